// rigid-rocking vehicle model: onset, Eq. 2.4 (linearised, first excursion), multi-cycle build-up,
// nonlinear → linear for small α*, energy and impact laws, step convergence, parameter errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "rigid_rocking.hpp"

using namespace runsafe;
using std::numbers::pi;

namespace {

constexpr double g = 9.80665;

// ü(t) = −A sin(ωt + ψ) sampled at dt for `duration` seconds.
RailMotion sine(double A, double w, double psi, double dt, double duration) {
  RailMotion r;
  r.dt = dt;
  const auto n = static_cast<std::size_t>(std::ceil(duration / dt)) + 1;
  r.acceleration.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    r.acceleration[i] = -A * std::sin(w * dt * static_cast<double>(i) + psi);
  return r;
}

RigidRockingParameters dimensionless(double alpha, double p, bool linear, double e) {
  RigidRockingParameters q;
  q.alpha_rad = alpha;
  q.p_rad_s = p;
  q.linearised = linear;
  q.restitution = e;
  q.lift_limit_m = 1e-3;  // irrelevant here: the tests look at overturning
  return q;
}

// Smallest A/(g·α*) at which the body reaches φ = α* in its first excursion, for a sinusoid that
// starts at the onset (A sin ψ = onset acceleration), by bisection.
double first_excursion_threshold(const RigidRockingModel& m, double w) {
  const double p = m.p(), onset = m.onset_acceleration();
  const double period = 2 * pi / w;
  const double dt = std::min(period / 2000.0, 1.0 / p / 2000.0);
  const double duration = 4.0 * period + 20.0 / p;
  auto overturns_first = [&](double A) {
    const double psi = std::asin(onset / A);
    const auto r = m.simulate(sine(A, w, psi, dt, duration), {});
    return r.overturned && r.impacts == 0;
  };
  const double ref = std::sqrt(1 + (w / p) * (w / p));
  double lo = 1.0 + 1e-9, hi = 1.5 * ref;
  REQUIRE_FALSE(overturns_first(lo * onset));
  REQUIRE(overturns_first(hi * onset));
  while (hi - lo > 1e-5 * ref) {
    const double mid = 0.5 * (lo + hi);
    (overturns_first(mid * onset) ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// Smallest A/(g α*) at which a sinusoid of `cycles` full cycles from rest overturns the body.
double multicycle_threshold(const RigidRockingModel& m, double w, double cycles) {
  const double period = 2 * pi / w;
  const double dt = period / 400.0;
  const double onset = m.onset_acceleration();
  auto overturns = [&](double A) {
    RailMotion r = sine(A, w, 0.0, dt, cycles * period);
    // free motion after the input ends, long enough for any excursion to finish
    r.acceleration.resize(r.acceleration.size() + static_cast<std::size_t>(30.0 / m.p() / dt), 0.0);
    return m.simulate(r, {}).overturned;
  };
  double lo = 1.0, hi = 1.0;
  while (!overturns(hi * onset)) {
    lo = hi;
    hi *= 1.05;
    REQUIRE(hi < 100.0);
  }
  // First overturning amplitude on the 5 % scan, refined by bisection within that bracket.
  while (hi - lo > 1e-4 * hi) {
    const double mid = 0.5 * (lo + hi);
    (overturns(mid * onset) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

TEST_CASE("derived parameters follow from h_g, the factor, b and the box") {
  const RigidRockingModel m;
  const double hs = 1.25 * 1.5, b = 0.75;
  CHECK(m.alpha() == Approx(std::atan(b / hs)).epsilon(1e-14));
  CHECK(m.radius() == Approx(std::hypot(hs, b)).epsilon(1e-14));
  CHECK(m.onset_acceleration() == Approx(g * b / hs).epsilon(1e-12));
  const double io = (3.4 * 3.4 + 3.0 * 3.0) / 12.0 + hs * hs + b * b;
  CHECK(m.p() == Approx(std::sqrt(g * m.radius() / io)).epsilon(1e-12));
  CHECK(m.restitution() == Approx(1 - 2 * b * b / io).epsilon(1e-12));
  CHECK(m.lift_limit_angle() == Approx(std::asin(0.025 / 1.5)).epsilon(1e-12));
}

TEST_CASE("the body stays on the rails until |ü| exceeds g tan α*") {
  const RigidRockingModel m;
  const double onset = m.onset_acceleration();
  for (double sign : {1.0, -1.0}) {
    auto below = sine(sign * 0.999 * onset, 2 * pi * 1.0, 0.0, 0.01, 10.0);
    const auto r0 = m.simulate(below, {});
    CHECK(r0.onsets == 0);
    CHECK(r0.max_ratio == 0.0);
    auto above = sine(sign * 1.05 * onset, 2 * pi * 1.0, 0.0, 0.01, 10.0);
    const auto r1 = m.simulate(above, {true, 0.0});
    CHECK(r1.onsets >= 1);
    CHECK(r1.max_ratio > 0.0);
    // ü < 0 (the paper's −A sin with A > 0) tips the body about O: φ > 0 first.
    double first = 0.0;
    for (double v : r1.criteria[1].history)
      if (v != 0.0) {
        first = v;
        break;
      }
    CHECK(first * sign > 0.0);
  }
}

TEST_CASE("wheel lift is 2b sin|phi| and the governing ratio is the lift's") {
  const RigidRockingModel m;
  const auto r = m.simulate(sine(1.2 * m.onset_acceleration(), 2 * pi * 0.8, 0.0, 0.01, 5.0), {true, 0.0});
  REQUIRE(r.criteria.size() == 2);
  const auto& lift = r.criteria[0];
  const auto& ang = r.criteria[1];
  CHECK(lift.peak == Approx(1.5 * std::sin(ang.peak)).epsilon(1e-12));
  CHECK(lift.ratio == Approx(lift.peak / 0.025));
  CHECK(r.governing == "wheel_lift");
  for (std::size_t k = 0; k < lift.history.size(); k += 37)
    CHECK(lift.history[k] == Approx(1.5 * std::sin(std::abs(ang.history[k]))).margin(1e-15));
  CHECK(r.not_modelled == std::vector<std::string>{"lateral_wheel_rail_displacement"});
}

TEST_CASE("linearised model, first excursion, reproduces Eq. 2.4") {
  // Eq. 2.4: A/(gα*) = √(1 + (ω/p)²). Within 1 % for ω/p ≥ 10, within 10 % for 0.5 ≤ ω/p < 10
  // (mid-range: φ reaches α* during the oscillation about α* before the growing mode decides).
  const double p = 2.0, alpha = 0.2;
  const RigidRockingModel m(dimensionless(alpha, p, true, 0.0));
  for (double ratio : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 40.0}) {
    const double num = first_excursion_threshold(m, ratio * p);
    const double ref = std::sqrt(1 + ratio * ratio);
    const double dev = (num - ref) / ref;
    INFO("omega/p = " << ratio << ": numerical " << num << ", Eq. 2.4 " << ref << ", deviation "
                      << dev);
    WARN("Eq. 2.4 check omega/p=" << ratio << " numerical=" << num << " eq24=" << ref
                                  << " rel.dev=" << dev);
    if (ratio >= 10.0)
      CHECK(std::abs(dev) < 0.01);
    else
      CHECK(std::abs(dev) < 0.10);
    // The first-excursion threshold never exceeds Eq. 2.4 by more than the bisection tolerance:
    // at Eq. 2.4 the particular solution oscillates about α* and touches it.
    CHECK(dev < 1e-4);
  }
}

TEST_CASE("many cycles with little impact loss overturn far below Eq. 2.4") {
  const double p = 2.0, alpha = 0.2, ratio = 5.0;
  const double ref = std::sqrt(1 + ratio * ratio);
  const RigidRockingModel low_loss(dimensionless(alpha, p, false, 0.98));
  const RigidRockingModel high_loss(dimensionless(alpha, p, false, 0.5));
  const double a_many = multicycle_threshold(low_loss, ratio * p, 40.0);
  const double a_one = multicycle_threshold(low_loss, ratio * p, 1.0);
  const double a_lossy = multicycle_threshold(high_loss, ratio * p, 40.0);
  WARN("multi-cycle omega/p=5: Eq.2.4=" << ref << "  1 cycle e=0.98: " << a_one
                                        << "  40 cycles e=0.98: " << a_many
                                        << "  40 cycles e=0.5: " << a_lossy);
  CHECK(a_many < 0.7 * ref);  // build-up: far below Eq. 2.4
  CHECK(a_many < a_one);
  CHECK(a_lossy > a_many);  // the impact loss limits the build-up
}

TEST_CASE("the full nonlinear model approaches the linearised one for small alpha") {
  const double p = 2.0, ratio = 5.0;
  double prev = 1e9;
  for (double alpha : {0.3, 0.1, 0.03}) {
    const RigidRockingModel nl(dimensionless(alpha, p, false, 0.0));
    const RigidRockingModel li(dimensionless(alpha, p, true, 0.0));
    // Compare in physical amplitude: onsets differ by tan α / α.
    const double a_nl = first_excursion_threshold(nl, ratio * p) * nl.onset_acceleration();
    const double a_li = first_excursion_threshold(li, ratio * p) * li.onset_acceleration();
    const double d = std::abs(a_nl - a_li) / a_li;
    WARN("alpha=" << alpha << " nonlinear/linear threshold difference " << d);
    CHECK(d < prev);
    prev = d;
  }
  CHECK(prev < 2e-3);
}

TEST_CASE("free rocking: energy conserved without loss, impact law with loss") {
  // A short pulse lifts the body, then the rail is still. Nonlinear Eq. 2.1 with ü = 0 conserves
  // ½Iφ̇² + MgR* cos(α*−|φ|); at each landing φ̇⁺ = e·φ̇⁻.
  auto peaks_of = [](const RigidRockingModel& m) {
    RailMotion r;
    r.dt = 0.0005;
    r.acceleration.assign(80000, 0.0);
    for (std::size_t i = 0; i < 400; ++i) r.acceleration[i] = -1.3 * m.onset_acceleration();
    const auto res = m.simulate(r, {true, 0.0});
    std::vector<double> pk;  // |φ| maxima of successive excursions (from the history)
    const auto& h = res.criteria[1].history;
    for (std::size_t k = 1; k + 1 < h.size(); ++k)
      if (std::abs(h[k]) > 1e-6 && std::abs(h[k]) >= std::abs(h[k - 1]) &&
          std::abs(h[k]) > std::abs(h[k + 1]) && k > 400)
        pk.push_back(std::abs(h[k]));
    return pk;
  };
  RigidRockingParameters q;
  q.restitution = 1.0;
  q.max_step_s = 2e-4;
  const RigidRockingModel lossless(q);
  const auto pk1 = peaks_of(lossless);
  REQUIRE(pk1.size() >= 4);
  for (double v : pk1) CHECK(v == Approx(pk1.front()).epsilon(1e-5));

  q.restitution = 0.8;
  const RigidRockingModel lossy(q);
  const auto pk2 = peaks_of(lossy);
  REQUIRE(pk2.size() >= 2);
  const double al = lossy.alpha();
  // landing speed² ∝ cos(α−φmax) − cos α; after the impact it is e² times that.
  const double c1 = std::cos(al) + 0.8 * 0.8 * (std::cos(al - pk2[0]) - std::cos(al));
  const double expected = al - std::acos(c1);
  CHECK(pk2[1] == Approx(expected).epsilon(1e-5));  // history sampled at 0.5 ms
}

TEST_CASE("RK4 with event location converges with the step") {
  // Two-tone input with several onsets and impacts; the peak lift converges at ~4th order.
  RailMotion r;
  r.dt = 0.01;
  const RigidRockingModel ref_model;
  const double a0 = ref_model.onset_acceleration();
  for (std::size_t i = 0; i < 1500; ++i) {
    const double t = 0.01 * static_cast<double>(i);
    r.acceleration.push_back(a0 * (1.15 * std::sin(2 * pi * 0.7 * t) + 0.35 * std::sin(2 * pi * 3.1 * t + 1)));
  }
  std::vector<double> peaks;
  for (double hmax : {5e-3, 2.5e-3, 1.25e-3, 6.25e-4, 3.125e-4}) {
    RigidRockingParameters q;
    q.max_step_s = hmax;
    const auto res = RigidRockingModel(q).simulate(r, {});
    REQUIRE(res.impacts >= 2);
    peaks.push_back(res.criteria[0].peak);
  }
  std::vector<double> diffs;
  for (std::size_t k = 1; k < peaks.size(); ++k) diffs.push_back(std::abs(peaks[k] - peaks[k - 1]));
  WARN("peak lift by step: " << peaks[0] << " " << peaks[1] << " " << peaks[2] << " " << peaks[3]
                             << " " << peaks[4] << "; successive differences " << diffs[0] << " "
                             << diffs[1] << " " << diffs[2] << " " << diffs[3]);
  for (std::size_t k = 1; k < diffs.size(); ++k) CHECK(diffs[k] < 0.5 * diffs[k - 1] + 1e-13);
  CHECK(diffs.back() / peaks.back() < 1e-6);
  // The default step (5e-4 s) is within 1e-5 of the finest.
  RigidRockingParameters q;
  const auto def = RigidRockingModel(q).simulate(r, {});
  CHECK(std::abs(def.criteria[0].peak - peaks.back()) / peaks.back() < 1e-5);
}

TEST_CASE("stop_at_ratio stops once the lift limit is reached") {
  const RigidRockingModel m;
  const auto rail = sine(1.5 * m.onset_acceleration(), 2 * pi * 0.8, 0.0, 0.01, 20.0);
  const auto full = m.simulate(rail, {});
  REQUIRE(full.max_ratio > 1.0);
  const auto early = m.simulate(rail, {false, 1.0});
  CHECK(early.stopped_early);
  CHECK(early.max_ratio >= 1.0);
  CHECK(early.steps < full.steps);
}

TEST_CASE("parameters: overrides, provenance and errors name the parameter") {
  const auto q = parse_rigid_rocking_config(R"({"h_g": 1.7, "restitution": 0.9, "inertia_about": "centre"})");
  CHECK(q.hg_m == 1.7);
  CHECK(q.restitution == 0.9);
  CHECK_FALSE(q.inertia_about_pivot);
  CHECK_THROWS_WITH(parse_rigid_rocking_config(R"({"hg": 1.7})"), Catch::Contains("'hg'"));
  CHECK_THROWS_WITH(parse_rigid_rocking_config(R"({"b": "wide"})"), Catch::Contains("'b'"));
  CHECK_THROWS_WITH(parse_rigid_rocking_config("{oops"), Catch::Contains("not JSON"));
  RigidRockingParameters bad;
  bad.restitution = 1.5;
  CHECK_THROWS_AS(RigidRockingModel(bad), std::invalid_argument);
  const RigidRockingModel m;
  bool saw_assumption = false;
  for (const auto& p : m.parameters()) {
    CHECK_FALSE(p.source.empty());
    if (p.status == "assumption") saw_assumption = true;
  }
  CHECK(saw_assumption);
  RailMotion empty;
  empty.dt = 0.01;
  CHECK_THROWS_AS(m.simulate(empty, {}), std::invalid_argument);
}
