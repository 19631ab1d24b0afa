// Fail-closed plausibility checks (see plausibility.hpp).
#include "runsafe/plausibility.hpp"

#include <cmath>
#include <fmt/format.h>

#include "runsafe/error.hpp"

namespace runsafe {

void check_record_dt(double dt, const std::string& source) {
  if (std::isfinite(dt) && dt >= kMinRecordDt && dt <= kMaxRecordDt) return;
  throw InputError(source, 0,
                   fmt::format("time step dt = {} s is outside the plausible range [{}, {}] s of a "
                               "strong-motion record (a unit slip, e.g. ms for s?); refused rather "
                               "than assessed",
                               dt, kMinRecordDt, kMaxRecordDt));
}

std::vector<std::string> record_duration_warnings(double duration_s, double teq_s, double band_end_s) {
  std::vector<std::string> w;
  if (band_end_s > 0.0 && duration_s < band_end_s)
    w.push_back(fmt::format("the record lasts {} s, less than the index's period band (up to {} s): "
                            "the long-period part of the index is underestimated",
                            duration_s, band_end_s));
  if (teq_s > 0.0 && duration_s < kMinPeriodsInRecord * teq_s)
    w.push_back(fmt::format("the record lasts {} s, less than {} structure periods ({} s at T_eq = {} s): "
                            "the response may not have built up",
                            duration_s, kMinPeriodsInRecord, kMinPeriodsInRecord * teq_s, teq_s));
  return w;
}

void require_finite_positive(double value, const std::string& what, const std::string& unit) {
  if (std::isfinite(value) && value > 0.0) return;
  throw Error(fmt::format("{} = {}{}{} is not a finite number > 0; the verdict is an error, not a "
                          "pass (fail closed)",
                          what, value, unit.empty() ? "" : " ", unit));
}

}  // namespace runsafe
