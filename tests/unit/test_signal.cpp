// Signal processing: scaling, baseline removal, padding, integration, Butterworth high-pass,
// Fourier amplitude, and PGV against the SLAMMER suite values (peer-methods.md §B.6 row 6).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "runsafe/error.hpp"
#include "runsafe/plain_text.hpp"
#include "runsafe/records.hpp"
#include "runsafe/signal.hpp"
#include "test_support.hpp"

using namespace runsafe;
using std::numbers::pi;

namespace {
std::vector<double> sine(std::size_t n, double dt, double f, double amp, double phase = 0.0) {
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) a[i] = amp * std::sin(2 * pi * f * dt * i + phase);
  return a;
}
std::vector<double> noise(std::size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> d(0.0, 1.0);
  std::vector<double> a(n);
  for (auto& x : a) x = d(gen);
  return a;
}
// Least-squares amplitude of a sinusoid of frequency f fitted to y[i0, i1).
double fitted_amplitude(std::span<const double> y, double dt, double f, std::size_t i0,
                        std::size_t i1) {
  double ss = 0, sc = 0, cc = 0, ys = 0, yc = 0, sc2 = 0;
  for (std::size_t i = i0; i < i1; ++i) {
    const double s = std::sin(2 * pi * f * dt * i), c = std::cos(2 * pi * f * dt * i);
    ss += s * s, cc += c * c, sc2 += s * c, ys += y[i] * s, yc += y[i] * c;
  }
  (void)sc;
  const double det = ss * cc - sc2 * sc2;
  const double A = (ys * cc - yc * sc2) / det, B = (yc * ss - ys * sc2) / det;
  return std::hypot(A, B);
}
double max_abs(std::span<const double> x) {
  double m = 0;
  for (double v : x) m = std::max(m, std::abs(v));
  return m;
}
}  // namespace

TEST_CASE("scale_to_pga sets the PGA and keeps the shape") {
  const Motion m(sine(1000, 0.01, 1.3, 0.37, 0.2), 0.01);
  const Motion s = scale_to_pga(m, 1.0);
  CHECK(std::abs(s.pga() - 1.0) < 1e-15);
  const double f = 1.0 / m.pga();
  for (std::size_t i = 0; i < m.size(); ++i)
    CHECK(std::abs(s.samples()[i] - f * m.samples()[i]) <= 1e-15);
  CHECK_THAT(s.provenance().notes, Catch::Contains("PGA 1"));
  CHECK_THROWS_WITH(scale_to_pga(Motion(std::vector<double>(10, 0.0), 0.01), 1.0),
                    Catch::Contains("identically zero"));
  CHECK_THROWS_WITH(scale_to_pga(m, 0.0), Catch::Contains("target PGA"));
  CHECK_THROWS_WITH(scale_to_pga(m, std::nan("")), Catch::Contains("target PGA"));
}

TEST_CASE("remove_mean and remove_linear_trend remove exactly what they claim") {
  const double dt = 0.02;
  const std::size_t n = 1501;
  std::vector<double> a(n), line(n);
  const auto s = sine(n, dt, 0.77, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    line[i] = 0.3 - 0.05 * dt * i;
    a[i] = s[i] + line[i];
  }
  // A pure line is removed to rounding.
  CHECK(max_abs(remove_linear_trend(Motion(line, dt)).samples()) < 1e-14);
  // A constant is removed by remove_mean to rounding.
  CHECK(max_abs(remove_mean(Motion(std::vector<double>(n, 4.2), dt)).samples()) < 1e-12);
  // Residual of line + sine: zero mean and no correlation with time (the normal equations).
  const Motion r = remove_linear_trend(Motion(a, dt));
  double sum = 0, sumt = 0;
  for (std::size_t i = 0; i < n; ++i) sum += r.samples()[i], sumt += r.samples()[i] * (dt * i);
  CHECK(std::abs(sum) < 1e-10);
  CHECK(std::abs(sumt) < 1e-9);
  const Motion rm = remove_mean(Motion(a, dt));
  double summ = 0;
  for (double x : rm.samples()) summ += x;
  CHECK(std::abs(summ) < 1e-10);
  CHECK_THAT(rm.provenance().notes, Catch::Contains("mean removed"));
}

