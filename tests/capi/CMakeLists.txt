# The C API (capi/): a C99 test program (test_capi.c, test_capi_errors.c) against librunsafe_c.so
# compared with the CLI's trace, the exported-symbol check, the docs example built as C99 and as
# C++17, and the example's listing in docs/embedding.md. The installed-tree C consumer is in tests/package/.
if(NOT TARGET runsafe_c)
  return()
endif()
find_package(Threads REQUIRED)

# Strict C: the header and the test are plain C99 (no GNU extensions, every warning an error).
set(RUNSAFE_C_STRICT -Wall -Wextra -pedantic -Werror -Wstrict-prototypes -Wmissing-prototypes -Wshadow)

add_executable(test_capi ${CMAKE_CURRENT_SOURCE_DIR}/test_capi.c ${CMAKE_CURRENT_SOURCE_DIR}/test_capi_errors.c)
set_target_properties(test_capi PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(test_capi PRIVATE ${RUNSAFE_C_STRICT})
target_link_libraries(test_capi PRIVATE runsafe::c Threads::Threads m)
add_dependencies(test_capi runsafe)
set(capi_args $<TARGET_FILE:runsafe> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME "capi: default job equals the CLI" COMMAND test_capi default-job ${capi_args})
add_test(NAME "capi: user motion equals the CLI" COMMAND test_capi record ${capi_args})
add_test(NAME "capi: error paths" COMMAND test_capi errors ${capi_args})
add_test(NAME "capi: threads" COMMAND test_capi threads ${capi_args})
add_test(NAME "capi: warnings, handles, lengths and UTF-8 (issue 23)" COMMAND test_capi handles ${capi_args})
add_test(NAME "capi: version" COMMAND test_capi version ${capi_args} ${PROJECT_VERSION})
add_test(NAME "capi: compare in English and Japanese" COMMAND test_capi compare ${capi_args})
# The record test loads the plugin modules of the build tree, as the CLI does.
set_tests_properties("capi: user motion equals the CLI" PROPERTIES
  ENVIRONMENT "RUNSAFE_PLUGIN_PATH=${RUNSAFE_BUILD_PLUGIN_DIR}")

# Only runsafe_* is exported, the soname is versioned, and every function of runsafe.h is there.
add_test(NAME "capi: exports only the C API"
         COMMAND ${CMAKE_COMMAND} -DLIB=$<TARGET_FILE:runsafe_c> -DHEADER=${PROJECT_SOURCE_DIR}/capi/include/runsafe.h
                 -DSONAME=$<TARGET_SONAME_FILE_NAME:runsafe_c> -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake)

# The docs example (docs/examples/embed.c) as C99 and, from a copy named .cpp, as C++17: a
# pre-C++20 code base uses runsafe through this header (the C++ headers need C++20).
set(example ${PROJECT_SOURCE_DIR}/docs/examples/embed.c)
add_executable(capi_example_c99 ${example})
set_target_properties(capi_example_c99 PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(capi_example_c99 PRIVATE ${RUNSAFE_C_STRICT})
target_link_libraries(capi_example_c99 PRIVATE runsafe::c)
configure_file(${example} ${CMAKE_CURRENT_BINARY_DIR}/embed_cxx17.cpp COPYONLY)
add_executable(capi_example_cxx17 ${CMAKE_CURRENT_BINARY_DIR}/embed_cxx17.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cxx17_header.cpp)
set_target_properties(capi_example_cxx17 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(capi_example_cxx17 PRIVATE -Wall -Wextra -Wpedantic -Werror -Wold-style-cast)
# GCC checks the header for a literal 0 used as a null pointer; clang also flags the example's
# own NULL (its stddef.h expands it to __null), which is correct C and C++.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(capi_example_cxx17 PRIVATE -Wzero-as-null-pointer-constant)
endif()
target_link_libraries(capi_example_cxx17 PRIVATE runsafe::c)
# Both builds must give a decided verdict (exit 0 pass, 1 fail) and print the same lines.
add_test(NAME "capi: docs example as C99 and as C++17"
         COMMAND ${CMAKE_COMMAND} "-DEXES=$<TARGET_FILE:capi_example_c99>;$<TARGET_FILE:capi_example_cxx17>"
                 -DDATA=${PROJECT_SOURCE_DIR} -DDOC=${PROJECT_SOURCE_DIR}/docs/embedding.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_example.cmake)
add_test(NAME "capi: docs/embedding.md shows the example"
         COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/docs/embedding.md -DEXAMPLE=${example}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_listing.cmake)
