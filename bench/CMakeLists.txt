find_package(benchmark REQUIRED)
file(GLOB RUNSAFE_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
list(FILTER RUNSAFE_BENCH_SOURCES EXCLUDE REGEX "builtin_init")
foreach(src IN LISTS RUNSAFE_BENCH_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  # builtin_init.cpp registers the built-in plugins before main (the kernel links none).
  add_executable(${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/builtin_init.cpp)
  target_link_libraries(${name} PRIVATE runsafe::kernel runsafe::builtin_plugins runsafe_warnings
                                        benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE RUNSAFE_SHARED_DIR="${RUNSAFE_SHARED_DIR}"
                                             RUNSAFE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# bench_assess writes its ground class with the tests' fixture writer (a header of the kernel only).
target_include_directories(bench_assess PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# bench_vehicle times MultibodyModel::run_batch against run() directly (the plugin's own header).
target_include_directories(bench_vehicle PRIVATE ${PROJECT_SOURCE_DIR}/plugins/vehicle_multibody)
target_link_libraries(bench_vehicle PRIVATE fmt::fmt)
