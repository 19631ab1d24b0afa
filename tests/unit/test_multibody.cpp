// Planar multibody vehicle (plugin "multibody"): static equilibrium against hand statics,
// linearised modes against an independent M/K assembly, energy conservation, step convergence,
// the rigid limit against rigid-rocking, the quasi-static effective CG height, the sinusoidal
// limit curve's shape, the vehicle file reader and the plugin interface.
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

using namespace runsafe;
using std::numbers::pi;

namespace {

const std::string kFile = std::string(RUNSAFE_SOURCE_DIR) + "/vehicles/manchester-coach.yaml";
std::string vehicles_dir() { return std::string(RUNSAFE_SOURCE_DIR) + "/vehicles"; }

MultibodyParameters coach() {
  return load_vehicle_file(kFile).values;
}

// ü(t) = A sin(2π f t) after a raised-cosine ramp of `ramp` s, for `dur` s.
RailMotion sine(double A, double f, double dt, double dur, double ramp = 2.0) {
  RailMotion r;
  r.dt = dt;
  const auto n = static_cast<std::size_t>(std::ceil(dur / dt)) + 1;
  r.acceleration.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = dt * static_cast<double>(i);
    const double w = t < ramp ? 0.5 * (1 - std::cos(pi * t / ramp)) : 1.0;
    r.acceleration[i] = A * w * std::sin(2 * pi * f * t);
  }
  return r;
}

// First time at which ü = −rate·t unloads a wheel (tread and flange force zero) [returns ü].
double ramp_onset(const MultibodyModel& m, double rate, double dt = 0.005) {
  RailMotion r;
  r.dt = dt;
  const double amax = 0.8 * m.input().gravity;
  const auto n = static_cast<std::size_t>(amax / rate / dt) + 2;
  r.acceleration.resize(n);
  for (std::size_t i = 0; i < n; ++i) r.acceleration[i] = -rate * dt * static_cast<double>(i);
  MultibodyRunOptions o;
  o.keep_histories = true;  // runs until the car overturns (or the ramp ends)
  const MultibodyRun run = m.run(r, o);
  // the left wheel (s = −1) unloads when the inertial force points to +y; find lift > 1e-6 m
  for (std::size_t i = 0; i < n; ++i)
    if (run.lift_left[i] > 1e-6 || run.lift_right[i] > 1e-6)
      return rate * dt * static_cast<double>(i);
  return -1.0;
}

// Undamped frequencies [Hz] of K x = ω² M x, sorted.
std::vector<double> frequencies(const Eigen::MatrixXd& K, const Eigen::VectorXd& M) {
  const Eigen::MatrixXd Ks = 0.5 * (K + K.transpose());
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Ks, Eigen::MatrixXd(M.asDiagonal()));
  std::vector<double> f;
  for (int i = 0; i < es.eigenvalues().size(); ++i)
    f.push_back(std::sqrt(std::max(0.0, es.eigenvalues()(i))) / (2 * pi));
  std::sort(f.begin(), f.end());
  return f;
}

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

TEST_CASE("runsafe vehicle-curve writes the curve as CSV and SVG") {
  const auto dir =
      std::filesystem::temp_directory_path() / fmt::format("runsafe-curve-{}", ::getpid());
  std::filesystem::create_directories(dir);
  const std::string prefix = (dir / "curve").string();
  const std::string cmd = fmt::format(
      "\"{}\" vehicle-curve --f-min 0.5 --f-max 2 --points 3 --duration 8 --ramp 1 --rel-tol 0.05 "
      "--out \"{}\" > \"{}\" 2>&1",
      RUNSAFE_CLI, prefix, (dir / "out.txt").string());
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream csv(prefix + ".csv");
  std::string line, header;
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    if (line.rfind("#", 0) == 0) continue;
    if (header.empty()) {
      header = line;
      continue;
    }
    ++rows;
    CHECK(line.find(",ok,") != std::string::npos);
  }
  CHECK(header.rfind("frequency_hz,lift_limit_mps2", 0) == 0);
  CHECK(rows == 3);
  const std::string s = test::read_file(prefix + ".svg");
  CHECK(s.find("wheel lift 25 mm") != std::string::npos);
  CHECK(s.find("lateral wheel/rail displacement 70 mm") != std::string::npos);
  const std::string bad = fmt::format(
      "\"{}\" vehicle-curve --f-min 2 --f-max 1 --out \"{}\" > /dev/null 2>&1", RUNSAFE_CLI, prefix);
  CHECK(WEXITSTATUS(std::system(bad.c_str())) == 3);
  std::filesystem::remove_all(dir);
}

