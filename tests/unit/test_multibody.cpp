// Planar multibody vehicle (plugin "multibody"): static equilibrium against hand statics,
// linearised modes against an independent M/K assembly, energy conservation, step convergence,
// the rigid limit against rigid-rocking, the quasi-static effective CG height, the sinusoidal
// limit curve's shape, the vehicle file reader and the plugin interface.
// This file: the vehicle files, static equilibrium, linearised and damped modes; the dynamics
// (flange, wheel/rail forces, energy, convergence, rigid and quasi-static limits, the limit curve)
// are in multibody/dynamics.cpp, the CLI and the plugin interface in multibody/cli_and_plugin.cpp.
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
#include "multibody/model_helpers.hpp"

using namespace runsafe;
using std::numbers::pi;

namespace {

// Independent linear assembly (hand derivation, docs/vehicle-models.md §3.4): each element adds
// k J Jᵀ + f H, with J the first-order and H the second-order (Hessian) change of its length
// coordinate at the nominal geometry and f its static force (tension positive).
struct Assembly {
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(9, 9);
  void add(const std::vector<std::pair<int, double>>& J, double k) {
    for (auto [i, a] : J)
      for (auto [j, b] : J) K(i, j) += k * a * b;
  }
  void addH(const std::vector<std::tuple<int, int, double>>& H, double f) {
    for (auto [i, j, h] : H) {
      K(i, j) += f * h;
      if (i != j) K(j, i) += f * h;
    }
  }
};

Eigen::MatrixXd hand_stiffness(const MultibodyParameters& p) {
  const double g = p.gravity, nb = p.bogies, nws = p.bogies * p.wheelsets_per_bogie;
  const double hc = p.car_body_cg_height, hb = p.bogie_cg_height, r0 = p.wheel_radius;
  const double lam = p.tread_conicity, kap = std::sqrt(1 + lam * lam), b = p.contact_half_span;
  const double W = (p.car_body_mass + nb * p.bogie_mass + nws * p.wheelset_mass) * g;
  Assembly A;
  // vertical spring between body a (offset az_a) and body c below (offset az_c) at lateral ±d:
  // δd = z_a − z_c + s d (φ_a − φ_c);  H: (y_a,φ_c) −1, (y_c,φ_c) +1, (φ_a,φ_c) az_a,
  // (φ_a,φ_a) −az_a, (φ_c,φ_c) −(h_a + az_a − h_c)
  auto vertical = [&](int a, int c, double d, double aza, double azc, double ha, double hcc,
                      double k, double F) {
    (void)azc;
    for (int s : {-1, 1}) {
      A.add({{3 * a + 1, 1.0}, {3 * a + 2, s * d}, {3 * c + 1, -1.0}, {3 * c + 2, -s * d}}, k);
      A.addH({{3 * a, 3 * c + 2, -1.0},
              {3 * c, 3 * c + 2, 1.0},
              {3 * a + 2, 3 * c + 2, aza},
              {3 * a + 2, 3 * a + 2, -aza},
              {3 * c + 2, 3 * c + 2, -(ha + aza - hcc)}},
             -F);  // compression F: tension −F
    }
  };
  // zero-length lateral bushing at height hl: δd = y_a − y_c − (hl − h_a) φ_a + (hl − h_c) φ_c
  auto lateral = [&](int a, int c, double hl, double ha, double hcc, double k) {
    A.add({{3 * a, 1.0}, {3 * a + 2, -(hl - ha)}, {3 * c, -1.0}, {3 * c + 2, hl - hcc}}, 2 * k);
  };
  vertical(0, 1, p.secondary_semi_span, p.secondary_top_height - hc, 0, hc, hb,
           nb * p.secondary_vertical_stiffness, 0.5 * p.car_body_mass * g);
  lateral(0, 1, p.secondary_lateral_height, hc, hb, nb * p.secondary_lateral_stiffness);
  vertical(1, 2, p.primary_semi_span, p.primary_top_height - hb, 0, hb, r0,
           nws * p.primary_vertical_stiffness, 0.5 * (p.car_body_mass + nb * p.bogie_mass) * g);
  lateral(1, 2, p.primary_lateral_height, hb, r0, nws * p.primary_lateral_stiffness);
  // tread contact: gap κ = z − λ s y + s(b − λ r0) φ + ½[−2 yφ − 2 λ s zφ − (r0 + λ b) φ²]
  const double kc = nws * p.contact_stiffness, N0 = kap * W / 2;
  for (int s : {-1, 1}) {
    A.add({{6, -lam * s / kap}, {7, 1 / kap}, {8, (s * b - lam * s * r0) / kap}}, kc);
    A.addH({{6, 8, -1 / kap}, {7, 8, -lam * s / kap}, {8, 8, -(r0 + lam * b) / kap}}, -N0);
  }
  return A.K;
}

Eigen::MatrixXd model_stiffness(const MultibodyModel& m) {
  Eigen::MatrixXd K(9, 9);
  const MbVector q0 = m.static_q(), v{};
  for (int j = 0; j < 9; ++j) {
    const double h = 1e-7;
    MbVector a = q0, b = q0;
    a[j] += h;
    b[j] -= h;
    const MbVector Qa = m.forces(a, v, 0), Qb = m.forces(b, v, 0);
    for (int i = 0; i < 9; ++i) K(i, j) = -(Qa[i] - Qb[i]) / (2 * h);
  }
  return K;
}

}  // namespace