TEST_CASE("zero_pad adds zeros and shifts t0") {
  const Motion m({1.0, 2.0, 3.0}, 0.5, AccelUnit::mps2, 10.0);
  const Motion p = zero_pad(m, 2, 3);
  REQUIRE(p.size() == 8);
  const std::vector<double> want = {0, 0, 1, 2, 3, 0, 0, 0};
  for (std::size_t i = 0; i < want.size(); ++i) CHECK(p.samples()[i] == want[i]);
  CHECK(p.t0() == 9.0);
  CHECK(p.dt() == 0.5);
}

TEST_CASE("trapezoid integration is exact for linear signals, velocity and displacement") {
  const double dt = 0.01, a0 = 0.5, b = -0.3;
  const std::size_t n = 1001;
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = a0 + b * dt * i;
  const auto y = integrate_trapezoid(x, dt, 2.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = dt * i;
    CHECK(std::abs(y[i] - (2.0 + a0 * t + 0.5 * b * t * t)) < 1e-12);
  }
  // Constant acceleration: v = a·t and (trapezoid of a linear v) d = a·t²/2, both exact.
  const Motion c(std::vector<double>(n, 1.5), dt);
  const auto v = velocity(c);
  const auto d = displacement(c);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = dt * i;
    CHECK(std::abs(v[i] - 1.5 * t) < 1e-12);
    CHECK(std::abs(d[i] - 0.75 * t * t) < 1e-11);
  }
  CHECK(std::abs(pgv(c) - 1.5 * dt * (n - 1)) < 1e-12);
  // Baselines: a constant acceleration has zero velocity after mean or linear removal.
  CHECK(pgv(c, Baseline::mean) < 1e-12);
  CHECK(pgv(c, Baseline::linear) < 1e-12);
  CHECK(parse_baseline("linear") == Baseline::linear);
  CHECK_THROWS_WITH(parse_baseline("cubic"), Catch::Contains("cubic"));
}

TEST_CASE("PGV equals the SLAMMER suite values (TCU068-090 176.9 cm/s, TAK-090 120.7 cm/s)") {
  RUNSAFE_REQUIRE_SHARED();
  PlainTextOptions o;
  o.unit = AccelUnit::g;
  const Motion tcu =
      read_plain_text(test::shared_record("chichi1999_tcu068_ew/Chi-Chi_1999_TCU068-090.csv"), o);
  const Motion tak =
      read_plain_text(test::shared_record("kobe1995_takatori_090_peer/Kobe_1995_TAK-090.csv"), o);
  const double v1 = pgv(tcu) * 100.0, v2 = pgv(tak) * 100.0;
  INFO("PGV TCU068-090 " << v1 << " cm/s, TAK-090 " << v2 << " cm/s");
  CHECK(std::abs(v1 - 176.9) <= 0.05);  // the suite prints one decimal
  CHECK(std::abs(v2 - 120.7) <= 0.05);
  CHECK(std::abs(tcu.pga() / kStandardGravity - 0.566) <= 0.0005);
  CHECK(std::abs(tak.pga() / kStandardGravity - 0.616) <= 0.0005);
}

