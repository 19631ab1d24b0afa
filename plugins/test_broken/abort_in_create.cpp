// Correct descriptor, but the factory calls abort() (review 6.5): no exception to catch, so the
// CLI's guard must name the plugin and the call (create_provision) and exit 4.
#include <cstdlib>

#include "broken_common.hpp"

namespace {
std::unique_ptr<runsafe::Provision> create() { std::abort(); }
}  // namespace

RUNSAFE_PROVISION_PLUGIN("test-abort-in-create", "0.0.1", "aborts in create_provision", "SI", create)