TEST_CASE("the Manchester coach file loads with a provenance for every parameter") {
  const VehicleFile vf = load_vehicle_file(kFile);
  CHECK(vf.id == "manchester-coach");
  CHECK(vf.values.car_body_mass == 32000.0);
  CHECK(vf.values.secondary_vertical_stiffness == 0.43e6);
  std::size_t required = 0;
  for (const auto& [k, u] : multibody_parameter_names()) required += !multibody_parameter_optional(k);
  CHECK(vf.provenance.size() == required);  // the coach has no anti-roll bar (optional, 0)
  for (const auto& p : vf.provenance) {
    INFO(p.name);
    CHECK(!p.source.empty());
    if (p.status == "assumption") CHECK(!p.alternatives.empty());
  }
}

TEST_CASE("every shipped vehicle file loads, every value has a source and every assumption its "
          "alternatives") {
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(vehicles_dir())) {
    if (e.path().extension() != ".yaml") continue;
    ++files;
    const VehicleFile vf = load_vehicle_file(e.path());
    INFO(e.path().string());
    for (const auto& p : vf.provenance) {
      INFO(p.name);
      CHECK(!p.source.empty());
      if (p.status == "assumption") CHECK(!p.alternatives.empty());
    }
    const MultibodyModel m(vf.values);  // and builds (static equilibrium found)
    CHECK(m.total_mass() > 0);
  }
  CHECK(files >= 2);
  // the Japanese-type car: the sourced 58 t per car, labelled as calibrated
  const VehicleFile jp = load_vehicle_file(vehicles_dir() + "/shinkansen-200-type.yaml");
  CHECK(jp.title.find("calibrated to published behaviour, not a manufacturer's data") !=
        std::string::npos);
  CHECK(MultibodyModel(jp.values).total_mass() == Approx(58000).epsilon(1e-12));
  CHECK(jp.values.anti_roll_stiffness > 0);
}

TEST_CASE("vehicle files: bad input names the file, line and field") {
  const std::string text = test::read_file(kFile);
  auto expect = [&](const std::string& from, const std::string& to, const std::string& msg) {
    std::string t = text;
    const auto pos = t.find(from);
    REQUIRE(pos != std::string::npos);
    t.replace(pos, from.size(), to);
    CHECK_THROWS_WITH(parse_vehicle_file(t, "x.yaml"), Catch::Contains(msg));
  };
  expect("car_body_mass:\n", "car_body_mas:\n", "x.yaml:16: unknown parameter 'car_body_mas'");
  expect("{value: 32000, unit: kg,", "{value: 32k, unit: kg,", "value must be a number");
  expect("{value: 32000, unit: kg,", "{value: 32000, unit: g,", "unit must be 'kg'");
  expect("schema: runsafe-vehicle/1", "schema: x", "schema must be");
  expect("  gravity: {value: 9.80665, unit: m/s2, status: sourced, source: \"standard gravity\"}\n",
         "", "missing parameter 'gravity'");
  CHECK_THROWS_WITH(make_multibody_model(R"({"car_body_mass": -1})", vehicles_dir()),
                    Catch::Contains("parameter 'car_body_mass' = -1 is outside the plausible range"));
  CHECK_THROWS_WITH(make_multibody_model(R"({"nonsense": 1})", vehicles_dir()),
                    Catch::Contains("unknown parameter"));
}

