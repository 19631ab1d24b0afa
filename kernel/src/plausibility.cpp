// Fail-closed plausibility checks (see plausibility.hpp).
#include "runsafe/plausibility.hpp"

#include <cmath>
#include <fmt/format.h>

#include "runsafe/error.hpp"
#include "runsafe/motion.hpp"
#include "runsafe/signal.hpp"

namespace runsafe {

void check_record_dt(double dt, const std::string& source) {
  if (std::isfinite(dt) && dt >= kMinRecordDt && dt <= kMaxRecordDt) return;
  throw InputError(source, 0,
                   fmt::format("time step dt = {} s is outside the plausible range [{}, {}] s of a "
                               "strong-motion record (a unit slip, e.g. ms for s?); refused rather "
                               "than assessed",
                               dt, kMinRecordDt, kMaxRecordDt));
}

double record_mean_period(const Motion& m) {
  if (m.size() < 2) return 0.0;
  const FourierSpectrum f = fourier_amplitude(m);
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < f.frequency.size(); ++i) {
    const double hz = f.frequency[i];
    if (hz < 0.1) continue;  // the drift of an unprocessed record is not its shaking
    const double c2 = f.amplitude[i] * f.amplitude[i];
    num += c2 / hz;
    den += c2;
  }
  return den > 0.0 && std::isfinite(num / den) ? num / den : 0.0;
}

double record_significant_duration(const Motion& m) {
  const auto a = m.samples();
  double total = 0.0;
  for (const double x : a) total += x * x;
  if (!(total > 0.0) || !std::isfinite(total)) return 0.0;
  double run = 0.0;
  std::size_t i5 = a.size(), i95 = a.size();
  for (std::size_t i = 0; i < a.size(); ++i) {
    run += a[i] * a[i];
    if (i5 == a.size() && run >= 0.05 * total) i5 = i;
    if (run >= 0.95 * total) {
      i95 = i;
      break;
    }
  }
  return i95 >= i5 && i95 < a.size() ? static_cast<double>(i95 - i5) * m.dt() : 0.0;
}

RecordTimeScale record_time_scale(const Motion& m) { return {record_mean_period(m), record_significant_duration(m)}; }

std::vector<std::string> record_time_scale_warnings(const Motion& m, const std::string& label) {
  return record_time_scale_warnings(record_time_scale(m), m.dt(), label);
}

std::vector<std::string> record_time_scale_warnings(const RecordTimeScale& ts, double dt, const std::string& label) {
  std::vector<std::string> w = record_time_scale_warnings(ts.mean_period_s, dt, label);
  const double product = ts.mean_period_s * ts.significant_duration_s;
  if (w.empty() && ts.mean_period_s > 0.0 && product < kMinTimeScaleProductWarnS2)
    w.push_back(fmt::format("mean period Tm = {:.3g} s times significant duration D5-95 = {:.3g} s at dt = {} s "
                            "is {:.3g} s^2, less than any real earthquake record's (1.87-54.6 s^2): check the time "
                            "step (a 2x slip to a smaller dt lowers the response)",
                            ts.mean_period_s, ts.significant_duration_s, dt, product));
  return w;
}

std::vector<std::string> record_time_scale_warnings(double tm, double dt, const std::string& label) {
  std::vector<std::string> w;
  if (tm <= 0.0) return w;
  if (tm < kMinMeanPeriodErrorS)
    throw InputError(label, 0,
                     fmt::format("mean period Tm = {:.3g} s at the stated time step dt = {} s is shorter than any "
                                 "earthquake record's (real records: 0.19-2.3 s; below {} s is refused): the time "
                                 "step is most likely too small (a slip such as 0.001 for 0.01 s); refused rather "
                                 "than assessed",
                                 tm, dt, kMinMeanPeriodErrorS));
  if (tm < kMinMeanPeriodWarnS)
    w.push_back(fmt::format("mean period Tm = {:.3g} s at dt = {} s is shorter than real earthquake records' "
                            "(0.19-2.3 s): check the time step (a slip to a smaller dt lowers the response)",
                            tm, dt));
  else if (tm > kMaxMeanPeriodWarnS)
    w.push_back(fmt::format("mean period Tm = {:.3g} s at dt = {} s is longer than real earthquake records' "
                            "(0.19-2.3 s): check the time step (a slip to a larger dt)",
                            tm, dt));
  return w;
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
