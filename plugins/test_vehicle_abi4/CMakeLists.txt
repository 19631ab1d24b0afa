# A vehicle plugin module of plugin ABI 4 (the table ends after `simulate`: no batch entries), for
# the test that the host still loads such a module file, runs it one simulation at a time and
# derives the same numbers (tests/unit/multibody/test_plugin_batch.cpp). The multibody car's own
# object code inside an ABI 4 descriptor; built only with the tests, never installed, in a folder
# of its own (no other test scans it).
add_library(runsafe_test_vehicle_abi4 MODULE vehicle_abi4.cpp $<TARGET_OBJECTS:runsafe_impl_vehicle_multibody>)
set_target_properties(runsafe_test_vehicle_abi4 PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON
                      LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/test-plugins-abi4")
target_compile_definitions(runsafe_test_vehicle_abi4 PRIVATE RUNSAFE_PLUGIN_MODULE)
target_include_directories(runsafe_test_vehicle_abi4 PRIVATE ${PROJECT_SOURCE_DIR}/plugins/vehicle_multibody)
target_link_libraries(runsafe_test_vehicle_abi4 PRIVATE runsafe::plugin_api Boost::headers runsafe_warnings
                      nlohmann_json::nlohmann_json fmt::fmt yaml-cpp PkgConfig::RUNSAFE_LIBYAML Eigen3::Eigen)
