cmake_minimum_required(VERSION 3.25)
project(runsafe VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Code-provision engine for the running safety of railway vehicles on structures")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Tests, benchmarks and install default to ON only when runsafe is the top project (fmt, CLI11).
option(RUNSAFE_BUILD_TESTS "Build the unit tests" ${PROJECT_IS_TOP_LEVEL})
option(RUNSAFE_BUILD_BENCH "Build the Google Benchmark targets" ${PROJECT_IS_TOP_LEVEL})
option(RUNSAFE_INSTALL "Generate the install target" ${PROJECT_IS_TOP_LEVEL})
option(RUNSAFE_WARNINGS_AS_ERRORS "Treat warnings as errors (CI)" OFF)
# The CLI's subcommand files each instantiate the same CLI11, nlohmann/json and fmt code; compiled
# in a few batches that code is generated once per batch instead of once per file (the largest part
# of a clean build). OFF gives one object per file (faster incremental rebuilds of one command).
option(RUNSAFE_UNITY_BUILD "Compile the CLI's subcommand files in unity batches" ON)

include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
# libyaml scans and parses the YAML data files (yaml-cpp holds the tree): plugins/common/strict_yaml.hpp.
find_package(PkgConfig REQUIRED)
pkg_check_modules(RUNSAFE_LIBYAML REQUIRED IMPORTED_TARGET GLOBAL yaml-0.1)

# Warnings live on an unexported interface target; only our own targets link it.
add_library(runsafe_warnings INTERFACE)
target_compile_options(runsafe_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wfloat-conversion
                       -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
if(RUNSAFE_WARNINGS_AS_ERRORS)
  target_compile_options(runsafe_warnings INTERFACE -Werror)
endif()

option(RUNSAFE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
if(RUNSAFE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 at -O1 with ASan reports false -Wmaybe-uninitialized inside libstdc++'s <regex>
  # (std::function moves in regex_automaton.h); only the sanitizer build turns it off.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(runsafe_warnings INTERFACE -Wno-maybe-uninitialized)
  else()
    # clang links UBSan's C++ part (vptr checks in the C++ libraries) and libstdc++ only when its
    # driver links C++; the C programs of the C API tests need both too.
    add_link_options($<$<LINK_LANGUAGE:C>:-fsanitize-link-c++-runtime>)
    set(CMAKE_C_STANDARD_LIBRARIES "${CMAKE_C_STANDARD_LIBRARIES} -lstdc++")
  endif()
endif()

# The build-tree marker: a binary of this build tree (CLI, tests, benches, modules) finds the
# shipped data of the source tree through this file (runsafe/paths.hpp); nothing of the build or
# source tree is compiled into the kernel, so an installed library carries no such path.
file(WRITE ${PROJECT_BINARY_DIR}/runsafe-build-tree.txt
     "# runsafe build tree (read by kernel/src/paths.cpp)\nsource=${PROJECT_SOURCE_DIR}\n")
set(RUNSAFE_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Folder with third-party reference records")

# The shipped data (editions, ground classes, vehicles, motion sets, records with their manifest,
# licences and attribution) under <dest>: share/runsafe of a prefix, and again inside the Python
# wheel's package (python/CMakeLists.txt; extra arguments such as COMPONENT go to every install()).
function(runsafe_install_data dest)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/provisions/ DESTINATION ${dest}/provisions ${ARGN}
          FILES_MATCHING PATTERN "*.yaml")
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/ground_classes/ DESTINATION ${dest}/ground_classes ${ARGN})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/vehicles/ DESTINATION ${dest}/vehicles ${ARGN}
          FILES_MATCHING PATTERN "*.yaml")
  # The motion set keeps its relative record paths (../data/records/) when installed.
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/motion_sets/ DESTINATION ${dest}/motion_sets ${ARGN})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${dest}/data ${ARGN})
  install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/NOTICE DESTINATION ${dest} ${ARGN})
endfunction()

add_subdirectory(kernel)
add_subdirectory(plugins)
add_subdirectory(serve)
add_subdirectory(cli)
# The tools (setup.py builds them for the wheel): the CLI (kernel, built-in plugins, HTTP service
# inside) and the shipped plugin modules, which a check loads in preference to the built-ins. The
# main job (scripts/main.sh) builds the target runsafe alone: its check runs on the built-ins.
get_property(runsafe_plugin_modules GLOBAL PROPERTY RUNSAFE_PLUGIN_MODULES)
add_custom_target(runsafe_tools)
add_dependencies(runsafe_tools runsafe ${runsafe_plugin_modules})
# The C API, librunsafe_c.so (runsafe::c; capi/). C is enabled here: language settings are
# directory-scoped and the C test programs live under tests/.
option(RUNSAFE_BUILD_C_API "Build the C API (librunsafe_c.so, target runsafe::c)" ON)
if(RUNSAFE_BUILD_C_API)
  enable_language(C)
  add_subdirectory(capi)
endif()

