# The Python package `runsafe` (docs/python.md): the compiled extension runsafe._runsafe (pybind11)
# beside the pure-Python modules, laid out under <build>/python/runsafe so that
# `PYTHONPATH=<build>/python /usr/bin/python3 -c "import runsafe"` works without installing.
set(RUNSAFE_PYTHON_PACKAGE_DIR "${PROJECT_BINARY_DIR}/python/runsafe")

pybind11_add_module(runsafe_python MODULE NO_EXTRAS src/module.cpp)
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
