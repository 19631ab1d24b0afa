// Planar multibody vehicle (plugin "multibody"): static equilibrium against hand statics,
// linearised modes against an independent M/K assembly, energy conservation, step convergence,
// the rigid limit against rigid-rocking, the quasi-static effective CG height, the sinusoidal
// limit curve's shape, the vehicle file reader and the plugin interface.
// This file: flange contact, wheel/rail forces, energy conservation, step convergence, the rigid
// and quasi-static limits and the sinusoidal limit curve.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <thread>

#include "linear_modes.hpp"
#include "multibody.hpp"
#include "sinusoid_curve.hpp"
#include "rigid_rocking.hpp"
#include "test_files.hpp"  // read_file, write_file
#include "model_helpers.hpp"

using namespace runsafe;
using std::numbers::pi;

TEST_CASE("flange of finite angle: on the face alone the wheel's Q/P is Nadal's limit") {
  // The wheelset lifted by 5 mm and pushed right until the right rail's crown sits on the flange
  // face, below the tread (so only the flange carries the wheel): the wheel's forces on the rail
  // then follow from the face's normal and the saturated friction up the face alone.
  for (double delta : {60.0, 70.0, 80.0}) {
    MultibodyParameters p = coach();
    p.flange_angle = delta;
    p.flange_attack_angle = 0.05;  // saturates the flange friction (f22 ψ cos δ ≫ μ N)
    const MultibodyModel m(p);
    const double d = delta * pi / 180, mu = p.friction_coefficient;
    MbVector q = m.static_q();
    const double lift = 0.005;  // crown 5 mm below the tread level, on the face
    q[7] += lift;
    // lateral position: the face crosses the crown 0.2 mm deep (penetration along the normal)
    // root at y_w + b − c_f; the face reaches depth `lift` at lift / tan δ inboard of the root
    q[6] = p.flange_clearance + lift / std::tan(d) + 0.0002 / std::sin(d);
    const MbWheel w = m.wheel(q, {}, 1);
    INFO("flange angle " << delta << ": Q " << w.Q << " N, P " << w.P << " N, flange N "
                         << w.flange << ", tread N " << w.normal);
    REQUIRE(w.normal == 0.0);
    REQUIRE(w.flange > 0.0);
    const double nadal = (std::tan(d) - mu) / (1 + mu * std::tan(d));
    CHECK(w.Q / w.P == Approx(nadal).epsilon(1e-9));
    // without an angle of attack the friction opposes the wheel sliding up: at rest no friction
    p.flange_attack_angle = 0;
    const MultibodyModel m0(p);
    const MbWheel w0 = m0.wheel(q, {}, 1);
    CHECK(w0.Q / w0.P == Approx(std::tan(d)).epsilon(1e-9));
  }
  // the vertical wall (90°) has no vertical normal component: P comes from friction only
  MultibodyParameters p = coach();
  p.flange_angle = 90;
  CHECK_THROWS_AS(
      [&] {
        p.flange_angle = 20;
        return MultibodyModel(p);
      }(),
      std::invalid_argument);
}

