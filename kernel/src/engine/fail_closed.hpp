#pragma once
// Fail-closed checks of the engine (issue 10): what a plugin returns and what the response step
// computes must be finite and > 0, or the verdict is an error. Kept apart from
// assessment_steps.cpp so the per-step assessment functions call one small function each.
#include <cmath>
#include <fmt/format.h>
#include <string>
#include <vector>

#include "runsafe/error.hpp"
#include "runsafe/motion.hpp"
#include "runsafe/plausibility.hpp"
#include "runsafe/provision_api.hpp"
#include "../../plugins/common/limit_block.hpp"

namespace runsafe::engine_detail {

/// A limit from a plugin: the value finite and > 0, every traced quantity finite (a trace holding
/// inf/NaN cannot be read back). Throws Error naming the plugin.
inline void check_limit(const LimitEvaluation& lim, const std::string& plugin, double teq_s,
                        const std::string& symbol) {
  const std::string who = fmt::format("plugin '{}': {}_L at T_eq = {} s", plugin, symbol, teq_s);
  require_finite_positive(lim.value, who, lim.unit);
  // A finite but absurd limit (1e300, or a gravity in cm/s² under m/s²: 8913 cm/s) is refused
  // too (docs/security.md, "Plausibility bounds").
  const auto [lo, hi] = plugin_common::plausible_limit_range(lim.unit);
  if (!(lim.value >= lo && lim.value <= hi))
    throw Error(fmt::format("{} = {:.6g} {} is outside the plausible range [{:g}, {:g}] {} of a running-safety "
                            "limit (a unit or data slip?); the verdict is an error, not a pass (fail closed)",
                            who, lim.value, lim.unit, lo, hi, lim.unit));
  for (const auto* qs : {&lim.inputs, &lim.intermediates})
    for (const auto& q : *qs)
      if (!std::isfinite(q.value))
        throw Error(fmt::format("plugin '{}': limit quantity '{}' = {} is not finite; the verdict is "
                                "an error, not a pass (fail closed)",
                                plugin, q.name, q.value));
}

/// Responses of the motions: each finite and > 0 (a zero or non-finite response means the motion
/// or the computation is unusable). Throws Error naming the motion.
inline void check_responses(const std::vector<double>& values, const std::vector<std::string>& labels,
                            const std::string& symbol, const std::string& unit) {
  for (std::size_t i = 0; i < values.size(); ++i)
    require_finite_positive(values[i],
                            fmt::format("{} of motion '{}'", symbol, i < labels.size() ? labels[i] : "?"),
                            unit);
}

/// A user motion: its time step and its time scale at that step must be plausible (throws);
/// warnings when its mean period is in a warning band, or when it is short compared with the
/// index's period band (`band_end_s`, 0 if none) or with T_eq.
inline std::vector<std::string> check_user_motion(const Motion& m, const std::string& label, double teq_s,
                                                  double band_end_s, const RecordTimeScale& time_scale) {
  check_record_dt(m.dt(), label);
  std::vector<std::string> w = record_time_scale_warnings(time_scale, m.dt(), label);
  for (auto& x : record_duration_warnings(m.duration(), teq_s, band_end_s)) w.push_back(std::move(x));
  return w;
}

}  // namespace runsafe::engine_detail
