find_package(ZLIB REQUIRED)
# test_serve (tests/unit/test_serve.cpp, tests/unit/serve/) is built by the loop of
# tests/CMakeLists.txt; it also needs the server library and the HTTP client.
target_link_libraries(test_serve PRIVATE runsafe::serve PkgConfig::HTTPLIB ZLIB::ZLIB)
target_include_directories(test_serve PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
