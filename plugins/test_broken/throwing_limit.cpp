// Loads fine; configure() refuses its input and limit() throws a non-standard exception: both
// come back through the trampolines as status + message, nothing unwinds into the host.
#include "broken_common.hpp"

namespace {
class Throwing final : public broken::Fine {
 public:
  void configure(const runsafe::ProvisionConfig& c) override {
    if (c.limit_json.find("refuse") != std::string::npos)
      throw std::invalid_argument("limit.refuse: deliberately refused by test-throwing-limit");
  }
  runsafe::LimitEvaluation limit(double) const override { throw 42; }  // not a std::exception
};
std::unique_ptr<runsafe::Provision> create() { return std::make_unique<Throwing>(); }
}  // namespace

RUNSAFE_PROVISION_PLUGIN("test-throwing-limit", "0.0.1", "configure refuses, limit throws", "SI", create)
