# The vehicle and derivation tests use the vehicle model classes directly (their objects come
# with runsafe::builtin_plugins, which every test links); they only need the headers.
foreach(t test_vehicle test_derive test_multibody)
  if(TARGET ${t})
    target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/plugins/vehicle_rigid_rocking
                                            ${PROJECT_SOURCE_DIR}/plugins/vehicle_multibody)
  endif()
endforeach()
# Heavy multibody checks shrink under the sanitizer build (ASan+UBSan at -O1 is several times slower).
if(TARGET test_multibody AND RUNSAFE_SANITIZE)
  target_compile_definitions(test_multibody PRIVATE RUNSAFE_SANITIZE)
endif()
# The ABI 4 vehicle plugin module (plugins/test_vehicle_abi4) for the plugin batch test.
if(TARGET test_multibody)
  target_compile_definitions(test_multibody PRIVATE RUNSAFE_TEST_ABI4_PLUGIN="$<TARGET_FILE:runsafe_test_vehicle_abi4>")
  add_dependencies(test_multibody runsafe_test_vehicle_abi4)
endif()
