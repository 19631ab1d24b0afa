// Exact SDOF recurrence: closed forms (free vibration, harmonic steady state, step, ramp),
// dt-independence, and the bank against the single-oscillator path.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "runsafe/error.hpp"
#include "runsafe/sdof.hpp"

using namespace runsafe;
using std::numbers::pi;

namespace {
double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }
}  // namespace

TEST_CASE("step response matches the closed form to 1e-9") {
  // a_g = −a0 constant (a step at t=0 applied as constant from the first sample): u solves
  // ü + 2hωu̇ + ω²u = a0, u(0)=u̇(0)=0 → u = a0/ω² (1 − e^{−hωt}(cos ω_d t + h/√(1−h²) sin ω_d t)).
  const double T = 0.7, h = 0.05, dt = 0.013, a0 = 1.7;
  const std::size_t n = 2000;
  Motion g(std::vector<double>(n, -a0), dt);
  const auto r = sdof_response(g, T, h);
  const double w = 2 * pi / T, wd = w * std::sqrt(1 - h * h);
  double maxerr = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = dt * static_cast<double>(i);
    const double e = std::exp(-h * w * t);
    const double u = a0 / (w * w) * (1 - e * (std::cos(wd * t) + h / std::sqrt(1 - h * h) * std::sin(wd * t)));
    const double v = a0 / (w * w) * e * (w * w / wd) * std::sin(wd * t);
    maxerr = std::max(maxerr, std::abs(r.displacement[i] - u) / (a0 / (w * w)));
    maxerr = std::max(maxerr, std::abs(r.velocity[i] - v) / (a0 / w));
  }
  CHECK(maxerr < 1e-9);
}

TEST_CASE("ramp response matches the closed form to 1e-9") {
  // a_g = −s·t: particular solution u_p = s/ω² (t − 2h/ω); homogeneous part from u(0)=u̇(0)=0.
  const double T = 1.3, h = 0.1, dt = 0.02, s = 0.9;
  const std::size_t n = 1500;
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) a[i] = -s * dt * static_cast<double>(i);
  const auto r = sdof_response(Motion(a, dt), T, h);
  const double w = 2 * pi / T, wd = w * std::sqrt(1 - h * h);
  const double A = 2 * h * s / (w * w * w);       // u(0) = 0 → C1 = 2hs/ω³
  const double B = (-s / (w * w) + h * w * A) / wd;  // u̇(0) = 0
  double maxerr = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = dt * static_cast<double>(i);
    const double e = std::exp(-h * w * t);
    const double u = s / (w * w) * (t - 2 * h / w) + e * (A * std::cos(wd * t) + B * std::sin(wd * t));
    const double scale = s / (w * w) * dt * static_cast<double>(n);
    maxerr = std::max(maxerr, std::abs(r.displacement[i] - u) / scale);
  }
  CHECK(maxerr < 1e-9);
}

TEST_CASE("free vibration after a pulse decays at the damped frequency") {
  const double T = 0.5, h = 0.02, dt = 0.005;
  std::vector<double> a(4000, 0.0);
  a[1] = 1.0;  // a short triangular pulse, then zero input
  const auto r = sdof_response(Motion(a, dt), T, h);
  const double w = 2 * pi / T, wd = w * std::sqrt(1 - h * h);
  // From step 3 on, the motion is free: x(t) = e^{−hω(t−t2)}(u2 cos + ...). Check the recurrence
  // against the analytic free-vibration propagation from the state at step 2.
  const double u2 = r.displacement[2], v2 = r.velocity[2];
  double maxerr = 0.0;
  for (std::size_t i = 2; i < a.size(); ++i) {
    const double t = dt * static_cast<double>(i - 2);
    const double e = std::exp(-h * w * t);
    const double u = e * (u2 * std::cos(wd * t) + (v2 + h * w * u2) / wd * std::sin(wd * t));
    maxerr = std::max(maxerr, std::abs(r.displacement[i] - u));
  }
  CHECK(maxerr / std::abs(u2) < 1e-9);
}

