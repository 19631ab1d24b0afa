// A descriptor of an ABI version the host does not speak (Falco's incompat_api test plugin idea).
#include "broken_common.hpp"

namespace {
std::unique_ptr<runsafe::Provision> create() { return std::make_unique<broken::Fine>(); }
const runsafe::PluginDescriptor* descriptor() {
  static constexpr runsafe::PluginDescriptor d{
      9999u, sizeof(runsafe::PluginDescriptor), runsafe::kPluginAbiTag, "provision", "test-wrong-abi",
      "0.0.1", "wrong ABI", "SI", &runsafe::plugin_detail::ProvisionTrampolines<&create>::table, nullptr};
  return &d;
}
}  // namespace

RUNSAFE_EXPORT_PLUGIN_DESCRIPTOR(descriptor)
