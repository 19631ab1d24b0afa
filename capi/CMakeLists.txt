# The C API (issue 14): librunsafe_c.so, a shared library with a versioned soname whose only
# exported symbols are the runsafe_* functions of include/runsafe.h. The kernel (static, PIC) and
# the built-in plugins are linked inside; their C++ dependencies (yaml-cpp, fmt, OpenSSL's
# libcrypto; Boost and Eigen are header-only) are runtime dependencies of the library only, so a
# consumer needs neither their headers nor a C++20 compiler.
# Added by the top-level CMakeLists.txt when RUNSAFE_BUILD_C_API is ON (it enables C).

# The soname's major version: bumped with RUNSAFE_C_API_VERSION in runsafe.h on an incompatible change.
set(RUNSAFE_C_SOVERSION 1 CACHE INTERNAL "soname version of librunsafe_c")
add_library(runsafe_c SHARED ${CMAKE_CURRENT_SOURCE_DIR}/src/runsafe_c.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/runsafe_c_compare.cpp)
add_library(runsafe::c ALIAS runsafe_c)
set_target_properties(runsafe_c PROPERTIES
  EXPORT_NAME c
  VERSION ${PROJECT_VERSION}
  SOVERSION ${RUNSAFE_C_SOVERSION}
  C_VISIBILITY_PRESET hidden
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/runsafe_c.map
  PUBLIC_HEADER ${CMAKE_CURRENT_SOURCE_DIR}/include/runsafe.h)
target_include_directories(runsafe_c PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(runsafe_c PRIVATE runsafe::kernel runsafe::builtin_plugins runsafe_warnings)
# cli/command_core.hpp (header only): compare's editions and rows, the CLI's and serve's own code.
target_include_directories(runsafe_c PRIVATE ${PROJECT_SOURCE_DIR}/cli)
target_link_libraries(runsafe_c PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(runsafe_c PRIVATE
  RUNSAFE_VERSION_MAJOR=${PROJECT_VERSION_MAJOR}
  RUNSAFE_VERSION_MINOR=${PROJECT_VERSION_MINOR}
  RUNSAFE_VERSION_PATCH=${PROJECT_VERSION_PATCH})
# Reproducible floating point, as in the kernel (nothing here computes, but keep the rule).
target_compile_options(runsafe_c PRIVATE -ffp-contract=off)
# --exclude-libs: symbols from the static archives (kernel, plugins) are never exported;
# the version script: nothing but runsafe_* is. --no-undefined: everything is resolved inside
# or by a runtime library (a sanitizer build resolves its runtime at load time instead).
target_link_options(runsafe_c PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/runsafe_c.map"
  "LINKER:--exclude-libs,ALL")
if(NOT RUNSAFE_SANITIZE)
  target_link_options(runsafe_c PRIVATE "LINKER:--no-undefined")
endif()

if(RUNSAFE_INSTALL)
  # Its own export set, so that find_package(runsafe COMPONENTS c) loads it without the kernel's
  # C++ dependencies (cmake/runsafeConfig.cmake.in).
  install(TARGETS runsafe_c EXPORT runsafeCTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          PUBLIC_HEADER DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT runsafeCTargets NAMESPACE runsafe::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/runsafe)
endif()
