# The vehicle and derivation tests use the rigid-rocking model class directly (its objects come
# with the kernel's built-in plugin registry); they only need its header.
foreach(t test_vehicle test_derive)
  if(TARGET ${t})
    target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/plugins/vehicle_rigid_rocking)
  endif()
endforeach()