# The Python package (python/, docs/python.md), built with pybind11 against Debian's interpreter
# (/usr/bin/python3 has numpy, pytest and dask; a pyenv python3 on PATH may not). Off by default in
# the sanitizer build: CPython loading an ASan-instrumented extension needs the ASan runtime
# preloaded (LD_PRELOAD), which the test would then have to fake; its pytest entry is a stated skip.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the runsafe package")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
set(RUNSAFE_PYTHON_DEFAULT OFF)
if(pybind11_FOUND AND NOT RUNSAFE_SANITIZE)
  set(RUNSAFE_PYTHON_DEFAULT ON)
endif()
option(RUNSAFE_PYTHON "Build the Python package runsafe (pybind11)" ${RUNSAFE_PYTHON_DEFAULT})
if(RUNSAFE_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "RUNSAFE_PYTHON=ON needs pybind11 (Debian pybind11-dev) and Python 3 headers (python3-dev)")
  endif()
  add_subdirectory(python)
endif()

if(RUNSAFE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RUNSAFE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Install and export (plugin-kernel issue): kernel + built-in plugins + plugin API headers,
# plugins under lib/runsafe/plugins (see plugins/CMakeLists.txt), data under share/runsafe, and a
# relocatable runsafeConfig.cmake with the runsafe:: namespace.
if(RUNSAFE_INSTALL)
  include(CMakePackageConfigHelpers)
  set(RUNSAFE_INSTALL_DATA_DIR "${CMAKE_INSTALL_DATADIR}/runsafe")
  set(RUNSAFE_INSTALL_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/runsafe")
  # runsafe_warnings is not exported (CLI11 style): it is our build's policy, not a consumer's.
  install(TARGETS runsafe_kernel runsafe_plugin_api runsafe_builtin_plugins
          EXPORT runsafeTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY kernel/include/runsafe plugins/api/runsafe plugins/builtin/runsafe
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.hpp")
  install(FILES ${PROJECT_BINARY_DIR}/kernel/include/runsafe/version.hpp
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/runsafe)
  runsafe_install_data(${RUNSAFE_INSTALL_DATA_DIR})
  install(EXPORT runsafeTargets NAMESPACE runsafe:: DESTINATION ${RUNSAFE_INSTALL_CMAKE_DIR})
  configure_package_config_file(cmake/runsafeConfig.cmake.in
    ${PROJECT_BINARY_DIR}/runsafeConfig.cmake INSTALL_DESTINATION ${RUNSAFE_INSTALL_CMAKE_DIR}
    PATH_VARS RUNSAFE_INSTALL_DATA_DIR RUNSAFE_INSTALL_PLUGIN_DIR)
  # Pre-1.0: a minor bump may break the API (the plugin ABI is versioned separately).
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/runsafeConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/runsafeConfig.cmake ${PROJECT_BINARY_DIR}/runsafeConfigVersion.cmake
          DESTINATION ${RUNSAFE_INSTALL_CMAKE_DIR})
endif()

# The Debian package (docs/packaging.md): `cpack -G DEB` in a build tree gives runsafe_<version>_<arch>.deb
# with everything `cmake --install` installs except the Python package (pip installs that:
# pyproject.toml): the CLI, the plugin modules, the data with their licences, the kernel and C
# libraries with their headers and CMake package, the man pages. Installed under /usr, it finds its
# data relative to its binaries (runsafe/paths.hpp, rule 4).
if(RUNSAFE_INSTALL)
  set(CPACK_PACKAGE_NAME runsafe)
  set(CPACK_PACKAGE_VENDOR "the runsafe contributors")
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
  set(CPACK_PACKAGE_DESCRIPTION
      "runsafe checks the running safety of railway vehicles on structures during earthquakes by the spectral intensity SI (RTRI's Displacement Limits standard): the runsafe command line, provision and vehicle plugins, the shipped editions, ground classes, design motions and records with their provenance and licences, the C API (librunsafe_c) and the C++ kernel with its CMake package.")
  set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
  set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
  # The maintainer field is required by dpkg; the project has no mail address (.invalid is reserved).
  set(CPACK_DEBIAN_PACKAGE_MAINTAINER "the runsafe contributors <runsafe@example.invalid>")
  set(CPACK_DEBIAN_PACKAGE_SECTION science)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  # Depends: computed from the binaries by dpkg-shlibdeps (dpkg-dev): libyaml-cpp, libfmt, libssl, ...
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  # The linker cache through dpkg's ldconfig trigger (Debian policy 8.1.1), not maintainer scripts:
  # the triggers file goes in, and CPack's own postinst/postrm running ldconfig are taken out after
  # packing (CPack has no switch for them; the script says why it matters).
  set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${PROJECT_SOURCE_DIR}/cmake/debian/triggers)
  set(CPACK_POST_BUILD_SCRIPTS ${PROJECT_SOURCE_DIR}/cmake/deb-ldconfig-trigger.cmake)
  # That script builds the package again with gzip: CPack's own archive stays uncompressed, so
  # the data are compressed once (the same CPU time as CPack's gzip alone: docs/packaging.md).
  set(CPACK_DEBIAN_COMPRESSION_TYPE none)
  # One package of the default component: the Python package (component python) is left to pip,
  # and python_wheel is setup.py's staging.
  set(CPACK_DEB_COMPONENT_INSTALL ON)
  set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
  set(CPACK_COMPONENTS_ALL Unspecified)
  include(CPack)
endif()
