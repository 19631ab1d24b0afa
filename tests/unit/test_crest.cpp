// Crest response of the structure SDOF and PV: absolute acceleration and velocity against
// independent closed forms and finite differences, PV of long sinusoids against the steady state.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "runsafe/crest.hpp"
#include "runsafe/sdof.hpp"
#include "runsafe/signal.hpp"

using namespace runsafe;
using std::numbers::pi;

TEST_CASE("crest absolute velocity = relative + ground velocity (constant ground acceleration)") {
  // a_g = a0 from the first sample: v_g = a0·t, and u solves ü + 2hωu̇ + ω²u = −a0 from rest:
  // u̇ = −a0/ω_d · e^{−hωt} sin ω_d t. Absolute velocity u̇ + v_g in closed form.
  const double T = 0.9, h = 0.05, dt = 0.01, a0 = 2.0;
  const std::size_t n = 1500;
  const CrestResponse r = crest_response(Motion(std::vector<double>(n, a0), dt), {T, h});
  const double w = 2 * pi / T, wd = w * std::sqrt(1 - h * h);
  double err = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = dt * i;
    const double v = -a0 / wd * std::exp(-h * w * t) * std::sin(wd * t) + a0 * t;
    err = std::max(err, std::abs(r.absolute_velocity[i] - v) / (a0 * dt * n));
  }
  INFO("max relative error " << err);
  CHECK(err < 1e-12);
}

TEST_CASE("crest absolute acceleration = ü + a_g (finite difference of the velocity history)") {
  // Independent of the kernel's formula −(2hωu̇ + ω²u): differentiate u̇ numerically (central
  // differences, O(dt²)) and add a_g. A sign error or a missing a_g would be O(1).
  const double T = 0.6, h = 0.1, dt = 0.001;
  const std::size_t n = 8000;
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = dt * i;
    a[i] = std::sin(2 * pi * 1.3 * t) * std::exp(-0.3 * t) * (1 - std::exp(-5 * t));
  }
  const Motion g(a, dt);
  const CrestResponse r = crest_response(g, {T, h});
  const SdofHistory hh = sdof_response(g, T, h);
  double err = 0.0, peak = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double udd = (hh.velocity[i + 1] - hh.velocity[i - 1]) / (2 * dt);
    err = std::max(err, std::abs(r.absolute_acceleration.samples()[i] - (udd + a[i])));
    peak = std::max(peak, std::abs(r.absolute_acceleration.samples()[i]));
  }
  INFO("max deviation " << err << " of peak " << peak);
  CHECK(err < 1e-4 * peak);
  // Integrating the crest acceleration reproduces the absolute velocity to O(dt²).
  const auto v = velocity(r.absolute_acceleration);
  double ev = 0.0, pv = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    ev = std::max(ev, std::abs(v[i] - r.absolute_velocity[i]));
    pv = std::max(pv, std::abs(r.absolute_velocity[i]));
  }
  INFO("integrated vs absolute velocity: " << ev << " of " << pv);
  CHECK(ev < 1e-4 * pv);
  CHECK_THAT(r.absolute_acceleration.provenance().notes, Catch::Contains("T=0.6 s h=0.1"));
  CHECK(r.relative_displacement.size() == n);
}

namespace {
// PV of a_g = A·w(t)·cos(Ωt) with a slow sin² ramp w (so transients and the ground-velocity offset
// are negligible), against the steady-state absolute-velocity amplitude
// (A/Ω)·|ω² + 2ihωΩ| / |ω² − Ω² + 2ihωΩ|.
void check_pv_steady(double T, double h, double f) {
  const double dt = 0.002, A = 1.0, Tr = 60.0, Tend = 150.0;
  const double W = 2 * pi * f, w = 2 * pi / T;
  const auto n = static_cast<std::size_t>(Tend / dt) + 1;
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = dt * i;
    const double env = t < Tr ? std::pow(std::sin(0.5 * pi * t / Tr), 2) : 1.0;
    a[i] = A * env * std::cos(W * t);
  }
  const CrestResponse r = crest_response(Motion(a, dt), {T, h});
  const PvResult pv = peak_velocity(r.absolute_acceleration);
  const double expect = A / W * std::hypot(w * w, 2 * h * w * W) /
                        std::hypot(w * w - W * W, 2 * h * w * W);
  INFO("T = " << T << " s, f = " << f << " Hz: PV " << pv.value_mps << " m/s, steady state "
              << expect << ", rel. diff " << pv.value_mps / expect - 1);
  CHECK(std::abs(pv.value_mps / expect - 1.0) < 1e-3);
  CHECK(pv.time > Tr);
}
}  // namespace

TEST_CASE("PV of a long sinusoid equals the steady-state amplitude (resonance and off resonance)") {
  check_pv_steady(1.0, 0.05, 1.0);   // resonance: (A/ω)·√(1+4h²)/(2h)
  check_pv_steady(1.0, 0.05, 0.4);   // below resonance
  check_pv_steady(0.5, 0.05, 0.8);   // above resonance
}

TEST_CASE("PV records its baseline option, and the option acts") {
  // A crest acceleration with a constant offset: the baseline choice changes PV, and says so.
  std::vector<double> a(2000);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = 0.05 + std::sin(2 * pi * 0.01 * i);
  const Motion m(a, 0.01);
  const PvResult p0 = peak_velocity(m);
  const PvResult pm = peak_velocity(m, Baseline::mean);
  const PvResult pl = peak_velocity(m, Baseline::linear);
  CHECK(p0.baseline == Baseline::none);
  CHECK(pm.baseline == Baseline::mean);
  CHECK(pl.baseline == Baseline::linear);
  CHECK(p0.value_mps > 1.2 * pm.value_mps);
  CHECK(std::abs(pm.value_mps - pgv(m, Baseline::mean)) < 1e-15);
  CHECK(std::abs(pl.value_mps - pgv(m, Baseline::linear)) < 1e-15);
}
