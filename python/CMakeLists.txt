# The Python package `runsafe` (docs/python.md): the compiled extension runsafe._runsafe (pybind11)
# beside the pure-Python modules, laid out under <build>/python/runsafe so that
# `PYTHONPATH=<build>/python /usr/bin/python3 -c "import runsafe"` works without installing.
set(RUNSAFE_PYTHON_PACKAGE_DIR "${PROJECT_BINARY_DIR}/python/runsafe")

pybind11_add_module(runsafe_python MODULE NO_EXTRAS src/module.cpp)
# cli/command_core.hpp (header only): compare's editions and rows, the CLI's and serve's own code.
target_include_directories(runsafe_python PRIVATE ${PROJECT_SOURCE_DIR}/cli)
set_target_properties(runsafe_python PROPERTIES OUTPUT_NAME _runsafe
                                                LIBRARY_OUTPUT_DIRECTORY "${RUNSAFE_PYTHON_PACKAGE_DIR}")
# The kernel and the built-in plugins are linked in (both static, position-independent): the
# module needs no plugin files to run (modules on the search path still take precedence, as in
# the CLI, so that traces name the same plugin source as `runsafe check`).
target_link_libraries(runsafe_python PRIVATE runsafe::kernel runsafe::builtin_plugins runsafe_warnings
                                             nlohmann_json::nlohmann_json fmt::fmt)
# pybind11's headers trip -Wshadow and -Wold-style-cast; they are system headers here.
target_compile_options(runsafe_python PRIVATE -Wno-shadow -Wno-old-style-cast)

# The pure-Python part is copied next to the extension at build time (edits are picked up by a rebuild).
file(GLOB RUNSAFE_PY_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/runsafe/*.py")
set(RUNSAFE_PY_COPIES "")
foreach(src IN LISTS RUNSAFE_PY_SOURCES)
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT "${RUNSAFE_PYTHON_PACKAGE_DIR}/${name}"
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} "${RUNSAFE_PYTHON_PACKAGE_DIR}/${name}"
                     DEPENDS ${src} VERBATIM)
  list(APPEND RUNSAFE_PY_COPIES "${RUNSAFE_PYTHON_PACKAGE_DIR}/${name}")
endforeach()
add_custom_target(runsafe_python_sources ALL DEPENDS ${RUNSAFE_PY_COPIES})
add_dependencies(runsafe_python runsafe_python_sources)

# Installing the package. The package folder is laid out as an install prefix of its own:
# runsafe/<libdir>/_runsafe*.so, runsafe/<libdir>/runsafe/plugins/, runsafe/<datadir>/runsafe/, because the
# kernel inside the extension finds its data and plugins relative to the binary that holds it
# (runsafe/paths.hpp, rule 4: <binary>/../<datadir>/runsafe); __init__.py loads the extension from
# there. Two forms:
#  - component python_wheel (not part of a plain `cmake --install`): the whole package with real
#    copies of the data and plugins, staged by setup.py for `pip install .` and the wheel;
#  - component python (part of `cmake --install`): the package under RUNSAFE_PYTHON_INSTALL_DIR,
#    whose <datadir> and <libdir>/runsafe are relative symbolic links to the prefix's own (the
#    data and plugins are installed once).
if(RUNSAFE_INSTALL)
  get_property(runsafe_plugin_modules GLOBAL PROPERTY RUNSAFE_PLUGIN_MODULES)
  file(GLOB RUNSAFE_PY_INSTALL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/runsafe/*.py")

  install(TARGETS runsafe_python LIBRARY DESTINATION runsafe/${CMAKE_INSTALL_LIBDIR}
          COMPONENT python_wheel EXCLUDE_FROM_ALL)
  install(TARGETS ${runsafe_plugin_modules} LIBRARY DESTINATION runsafe/${RUNSAFE_INSTALL_PLUGIN_DIR}
          COMPONENT python_wheel EXCLUDE_FROM_ALL)
  install(FILES ${RUNSAFE_PY_INSTALL_SOURCES} DESTINATION runsafe COMPONENT python_wheel EXCLUDE_FROM_ALL)
  runsafe_install_data(runsafe/${CMAKE_INSTALL_DATADIR}/runsafe COMPONENT python_wheel EXCLUDE_FROM_ALL)

  # Debian's layout: /usr/lib/python3/dist-packages for the /usr prefix, and the versioned
  # lib/python3.X/dist-packages that Debian's python3 searches under /usr/local (another prefix
  # needs PYTHONPATH, or this option set to a folder on sys.path).
  if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    set(runsafe_py_default "lib/python3/dist-packages")
  else()
    set(runsafe_py_default "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
  endif()
  set(RUNSAFE_PYTHON_INSTALL_DIR "${runsafe_py_default}" CACHE STRING
      "Where cmake --install puts the Python package runsafe, relative to the prefix")
  set(pkg "${RUNSAFE_PYTHON_INSTALL_DIR}/runsafe")
  install(TARGETS runsafe_python LIBRARY DESTINATION ${pkg}/${CMAKE_INSTALL_LIBDIR} COMPONENT python)
  install(FILES ${RUNSAFE_PY_INSTALL_SOURCES} DESTINATION ${pkg} COMPONENT python)
  file(RELATIVE_PATH to_data "/p/${pkg}" "/p/${CMAKE_INSTALL_DATADIR}")
  file(RELATIVE_PATH to_lib "/p/${pkg}/${CMAKE_INSTALL_LIBDIR}" "/p/${CMAKE_INSTALL_LIBDIR}/runsafe")
  install(CODE "
    set(pkg \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${pkg}\")
    file(CREATE_LINK \"${to_data}\" \"\${pkg}/${CMAKE_INSTALL_DATADIR}\" SYMBOLIC)
    file(CREATE_LINK \"${to_lib}\" \"\${pkg}/${CMAKE_INSTALL_LIBDIR}/runsafe\" SYMBOLIC)
    message(STATUS \"Installing: \${pkg}/${CMAKE_INSTALL_DATADIR} -> ${to_data} (and ${CMAKE_INSTALL_LIBDIR}/runsafe)\")
  " COMPONENT python)
endif()