TEST_CASE("static equilibrium: wheel loads and suspension deflections equal hand statics") {
  const MultibodyParameters p = coach();
  const MultibodyModel m(p);
  const double g = p.gravity, nws = 4, kap = std::sqrt(1 + p.tread_conicity * p.tread_conicity);
  const double W = (p.car_body_mass + 2 * p.bogie_mass + 4 * p.wheelset_mass) * g;
  const MbVector q = m.static_q();
  // wheel loads: W / 8 per wheel (vertical), normal N = κ W / 8
  for (int s : {-1, 1}) {
    const MbWheel w = m.wheel(q, {}, s);
    CHECK(w.normal / kap / nws == Approx(W / 8).epsilon(1e-9));
    CHECK(w.flange == 0.0);
  }
  // contact compression: the whole car sinks by κ² W / (2 · 4 k)
  const double dz = kap * kap * W / (2 * nws * p.contact_stiffness);
  CHECK(q[7] == Approx(p.wheel_radius - dz).epsilon(1e-12));
  CHECK(q[4] == Approx(p.bogie_cg_height - dz).epsilon(1e-12));
  CHECK(q[1] == Approx(p.car_body_cg_height - dz).epsilon(1e-12));
  for (int i : {0, 2, 3, 5, 6, 8}) CHECK(std::abs(q[i]) < 1e-12);
  // suspension deflections: secondary per spring m_c g / 4 / k2, primary (m_c + 2 m_b) g / 8 / k1;
  // the model's springs: height difference of the ends at equilibrium vs the unloaded free length
  const double sec = (q[1] + p.secondary_top_height - p.car_body_cg_height) -
                     (q[4] + p.secondary_bottom_height - p.bogie_cg_height);
  const double pri = (q[4] + p.primary_top_height - p.bogie_cg_height) -
                     (q[7] + p.primary_bottom_height - p.wheel_radius);
  const double sec_hand = p.car_body_mass * g / 4 / p.secondary_vertical_stiffness;
  const double pri_hand =
      (p.car_body_mass + 2 * p.bogie_mass) * g / 8 / p.primary_vertical_stiffness;
  // the force in the model's springs at equilibrium (from its generalised forces, car body only)
  MbVector noG{};
  const MbVector Q = m.forces(q, noG, 0.0);
  CHECK(std::abs(Q[1]) < 1e-6 * W);
  // free length minus loaded length = deflection: compare the spring force k·deflection with the
  // weight it carries by perturbing the car body's height (the car body only touches the
  // secondary springs): ∂Q_z/∂z_c = −2 (sides) · 2 (bogies) · k2
  MbVector up = q;
  up[1] += 1e-6;
  const MbVector Qu = m.forces(up, noG, 0.0);
  CHECK((Qu[1] - Q[1]) / 1e-6 == Approx(-4 * p.secondary_vertical_stiffness).epsilon(1e-6));
  WARN("static: wheel load " << W / 8 << " N, contact compression " << dz * 1e6
                             << " um, secondary deflection " << sec_hand * 1e3
                             << " mm, primary deflection " << pri_hand * 1e3 << " mm (springs "
                             << sec << " / " << pri << " m long)");
  CHECK(sec == Approx(p.secondary_top_height - p.secondary_bottom_height).epsilon(1e-12));
  CHECK(pri == Approx(p.primary_top_height - p.primary_bottom_height).epsilon(1e-12));
}

