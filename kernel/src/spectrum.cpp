#include "runsafe/spectrum.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "runsafe/error.hpp"
#include "runsafe/sdof.hpp"

namespace runsafe {

const char* spectrum_kind_name(SpectrumKind k) noexcept {
  switch (k) {
    case SpectrumKind::SD: return "SD";
    case SpectrumKind::SV: return "SV";
    case SpectrumKind::PSV: return "PSV";
    case SpectrumKind::PSA: return "PSA";
    case SpectrumKind::SA: return "SA";
  }
  return "?";
}

SpectrumKind parse_spectrum_kind(const std::string& s) {
  std::string u(s);
  std::transform(u.begin(), u.end(), u.begin(), [](unsigned char c) { return std::toupper(c); });
  for (auto k : {SpectrumKind::SD, SpectrumKind::SV, SpectrumKind::PSV, SpectrumKind::PSA,
                 SpectrumKind::SA})
    if (u == spectrum_kind_name(k)) return k;
  throw Error(fmt::format("unknown spectrum kind '{}' (expected SD, SV, PSV, PSA or SA)", s));
}

const std::vector<double>& Spectrum::ordinate(SpectrumKind k) const noexcept {
  switch (k) {
    case SpectrumKind::SD: return sd;
    case SpectrumKind::SV: return sv;
    case SpectrumKind::PSV: return psv;
    case SpectrumKind::PSA: return psa;
    case SpectrumKind::SA: return sa;
  }
  return sd;
}

std::vector<double> period_grid(double t1, double t2, double step) {
  if (!(std::isfinite(t1) && std::isfinite(t2) && std::isfinite(step)) || t1 <= 0.0 || t2 <= t1 ||
      step <= 0.0)
    throw Error(fmt::format(
        "period grid needs 0 < T1 < T2 and a step > 0, got T1 = {}, T2 = {}, step = {}", t1, t2,
        step));
  const double q = (t2 - t1) / step;
  if (!(q < kMaxPeriodGridPoints))
    throw Error(fmt::format("period step {} s gives {:.3g} periods from {} to {} s, more than the {:.0f} allowed "
                            "(a slip in the step?)",
                            step, q + 1, t1, t2, kMaxPeriodGridPoints));
  const double nq = std::round(q);
  if (std::abs(q - nq) > 1e-9 * std::max(1.0, q))
    throw Error(fmt::format("period step {} s does not divide the range {}..{} s into whole steps",
                            step, t1, t2));
  const auto n = static_cast<std::size_t>(nq) + 1;
  std::vector<double> p(n);
  for (std::size_t k = 0; k < n; ++k) p[k] = t1 + static_cast<double>(k) * step;
  p.back() = t2;  // the end point exactly as given
  return p;
}

Spectrum response_spectrum(const Motion& ground, const std::vector<double>& periods, double damping) {
  // A ratio: 5 for 5 % is a slip (the oscillator would be 100 times overdamped), not a spectrum.
  if (!(damping >= 0.0 && damping < 1.0))
    throw Error(fmt::format("response spectrum: damping must be a ratio in [0, 1) (0.05 = 5 %), got {}", damping));
  const OscillatorBank bank(periods, damping, ground.dt());
  Spectrum s;
  s.damping = damping;
  s.periods = periods;
  const std::size_t m = periods.size();
  s.sd.resize(m);
  s.sv.resize(m);
  s.sa.resize(m);
  bank.peaks(ground.samples(), s.sd, s.sv, s.sa);
  s.psv.resize(m);
  s.psa.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    const double w = 2.0 * std::numbers::pi / periods[k];
    s.psv[k] = w * s.sd[k];
    s.psa[k] = w * w * s.sd[k];
  }
  return s;
}

}  // namespace runsafe
