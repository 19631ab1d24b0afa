// Correct descriptor, but the factory throws: the exception is caught inside the plugin (the
// trampoline) and comes back as status + message; the host reports "failed to initialise".
#include "broken_common.hpp"

namespace {
std::unique_ptr<runsafe::Provision> create() {
  throw std::runtime_error("test-throwing-factory: deliberate failure in create_provision");
}
}  // namespace

RUNSAFE_PROVISION_PLUGIN("test-throwing-factory", "0.0.1", "factory throws", "SI", create)
