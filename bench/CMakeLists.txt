find_package(benchmark REQUIRED)
file(GLOB RUNSAFE_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
foreach(src IN LISTS RUNSAFE_BENCH_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE runsafe::kernel runsafe_warnings benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE RUNSAFE_SHARED_DIR="${RUNSAFE_SHARED_DIR}"
                                             RUNSAFE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
