# A project that embeds runsafe from an installed tree (see docs/embedding.md).
cmake_minimum_required(VERSION 3.25)
project(runsafe_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(runsafe 0.1 REQUIRED)
add_executable(runsafe_consumer main.cpp)
target_link_libraries(runsafe_consumer PRIVATE runsafe::kernel runsafe::builtin_plugins)
target_compile_definitions(runsafe_consumer PRIVATE
  RUNSAFE_DATA_DIR="${runsafe_DATA_DIR}" RUNSAFE_PLUGIN_DIR="${runsafe_PLUGIN_DIR}")
