// Loads fine, then never returns from limit() (a sleeping loop, so the compiler cannot drop it).
#include <chrono>
#include <thread>

#include "broken_common.hpp"

namespace {
class HangInLimit final : public broken::Fine {
 public:
  runsafe::LimitEvaluation limit(double) const override {
    for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
  }
};
std::unique_ptr<runsafe::Provision> create() { return std::make_unique<HangInLimit>(); }
}  // namespace

RUNSAFE_PROVISION_PLUGIN("test-hang-in-limit", "0.0.1", "never returns from limit", "SI", create)
