// Loads fine, then calls exit(0) inside limit(): the host must never report a pass or exit 0
// (issue 10). The CLI's guard (runsafe/plugin_guard.hpp) turns it into exit 4 naming the plugin.
#include <cstdlib>

#include "broken_common.hpp"

namespace {
class ExitInLimit final : public broken::Fine {
 public:
  runsafe::LimitEvaluation limit(double) const override { std::exit(0); }
};
std::unique_ptr<runsafe::Provision> create() { return std::make_unique<ExitInLimit>(); }
}  // namespace

RUNSAFE_PROVISION_PLUGIN("test-exit-in-limit", "0.0.1", "calls exit(0) in limit", "SI", create)
