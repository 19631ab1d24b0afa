# Deliberately broken plugins for the contract tests (tests/unit/test_plugins.cpp): modules in
# test-plugins/ and object libraries for the built-in path; neither is installed nor shipped.
foreach(p wrong_abi missing_entry throwing_factory)
  runsafe_add_plugin(test_${p} TEST SOURCES ${p}.cpp)
endforeach()
# A library with the three built-in variants for the tests.
add_library(runsafe_test_broken_builtin STATIC $<TARGET_OBJECTS:runsafe_builtin_test_wrong_abi>
            $<TARGET_OBJECTS:runsafe_builtin_test_missing_entry>
            $<TARGET_OBJECTS:runsafe_builtin_test_throwing_factory>)
target_link_libraries(runsafe_test_broken_builtin PUBLIC runsafe::plugin_api)
add_custom_target(runsafe_test_plugins DEPENDS runsafe_test_wrong_abi runsafe_test_missing_entry
                                               runsafe_test_throwing_factory)
