# Planar multibody vehicle model (issue 11): MODULE runsafe_vehicle_multibody.so and the built-in
# registry entry, from the same sources. Parameters come from vehicles/*.yaml (never compiled in).
runsafe_add_plugin(vehicle_multibody SOURCES plugin.cpp IMPL_SOURCES multibody.cpp multibody_forces.cpp multibody_run.cpp multibody_batch.cpp vehicle_file.cpp sinusoid_curve.cpp linear_modes.cpp
                   LINK nlohmann_json::nlohmann_json fmt::fmt yaml-cpp PkgConfig::RUNSAFE_LIBYAML Eigen3::Eigen)
# The lane paths enable FMA in their regions: without this the compiler would fuse a*b + c there
# and the batched runs would no longer equal run() to the bit.
set_source_files_properties(multibody_batch.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
