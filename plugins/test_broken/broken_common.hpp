#pragma once
// Deliberately broken test plugins (never installed, never in the shipped built-in registry).
// Each file exports a chosen subset of aliases, through Boost.DLL for the module build or through a
// built-in alias table (runsafe_builtin::<id>()) for the no-dlopen path, so the contract tests can
// run the same failure cases through both loaders.
#include <memory>
#include <stdexcept>

#include "runsafe/provision_api.hpp"

#define BROKEN_ADDR(fn) reinterpret_cast<const void*>(&(fn))

namespace broken {

/// A provision that works (used by the plugins whose breakage lies elsewhere).
class Fine final : public runsafe::Provision {
 public:
  void configure(const runsafe::ProvisionConfig&) override {}
  runsafe::LimitEvaluation limit(double) const override {
    runsafe::LimitEvaluation r;
    r.value = 1.0;
    return r;
  }
  std::pair<double, double> teq_range() const override { return {0.1, 2.5}; }
};

}  // namespace broken