TEST_CASE("Butterworth high-pass: gain, pass band, stop band, zero phase") {
  const double dt = 0.01, fc = 0.5;
  const std::size_t n = 12001;  // 120 s
  SECTION("gain at the corner is 1/sqrt(2)") {
    const Motion m(sine(n, dt, fc, 1.0), dt);
    const Motion y = highpass_butterworth(m, fc, 4);
    const double g = fitted_amplitude(y.samples(), dt, fc, n / 4, 3 * n / 4);
    INFO("gain at fc " << g);
    CHECK(std::abs(g - 1.0 / std::sqrt(2.0)) < 1e-4);
  }
  SECTION("a sine at 10 fc passes unchanged, one at fc/10 is removed") {
    const Motion hi(sine(n, dt, 10 * fc, 1.0, 0.4), dt);
    const Motion yh = highpass_butterworth(hi, fc, 4);
    double e = 0.0;
    for (std::size_t i = n / 4; i < 3 * n / 4; ++i)
      e = std::max(e, std::abs(yh.samples()[i] - hi.samples()[i]));
    INFO("pass-band max deviation " << e);
    CHECK(e < 1e-7);  // ideal: 1 − (1 + 10⁻⁸)^−½ ≈ 5e-9
    const Motion lo(sine(n, dt, fc / 10, 1.0, 0.4), dt);
    const Motion yl = highpass_butterworth(lo, fc, 4);
    const double r = max_abs(std::span(yl.samples()).subspan(n / 4, n / 2));
    INFO("stop-band residual " << r << " (ideal gain 1e-4)");
    CHECK(std::abs(r / 1e-4 - 1.0) < 0.01);  // gain (1 + 10⁸)^−½ ≈ 1e-4
  }
  SECTION("zero phase: a symmetric pulse stays symmetric and is not shifted") {
    std::vector<double> p(4001, 0.0);
    const std::size_t c = 2000;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double t = dt * (static_cast<double>(i) - c);
      p[i] = std::exp(-t * t / 0.5) * std::cos(2 * pi * 2.0 * t);
    }
    const Motion y = highpass_butterworth(Motion(p, dt), fc, 4);
    const auto s = y.samples();
    double asym = 0.0;
    for (std::size_t k = 1; k <= c; ++k) asym = std::max(asym, std::abs(s[c + k] - s[c - k]));
    INFO("max asymmetry " << asym << ", peak " << max_abs(s));
    CHECK(asym < 1e-12 * max_abs(s));
    CHECK(std::abs(s[c]) == Approx(max_abs(s)));  // the peak stays at the centre
  }
  SECTION("invalid order or corner is refused with the value") {
    const Motion m(sine(100, dt, 1.0, 1.0), dt);
    CHECK_THROWS_WITH(highpass_butterworth(m, fc, 0), Catch::Contains("order") && Catch::Contains("0"));
    CHECK_THROWS_WITH(highpass_butterworth(m, 0.0, 4), Catch::Contains("corner"));
    CHECK_THROWS_WITH(highpass_butterworth(m, -1.0, 4), Catch::Contains("-1"));
    CHECK_THROWS_WITH(highpass_butterworth(m, 50.0, 4), Catch::Contains("50"));
    CHECK_THROWS_WITH(highpass_butterworth(m, std::nan(""), 4), Catch::Contains("corner"));
  }
}

TEST_CASE("Fourier amplitude: a sinusoid peaks at its frequency, Parseval") {
  const double dt = 0.01;
  const std::size_t n = 4096;  // a power of two: no padding, the sine sits on bin 200
  const double f = 200.0 / (n * dt), A = 0.8;
  const auto fs = fourier_amplitude(Motion(sine(n, dt, f, A), dt));
  REQUIRE(fs.frequency.size() == n / 2 + 1);
  std::size_t kmax = 0;
  for (std::size_t k = 0; k < fs.amplitude.size(); ++k)
    if (fs.amplitude[k] > fs.amplitude[kmax]) kmax = k;
  CHECK(kmax == 200);
  CHECK(std::abs(fs.frequency[kmax] - f) < 1e-12);
  CHECK(std::abs(fs.amplitude[kmax] - A * n * dt / 2) < 1e-9);
  // Parseval for a record that gets zero-padded: Σx²dt = df·(A0² + 2ΣA_k² + A_{N/2}²).
  const auto x = noise(3000, 7);
  const auto g = fourier_amplitude(Motion(x, dt));
  const std::size_t N = 2 * (g.frequency.size() - 1);
  REQUIRE(N == 4096);
  const double df = 1.0 / (N * dt);
  double et = 0, ef = g.amplitude.front() * g.amplitude.front() + g.amplitude.back() * g.amplitude.back();
  for (double v : x) et += v * v * dt;
  for (std::size_t k = 1; k + 1 < g.amplitude.size(); ++k) ef += 2 * g.amplitude[k] * g.amplitude[k];
  ef *= df;
  INFO("time energy " << et << ", frequency energy " << ef);
  CHECK(std::abs(ef / et - 1.0) < 1e-12);
}

TEST_CASE("PGA, PGV, PGD equal eqsig's unit-test values for its test motion") {
  // peer-methods.md §B.6 row 7: PGA 1.41 m/s², PGV 0.26006 m/s, PGD 0.07278 m (raw trapezoid).
  RecordOptions o;
  o.unit = AccelUnit::mps2;
  const Motion m = read_record(test::record("eqsig_test_motion/test_motion_dt0p01.txt"), o);
  const auto d = displacement(m);
  const double v = pgv(m), pd = max_abs(d);
  INFO("PGA " << m.pga() << " PGV " << v << " PGD " << pd);
  CHECK(std::abs(m.pga() - 1.41) <= 5e-3);
  CHECK(std::abs(v - 0.26006) <= 5e-6);
  CHECK(std::abs(pd - 0.07278) <= 5e-6);
}