TEST_CASE("wheel/rail forces: per-wheel Q and P add up to the wheelset's contact forces, and the "
          "optional Q/P and dP/P criteria come from the data") {
  MultibodyParameters p = coach();
  const MultibodyModel m(p);
  // at rest: P = P0 on each wheel, Q = the tread normal's lateral component λ-wise (zero net)
  const MbVector q0 = m.static_q();
  for (int s : {-1, 1}) {
    const MbWheel w = m.wheel(q0, {}, s);
    CHECK(w.P == Approx(m.static_wheel_load()).epsilon(1e-9));
    // the cone's normal leans inboard: Q = λ P on both wheels, and the two balance
    CHECK(w.Q == Approx(p.tread_conicity * w.P).epsilon(1e-9));
  }
  // the sum over both sides equals the contact part of the wheelset's generalised force
  const RailMotion r = sine(3.0, 1.2, 0.005, 6.0);
  MultibodyRunOptions o;
  o.keep_histories = true;
  const MultibodyRun run = m.run(r, o);
  REQUIRE(run.Q_left.size() == r.acceleration.size());
  double peak_qp = 0;
  for (std::size_t i = 0; i < run.Q_left.size(); ++i)
    for (double x : {run.P_left[i] > 0 ? run.Q_left[i] / run.P_left[i] : 0.0,
                     run.P_right[i] > 0 ? run.Q_right[i] / run.P_right[i] : 0.0})
      peak_qp = std::max(peak_qp, x);
  WARN("1.2 Hz, 3 m/s2: peak Q " << run.peak_Q[0] << " / " << run.peak_Q[1] << " N, min P "
                                 << run.min_P[0] << " / " << run.min_P[1] << " N, peak Q/P "
                                 << run.peak_quotient[0] << " / " << run.peak_quotient[1]
                                 << ", peak dP/P " << run.peak_unloading[0] << " / "
                                 << run.peak_unloading[1]);
  // the per-step peak is at least the peak over the samples
  CHECK(std::max(run.peak_quotient[0], run.peak_quotient[1]) >= peak_qp);
  CHECK(run.peak_unloading[0] > 0.0);
  // without limits they are reported, not criteria; with limits they are criteria
  CHECK(run.result.criteria.size() == 2);
  p.derailment_quotient_limit = 0.8;
  p.unloading_limit = 0.8;
  const MultibodyModel mq(p);
  const MultibodyRun rq = mq.run(r, {});
  REQUIRE(rq.result.criteria.size() == 4);
  CHECK(rq.result.criteria[2].name == "derailment_quotient");
  CHECK(rq.result.criteria[2].peak ==
        Approx(std::max(rq.peak_quotient[0], rq.peak_quotient[1])).epsilon(1e-12));
  CHECK(rq.result.criteria[3].name == "wheel_unloading");
  CHECK(rq.result.criteria[3].ratio == Approx(rq.result.criteria[3].peak / 0.8).epsilon(1e-12));
  // the motion itself does not change with the criteria (they only observe)
  CHECK(rq.result.criteria[0].peak == run.result.criteria[0].peak);
}

TEST_CASE("energy is conserved without dampers and contact loss, to RK4's order") {
  MultibodyParameters p = coach();
  p.primary_vertical_damping = p.primary_lateral_damping = 0;
  p.secondary_vertical_damping = p.secondary_lateral_damping = 0;
  p.contact_damping_ratio = 0;
  p.creep_coefficient = 0;
  p.bump_stop_stiffness = 0;
  p.flange_clearance = 0.05;  // no flange contact: the motion stays smooth
  std::vector<double> drift;
  for (double h : {2e-3, 1e-3, 5e-4}) {
    p.max_step = h;
    const MultibodyModel m(p);
    MbVector v{};
    v[0] = 0.05;  // car body sways and rolls (no contact loss)
    v[2] = 0.01;
    RailMotion r;
    r.dt = 0.01;
    r.acceleration.assign(301, 0.0);
    MultibodyRunOptions o;
    o.initial_v = &v;
    o.record_energy = true;
    const MultibodyRun run = m.run(r, o);
    REQUIRE(run.contact_losses == 0);
    const double T0 = 0.5 * (m.mass()[0] * v[0] * v[0] + m.mass()[2] * v[2] * v[2]);
    double d = 0;
    for (double e : run.energy) d = std::max(d, std::abs(e - run.energy[0]));
    drift.push_back(d / T0);
  }
  WARN("energy drift / initial kinetic energy over 3 s: " << drift[0] << ", " << drift[1] << ", "
                                                          << drift[2] << " (h = 2, 1, 0.5 ms)");
  CHECK(drift[2] < 1e-9);
  CHECK(drift[0] / drift[1] > 8.0);  // fourth order: 16
  CHECK(drift[1] / drift[2] > 8.0);
}

