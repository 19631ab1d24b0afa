// Provision plugin "pv-table": the PV alternative, crest peak absolute velocity ≤ PV_L(T_eq),
// with PV_L tabulated in the edition file and interpolated by the stated rule.
#include "../common/limit_block.hpp"
#include "runsafe/provision_api.hpp"

namespace {

using namespace runsafe;

class PvTable final : public Provision {
 public:
  void configure(const ProvisionConfig& config) override {
    if (config.index != "PV")
      throw std::invalid_argument("index: the pv-table plugin compares PV, the edition says '" +
                                  config.index + "'");
    table_.configure(plugin_common::parse_block(config.limit_json), config.unit);
  }
  LimitEvaluation limit(double teq_s) const override { return table_.evaluate(teq_s, "PV_L"); }
  std::pair<double, double> teq_range() const override { return table_.range(); }

 private:
  plugin_common::TableLimit table_;
};

std::unique_ptr<Provision> create() { return std::make_unique<PvTable>(); }

}  // namespace

RUNSAFE_PROVISION_PLUGIN("pv-table", "1.0.0",
                         "Tabulated PV_L(T_eq) limit on the crest's peak absolute velocity",
                         "PV", create)
