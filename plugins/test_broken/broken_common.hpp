#pragma once
// Deliberately broken test plugins (never installed, never in the shipped built-in registry, only
// built with RUNSAFE_BUILD_TESTS). Each file breaks one part of the contract (docs/plugins.md),
// through Boost.DLL for the module build or through runsafe_builtin::<id>() for the no-dlopen
// path, so the contract tests run the same failure cases through both loaders.
#include <memory>
#include <stdexcept>

#include "runsafe/provision_api.hpp"

namespace broken {

/// A provision that works (used by the plugins whose breakage lies elsewhere).
class Fine : public runsafe::Provision {
 public:
  void configure(const runsafe::ProvisionConfig&) override {}
  runsafe::LimitEvaluation limit(double) const override {
    runsafe::LimitEvaluation r;
    r.value = 1.0e6;  // any response passes this limit: a guard failure can never look like a fail
    return r;
  }
  std::pair<double, double> teq_range() const override { return {0.1, 2.5}; }
};

}  // namespace broken