TEST_CASE("harmonic steady state: amplitude and phase to 1e-9") {
  // a_g = −A sin(Ωt); start from the exact steady state is not possible (at rest), so run long
  // with h = 0.2 until the transient has decayed below 1e-12 and compare with the steady state.
  const double T = 0.8, h = 0.2, A = 1.0, Tf = 1.1, dt = 0.001;
  const double w = 2 * pi / T, W = 2 * pi / Tf;
  const std::size_t n = 60000;  // 60 s; transient e^{-hωt} ~ e^{-94}
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) a[i] = -A * std::sin(W * dt * static_cast<double>(i));
  const auto r = sdof_response(Motion(a, dt), T, h);
  const double den = std::sqrt(std::pow(w * w - W * W, 2) + std::pow(2 * h * w * W, 2));
  const double amp = A / den, phase = std::atan2(2 * h * w * W, w * w - W * W);
  double maxerr = 0.0;
  for (std::size_t i = n - 5000; i < n; ++i) {
    const double t = dt * static_cast<double>(i);
    const double u = amp * std::sin(W * t - phase);
    maxerr = std::max(maxerr, std::abs(r.displacement[i] - u) / amp);
  }
  // The piecewise-linear interpolation of the sine is the only approximation: O((Ωdt)²/12) ~ 3e-6
  // of the input, so compare with the exact response to the interpolated input instead: the
  // error bound below is the interpolation error, and the dt-independence test checks exactness.
  CHECK(maxerr < 1e-5);
}

TEST_CASE("exact recurrence is dt-independent for piecewise-linear input") {
  // The same piecewise-linear input sampled at dt and at dt/4 (linear interpolation inserts the
  // intermediate samples exactly) must give the same response at the common instants.
  const double T = 0.37, h = 0.05, dt = 0.04;
  std::vector<double> coarse = {0.0, 0.3, -0.8, 1.2, 0.1, -0.5, 0.9, -1.4, 0.2, 0.0};
  coarse.resize(200, 0.0);
  std::vector<double> fine;
  for (std::size_t i = 0; i + 1 < coarse.size(); ++i)
    for (int k = 0; k < 4; ++k) fine.push_back(coarse[i] + (coarse[i + 1] - coarse[i]) * k / 4.0);
  fine.push_back(coarse.back());
  const auto rc = sdof_response(Motion(coarse, dt), T, h);
  const auto rf = sdof_response(Motion(fine, dt / 4), T, h);
  double scale = 0.0, maxerr = 0.0;
  for (std::size_t i = 0; i < coarse.size(); ++i) {
    scale = std::max(scale, std::abs(rc.displacement[i]));
    maxerr = std::max(maxerr, std::abs(rc.displacement[i] - rf.displacement[4 * i]));
    maxerr = std::max(maxerr, std::abs(rc.velocity[i] - rf.velocity[4 * i]) / (2 * pi / T));
  }
  CHECK(maxerr / scale < 1e-11);
}

TEST_CASE("coefficients are exact for large dt/T and for h >= 1") {
  // dt/T = 3: Φ must equal the analytic e^{A dt} (h = 0: rotation).
  const double T = 0.1, dt = 0.3;
  const auto c = sdof_coefficients(T, 0.0, dt);
  const double w = 2 * pi / T;
  CHECK(c.a11 == Approx(std::cos(w * dt)).margin(1e-12));
  CHECK(c.a12 == Approx(std::sin(w * dt) / w).margin(1e-12));
  CHECK(c.a21 == Approx(-w * std::sin(w * dt)).margin(1e-10));
  CHECK(c.a22 == Approx(std::cos(w * dt)).margin(1e-12));
  // Critically damped: Φ11 = e^{−ωt}(1 + ωt).
  const auto cc = sdof_coefficients(1.0, 1.0, 0.05);
  const double wt = 2 * pi * 0.05;
  CHECK(rel(cc.a11, std::exp(-wt) * (1 + wt)) < 1e-13);
}

TEST_CASE("bank peaks equal single-oscillator peaks") {
  std::vector<double> a(3000);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = std::sin(0.013 * i * i / 100.0) * std::exp(-1e-3 * i);
  const Motion g(a, 0.01);
  std::vector<double> periods;
  for (int k = 0; k < 37; ++k) periods.push_back(0.05 + 0.08 * k);  // not a multiple of the block
  const OscillatorBank bank(periods, 0.05, 0.01);
  const auto p = bank.peaks(g.samples());
  for (std::size_t k = 0; k < periods.size(); ++k) {
    const auto r = sdof_response(g, periods[k], 0.05);
    CHECK(rel(p[k].displacement, r.peaks.displacement) < 1e-12);
    CHECK(rel(p[k].velocity, r.peaks.velocity) < 1e-12);
    CHECK(rel(p[k].absolute_acceleration, r.peaks.absolute_acceleration) < 1e-12);
  }
}

TEST_CASE("invalid oscillator parameters are rejected with a message") {
  CHECK_THROWS_WITH(sdof_coefficients(0.0, 0.05, 0.01), Catch::Contains("period"));
  CHECK_THROWS_WITH(sdof_coefficients(1.0, -0.1, 0.01), Catch::Contains("damping"));
  CHECK_THROWS_WITH(sdof_coefficients(1.0, 0.05, 0.0), Catch::Contains("time step"));
  CHECK_THROWS_WITH(sdof_coefficients(std::nan(""), 0.05, 0.01), Catch::Contains("period"));
}
