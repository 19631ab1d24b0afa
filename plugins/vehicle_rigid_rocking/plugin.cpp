// Plugin entry points of the rigid-rocking vehicle model (MODULE build and built-in registry).
#include <memory>
#include <string>

#include "rigid_rocking.hpp"
#include "runsafe/vehicle_api.hpp"

namespace runsafe_rigid_rocking {

std::unique_ptr<runsafe::VehicleModel> create_vehicle(const std::string& config_json,
                                                      const std::string& /*vehicles_dir*/) {
  return std::make_unique<runsafe::RigidRockingModel>(
      runsafe::parse_rigid_rocking_config(config_json));
}

}  // namespace runsafe_rigid_rocking

RUNSAFE_VEHICLE_PLUGIN("rigid-rocking", "1.0.0",
                       "rigid car body rocking about a wheel-rail contact point (Luo 2008 Eq. 2.1, full "
                       "nonlinear, pivot-switch impact loss, 25 mm wheel-lift limit)",
                       runsafe_rigid_rocking::create_vehicle)
