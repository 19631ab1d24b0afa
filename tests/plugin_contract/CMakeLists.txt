# Wiring for the plugin contract tests (tests/unit/test_plugins.cpp): the module directories and
# the built-in variants of the deliberately broken test plugins.
if(TARGET test_plugins)
  target_link_libraries(test_plugins PRIVATE runsafe_test_broken_builtin)
  target_compile_definitions(test_plugins PRIVATE
    RUNSAFE_TEST_PLUGIN_DIR="${RUNSAFE_TEST_PLUGIN_DIR}"
    RUNSAFE_BUILD_PLUGIN_DIR="${RUNSAFE_BUILD_PLUGIN_DIR}")
  add_dependencies(test_plugins runsafe_test_plugins runsafe_provision_sinusoid
                   runsafe_provision_si_envelope runsafe_provision_pv_table
                   runsafe_vehicle_rigid_rocking)
endif()
# The guard tests run the CLI on the deliberately broken modules.
if(TARGET test_plugin_guard)
  target_compile_definitions(test_plugin_guard PRIVATE RUNSAFE_TEST_PLUGIN_DIR="${RUNSAFE_TEST_PLUGIN_DIR}")
  add_dependencies(test_plugin_guard runsafe_test_plugins)
endif()
foreach(t test_engine test_edition)
  if(TARGET ${t})
    target_compile_definitions(${t} PRIVATE RUNSAFE_BUILD_PLUGIN_DIR="${RUNSAFE_BUILD_PLUGIN_DIR}")
    add_dependencies(${t} runsafe_provision_sinusoid runsafe_provision_si_envelope
                     runsafe_provision_pv_table)
  endif()
endforeach()
