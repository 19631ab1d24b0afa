# Planar multibody vehicle model (issue 11): MODULE runsafe_vehicle_multibody.so and the built-in
# registry entry, from the same sources. Parameters come from vehicles/*.yaml (never compiled in).
runsafe_add_plugin(vehicle_multibody SOURCES plugin.cpp multibody.cpp vehicle_file.cpp
                   LINK nlohmann_json::nlohmann_json fmt::fmt yaml-cpp Eigen3::Eigen)
foreach(t runsafe_vehicle_multibody runsafe_builtin_vehicle_multibody)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/vehicle_file.cpp TARGET_DIRECTORY ${t}
    PROPERTIES COMPILE_DEFINITIONS
    "RUNSAFE_SOURCE_VEHICLES_DIR=\"${PROJECT_SOURCE_DIR}/vehicles\";RUNSAFE_INSTALL_VEHICLES_DIR=\"${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/runsafe/vehicles\"")
endforeach()
