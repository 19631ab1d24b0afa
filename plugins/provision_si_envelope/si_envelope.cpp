// Provision plugin "si-envelope": the 2006 Displacement-Limits check, response SI ≤ SI_L(T_eq),
// with SI_L a tabulated envelope curve (the nomogram line) interpolated by the stated rule.
// The numbers come from the edition file; this plugin holds no curve of its own.
#include "../common/limit_block.hpp"
#include "runsafe/provision_api.hpp"

namespace {

using namespace runsafe;

class SiEnvelope final : public Provision {
 public:
  void configure(const ProvisionConfig& config) override {
    if (config.index != "SI")
      throw std::invalid_argument("index: the si-envelope plugin compares SI, the edition says '" +
                                  config.index + "'");
    // The unit comes from the kernel's response definition (the table must be in the same unit).
    table_.configure(plugin_common::parse_block(config.limit_json), config.unit);
  }
  LimitEvaluation limit(double teq_s) const override { return table_.evaluate(teq_s, "SI_L"); }
  std::pair<double, double> teq_range() const override { return table_.range(); }

 private:
  plugin_common::TableLimit table_;
};

std::unique_ptr<Provision> create() { return std::make_unique<SiEnvelope>(); }

}  // namespace

RUNSAFE_PROVISION_PLUGIN("si-envelope", "1.0.0",
                         "Tabulated SI_L(T_eq) envelope (nomogram line), linear or log-log interpolation",
                         "SI", create)