TEST_CASE("linearised modes equal an independent M, K assembly, sway-roll modes") {
  const MultibodyParameters p = coach();
  const MultibodyModel m(p);
  Eigen::VectorXd M(9);
  for (int i = 0; i < 9; ++i) M(i) = m.mass()[i];
  // independent mass matrix
  Eigen::VectorXd Mh(9);
  Mh << p.car_body_mass, p.car_body_mass, p.car_body_roll_inertia, 2 * p.bogie_mass,
      2 * p.bogie_mass, 2 * p.bogie_roll_inertia, 4 * p.wheelset_mass, 4 * p.wheelset_mass,
      4 * p.wheelset_roll_inertia;
  CHECK((M - Mh).norm() == 0.0);
  const Eigen::MatrixXd Km = model_stiffness(m), Kh = hand_stiffness(p);
  const auto fm = frequencies(Km, M), fh = frequencies(Kh, Mh);
  for (int i = 0; i < 9; ++i) {
    INFO("mode " << i << ": model " << fm[i] << " Hz, hand " << fh[i] << " Hz");
    CHECK(fm[i] == Approx(fh[i]).epsilon(2e-3));
  }
  // lateral-roll subsystem (y, φ of the three bodies): the two lowest are the sway-roll modes
  const std::vector<int> lr = {0, 2, 3, 5, 6, 8};
  Eigen::MatrixXd K6(6, 6);
  Eigen::VectorXd M6(6);
  for (int i = 0; i < 6; ++i) {
    M6(i) = M(lr[i]);
    for (int j = 0; j < 6; ++j) K6(i, j) = Km(lr[i], lr[j]);
  }
  const auto f6 = frequencies(K6, M6);
  // the car body alone on its secondary suspension (bogies held): the classic sway-roll pair
  Eigen::MatrixXd K2(2, 2);
  Eigen::VectorXd M2(2);
  const int cb[2] = {0, 2};
  for (int i = 0; i < 2; ++i) {
    M2(i) = M(cb[i]);
    for (int j = 0; j < 2; ++j) K2(i, j) = Km(cb[i], cb[j]);
  }
  const auto f2 = frequencies(K2, M2);
  WARN("lateral-roll modes of the whole car [Hz]: "
       << f6[0] << ", " << f6[1] << ", " << f6[2] << ", " << f6[3] << ", " << f6[4] << ", " << f6[5]
       << "; car body on the secondary suspension "
          "(bogies held): lower sway-roll "
       << f2[0] << " Hz, upper " << f2[1] << " Hz (hand estimate about 0.4 / 1.1 Hz)");
  // plausibility only (the hand estimate is not a reference)
  CHECK(f2[0] > 0.25);
  CHECK(f2[0] < 0.8);
  CHECK(f2[1] > 0.8);
  CHECK(f2[1] < 2.0);
  WARN("all modes [Hz]: " << fm[0] << ", " << fm[1] << ", " << fm[2] << ", " << fm[3] << ", "
                          << fm[4] << ", " << fm[5] << ", " << fm[6] << ", " << fm[7] << ", "
                          << fm[8]);
}

// Steady-state amplitude and phase of x at frequency f over [t0, end) by least squares on
// (1, sin ωt, cos ωt): x ≈ c + a sin ωt + b cos ωt; returns a + i b.
std::complex<double> fit_sine(const std::vector<double>& x, double dt, double f, double t0) {
  Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (std::size_t i = static_cast<std::size_t>(t0 / dt); i < x.size(); ++i) {
    const double t = dt * static_cast<double>(i);
    const Eigen::Vector3d phi(1.0, std::sin(2 * pi * f * t), std::cos(2 * pi * f * t));
    N += phi * phi.transpose();
    r += phi * x[i];
  }
  const Eigen::Vector3d c = N.ldlt().solve(r);
  return {c(1), c(2)};
}

