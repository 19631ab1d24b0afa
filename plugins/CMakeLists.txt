# Provision and vehicle-model plugins. Each plugin lives in its own subfolder with a CMakeLists.txt;
# the plugin API headers are in plugins/api/runsafe/ (target runsafe::plugin_api).
add_library(runsafe_plugin_api INTERFACE)
add_library(runsafe::plugin_api ALIAS runsafe_plugin_api)
set_target_properties(runsafe_plugin_api PROPERTIES EXPORT_NAME plugin_api)
target_include_directories(runsafe_plugin_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/api>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(runsafe_plugin_api INTERFACE cxx_std_20)

# Plugins built in this tree land where an installed tree keeps them (lib/runsafe/plugins), so the
# kernel finds them from the build tree too (through the marker file, see the top CMakeLists.txt).
set(RUNSAFE_BUILD_PLUGIN_DIR "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/runsafe/plugins"
    CACHE INTERNAL "Plugin modules in the build tree")
set(RUNSAFE_INSTALL_PLUGIN_DIR "${CMAKE_INSTALL_LIBDIR}/runsafe/plugins"
    CACHE INTERNAL "Plugin modules, relative to the install prefix")
set(RUNSAFE_TEST_PLUGIN_DIR "${PROJECT_BINARY_DIR}/test-plugins"
    CACHE INTERNAL "Deliberately broken test plugins (never installed)")
set_property(GLOBAL PROPERTY RUNSAFE_BUILTIN_PLUGIN_IDS "")

# runsafe_add_plugin(<id> SOURCES <src>... [IMPL_SOURCES <src>...] [TEST] [NO_BUILTIN] [LINK <lib>...])
#   <id>: a C identifier (e.g. provision_sinusoid). Builds, from the same sources,
#   - MODULE target runsafe_<id> (file runsafe_<id>.so) with RUNSAFE_PLUGIN_MODULE, hidden
#     visibility, in lib/runsafe/plugins (TEST: in test-plugins/, not installed);
#   - OBJECT target runsafe_builtin_<id> with RUNSAFE_PLUGIN_BUILTIN_ID=<id>; unless TEST or
#     NO_BUILTIN it joins the built-in registry runsafe::builtin_plugins.
#   SOURCES are the files that expand RUNSAFE_EXPORT_PLUGIN_DESCRIPTOR (compiled once per form);
#   IMPL_SOURCES must not use either macro and are compiled once (OBJECT target runsafe_impl_<id>,
#   position-independent, hidden visibility) into both forms: the model code is the bulk of a
#   plugin's compile time, and both forms then run the very same object code.
function(runsafe_add_plugin id)
  cmake_parse_arguments(P "TEST;NO_BUILTIN" "" "SOURCES;IMPL_SOURCES;LINK" ${ARGN})
  set(impl_objs "")
  if(P_IMPL_SOURCES)
    set(impl runsafe_impl_${id})
    add_library(${impl} OBJECT ${P_IMPL_SOURCES})
    set_target_properties(${impl} PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                             VISIBILITY_INLINES_HIDDEN ON)
    target_link_libraries(${impl} PRIVATE runsafe::plugin_api runsafe_warnings ${P_LINK})
    set(impl_objs $<TARGET_OBJECTS:${impl}>)
  endif()
  set(mod runsafe_${id})
  add_library(${mod} MODULE ${P_SOURCES} ${impl_objs})
  set_target_properties(${mod} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                                          VISIBILITY_INLINES_HIDDEN ON)
  target_compile_definitions(${mod} PRIVATE RUNSAFE_PLUGIN_MODULE)
  # Every load hashes the whole module file (the trace's plugin hash) and a cold `runsafe check`
  # loads one: a Release module ships without its static symbol table (a fifth of the file);
  # the dynamic symbols that Boost.DLL looks up stay.
  target_link_options(${mod} PRIVATE $<$<CONFIG:Release>:LINKER:--strip-all>)
  target_link_libraries(${mod} PRIVATE runsafe::plugin_api Boost::headers runsafe_warnings ${P_LINK})
  if(P_TEST)
    set_target_properties(${mod} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${RUNSAFE_TEST_PLUGIN_DIR}")
  else()
    set_target_properties(${mod} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${RUNSAFE_BUILD_PLUGIN_DIR}")
    set_property(GLOBAL APPEND PROPERTY RUNSAFE_PLUGIN_MODULES ${mod})
    if(RUNSAFE_INSTALL)
      install(TARGETS ${mod} LIBRARY DESTINATION ${RUNSAFE_INSTALL_PLUGIN_DIR})
    endif()
  endif()

  set(obj runsafe_builtin_${id})
  add_library(${obj} OBJECT ${P_SOURCES})
  set_target_properties(${obj} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_definitions(${obj} PRIVATE RUNSAFE_PLUGIN_BUILTIN_ID=${id})
  target_link_libraries(${obj} PRIVATE runsafe::plugin_api runsafe_warnings ${P_LINK})
  if(NOT P_TEST AND NOT P_NO_BUILTIN)
    set_property(GLOBAL APPEND PROPERTY RUNSAFE_BUILTIN_PLUGIN_IDS ${id})
    set_property(GLOBAL APPEND PROPERTY RUNSAFE_BUILTIN_PLUGIN_LINKS ${P_LINK})
    set_property(GLOBAL APPEND PROPERTY RUNSAFE_BUILTIN_IMPL_OBJECTS ${impl_objs})
  endif()
endfunction()

file(GLOB RUNSAFE_PLUGIN_DIRS CONFIGURE_DEPENDS LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt")
foreach(f IN LISTS RUNSAFE_PLUGIN_DIRS)
  get_filename_component(d ${f} DIRECTORY)
  # The deliberately broken plugins exist for the tests only.
  if(d MATCHES "/test_[^/]*$" AND NOT RUNSAFE_BUILD_TESTS)
    continue()
  endif()
  add_subdirectory(${d})
endforeach()

# The built-in registry: a generated table of every registered plugin's descriptor function,
# compiled with the plugins' object files into one static library (no dlopen, no -rdynamic). The
# kernel does not link it: programs do (CLI, tests, benches, embedders), and call
# runsafe::initialize_builtin_plugins() (runsafe/builtin_plugins.hpp) once.
get_property(ids GLOBAL PROPERTY RUNSAFE_BUILTIN_PLUGIN_IDS)
list(SORT ids)
set(decls "")
set(entries "")
set(objs "")
foreach(id IN LISTS ids)
  string(APPEND decls "const ::runsafe::PluginDescriptor* ${id}();\n")
  string(APPEND entries "      {\"${id}\", &runsafe_builtin::${id}},\n")
  list(APPEND objs $<TARGET_OBJECTS:runsafe_builtin_${id}>)
endforeach()
get_property(impl_objs GLOBAL PROPERTY RUNSAFE_BUILTIN_IMPL_OBJECTS)
list(APPEND objs ${impl_objs})
configure_file(builtin_registry.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_registry.cpp @ONLY)
add_library(runsafe_builtin_plugins STATIC ${CMAKE_CURRENT_BINARY_DIR}/builtin_registry.cpp ${objs})
add_library(runsafe::builtin_plugins ALIAS runsafe_builtin_plugins)
set_target_properties(runsafe_builtin_plugins PROPERTIES EXPORT_NAME builtin_plugins
                                                         OUTPUT_NAME runsafe_builtin_plugins
                                                         POSITION_INDEPENDENT_CODE ON)
# Object files do not carry their link dependencies: the registry library links them.
get_property(links GLOBAL PROPERTY RUNSAFE_BUILTIN_PLUGIN_LINKS)
if(links)
  list(REMOVE_DUPLICATES links)
endif()
target_include_directories(runsafe_builtin_plugins PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/builtin>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The registry calls the kernel's register_builtin_plugins(); the warnings reach only our build.
target_link_libraries(runsafe_builtin_plugins PUBLIC runsafe::plugin_api runsafe::kernel
                                              PRIVATE $<BUILD_INTERFACE:runsafe_warnings> ${links})

# The kernel uses the plugin API types in its public headers; it links no plugin.
target_link_libraries(runsafe_kernel PUBLIC runsafe::plugin_api)
# The build tree's plugin directory reaches the kernel only through the build-tree marker file.
file(APPEND ${PROJECT_BINARY_DIR}/runsafe-build-tree.txt "plugins=${RUNSAFE_BUILD_PLUGIN_DIR}\n")