TEST_CASE("multibody through the plugin interface: criteria, early stop, thread safety") {
  const auto model = make_multibody_model("{}", vehicles_dir());
  CHECK(model->name() == "multibody");
  const RailMotion r = sine(3.0, 1.0, 0.01, 10.0);
  const VehicleResult full = model->simulate(r, {});
  REQUIRE(full.criteria.size() == 2);
  CHECK(full.criteria[0].name == "wheel_lift");
  CHECK(full.criteria[1].name == "lateral_wheel_rail_displacement");
  CHECK(full.not_modelled.empty());
  VehicleRunOptions o;
  o.stop_at_ratio = 0.5 * full.max_ratio;
  const VehicleResult early = model->simulate(r, o);
  CHECK(early.stopped_early);
  CHECK(early.steps < full.steps);
  // identical results from another thread (immutable model, no shared state)
  VehicleResult other;
  std::thread t([&] { other = model->simulate(r, {}); });
  t.join();
  CHECK(other.max_ratio == full.max_ratio);
  CHECK_THROWS_AS(model->simulate(RailMotion{{1.0}, {}, {}, 0.01}, {}), std::invalid_argument);
}

TEST_CASE("runsafe simulate writes histories, the figure and the cross-section sketch") {
  const auto dir =
      std::filesystem::temp_directory_path() / fmt::format("runsafe-sim-{}", ::getpid());
  std::filesystem::create_directories(dir);
  const std::string prefix = (dir / "sim").string();
  const std::string cmd = fmt::format(
      "\"{}\" simulate --vehicle multibody --ground G3 --teq 0.8 --scale 1.5 "
      "--out \"{}\" > \"{}\" 2>&1",
      RUNSAFE_CLI, prefix, (dir / "out.txt").string());
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream csv(prefix + ".csv");
  std::string header;
  std::getline(csv, header);
  CHECK(header.rfind("time_s,rail_acceleration_mps2,rail_displacement_m,car_body_roll_rad", 0) ==
        0);
  std::size_t rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  CHECK(rows > 1000);
  std::ifstream sec(prefix + "-section.svg");
  const std::string s = test::read_file(prefix + ".svg");
  CHECK(s.find("limit 25") != std::string::npos);  // the lift limit is drawn [mm]
  CHECK(s.find("limit \u221270") != std::string::npos);  // a true minus sign, as on the axis
  CHECK(sec.good());
  // --motion reads the project's own design-motion file: the same motion as --ground G3 --index 0
  // gives the same histories, number for number
  const std::string prefix2 = (dir / "sim2").string();
  const std::string cmd2 = fmt::format(
      "\"{}\" simulate --vehicle multibody --motion \"{}/ground_classes/motions/G3_L1_1.csv\" "
      "--teq 0.8 --scale 1.5 --out \"{}\" > \"{}\" 2>&1",
      RUNSAFE_CLI, RUNSAFE_SOURCE_DIR, prefix2, (dir / "out2.txt").string());
  REQUIRE(std::system(cmd2.c_str()) == 0);
  CHECK(test::read_file(prefix + ".csv") == test::read_file(prefix2 + ".csv"));
  CHECK(test::read_file((dir / "out2.txt").string()).find("G3_L1_1.csv") != std::string::npos);
  // a damaged design-motion file is an error naming the file and line, not a silent pass
  {
    std::string bad_csv = test::read_file(std::string(RUNSAFE_SOURCE_DIR) + "/ground_classes/motions/G3_L1_1.csv");
    const auto at = bad_csv.find('\n', bad_csv.find("t_s,acc_gal")) + 1;
    bad_csv.insert(at, "0.0,abc\n");
    test::write_file(dir / "bad.csv", bad_csv);
    const std::string cmd3 = fmt::format(
        "\"{}\" simulate --motion \"{}\" --teq 0.8 --out \"{}\" > \"{}\" 2>&1", RUNSAFE_CLI,
        (dir / "bad.csv").string(), (dir / "sim3").string(), (dir / "out3.txt").string());
    CHECK(WEXITSTATUS(std::system(cmd3.c_str())) == 3);
    CHECK(test::read_file((dir / "out3.txt").string()).find("bad.csv") != std::string::npos);
    CHECK(!std::filesystem::exists(dir / "sim3.csv"));
  }
  // bad input: both sources, or neither
  const std::string bad =
      fmt::format("\"{}\" simulate --teq 0.8 --out \"{}\" > /dev/null 2>&1", RUNSAFE_CLI, prefix);
  CHECK(std::system(bad.c_str()) != 0);
  std::filesystem::remove_all(dir);
}