TEST_CASE("damped modes with creep: simulate's frequency response equals the linearisation's and "
          "peaks at its damped sway-roll mode") {
  const MultibodyModel m(coach());
  const auto modes = damped_modes(m), undamped = damped_modes(m, false);
  WARN("damped modes (dampers, contact damping, creep at V = " << m.input().running_speed
                                                                << " m/s):\n"
                                                                << modes_table(modes)
                                                                << "undamped:\n"
                                                                << modes_table(undamped));
  REQUIRE(modes.size() >= 9);
  // the undamped linearisation is the old one: its frequencies are the symmetric eigenproblem's
  // (checked against the hand assembly above)
  {
    const Eigen::MatrixXd Km = model_stiffness(m);
    Eigen::VectorXd M(9);
    for (int i = 0; i < 9; ++i) M(i) = m.mass()[i];
    const auto f = frequencies(Km, M);
    std::vector<double> g;
    for (const auto& d : undamped)
      if (d.oscillatory) g.push_back(d.natural_frequency);
    REQUIRE(g.size() == f.size());
    for (std::size_t i = 0; i < f.size(); ++i) CHECK(g[i] == Approx(f[i]).epsilon(1e-6));
  }
  // every mode of the running car decays (creep and dampers dissipate)
  for (const auto& d : modes) CHECK(d.decay_rate > 0.0);
  double slowest = 1e300;
  for (const auto& d : modes) slowest = std::min(slowest, d.decay_rate);
  // the lowest oscillatory mode in which the car body carries most of the kinetic energy: the
  // lower sway-roll mode of the running car
  const DampedMode* sway = nullptr;
  for (const auto& d : modes)
    if (d.oscillatory && d.energy_share[0] > 0.5 && d.damping_ratio < 0.5) {
      sway = &d;
      break;
    }
  REQUIRE(sway != nullptr);
  // linear frequency response of the car-body roll to the lateral rail acceleration: its peak
  const MbLinearisation lin = linearise(m);
  auto lin_roll = [&](double f) { return frequency_response(lin, f)[2]; };
  double fpk = 0.1, apk = 0;
  for (double f = 0.1; f < 3.0; f *= 1.002)
    if (std::abs(lin_roll(f)) > apk) apk = std::abs(lin_roll(f)), fpk = f;
  // simulate (the nonlinear model, RK4) with a small sinusoid at a sweep of frequencies
  const double A = 0.05;  // m/s²: far inside the flange clearance, no contact loss, creep linear
#ifdef RUNSAFE_SANITIZE
  std::vector<double> sweep = {0.25, 0.4, fpk / 1.05, fpk, fpk * 1.05, 0.7, 1.2};
#else
  std::vector<double> sweep;
  for (double f = 0.2; f < 2.6; f *= 1.08) sweep.push_back(f);
  for (double f : {fpk / 1.04, fpk / 1.02, fpk, fpk * 1.02, fpk * 1.04}) sweep.push_back(f);
#endif
  std::sort(sweep.begin(), sweep.end());
  const double settle = std::min(60.0, 10.0 / slowest);  // transients below e^-10 (capped)
  double worst = 0.0, sim_pk_f = 0.0, sim_pk_a = 0.0;
  std::string table;
  for (double f : sweep) {
    const double dt = std::min(0.01, 1.0 / (40 * f));
    const double dur = 5.0 + settle + std::max(10.0, 5.0 / f);
    const MultibodyRun run = [&] {
      MultibodyRunOptions o;
      o.keep_histories = true;
      return m.run(sine(A, f, dt, dur, 5.0), o);
    }();
    REQUIRE(run.contact_losses == 0);
    const std::complex<double> X = fit_sine(run.car_roll, dt, f, 5.0 + settle);
    // ü = A sin ωt = Im(A e^{iωt}), so the linear response Im(A H e^{iωt}) = A (Re H sin ωt +
    // Im H cos ωt): its (sin, cos) coefficients are a + i b = A H (amplitude and phase)
    const std::complex<double> Xlin = A * lin_roll(f);
    const double dev = std::abs(X - Xlin) / std::abs(Xlin);
    worst = std::max(worst, dev);
    if (std::abs(X) > sim_pk_a) sim_pk_a = std::abs(X), sim_pk_f = f;
    table += fmt::format("\n  {:.3f} Hz: simulate {:.5g} rad, linear {:.5g} rad, |diff| {:.2e}", f,
                         std::abs(X), std::abs(Xlin), dev);
  }
  WARN("car-body roll per sinusoid of " << A << " m/s2 (steady state after " << settle << " s):"
                                        << table << "\n  linear peak " << fpk
                                        << " Hz, simulated peak " << sim_pk_f
                                        << " Hz; damped sway-roll mode " << sway->damped_frequency
                                        << " Hz (natural " << sway->natural_frequency
                                        << " Hz, zeta " << sway->damping_ratio
                                        << "); worst deviation " << worst);
  // simulate equals the linearisation with creep (the rest is the piecewise-linear input, about
  // (ω dt)²/12 = 2e-3 at 40 samples a cycle)
  CHECK(worst < 0.005);
  CHECK(sim_pk_f == Approx(fpk).epsilon(0.03));              // the same peak
  CHECK(fpk == Approx(sway->damped_frequency).epsilon(0.02));  // at the damped sway-roll mode
  // and not at the undamped one of the old table (no creep: the wheelsets float)
  const DampedMode* sway0 = nullptr;
  for (const auto& d : undamped)
    if (d.oscillatory && d.energy_share[0] > 0.5) {
      sway0 = &d;
      break;
    }
  REQUIRE(sway0 != nullptr);
  CHECK(std::abs(fpk - sway0->natural_frequency) > 0.1 * fpk);
}

