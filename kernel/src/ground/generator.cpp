// Spectrum-compatible motion generator (algorithm runsafe-specgen/1, docs/ground-classes.md).
#include "runsafe/generator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <unsupported/Eigen/FFT>

#include "runsafe/error.hpp"
#include "runsafe/sdof.hpp"
#include "runsafe/signal.hpp"
#include "runsafe/spectrum.hpp"

namespace runsafe {

// ---- PRNG: published definitions, transcribed --------------------------------------------------

std::uint64_t SplitMix64::next() noexcept {
  std::uint64_t z = (x_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

namespace {
constexpr std::uint64_t rotl(std::uint64_t x, int k) noexcept {
  return (x << k) | (x >> (64 - k));
}
}  // namespace

Xoshiro256StarStar::Xoshiro256StarStar(std::uint64_t seed) noexcept {
  SplitMix64 sm(seed);
  for (auto& w : s_) w = sm.next();
}

std::uint64_t Xoshiro256StarStar::next() noexcept {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Xoshiro256StarStar::uniform() noexcept {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

double Xoshiro256StarStar::normal() noexcept {
  const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// ---- Envelope ---------------------------------------------------------------------------------

double Envelope::at(double t) const noexcept {
  if (t <= 0.0) return 0.0;
  if (t < rise) {
    const double x = t / rise;
    return x * x;
  }
  const double tau = t - rise - strong;
  if (tau <= 0.0) return 1.0;
  if (tau >= decay) return 0.0;
  const double c = 4.0 / decay;
  const double end = std::exp(-c * decay);
  return (std::exp(-c * tau) - end) / (1.0 - end);
}

Envelope default_envelope(const std::string& level_id) {
  const std::string id = canonical_level_id(level_id);
  if (id == "L1") return {3.0, 12.0, 25.0};
  if (id == "L2-II") return {2.0, 8.0, 30.0};
  throw Error(
      fmt::format("no default time envelope for level '{}' (defaults exist for L1 and "
                  "L2-II); give the envelope's rise, strong-motion and decay durations",
                  level_id));
}

// ---- Acceptance -------------------------------------------------------------------------------

std::vector<double> spectrum_ratios(const Motion& m, const TargetSpectrum& target,
                                    const std::vector<double>& periods) {
  const OscillatorBank bank(periods, target.damping, m.dt());
  std::vector<double> sa(periods.size());
  bank.peaks(m.samples(), {}, {}, sa);
  for (std::size_t j = 0; j < periods.size(); ++j) sa[j] /= target.sa(periods[j]);
  return sa;
}

namespace {

Acceptance evaluate(const std::vector<double>& periods, const std::vector<double>& r,
                    const AcceptanceCriteria& c) {
  Acceptance a;
  a.min_ratio = a.max_ratio = r.at(0);
  a.min_period = a.max_period = periods[0];
  double worst = -1.0;
  for (std::size_t j = 0; j < r.size(); ++j) {
    if (r[j] < a.min_ratio) a.min_ratio = r[j], a.min_period = periods[j];
    if (r[j] > a.max_ratio) a.max_ratio = r[j], a.max_period = periods[j];
    const double dev = std::abs(std::log(r[j]));
    if (dev > worst) worst = dev, a.worst_period = periods[j], a.worst_ratio = r[j];
  }
  a.pass = a.min_ratio >= c.low && a.max_ratio <= c.high;
  return a;
}

}  // namespace

Acceptance check_motion(const Motion& m, const TargetSpectrum& target,
                        const AcceptanceCriteria& c) {
  const auto periods = period_grid(c.t1, c.t2, c.step);
  Acceptance a = evaluate(periods, spectrum_ratios(m, target, periods), c);
  const auto v = velocity(m);
  const auto d = integrate_trapezoid(v, m.dt());
  a.final_velocity = v.back();
  a.final_displacement = d.back();
  a.pga = m.pga();
  return a;
}

SetAcceptance check_set(const std::vector<Motion>& ms, const TargetSpectrum& target,
                        const AcceptanceCriteria& c) {
  if (ms.empty()) throw Error("check_set: no motions to check");
  const auto periods = period_grid(c.t1, c.t2, c.step);
  SetAcceptance s;
  std::vector<double> mean(periods.size(), 0.0);
  bool all = true;
  for (const auto& m : ms) {
    const auto r = spectrum_ratios(m, target, periods);
    Acceptance a = evaluate(periods, r, c);
    const auto v = velocity(m);
    a.final_velocity = v.back();
    a.final_displacement = integrate_trapezoid(v, m.dt()).back();
    a.pga = m.pga();
    all = all && a.pass;
    s.motions.push_back(a);
    for (std::size_t j = 0; j < r.size(); ++j) mean[j] += r[j] / static_cast<double>(ms.size());
  }
  s.mean_min = *std::min_element(mean.begin(), mean.end());
  s.mean_max = *std::max_element(mean.begin(), mean.end());
  double worst = -1.0;
  for (std::size_t j = 0; j < mean.size(); ++j)
    if (std::abs(mean[j] - 1.0) > worst)
      worst = std::abs(mean[j] - 1.0), s.worst_period = periods[j], s.worst_mean = mean[j];
  s.pass = all && worst <= c.set_tolerance;
  return s;
}

// ---- Generator --------------------------------------------------------------------------------

namespace {

std::size_t next_pow2(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

// Control periods: 0.05–0.095 by 0.005, 0.10–3.00 by 0.01 (the check grid), 3.05–6.00 by 0.05,
// clipped to the band. Written as integers over a step so no rounding accumulates.
std::vector<double> control_periods(double t1, double t2) {
  std::vector<double> p;
  for (int k = 10; k < 20; ++k) p.push_back(0.005 * k);
  for (int k = 10; k <= 300; ++k) p.push_back(0.01 * k);
  for (int k = 61; k <= 120; ++k) p.push_back(0.05 * k);
  std::vector<double> out;
  for (double t : p)
    if (t >= t1 - 1e-12 && t <= t2 + 1e-12) out.push_back(t);
  return out;
}

// Linear interpolation of y(x) on increasing x, clamped at the ends.
double interp(const std::vector<double>& x, const std::vector<double>& y, double v) {
  if (v <= x.front()) return y.front();
  if (v >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), v);
  const std::size_t j = static_cast<std::size_t>(it - x.begin());
  const double w = (v - x[j - 1]) / (x[j] - x[j - 1]);
  return y[j - 1] + w * (y[j] - y[j - 1]);
}

// End velocity and displacement of `a` by the same trapezoid rule runsafe::velocity() uses.
std::array<double, 2> ends(const std::vector<double>& a, double dt) {
  const auto v = integrate_trapezoid(a, dt);
  const auto d = integrate_trapezoid(v, dt);
  return {v.back(), d.back()};
}

// Baseline correction: subtract (c0 + c1·t/T)·env(t), with c0, c1 solving the 2×2 system that
// makes the trapezoid-integrated final velocity and displacement zero. The correction is a
// slowly varying multiple of the envelope, so it keeps a(0) = a(end) = 0 and touches only the
// lowest frequencies.
class Baseline2 {
 public:
  Baseline2(const Envelope& env, std::size_t n, double dt) : dt_(dt), b0_(n), b1_(n) {
    const double total = dt * static_cast<double>(n - 1);
    for (std::size_t i = 0; i < n; ++i) {
      const double t = dt * static_cast<double>(i);
      b0_[i] = env.at(t);
      b1_[i] = b0_[i] * t / total;
    }
    const auto e0 = ends(b0_, dt), e1 = ends(b1_, dt);
    m_ = {e0[0], e1[0], e0[1], e1[1]};
    det_ = m_[0] * m_[3] - m_[1] * m_[2];
    if (!(std::abs(det_) > 0.0))
      throw Error("baseline correction: singular system (envelope too short)");
  }
  void apply(std::vector<double>& a) const {
    const auto e = ends(a, dt_);
    const double c0 = (e[0] * m_[3] - m_[1] * e[1]) / det_;
    const double c1 = (m_[0] * e[1] - m_[2] * e[0]) / det_;
    for (std::size_t i = 0; i < a.size(); ++i) a[i] -= c0 * b0_[i] + c1 * b1_[i];
  }

 private:
  double dt_;
  std::vector<double> b0_, b1_;
  std::array<double, 4> m_{};
  double det_ = 0.0;
};

void validate(const GeneratorSettings& s) {
  const auto bad = [](double v) { return !(v > 0.0) || !std::isfinite(v); };
  if (bad(s.dt)) throw Error(fmt::format("generator: dt must be > 0 s, got {}", s.dt));
  if (bad(s.envelope.rise) || bad(s.envelope.strong) || bad(s.envelope.decay))
    throw Error(
        fmt::format("generator: envelope durations must be > 0 s, got rise {} strong {} "
                    "decay {}",
                    s.envelope.rise, s.envelope.strong, s.envelope.decay));
  if (s.max_iterations < 1) throw Error("generator: max_iterations must be >= 1");
  if (bad(s.band_t1) || !(s.band_t2 > s.band_t1))
    throw Error("generator: the corrected band needs 0 < band_t1 < band_t2");
  if (s.band_t1 < 2.0 * s.dt)
    throw Error(fmt::format("generator: band_t1 = {} s is below the Nyquist period 2·dt = {} s",
                            s.band_t1, 2.0 * s.dt));
  if (s.criteria.t1 < s.band_t1 || s.criteria.t2 > s.band_t2)
    throw Error("generator: the check periods must lie inside the corrected band");
  if (s.envelope.total() / s.dt > 1.0e7) throw Error("generator: more than 1e7 samples requested");
}

}  // namespace

GeneratedMotion generate_motion(const TargetSpectrum& target, const GeneratorSettings& s,
                                std::uint64_t seed, std::size_t index) {
  validate(s);
  const double dt = s.dt;
  const auto n = static_cast<std::size_t>(std::llround(s.envelope.total() / dt)) + 1;
  const std::size_t nfft = 2 * next_pow2(n);  // zero padding: the correction filter must not wrap
  const std::size_t nh = nfft / 2;
  const double df = 1.0 / (static_cast<double>(nfft) * dt);

  // Motion `index` uses SplitMix64(seed) outputs 4·index … 4·index+3 as its xoshiro state.
  SplitMix64 sm(seed);
  for (std::size_t k = 0; k < 4 * index; ++k) sm.next();
  std::array<std::uint64_t, 4> st{};
  for (auto& w : st) w = sm.next();
  if ((st[0] | st[1] | st[2] | st[3]) == 0) st[0] = 1;  // all-zero state is invalid (never seen)
  Xoshiro256StarStar rng(st);

  // Start amplitudes ∝ Sa·√T (a stationary process whose PSD ∝ Sa²/ω, the usual first guess);
  // nothing below f_min.
  std::vector<double> amp(nh, 0.0), period(nh + 1, 0.0);
  for (std::size_t k = 1; k <= nh; ++k) {
    const double f = df * static_cast<double>(k);
    period[k] = 1.0 / f;
    if (f < s.f_min || k == nh) continue;
    amp[k] = target.sa(std::min(period[k], s.band_t2)) * std::sqrt(period[k]);
  }

  // Control periods and the targets there (aimed `aim` above the target: the acceptance band is
  // asymmetric, −10 %/+30 %, so centring the residual scatter slightly high keeps the lows away
  // from the lower limit).
  const std::vector<double> cp = control_periods(s.band_t1, s.band_t2);
  std::vector<double> tgt(cp.size());
  for (std::size_t j = 0; j < cp.size(); ++j) tgt[j] = s.aim * target.sa(cp[j]);
  std::vector<std::size_t> check;  // control-grid indices inside the acceptance range
  for (std::size_t j = 0; j < cp.size(); ++j)
    if (cp[j] >= s.criteria.t1 - 1e-9 && cp[j] <= s.criteria.t2 + 1e-9) check.push_back(j);
  const OscillatorBank bank(cp, target.damping, dt);
  const Baseline2 baseline(s.envelope, n, dt);
  std::vector<double> env(n);
  for (std::size_t i = 0; i < n; ++i) env[i] = s.envelope.at(dt * static_cast<double>(i));
  // After each correction the first and last second are tapered (cosine) back to zero, since
  // filtering smears a little energy past the ends of the envelope.
  std::vector<double> taper(n, 1.0);
  const std::size_t nt = std::min(n / 4, static_cast<std::size_t>(std::llround(1.0 / dt)));
  for (std::size_t i = 0; i < nt; ++i) {
    const double w =
        0.5 - 0.5 * std::cos(std::numbers::pi * static_cast<double>(i) / static_cast<double>(nt));
    taper[i] = w;
    taper[n - 1 - i] = w;
  }
  // Correction gain per FFT bin: the control-period ratio at T = 1/f, 1 outside the band.
  std::vector<double> gain(nh + 1, 1.0);

  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> X(nfft), unit(nh);
  std::vector<double> y, a(n), sa(cp.size()), ratio(cp.size()), xpad(nfft, 0.0);
  std::vector<double> best;
  double best_dev = 1e300;
  // Highs are measured against the set tolerance (+10 %), not the looser +30 %: the set mean
  // must stay within ±10 % too.
  const double lnlo = std::log(s.criteria.low);
  const double lnhi = std::log(std::min(s.criteria.high, 1.0 + s.criteria.set_tolerance));
  const double stop_dev = std::max(std::log(s.stop_low) / lnlo, std::log(s.stop_high) / lnhi);
  int best_iter = 0;

  for (int cand = 0; cand < s.candidates; ++cand) {
    // Random phases for bins 1 … nh−1 (DC and Nyquist stay zero), drawn in bin order; each
    // candidate continues the same stream.
    for (std::size_t k = 1; k < nh; ++k)
      unit[k] = std::polar(1.0, 2.0 * std::numbers::pi * rng.uniform());
    std::fill(X.begin(), X.end(), std::complex<double>(0.0, 0.0));
    for (std::size_t k = 1; k < nh; ++k) {
      X[k] = amp[k] * unit[k];
      X[nfft - k] = std::conj(X[k]);
    }
    fft.inv(y, X);
    for (std::size_t i = 0; i < n; ++i) a[i] = y[i] * env[i];
    baseline.apply(a);

    for (int it = 1; it <= s.max_iterations; ++it) {
      bank.peaks(a, {}, {}, sa);
      for (std::size_t j = 0; j < cp.size(); ++j) ratio[j] = tgt[j] / sa[j];
      if (it == 1) {  // linear in the amplitude: one global scale first (median ratio)
        std::vector<double> r = ratio;
        std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2), r.end());
        const double g = r[r.size() / 2];
        for (auto& v : a) v *= g;
        for (auto& v : ratio) v /= g;
      }
      // Deviation from the true target (not the aim) over the check periods, as the fraction of
      // the allowed band used (1 = at the acceptance limit), so lows and highs weigh alike.
      double dev = 0.0, lo = 1e300, hi = 0.0;
      for (std::size_t j : check) {
        const double r = s.aim / ratio[j];  // SA/target
        dev = std::max(dev, std::max(std::log(r) / lnhi, std::log(r) / lnlo));
        lo = std::min(lo, r);
        hi = std::max(hi, r);
      }
      if (dev < best_dev) best_dev = dev, best = a, best_iter = cand * s.max_iterations + it;
      if (lo >= s.stop_low && hi <= s.stop_high) break;
      if (it == s.max_iterations) break;
      // Fourier-amplitude correction of the current motion (zero-phase: phases are kept).
      for (std::size_t k = 1; k <= nh; ++k) {
        const double t = period[k];
        gain[k] =
            (t < s.band_t1 || 1.0 / t < s.f_min) ? 1.0 : interp(cp, ratio, std::min(t, s.band_t2));
      }
      std::fill(xpad.begin(), xpad.end(), 0.0);
      std::copy(a.begin(), a.end(), xpad.begin());
      fft.fwd(X, xpad);
      for (std::size_t k = 1; k < nh; ++k) {
        X[k] *= gain[k];
        X[nfft - k] *= gain[k];
      }
      fft.inv(y, X);
      for (std::size_t i = 0; i < n; ++i) a[i] = y[i] * taper[i];
      baseline.apply(a);
    }
    if (best_dev <= stop_dev) break;  // good enough: no further candidates
  }

  // Round to the file's resolution (1e-4 gal) so the in-memory motion equals the written one.
  std::vector<double> gal(n);
  for (std::size_t i = 0; i < n; ++i) gal[i] = std::round(best[i] * 1.0e6) / 1.0e4;
  Provenance p;
  p.source = fmt::format("{} seed {} motion {}", kGeneratorVersion, seed, index + 1);
  p.format = "generated";
  GeneratedMotion g{
      Motion(std::move(gal), dt, AccelUnit::gal, 0.0, std::move(p)), seed, index, best_iter, {}};
  g.acceptance = check_motion(g.motion, target, s.criteria);
  return g;
}

}  // namespace runsafe
