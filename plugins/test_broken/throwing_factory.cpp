// Correct handshake, but the factory throws: the host must report "failed to initialise".
#include "broken_common.hpp"

namespace {
runsafe::PluginInfo info() {
  return {"provision", "test-throwing-factory", "0.0.1", "factory throws", "SI"};
}
std::unique_ptr<runsafe::Provision> create() {
  throw std::runtime_error("test-throwing-factory: deliberate failure in create_provision");
}
}  // namespace

RUNSAFE_DEFINE_PLUGIN(info, create_provision, create)
