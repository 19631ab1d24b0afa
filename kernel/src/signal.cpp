#include "runsafe/signal.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <fmt/format.h>
#include <unsupported/Eigen/FFT>

#include "runsafe/error.hpp"

namespace runsafe {

namespace {
Motion with_samples(const Motion& m, std::vector<double> a, const std::string& note, double t0) {
  Provenance p = m.provenance();
  p.notes += (p.notes.empty() ? "" : "; ") + note;
  return Motion(std::move(a), m.dt(), AccelUnit::mps2, t0, std::move(p));
}
Motion with_samples(const Motion& m, std::vector<double> a, const std::string& note) {
  return with_samples(m, std::move(a), note, m.t0());
}
std::size_t next_pow2(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}
}  // namespace

Motion scale(const Motion& m, double factor) {
  if (!std::isfinite(factor)) throw Error(fmt::format("scale factor must be finite, got {}", factor));
  std::vector<double> a(m.samples().begin(), m.samples().end());
  for (auto& x : a) x *= factor;
  return with_samples(m, std::move(a), fmt::format("scaled by {:.17g}", factor));
}

Motion scale_to_pga(const Motion& m, double target_mps2) {
  if (!std::isfinite(target_mps2) || target_mps2 <= 0.0)
    throw Error(fmt::format("target PGA must be > 0, got {} m/s2", target_mps2));
  const double pga = m.pga();
  if (pga == 0.0) throw Error("cannot scale a motion that is identically zero to a target PGA");
  Motion out = scale(m, target_mps2 / pga);
  out.provenance().notes += fmt::format(" (to PGA {:g} m/s2)", target_mps2);
  return out;
}

Motion remove_mean(const Motion& m) {
  const auto s = m.samples();
  double mean = 0.0;
  for (double x : s) mean += x;
  mean /= static_cast<double>(s.size());
  std::vector<double> a(s.begin(), s.end());
  for (auto& x : a) x -= mean;
  return with_samples(m, std::move(a), "mean removed");
}

Motion remove_linear_trend(const Motion& m) {
  const auto s = m.samples();
  const auto n = static_cast<double>(s.size());
  // Least squares on the index k (centred) keeps the normal equations well conditioned.
  const double kc = (n - 1.0) / 2.0;
  double sy = 0.0, sky = 0.0, skk = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double k = static_cast<double>(i) - kc;
    sy += s[i];
    sky += k * s[i];
    skk += k * k;
  }
  const double mean = sy / n, slope = sky / skk;
  std::vector<double> a(s.begin(), s.end());
  for (std::size_t i = 0; i < a.size(); ++i) a[i] -= mean + slope * (static_cast<double>(i) - kc);
  return with_samples(m, std::move(a), "linear trend removed");
}

Motion zero_pad(const Motion& m, std::size_t before, std::size_t after) {
  const auto s = m.samples();
  std::vector<double> a(before + s.size() + after, 0.0);
  std::copy(s.begin(), s.end(), a.begin() + static_cast<std::ptrdiff_t>(before));
  return with_samples(m, std::move(a), fmt::format("zero-padded {}+{}", before, after),
                      m.t0() - m.dt() * static_cast<double>(before));
}

Motion highpass_butterworth(const Motion& m, double corner_hz, int order) {
  const double nyquist = 0.5 / m.dt();
  if (order < 1) throw Error(fmt::format("Butterworth order must be >= 1, got {}", order));
  if (!std::isfinite(corner_hz) || corner_hz <= 0.0 || corner_hz >= nyquist)
    throw Error(fmt::format("high-pass corner must lie in (0, {:g}) Hz, got {}", nyquist, corner_hz));
  const auto s = m.samples();
  const auto pad = static_cast<std::size_t>(std::ceil(1.5 * order / corner_hz / m.dt()));
  const std::size_t nfft = next_pow2(s.size() + 2 * pad);
  const std::size_t lead = (nfft - s.size()) / 2;
  std::vector<double> x(nfft, 0.0);
  std::copy(s.begin(), s.end(), x.begin() + static_cast<std::ptrdiff_t>(lead));
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> X;
  fft.fwd(X, x);
  const double df = 1.0 / (static_cast<double>(nfft) * m.dt());
  for (std::size_t k = 0; k < X.size(); ++k) {
    const std::size_t kk = k <= nfft / 2 ? k : nfft - k;  // full spectrum: mirror the index
    const double f = static_cast<double>(kk) * df;
    const double gain = f == 0.0 ? 0.0 : 1.0 / std::sqrt(1.0 + std::pow(corner_hz / f, 2 * order));
    X[k] *= gain;
  }
  std::vector<double> y;
  fft.inv(y, X);
  std::vector<double> a(y.begin() + static_cast<std::ptrdiff_t>(lead),
                        y.begin() + static_cast<std::ptrdiff_t>(lead + s.size()));
  return with_samples(m, std::move(a),
                      fmt::format("zero-phase Butterworth high-pass fc={:g} Hz order {}", corner_hz,
                                  order));
}

std::vector<double> integrate_trapezoid(std::span<const double> x, double dt, double initial) {
  std::vector<double> y(x.size());
  if (x.empty()) return y;
  y[0] = initial;
  for (std::size_t i = 1; i < x.size(); ++i) y[i] = y[i - 1] + 0.5 * dt * (x[i - 1] + x[i]);
  return y;
}

const char* baseline_name(Baseline b) noexcept {
  switch (b) {
    case Baseline::none: return "none";
    case Baseline::mean: return "mean";
    case Baseline::linear: return "linear";
  }
  return "?";
}

Baseline parse_baseline(const std::string& s) {
  for (auto b : {Baseline::none, Baseline::mean, Baseline::linear})
    if (s == baseline_name(b)) return b;
  throw Error(fmt::format("unknown baseline '{}' (expected none, mean or linear)", s));
}

namespace {
Motion corrected(const Motion& m, Baseline b) {
  switch (b) {
    case Baseline::none: return m;
    case Baseline::mean: return remove_mean(m);
    case Baseline::linear: return remove_linear_trend(m);
  }
  return m;
}
}  // namespace

std::vector<double> velocity(const Motion& m, Baseline baseline) {
  const Motion c = corrected(m, baseline);
  return integrate_trapezoid(c.samples(), c.dt());
}

std::vector<double> displacement(const Motion& m, Baseline baseline) {
  const auto v = velocity(m, baseline);
  return integrate_trapezoid(v, m.dt());
}

double pgv(const Motion& m, Baseline baseline) {
  double p = 0.0;
  for (double v : velocity(m, baseline)) p = std::max(p, std::abs(v));
  return p;
}

FourierSpectrum fourier_amplitude(const Motion& m) {
  const auto s = m.samples();
  const std::size_t nfft = next_pow2(s.size());
  std::vector<double> x(nfft, 0.0);
  std::copy(s.begin(), s.end(), x.begin());
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  std::vector<std::complex<double>> X;
  fft.fwd(X, x);
  FourierSpectrum out;
  const std::size_t nh = nfft / 2 + 1;
  out.frequency.resize(nh);
  out.amplitude.resize(nh);
  for (std::size_t k = 0; k < nh; ++k) {
    out.frequency[k] = static_cast<double>(k) / (static_cast<double>(nfft) * m.dt());
    out.amplitude[k] = std::abs(X[k]) * m.dt();
  }
  return out;
}

}  // namespace runsafe