TEST_CASE("the peaks converge with the step, also with contact loss and flange contact") {
  MultibodyParameters p = coach();
  const double default_step = p.max_step;
  // 0.3 Hz near the lift limit: the wheel lifts, lands and the flange touches several times
  const RailMotion r = sine(2.15, 0.3, 0.01, 40.0);
  std::vector<double> lift, lat;
#ifdef RUNSAFE_SANITIZE
  const std::vector<double> steps = {2e-3, 1e-3, 5e-4};  // shrunk under the sanitizer build
#else
  const std::vector<double> steps = {2e-3, 1e-3, 5e-4, 2.5e-4, 1.25e-4};
#endif
  for (double h : steps) {
    p.max_step = h;
    const MultibodyModel m(p);
    const MultibodyRun run = m.run(r, {});
    lift.push_back(run.result.criteria[0].peak);
    lat.push_back(run.result.criteria[1].peak);
    if (h == steps.back()) {
      CHECK(run.contact_losses > 0);
      CHECK(run.peak_lateral[0] + run.peak_lateral[1] > 2 * p.flange_clearance);  // flange contact
      CHECK(run.result.criteria[0].peak > 0.002);
    }
  }
  const double ref_l = lift.back(), ref_y = lat.back();
  std::string text;
  for (std::size_t i = 0; i < steps.size(); ++i)
    text += fmt::format(" h={:g} ms: lift {:.4f} mm, lateral {:.4f} mm;", steps[i] * 1e3,
                        lift[i] * 1e3, lat[i] * 1e3);
  WARN("step convergence (0.3 Hz, 2.15 m/s2, 40 s):" << text);
  // the default step (2 ms) is within 1 % of the finest step
  CHECK(default_step == 2e-3);
  CHECK(std::abs(lift[0] - ref_l) < 0.01 * ref_l);
  CHECK(std::abs(lat[0] - ref_y) < 0.01 * ref_y);
}

TEST_CASE(
    "rigid limit: stiff suspension and no flange clearance lift off at rigid-rocking's g tan a*") {
  std::vector<double> ratio;
  double onset_rigid = 0;
  for (double stiff : {1.0, 30.0, 1000.0}) {
    MultibodyParameters p = coach();
    for (double* k : {&p.primary_vertical_stiffness, &p.primary_lateral_stiffness,
                      &p.secondary_vertical_stiffness, &p.secondary_lateral_stiffness})
      *k *= stiff;
    p.flange_clearance = 0;
    p.max_step = stiff > 100 ? 1e-4 : 5e-4;
    const MultibodyModel m(p);
    RigidRockingParameters rp;
    rp.hg_m = m.total_cg_height();
    rp.hg_factor = 1.0;
    rp.b_m = p.contact_half_span;
    const RigidRockingModel rigid(rp);
    onset_rigid = rigid.onset_acceleration();
    const double a = ramp_onset(m, 0.05 * p.gravity);
    REQUIRE(a > 0);
    ratio.push_back(a / onset_rigid);
  }
  WARN("lift-off / rigid-rocking g tan a* ("
       << onset_rigid << " m/s2) for suspension x1, x30, x1000: " << ratio[0] << ", " << ratio[1]
       << ", " << ratio[2]);
  CHECK(ratio[2] == Approx(1.0).epsilon(0.01));
  CHECK(std::abs(ratio[1] - 1) < std::abs(ratio[0] - 1));
  CHECK(ratio[0] < 1.0);
}

TEST_CASE("quasi-static ramp: a wheel unloads at g b / h_eff, the suspension raises h_eff") {
  const MultibodyParameters p = coach();
  const MultibodyModel m(p);
  const double slow = ramp_onset(m, 0.02 * p.gravity), fast = ramp_onset(m, 0.05 * p.gravity);
  REQUIRE(slow > 0);
  const double heff = p.gravity * p.contact_half_span / slow;
  WARN("quasi-static unloading at " << slow << " m/s2 (" << slow / p.gravity
                                    << " g; ramp 0.05 g/s: " << fast << "): h_eff = " << heff
                                    << " m, h_g = " << m.total_cg_height()
                                    << " m, h_eff/h_g = " << heff / m.total_cg_height());
  CHECK(std::abs(fast - slow) < 0.02 * slow);  // quasi-static: independent of the ramp rate
  CHECK(heff / m.total_cg_height() > 1.0);
  CHECK(heff / m.total_cg_height() < 1.6);
  // how much of it is the (assumed) lateral bump stop: the same ramp without it
  MultibodyParameters nb = p;
  nb.bump_stop_stiffness = 0;
  const MultibodyModel m0(nb);
  const double slow0 = ramp_onset(m0, 0.02 * p.gravity);
  REQUIRE(slow0 > 0);
  const double heff0 = p.gravity * p.contact_half_span / slow0;
  WARN("without the bump stop: unloading at " << slow0 << " m/s2, h_eff = " << heff0
                                              << " m, h_eff/h_g = " << heff0 / m0.total_cg_height());
  CHECK(heff0 > heff);  // the stop limits the car body's drift, so it lowers h_eff
}

