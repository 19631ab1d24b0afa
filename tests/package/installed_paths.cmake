# Runs the INSTALLED `runsafe paths --json` with no options and no RUNSAFE_* environment and fails
# unless it exits 0 and every directory it reports exists and lies under the install prefix; also
# fails when the installed version.hpp names the source or build tree, or the export file names
# runsafe_warnings or links the built-in plugins into runsafe::kernel. Usage:
#   cmake -DPREFIX=<prefix> -DSOURCE=<source dir> -DBINARY=<build dir> -P installed_paths.cmake
cmake_policy(VERSION 3.25)
set(cli "${PREFIX}/bin/runsafe")
if(NOT EXISTS "${cli}")
  message(FATAL_ERROR "no installed CLI at ${cli}")
endif()
execute_process(
  COMMAND env -u RUNSAFE_PROVISIONS_DIR -u RUNSAFE_GROUND_DIR -u RUNSAFE_VEHICLES_DIR
          -u RUNSAFE_PLUGIN_PATH "${cli}" paths --json
  WORKING_DIRECTORY "${PREFIX}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installed `runsafe paths --json` exited ${rc}: ${err}")
endif()
file(REAL_PATH "${PREFIX}" prefix_real)
string(JSON n LENGTH "${out}")
if(n LESS 4)
  message(FATAL_ERROR "expected at least 4 entries (editions, ground classes, vehicles, plugins):\n${out}")
endif()
math(EXPR last "${n} - 1")
set(kinds "")
foreach(i RANGE ${last})
  string(JSON kind GET "${out}" ${i} kind)
  string(JSON path GET "${out}" ${i} path)
  string(JSON rule GET "${out}" ${i} rule)
  string(JSON exists GET "${out}" ${i} exists)
  list(APPEND kinds "${kind}")
  string(FIND "${path}/" "${prefix_real}/" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "${kind}: ${path} (rule: ${rule}) is not under the install prefix ${prefix_real}")
  endif()
  if(NOT exists)
    message(FATAL_ERROR "${kind}: ${path} does not exist")
  endif()
  message(STATUS "${kind}: ${path} (${rule})")
endforeach()
foreach(k editions "ground classes" vehicles plugins)
  if(NOT k IN_LIST kinds)
    message(FATAL_ERROR "no '${k}' entry in:\n${out}")
  endif()
endforeach()
file(READ "${PREFIX}/include/runsafe/version.hpp" version)
foreach(p "${SOURCE}" "${BINARY}")
  string(FIND "${version}" "${p}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "installed version.hpp names ${p}")
  endif()
endforeach()
# The project's warning flags are its own build policy: the installed package must not export them.
file(GLOB exports "${PREFIX}/lib*/cmake/runsafe/runsafeTargets*.cmake")
if(NOT exports)
  message(FATAL_ERROR "no installed runsafeTargets*.cmake under ${PREFIX}")
endif()
foreach(f IN LISTS exports)
  file(READ "${f}" text)
  string(FIND "${text}" "runsafe_warnings" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "${f} exports runsafe_warnings")
  endif()
  # The kernel links no plugin: only runsafe::builtin_plugins carries the built-ins.
  string(REGEX MATCH "set_target_properties\\(runsafe::kernel[^)]*\\)" kernel_props "${text}")
  string(FIND "${kernel_props}" "builtin_plugins" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "${f}: runsafe::kernel links the built-in plugins: ${kernel_props}")
  endif()
endforeach()
# The installed motion set names its records as ../data/records/... (pinned by SHA-256): they lie
# in its data directory <prefix>/share/runsafe, so the confinement (docs/security.md) lets the
# installed CLI derive from it. A 2-point grid keeps it to about a second.
set(mset "${PREFIX}/share/runsafe/motion_sets/paper11.yaml")
if(NOT EXISTS "${mset}")
  message(FATAL_ERROR "no installed motion set at ${mset}")
endif()
set(work "${BINARY}/tests/package/derive-installed")
file(REMOVE_RECURSE "${work}")
file(MAKE_DIRECTORY "${work}")
execute_process(
  COMMAND env -u RUNSAFE_PROVISIONS_DIR -u RUNSAFE_GROUND_DIR -u RUNSAFE_VEHICLES_DIR
          -u RUNSAFE_PLUGIN_PATH "${cli}" derive --motions "${mset}" --teq-min 0.8 --teq-max 0.9
          --teq-step 0.1 --threads 1 --out "${work}/si.yaml"
  WORKING_DIRECTORY "${work}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${work}/si.yaml")
  message(FATAL_ERROR "installed `runsafe derive --motions ${mset}` exited ${rc}:\n${out}\n${err}")
endif()
string(FIND "${out}" "over 11 motions" at)
if(at EQUAL -1)
  message(FATAL_ERROR "installed derive did not use all 11 motions of the shipped set:\n${out}\n${err}")
endif()
message(STATUS "derive from the installed motion set: ok")
