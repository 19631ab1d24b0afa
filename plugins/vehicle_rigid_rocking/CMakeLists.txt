# rigid-rocking vehicle model (Luo 2008 Eq. 2.1): MODULE runsafe_vehicle_rigid_rocking.so and the
# built-in registry entry, from the same sources. The model class (rigid_rocking.hpp) is reachable
# by the tests and `runsafe derive` through the built-in registry's objects (linked by the kernel).
runsafe_add_plugin(vehicle_rigid_rocking SOURCES plugin.cpp IMPL_SOURCES rigid_rocking.cpp
                   LINK nlohmann_json::nlohmann_json fmt::fmt)
