// A descriptor of kind "provision" without the provision functions (no create_provision).
#include "broken_common.hpp"

namespace {
const runsafe::PluginDescriptor* descriptor() {
  static constexpr runsafe::PluginDescriptor d{
      runsafe::kPluginAbiVersion, sizeof(runsafe::PluginDescriptor), runsafe::kPluginAbiTag,
      "provision", "test-missing-entry", "0.0.1", "no factory", "SI", nullptr, nullptr};
  return &d;
}
}  // namespace

RUNSAFE_EXPORT_PLUGIN_DESCRIPTOR(descriptor)
