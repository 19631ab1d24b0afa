# Package consumer test: install this build into a private prefix, configure and build the
# consumer project in consumer/ against the INSTALLED tree only, and run it (one assessment via
# the installed plugin modules and one via the built-in registry). Part of the normal `ctest` run.
if(NOT RUNSAFE_INSTALL)
  return()
endif()
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(cbuild ${CMAKE_CURRENT_BINARY_DIR}/consumer-build)
add_test(NAME package.install
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${prefix})
if(RUNSAFE_SANITIZE)
  set(RUNSAFE_CONSUMER_FLAGS "-fsanitize=address,undefined")
else()
  set(RUNSAFE_CONSUMER_FLAGS "")
endif()
add_test(NAME package.configure
         COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/consumer -B ${cbuild}
                 -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
                 -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 # a sanitized kernel needs the sanitizer runtime in the consumer too
                 "-DCMAKE_CXX_FLAGS=${RUNSAFE_CONSUMER_FLAGS}"
                 "-DCMAKE_EXE_LINKER_FLAGS=${RUNSAFE_CONSUMER_FLAGS}")
add_test(NAME package.build COMMAND ${CMAKE_COMMAND} --build ${cbuild})
# Installed data (editions, ground classes, motion sets, records) carry no absolute path.
add_test(NAME package.data.relocatable
         COMMAND ${CMAKE_COMMAND} -DDIR=${prefix}/share/runsafe -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DBINARY=${PROJECT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/scan_paths.cmake)
set_tests_properties(package.data.relocatable PROPERTIES FIXTURES_REQUIRED runsafe_pkg_installed)
# The installed CLI, run with no options and no environment, finds everything under its prefix.
add_test(NAME package.installed_paths
         COMMAND ${CMAKE_COMMAND} -DPREFIX=${prefix} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DBINARY=${PROJECT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/installed_paths.cmake)
set_tests_properties(package.installed_paths PROPERTIES FIXTURES_REQUIRED runsafe_pkg_installed)
add_test(NAME package.run.modules COMMAND ${cbuild}/runsafe_consumer modules)
add_test(NAME package.run.builtin COMMAND ${cbuild}/runsafe_consumer builtin)
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP runsafe_pkg_installed)
set_tests_properties(package.configure PROPERTIES FIXTURES_REQUIRED runsafe_pkg_installed
                                                  FIXTURES_SETUP runsafe_pkg_configured)
set_tests_properties(package.build PROPERTIES FIXTURES_REQUIRED runsafe_pkg_configured
                                              FIXTURES_SETUP runsafe_pkg_built)
# The consumer's exit code decides (0: a decided verdict through the requested plugin path; 1: no
# decided verdict; 4: the module run fell back to a built-in; 64: bad usage). No output regular
# expression: under PASS_REGULAR_EXPRESSION CTest would ignore the exit code.
add_test(NAME package.run.usage COMMAND ${cbuild}/runsafe_consumer no-such-mode)
# What the example shows an embedder: the headline with its "indicative" label and numbers at
# display precision (usability review 2026-12-24 §3.4: a bare "pass" at 17 digits). The exit
# code is checked by package.run.builtin; this one checks the words.
add_test(NAME package.run.headline COMMAND ${cbuild}/runsafe_consumer builtin)
set_tests_properties(package.run.headline PROPERTIES FIXTURES_REQUIRED runsafe_pkg_built
                     PASS_REGULAR_EXPRESSION "response [0-9]+(\\.[0-9][0-9]?[0-9]?[0-9]?)? cm/s, limit [0-9]+(\\.[0-9][0-9]?[0-9]?[0-9]?)? cm/s, utilisation [0-9]+(\\.[0-9][0-9]?[0-9]?[0-9]?)?\nverdict (PASS|FAIL) — indicative: ")
set_tests_properties(package.run.modules package.run.builtin package.run.usage PROPERTIES
                     FIXTURES_REQUIRED runsafe_pkg_built)
# A consumer that reports a usage error must fail: proves that the exit code is what is checked.
set_tests_properties(package.run.usage PROPERTIES WILL_FAIL TRUE)

# The C API from the installed tree (capi/, docs/embedding.md): a C-only project with
# find_package(runsafe COMPONENTS c) builds the docs example and runs it on the installed data.
if(TARGET runsafe_c)
  set(RUNSAFE_CONSUMER_C_LINK_FLAGS "${RUNSAFE_CONSUMER_FLAGS}")
  set(RUNSAFE_CONSUMER_C_LIBS "")
  if(RUNSAFE_SANITIZE AND CMAKE_C_COMPILER_ID MATCHES "Clang")
    # as for the in-tree C programs (top-level CMakeLists.txt): UBSan's C++ part and libstdc++
    # (in the flags, not only the libraries: CMake's own compiler check links with the flags)
    string(APPEND RUNSAFE_CONSUMER_C_LINK_FLAGS " -fsanitize-link-c++-runtime -Wl,--no-as-needed -lstdc++")
    set(RUNSAFE_CONSUMER_C_LIBS "-lstdc++")
  endif()
  set(cbuild_c ${CMAKE_CURRENT_BINARY_DIR}/consumer-c-build)
  add_test(NAME package.c.configure
           COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/consumer_c -B ${cbuild_c}
                   -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
                   -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
                   -DRUNSAFE_C_EXAMPLE=${PROJECT_SOURCE_DIR}/docs/examples/embed.c
                   "-DCMAKE_C_FLAGS=${RUNSAFE_CONSUMER_FLAGS}"
                   "-DCMAKE_EXE_LINKER_FLAGS=${RUNSAFE_CONSUMER_C_LINK_FLAGS}"
                   "-DCMAKE_C_STANDARD_LIBRARIES=${RUNSAFE_CONSUMER_C_LIBS}")
  add_test(NAME package.c.build COMMAND ${CMAKE_COMMAND} --build ${cbuild_c})
  # exit 0 (pass) or 1 (fail): a decided verdict on the installed editions and ground classes
  add_test(NAME package.c.run
           COMMAND ${CMAKE_COMMAND} -DEXES=${cbuild_c}/runsafe_consumer_c -DDATA=${prefix}/share/runsafe
                   -P ${PROJECT_SOURCE_DIR}/tests/capi/run_example.cmake)
  set_tests_properties(package.c.configure PROPERTIES FIXTURES_REQUIRED runsafe_pkg_installed
                                                      FIXTURES_SETUP runsafe_pkg_c_configured)
  set_tests_properties(package.c.build PROPERTIES FIXTURES_REQUIRED runsafe_pkg_c_configured
                                                  FIXTURES_SETUP runsafe_pkg_c_built)
  set_tests_properties(package.c.run PROPERTIES FIXTURES_REQUIRED runsafe_pkg_c_built)
endif()

# The Python package as `cmake --install` installs it (python/CMakeLists.txt: its data and plugin
# folders are links to the prefix's own): imported from the prefix, it reads the prefix's data.
if(TARGET runsafe_python)
  add_test(NAME package.python
           COMMAND ${Python3_EXECUTABLE} -c "import os, sys, runsafe; p = os.path.realpath(sys.argv[1]); d = os.path.realpath(runsafe.data_root()); f = os.path.realpath(runsafe.__file__); assert f.startswith(p + os.sep), f; assert d == os.path.join(p, 'share', 'runsafe'), d; print(f, d, runsafe.check(teq=0.8, ground='G3'))" ${prefix})
  set_tests_properties(package.python PROPERTIES FIXTURES_REQUIRED runsafe_pkg_installed
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${prefix}/${RUNSAFE_PYTHON_INSTALL_DIR}")
endif()

# The Debian package (cpack -G DEB): package.deb makes it and checks its contents (deb.sh);
# package.dpkg installs it with the real dpkg into a scratch root with a database of its own, runs
# it there with the trees hidden and removes it (dpkg.sh). Neither touches the machine's /usr or
# dpkg database. Made from the Release build only; label "deb".
set(RUNSAFE_DEB_OUT ${CMAKE_CURRENT_BINARY_DIR}/deb)
if(RUNSAFE_SANITIZE)
  foreach(t package.deb package.dpkg)
    add_test(NAME ${t} COMMAND sh -c "echo 'skipped: the Debian package is made from the Release build (scripts/test.sh), not the sanitizer build'; exit 77")
  endforeach()
else()
  add_test(NAME package.deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${RUNSAFE_DEB_OUT})
  add_test(NAME package.dpkg COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dpkg.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${RUNSAFE_DEB_OUT})
  set_tests_properties(package.deb PROPERTIES TIMEOUT 300 FIXTURES_SETUP runsafe_deb)
  # (a skipped package.deb leaves no package: package.dpkg then skips too)
  set_tests_properties(package.dpkg PROPERTIES TIMEOUT 120 FIXTURES_REQUIRED runsafe_deb)
endif()
set_tests_properties(package.deb package.dpkg PROPERTIES SKIP_RETURN_CODE 77 LABELS deb)
