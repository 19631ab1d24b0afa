# The runsafe command line. Each subcommand lives in its own cmd_*.cpp and registers itself.
file(GLOB RUNSAFE_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(runsafe ${RUNSAFE_CLI_SOURCES})
target_link_libraries(runsafe PRIVATE runsafe::kernel runsafe::builtin_plugins runsafe::serve runsafe_warnings CLI11::CLI11
                                      nlohmann_json::nlohmann_json fmt::fmt yaml-cpp)
# `runsafe simulate` uses the multibody model class directly (its objects come with
# runsafe::builtin_plugins) for the full histories and the cross-section sketch.
target_include_directories(runsafe PRIVATE ${PROJECT_SOURCE_DIR}/plugins/vehicle_multibody)
if(RUNSAFE_UNITY_BUILD)
  # Four batches of about four files: most of the saving, and both cores still busy.
  set_target_properties(runsafe PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 5)
endif()
if(RUNSAFE_INSTALL)
  install(TARGETS runsafe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
