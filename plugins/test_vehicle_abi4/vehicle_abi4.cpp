// The multibody car as a plugin of ABI 4: its descriptor says version 4 and its vehicle table has
// the four entries of that version only (create, destroy, describe, simulate), in an object of
// exactly that size, as a plugin built against the ABI 4 headers exports it. The host must read
// no further, report a batch width of 1 and run it one simulation at a time.
#include <cstddef>
#include <memory>
#include <string>

#include "multibody.hpp"
#include "runsafe/vehicle_api.hpp"

namespace {

std::unique_ptr<runsafe::VehicleModel> create_vehicle(const std::string& config_json,
                                                      const std::string& vehicles_dir) {
  return runsafe::make_multibody_model(config_json, vehicles_dir);
}

using Trampolines = runsafe::plugin_detail::VehicleTrampolines<&create_vehicle>;

// ABI 4's VehicleFunctions
struct VehicleFunctionsAbi4 {
  decltype(runsafe::VehicleFunctions::create) create;
  decltype(runsafe::VehicleFunctions::destroy) destroy;
  decltype(runsafe::VehicleFunctions::describe) describe;
  decltype(runsafe::VehicleFunctions::simulate) simulate;
};
static_assert(sizeof(VehicleFunctionsAbi4) == offsetof(runsafe::VehicleFunctions, batch_width));

const VehicleFunctionsAbi4 kTable{&Trampolines::create, &Trampolines::destroy, &Trampolines::describe,
                                  &Trampolines::simulate};

const runsafe::PluginDescriptor* descriptor_fn() {
  static const runsafe::PluginDescriptor descriptor{
      4u,
      sizeof(runsafe::PluginDescriptor),
      runsafe::kPluginAbiTag,
      "vehicle",
      "multibody-abi4",
      "1.1.0",
      "the multibody car behind an ABI 4 vehicle table (test plugin)",
      "",
      nullptr,
      // the host reads an ABI 4 table only up to `simulate` (its prefix of VehicleFunctions)
      reinterpret_cast<const runsafe::VehicleFunctions*>(&kTable)};
  return &descriptor;
}

}  // namespace

RUNSAFE_EXPORT_PLUGIN_DESCRIPTOR(descriptor_fn)
