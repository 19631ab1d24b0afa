# The runsafe command line. Each subcommand lives in its own cmd_*.cpp and registers itself.
file(GLOB RUNSAFE_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(runsafe ${RUNSAFE_CLI_SOURCES})
target_link_libraries(runsafe PRIVATE runsafe::kernel runsafe_warnings CLI11::CLI11
                                      nlohmann_json::nlohmann_json fmt::fmt yaml-cpp)
if(RUNSAFE_INSTALL)
  install(TARGETS runsafe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