TEST_CASE(
    "sinusoidal limit curve: a minimum near the sway-roll modes, rising steeply at high frequency") {
  const MultibodyModel m(coach());
  SinusoidCurveOptions o;
#ifdef RUNSAFE_SANITIZE
  // ASan+UBSan at -O1 is several times slower: fewer frequencies and shorter sinusoids, same checks
  o.frequencies = {0.2, 0.5, 0.8, 1.6, 3.0, 5.0};
  o.duration = 12.0;
#else
  o.frequencies = {0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.3, 1.6, 2.0, 2.5, 3.2, 4.0, 5.0};
#endif
  o.rel_tol = 0.02;
  const SinusoidCurve c = sinusoid_curve(m, o);
  REQUIRE(c.points.size() == o.frequencies.size());
  std::string table;
  for (const auto& p : c.points) {
    table += fmt::format("\n  {:.2f} Hz: lift {:.3g} ({}), lateral {:.3g} ({}) m/s2", p.frequency,
                         p.lift_amplitude, p.lift_how, p.lateral_amplitude, p.lateral_how);
    CHECK(p.lift_status == "ok");
  }
  const auto& mn = c.points[c.minimum()];
  const double amin = mn.governing_amplitude();
  const double ahigh = c.points.back().governing_amplitude();
  std::string modes;
  for (double f : c.modes) modes += fmt::format(" {:.3f}", f);
  WARN("sinusoid limit curve [m/s2]:" << table << "\n  minimum " << amin << " at " << mn.frequency
                                      << " Hz; at 5 Hz " << ahigh << " = " << ahigh / amin
                                      << " x the minimum; modes below 5 Hz [Hz]:" << modes << "; "
                                      << c.runs << " runs");
  // the modes of the figure are the damped lateral/roll modes of the running car ("damped modes
  // with creep" checks them against simulate): the minimum lies at the lower sway-roll mode
  REQUIRE(!c.modes.empty());
  CHECK(mn.frequency > c.modes.front() / 1.25);
  CHECK(mn.frequency < c.modes.front() * 1.25);
  // a real minimum: higher at the lowest frequency (quasi-static) and at the highest
  CHECK(c.points.front().governing_amplitude() > 1.2 * amin);
  CHECK(ahigh > 10.0 * amin);  // steep rise at high frequency
  // and from 3 Hz on (above the second, flange / bump-stop regime) the curve rises monotonically
  double prev = 0;
  for (const auto& p : c.points)
    if (p.frequency >= 3.0) {
      CHECK(p.governing_amplitude() >= prev);
      prev = p.governing_amplitude();
    }
  // the curve does not depend on the thread count
  o.threads = 1;
  o.frequencies = {o.frequencies.front(), o.frequencies.back()};
  const SinusoidCurve one = sinusoid_curve(m, o);
  o.threads = 2;
  const SinusoidCurve two = sinusoid_curve(m, o);
  CHECK(one.points[0].lift_amplitude == two.points[0].lift_amplitude);
  CHECK(one.points[1].lateral_amplitude == two.points[1].lateral_amplitude);
  CHECK_THROWS_AS(sinusoid_curve(m, SinusoidCurveOptions{{1.0, 0.5}}), std::invalid_argument);
}

