// Planar multibody car: equations of motion, contact, RK4 integration. docs/vehicle-models.md §5.
#include "multibody.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <type_traits>

namespace runsafe {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("multibody: " + what);
}

// Pose of one body: CG (y, z) and cos/sin of its roll angle φ (counter-clockwise seen from the
// rear, y to the right, z up). A body-fixed offset a = (ax, az) is at C + R(φ)a in the rail frame.
struct Pose {
  double y, z, c, s;
  double px(double ax, double az) const { return y + c * ax - s * az; }
  double pz(double ax, double az) const { return z + s * ax + c * az; }
  // ∂(R a)/∂φ
  double dx(double ax, double az) const { return -s * ax - c * az; }
  double dz(double ax, double az) const { return c * ax - s * az; }
};
Pose pose(const MbVector& q, int b) {
  return {q[3 * b], q[3 * b + 1], std::cos(q[3 * b + 2]), std::sin(q[3 * b + 2])};
}

// A directional spring/damper between body A (offset aA) and body B (offset aB): its length
// coordinate d = e_B·(P_A − P_B), with e_B body B's lateral (vertical=false) or vertical axis.
// J = ∂d/∂(yA, zA, φA, yB, zB, φB). Deriving every force from d keeps the elements conservative
// (energy test) and rotation-invariant (no small-angle geometry).
struct Dir {
  double d = 0, dd = 0;
  double J[6] = {0, 0, 0, 0, 0, 0};
};
using Poses = std::array<Pose, 3>;
Poses poses(const MbVector& q) {
  return {pose(q, 0), pose(q, 1), pose(q, 2)};
}
// The same poses from cos and sin evaluated before (MultibodyModel::roll_trig, the same calls).
Pose pose(const MbVector& q, const std::array<double, 6>& cs, int b) {
  return {q[3 * b], q[3 * b + 1], cs[2 * b], cs[2 * b + 1]};
}
Poses poses(const MbVector& q, const std::array<double, 6>& cs) {
  return {pose(q, cs, 0), pose(q, cs, 1), pose(q, cs, 2)};
}
// The bodies and the axis are template parameters so that each element of forces() is inlined
// and kept in registers (forces() is the inner loop of every simulation); the arithmetic is the
// same expression for every element, so the results do not depend on the specialisation.
template <int A, int B, bool vertical>
[[gnu::always_inline]] inline Dir directional(const Poses& P, const MbVector& v, double aAx,
                                              double aAz, double aBx, double aBz) {
  const Pose &pa = P[A], &pb = P[B];
  const double ex = vertical ? -pb.s : pb.c, ez = vertical ? pb.c : pb.s;
  const double dex = vertical ? -pb.c : -pb.s, dez = vertical ? -pb.s : pb.c;  // ∂e/∂φB
  const double rx = pa.px(aAx, aAz) - pb.px(aBx, aBz), rz = pa.pz(aAx, aAz) - pb.pz(aBx, aBz);
  Dir r;
  r.d = ex * rx + ez * rz;
  r.J[0] = ex;
  r.J[1] = ez;
  r.J[2] = ex * pa.dx(aAx, aAz) + ez * pa.dz(aAx, aAz);
  r.J[3] = -ex;
  r.J[4] = -ez;
  r.J[5] = dex * rx + dez * rz - (ex * pb.dx(aBx, aBz) + ez * pb.dz(aBx, aBz));
  for (int k = 0; k < 3; ++k) r.dd += r.J[k] * v[3 * A + k] + r.J[3 + k] * v[3 * B + k];
  return r;
}
// Q −= f·J (f: the element's tension-positive force along d).
template <int A, int B>
[[gnu::always_inline]] inline void apply(MbVector& Q, const Dir& e, double f) {
  for (int k = 0; k < 3; ++k) {
    Q[3 * A + k] -= f * e.J[k];
    Q[3 * B + k] -= f * e.J[3 + k];
  }
}

// Geometry of the wheel on side s against its rail crown X = (s·b, 0) (rail frame).
struct WheelGeo {
  double gap = 0;           // normal distance crown → tread line (< 0: penetration)
  double g[3] = {0, 0, 0};  // ∂gap/∂(y, z, φ) of the wheelset
  double eta = 0;           // outward tread coordinate of the crown (0: tape circle)
  double lift = 0;          // vertical gap at the crown
  double lateral = 0;       // tape point x − crown x
  double gapf = 0;          // flange gap (< 0: penetration)
  double gf[3] = {0, 0, 0};
  double depth = 0;       // crown depth below the tread level along the flange face
  double rx = 0, rz = 0;  // crown − wheelset CG
  double tx = 0, tz = 0;  // tread tangent (world)
  double fx = 0, fz = 0;  // flange face tangent (world, up the face)
};

template <int s>
[[gnu::always_inline]] inline WheelGeo wheel_geometry(const MultibodyParameters& p,
                                                      const MbGeometry& k, const Pose& w) {
  const double b = p.contact_half_span, r0 = p.wheel_radius, lam = p.tread_conicity;
  const double kap = k.kap;
  const double Xx = s * b, Xz = 0.0;
  WheelGeo G;
  G.rx = Xx - w.y;
  G.rz = Xz - w.z;
  // tread: body-fixed line a = s(b + η), c = −r0 + λη; normal n_b = (−λs, 1)/κ
  const double nbx = k.nbx[s > 0], nbz = k.nbz;
  const double nx = w.c * nbx - w.s * nbz, nz = w.s * nbx + w.c * nbz;
  G.gap = nx * (w.y - Xx) + nz * (w.z - Xz) + k.gap0[s > 0];
  G.g[0] = nx;
  G.g[1] = nz;
  G.g[2] = (-w.s * nbx - w.c * nbz) * (w.y - Xx) + (w.c * nbx - w.s * nbz) * (w.z - Xz);
  G.tx = (w.c * s - w.s * lam) / kap;
  G.tz = (w.s * s + w.c * lam) / kap;
  const double den = s * w.c - lam * w.s;
  G.eta = std::abs(den) > 1e-12 ? (Xx - w.y - w.c * s * b - w.s * r0) / den : 1e9;
  G.lift = w.z + w.s * s * (b + G.eta) + w.c * (-r0 + lam * G.eta) - Xz;
  G.lateral = w.px(s * b, -r0) - Xx;
  // flange: a straight face (in the wheel frame) through its root a = s(b − c_f), c = −r0, at the
  // flange angle δ to the horizontal, sloping down and inboard; its normal towards the rail is
  // n_f = R(s sin δ, −cos δ). δ = 90° is the vertical wall (Miura 1997); then sin δ = 1 and
  // cos δ = 0 exactly, and every expression below is the wall's, bit for bit.
  const double fs = k.fsin, fc = k.fcos;
  const double nfbx = s * fs, nfbz = -fc;
  const double nfx = w.c * nfbx - w.s * nfbz, nfz = w.s * nfbx + w.c * nfbz;
  G.gapf = nfx * (Xx - w.y) + nfz * (Xz - w.z) - k.gapf0;
  G.gf[0] = -nfx;
  G.gf[1] = -nfz;
  G.gf[2] = (-w.s * nfbx - w.c * nfbz) * (Xx - w.y) + (w.c * nfbx - w.s * nfbz) * (Xz - w.z);
  // up the face (from the tip to the root): R(s cos δ, sin δ)
  const double ubx = s * fc, ubz = fs;
  G.fx = w.c * ubx - w.s * ubz;
  G.fz = w.s * ubx + w.c * ubz;
  const double pfx = w.px(s * (b - p.flange_clearance), -r0),
               pfz = w.pz(s * (b - p.flange_clearance), -r0);
  G.depth = G.fx * (pfx - Xx) + G.fz * (pfz - Xz);  // along the face, below the root
  return G;
}
WheelGeo wheel_geometry(const MultibodyParameters& p, const MbGeometry& k, const Pose& w, int s) {
  return s < 0 ? wheel_geometry<-1>(p, k, w) : wheel_geometry<1>(p, k, w);
}

// Linear creep f·v/V saturated at μN (Kalker linear theory with Coulomb saturation).
double creep(double f22, double slip, double V, double mu, double N) {
  const double lin = f22 * slip / V, cap = mu * N;
  return -std::clamp(lin, -cap, cap);
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& multibody_parameter_names() {
  static const std::vector<std::pair<std::string, std::string>> v = {
      {"car_body_mass", "kg"},
      {"car_body_roll_inertia", "kg m2"},
      {"car_body_cg_height", "m"},
      {"bogie_mass", "kg"},
      {"bogie_roll_inertia", "kg m2"},
      {"bogie_cg_height", "m"},
      {"wheelset_mass", "kg"},
      {"wheelset_roll_inertia", "kg m2"},
      {"wheel_radius", "m"},
      {"bogies", "-"},
      {"wheelsets_per_bogie", "-"},
      {"contact_half_span", "m"},
      {"primary_vertical_stiffness", "N/m"},
      {"primary_vertical_damping", "N s/m"},
      {"primary_lateral_stiffness", "N/m"},
      {"primary_lateral_damping", "N s/m"},
      {"primary_semi_span", "m"},
      {"primary_top_height", "m"},
      {"primary_bottom_height", "m"},
      {"primary_lateral_height", "m"},
      {"secondary_vertical_stiffness", "N/m"},
      {"secondary_vertical_damping", "N s/m"},
      {"secondary_lateral_stiffness", "N/m"},
      {"secondary_lateral_damping", "N s/m"},
      {"secondary_semi_span", "m"},
      {"secondary_top_height", "m"},
      {"secondary_bottom_height", "m"},
      {"secondary_lateral_height", "m"},
      {"bump_stop_clearance", "m"},
      {"bump_stop_stiffness", "N/m"},
      {"anti_roll_stiffness", "N m/rad"},
      {"contact_stiffness", "N/m"},
      {"contact_damping_ratio", "-"},
      {"tread_conicity", "-"},
      {"tread_outer_width", "m"},
      {"flange_clearance", "m"},
      {"flange_height", "m"},
      {"flange_stiffness", "N/m"},
      {"flange_angle", "deg"},
      {"flange_attack_angle", "rad"},
      {"creep_coefficient", "N"},
      {"friction_coefficient", "-"},
      {"running_speed", "m/s"},
      {"lift_limit", "m"},
      {"lateral_limit", "m"},
      {"derailment_quotient_limit", "-"},
      {"unloading_limit", "-"},
      {"gravity", "m/s2"},
      {"max_step", "s"}};
  return v;
}

bool multibody_parameter_optional(const std::string& key) { return key == "anti_roll_stiffness"; }

MultibodyModel::MultibodyModel(MultibodyParameters p, std::vector<VehicleParameter> provenance,
                               std::string vehicle_id)
    : p_(p), prov_(std::move(provenance)), id_(std::move(vehicle_id)) {
  const auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
  const auto nonneg = [](double x) { return std::isfinite(x) && x >= 0.0; };
  for (auto [name, val] : {std::pair{"car_body_mass", p.car_body_mass},
                           {"car_body_roll_inertia", p.car_body_roll_inertia},
                           {"car_body_cg_height", p.car_body_cg_height},
                           {"bogie_mass", p.bogie_mass},
                           {"bogie_roll_inertia", p.bogie_roll_inertia},
                           {"bogie_cg_height", p.bogie_cg_height},
                           {"wheelset_mass", p.wheelset_mass},
                           {"wheelset_roll_inertia", p.wheelset_roll_inertia},
                           {"wheel_radius", p.wheel_radius},
                           {"contact_half_span", p.contact_half_span},
                           {"primary_vertical_stiffness", p.primary_vertical_stiffness},
                           {"primary_lateral_stiffness", p.primary_lateral_stiffness},
                           {"secondary_vertical_stiffness", p.secondary_vertical_stiffness},
                           {"secondary_lateral_stiffness", p.secondary_lateral_stiffness},
                           {"contact_stiffness", p.contact_stiffness},
                           {"flange_stiffness", p.flange_stiffness},
                           {"running_speed", p.running_speed},
                           {"lift_limit", p.lift_limit},
                           {"lateral_limit", p.lateral_limit},
                           {"gravity", p.gravity},
                           {"max_step", p.max_step},
                           {"flange_height", p.flange_height},
                           {"tread_outer_width", p.tread_outer_width}})
    require(pos(val), fmt::format("parameter '{}' must be > 0, got {}", name, val));
  for (auto [name, val] : {std::pair{"primary_vertical_damping", p.primary_vertical_damping},
                           {"primary_lateral_damping", p.primary_lateral_damping},
                           {"secondary_vertical_damping", p.secondary_vertical_damping},
                           {"secondary_lateral_damping", p.secondary_lateral_damping},
                           {"bump_stop_clearance", p.bump_stop_clearance},
                           {"bump_stop_stiffness", p.bump_stop_stiffness},
                           {"contact_damping_ratio", p.contact_damping_ratio},
                           {"tread_conicity", p.tread_conicity},
                           {"flange_clearance", p.flange_clearance},
                           {"creep_coefficient", p.creep_coefficient},
                           {"friction_coefficient", p.friction_coefficient},
                           {"primary_semi_span", p.primary_semi_span},
                           {"secondary_semi_span", p.secondary_semi_span},
                           {"derailment_quotient_limit", p.derailment_quotient_limit},
                           {"unloading_limit", p.unloading_limit},
                           {"flange_attack_angle", p.flange_attack_angle},
                           {"anti_roll_stiffness", p.anti_roll_stiffness}})
    require(nonneg(val), fmt::format("parameter '{}' must be >= 0, got {}", name, val));
  require(p.bogies >= 1 && p.bogies == std::floor(p.bogies) && p.wheelsets_per_bogie >= 1 &&
              p.wheelsets_per_bogie == std::floor(p.wheelsets_per_bogie),
          "bogies and wheelsets_per_bogie must be whole numbers >= 1");
  require(p.max_step <= 0.005, fmt::format("max_step must be <= 0.005 s, got {}", p.max_step));
  require(p.secondary_top_height > p.secondary_bottom_height,
          "secondary_top_height must be above secondary_bottom_height");
  require(p.primary_top_height > p.primary_bottom_height,
          "primary_top_height must be above primary_bottom_height");
  require(p.tread_conicity < 1.0, "tread_conicity must be < 1");
  require(p.flange_clearance < p.contact_half_span, "flange_clearance must be < contact_half_span");
  require(std::isfinite(p.flange_angle) && p.flange_angle > 30.0 && p.flange_angle <= 90.0,
          fmt::format("parameter 'flange_angle' must be in (30, 90] deg, got {}", p.flange_angle));

  const double nb = p.bogies, nws = p.bogies * p.wheelsets_per_bogie;
  m_ = {p.car_body_mass,       p.car_body_mass,       p.car_body_roll_inertia,
        nb * p.bogie_mass,     nb * p.bogie_mass,     nb * p.bogie_roll_inertia,
        nws * p.wheelset_mass, nws * p.wheelset_mass, nws * p.wheelset_roll_inertia};
  k2z_ = nb * p.secondary_vertical_stiffness;
  c2z_ = nb * p.secondary_vertical_damping;
  k2y_ = nb * p.secondary_lateral_stiffness;
  c2y_ = nb * p.secondary_lateral_damping;
  k1z_ = nws * p.primary_vertical_stiffness;
  c1z_ = nws * p.primary_vertical_damping;
  k1y_ = nws * p.primary_lateral_stiffness;
  c1y_ = nws * p.primary_lateral_damping;
  kbs_ = nb * p.bump_stop_stiffness;
  kar_ = nb * p.anti_roll_stiffness;
  nwheels_ = nws;
  kc_ = nws * p.contact_stiffness;
  kf_ = nws * p.flange_stiffness;
  // contact damping from a damping ratio of half a wheelset bouncing on one wheel's spring
  cc_ =
      nws * 2.0 * p.contact_damping_ratio * std::sqrt(p.contact_stiffness * 0.5 * p.wheelset_mass);
  cf_ = nws * 2.0 * p.contact_damping_ratio * std::sqrt(p.flange_stiffness * 0.5 * p.wheelset_mass);
  f22_ = nws * p.creep_coefficient;
  const double g = p.gravity;
  // Free lengths: the springs carry the statically determinate loads at the nominal geometry
  // (symmetric car), so the nominal heights are the loaded heights given in the vehicle file.
  free2_ = (p.secondary_top_height - p.secondary_bottom_height) + 0.5 * p.car_body_mass * g / k2z_;
  free1_ = (p.primary_top_height - p.primary_bottom_height) +
           0.5 * (p.car_body_mass + nb * p.bogie_mass) * g / k1z_;
  const double kap = std::sqrt(1.0 + p.tread_conicity * p.tread_conicity);
  n0_wheel_ = kap * 0.5 * total_mass() * g / nws;
  // constant geometry of the force evaluation (the same expressions it used to evaluate per call)
  geo_.kap = kap;
  geo_.nbz = 1.0 / kap;
  for (int s = -1; s <= 1; s += 2) {
    const double nbx = -p.tread_conicity * s / kap;
    geo_.nbx[s > 0] = nbx;
    geo_.gap0[s > 0] = nbx * s * p.contact_half_span + geo_.nbz * (-p.wheel_radius);
  }
  const double hc = p.car_body_cg_height, hb = p.bogie_cg_height, r0 = p.wheel_radius;
  geo_.sec_v_a = p.secondary_top_height - hc;
  geo_.sec_v_b = p.secondary_bottom_height - hb;
  geo_.sec_l_a = p.secondary_lateral_height - hc;
  geo_.sec_l_b = p.secondary_lateral_height - hb;
  geo_.pri_v_a = p.primary_top_height - hb;
  geo_.pri_v_b = p.primary_bottom_height - r0;
  geo_.pri_l_a = p.primary_lateral_height - hb;
  geo_.pri_l_b = p.primary_lateral_height - r0;
  // flange face: exactly the vertical wall at 90° (sin 1, cos 0), so that case keeps its numbers
  if (p.flange_angle == 90.0) {
    geo_.fsin = 1.0;
    geo_.fcos = 0.0;
  } else {
    const double d = p.flange_angle * std::numbers::pi / 180.0;
    geo_.fsin = std::sin(d);
    geo_.fcos = std::cos(d);
  }
  geo_.gapf0 = (p.contact_half_span - p.flange_clearance) * geo_.fsin + r0 * geo_.fcos;
  geo_.flen = p.flange_height / geo_.fsin;
  geo_.fslip = p.running_speed * p.flange_attack_angle * geo_.fcos;  // 0 for the wall

  // Static equilibrium: Newton with a central-difference Jacobian, from the nominal geometry.
  MbVector q = nominal();
  const MbVector zero{};
  for (int it = 0; it < 50; ++it) {
    const MbVector Q = forces(q, zero, 0.0);
    Eigen::Matrix<double, kMbDof, kMbDof> K;
    for (int j = 0; j < kMbDof; ++j) {
      const double h = 1e-7;
      MbVector qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      const MbVector a = forces(qp, zero, 0.0), b = forces(qm, zero, 0.0);
      for (int i = 0; i < kMbDof; ++i) K(i, j) = (a[i] - b[i]) / (2 * h);
    }
    Eigen::Matrix<double, kMbDof, 1> r;
    for (int i = 0; i < kMbDof; ++i) r(i) = Q[i];
    const Eigen::Matrix<double, kMbDof, 1> dq = K.fullPivLu().solve(-r);
    double step = 0.0;
    for (int i = 0; i < kMbDof; ++i) {
      q[i] += dq(i);
      step = std::max(step, std::abs(dq(i)));
    }
    if (step < 1e-13) break;
  }
  const MbVector Q = forces(q, zero, 0.0);
  double res = 0.0;
  for (int i = 0; i < kMbDof; ++i)
    res = std::max(res, std::abs(Q[i]) / (m_[i % 3 == 2 ? i - 1 : i] * g));
  require(res < 1e-8, fmt::format("no static equilibrium found (residual {:.3g} g)", res));
  q0_ = q;
}

MbVector MultibodyModel::nominal() const {
  return {0.0, p_.car_body_cg_height, 0.0, 0.0, p_.bogie_cg_height, 0.0, 0.0, p_.wheel_radius, 0.0};
}

double MultibodyModel::total_cg_height() const {
  return (m_[0] * q0_[1] + m_[3] * q0_[4] + m_[6] * q0_[7]) / total_mass();
}

double MultibodyModel::step_for(double dt) const {
  const double n = std::max(1.0, std::ceil(dt / p_.max_step - 1e-9));
  return dt / n;
}

MultibodyModel::RollTrig MultibodyModel::roll_trig(const MbVector& q) {
  RollTrig cs;
  for (int b = 0; b < 3; ++b) {
    cs[2 * b] = std::cos(q[3 * b + 2]);
    cs[2 * b + 1] = std::sin(q[3 * b + 2]);
  }
  return cs;
}

MbVector MultibodyModel::forces(const MbVector& q, const MbVector& v, double ua, double az) const {
  return forces(q, roll_trig(q), v, ua, az);
}

MbVector MultibodyModel::forces(const MbVector& q, const RollTrig& cs, const MbVector& v, double ua,
                                double az) const {
  const auto& p = p_;
  const MbGeometry& k = geo_;
  MbVector Q{};
  const Poses P = poses(q, cs);
  const double g = p.gravity + az;
  for (int b = 0; b < 3; ++b) {
    Q[3 * b] -= m_[3 * b] * ua;  // rail frame: inertial force of the rail's lateral acceleration
    Q[3 * b + 1] -= m_[3 * b + 1] * g;
  }
  // suspension of one side (s = -1, then +1: the order of the sums is fixed)
  auto suspension = [&](auto side) {
    constexpr int s = decltype(side)::value;
    // secondary: vertical spring+damper at ±span between car body and bogie, lateral at its height
    const double x2 = s * p.secondary_semi_span, x1 = s * p.primary_semi_span;
    const Dir v2 = directional<kCarBody, kBogie, true>(P, v, x2, k.sec_v_a, x2, k.sec_v_b);
    apply<kCarBody, kBogie>(Q, v2, k2z_ * (v2.d - free2_) + c2z_ * v2.dd);
    const Dir l2 = directional<kCarBody, kBogie, false>(P, v, x2, k.sec_l_a, x2, k.sec_l_b);
    apply<kCarBody, kBogie>(Q, l2, k2y_ * l2.d + c2y_ * l2.dd);
    // primary: between bogie and wheelset
    const Dir v1 = directional<kBogie, kWheelset, true>(P, v, x1, k.pri_v_a, x1, k.pri_v_b);
    apply<kBogie, kWheelset>(Q, v1, k1z_ * (v1.d - free1_) + c1z_ * v1.dd);
    const Dir l1 = directional<kBogie, kWheelset, false>(P, v, x1, k.pri_l_a, x1, k.pri_l_b);
    apply<kBogie, kWheelset>(Q, l1, k1y_ * l1.d + c1y_ * l1.dd);
  };
  suspension(std::integral_constant<int, -1>{});
  suspension(std::integral_constant<int, 1>{});
  // lateral bump stop between car body and bogie (dead band ± clearance)
  if (kbs_ > 0.0) {
    const Dir bs = directional<kCarBody, kBogie, false>(P, v, 0.0, k.sec_l_a, 0.0, k.sec_l_b);
    const double over = std::abs(bs.d) - p.bump_stop_clearance;
    if (over > 0.0) apply<kCarBody, kBogie>(Q, bs, std::copysign(kbs_ * over, bs.d));
  }
  // anti-roll bar: a torsion spring on the relative roll of car body and bogie
  if (kar_ > 0.0) {
    const double M = kar_ * (q[3 * kCarBody + 2] - q[3 * kBogie + 2]);
    Q[3 * kCarBody + 2] -= M;
    Q[3 * kBogie + 2] += M;
  }
  // wheel/rail contacts (lumped over the wheels of one side)
  const double V = p.running_speed, mu = p.friction_coefficient;
  const int W = 3 * kWheelset;
  auto contact = [&](auto side) {
    constexpr int s = decltype(side)::value;
    const WheelGeo G = wheel_geometry<s>(p, k, P[kWheelset]);
    const double vcx = v[W] - v[W + 2] * G.rz,
                 vcz = v[W + 1] + v[W + 2] * G.rx;  // wheel material at crown
    auto tangential = [&](double N, double tx, double tz, double attack) {
      if (f22_ <= 0.0 || mu <= 0.0 || N <= 0.0) return;
      // Kalker's coefficient at the static load (its growth with the contact area is neglected;
      // the saturation at μN bounds the force as the wheel unloads); on the flange the angle of
      // attack adds the slip −V ψ cos δ along the face (friction up the face, as Nadal assumes)
      const double F = creep(f22_, tx * vcx + tz * vcz - attack, V, mu, N);
      Q[W] += F * tx;
      Q[W + 1] += F * tz;
      Q[W + 2] += G.rx * F * tz - G.rz * F * tx;
    };
    if (G.gap < 0.0 && G.eta <= p.tread_outer_width) {
      const double rate = G.g[0] * v[W] + G.g[1] * v[W + 1] + G.g[2] * v[W + 2];
      const double N = std::max(0.0, -kc_ * G.gap - cc_ * rate);
      for (int j = 0; j < 3; ++j) Q[W + j] += N * G.g[j];
      tangential(N, G.tx, G.tz, 0.0);
    }
    if (G.gapf < 0.0 && G.depth < k.flen) {
      const double rate = G.gf[0] * v[W] + G.gf[1] * v[W + 1] + G.gf[2] * v[W + 2];
      const double N = std::max(0.0, -kf_ * G.gapf - cf_ * rate);
      for (int j = 0; j < 3; ++j) Q[W + j] += N * G.gf[j];
      tangential(N, G.fx, G.fz, k.fslip);
    }
  };
  contact(std::integral_constant<int, -1>{});
  contact(std::integral_constant<int, 1>{});
  return Q;
}

double MultibodyModel::potential_energy(const MbVector& q) const {
  const auto& p = p_;
  const MbGeometry& k = geo_;
  const MbVector v{};
  const Poses P = poses(q);
  double U = 0.0;
  for (int b = 0; b < 3; ++b) U += m_[3 * b + 1] * p.gravity * q[3 * b + 1];
  for (int s = -1; s <= 1; s += 2) {
    const double x2 = s * p.secondary_semi_span, x1 = s * p.primary_semi_span;
    const Dir v2 = directional<kCarBody, kBogie, true>(P, v, x2, k.sec_v_a, x2, k.sec_v_b);
    const Dir l2 = directional<kCarBody, kBogie, false>(P, v, x2, k.sec_l_a, x2, k.sec_l_b);
    const Dir v1 = directional<kBogie, kWheelset, true>(P, v, x1, k.pri_v_a, x1, k.pri_v_b);
    const Dir l1 = directional<kBogie, kWheelset, false>(P, v, x1, k.pri_l_a, x1, k.pri_l_b);
    U += 0.5 * (k2z_ * (v2.d - free2_) * (v2.d - free2_) + k2y_ * l2.d * l2.d +
                k1z_ * (v1.d - free1_) * (v1.d - free1_) + k1y_ * l1.d * l1.d);
    const WheelGeo G = wheel_geometry(p, k, P[kWheelset], s);
    if (G.gap < 0.0 && G.eta <= p.tread_outer_width) U += 0.5 * kc_ * G.gap * G.gap;
    if (G.gapf < 0.0 && G.depth < k.flen) U += 0.5 * kf_ * G.gapf * G.gapf;
  }
  if (kbs_ > 0.0) {
    const Dir bs = directional<kCarBody, kBogie, false>(P, v, 0.0, k.sec_l_a, 0.0, k.sec_l_b);
    const double over = std::abs(bs.d) - p.bump_stop_clearance;
    if (over > 0.0) U += 0.5 * kbs_ * over * over;
  }
  if (kar_ > 0.0) {
    const double d = q[3 * kCarBody + 2] - q[3 * kBogie + 2];
    U += 0.5 * kar_ * d * d;
  }
  return U;
}

MbWheel MultibodyModel::wheel(const MbVector& q, const MbVector& v, int s) const {
  return wheel(q, roll_trig(q), v, s);
}

MbWheel MultibodyModel::wheel(const MbVector& q, const RollTrig& cs, const MbVector& v, int s) const {
  const WheelGeo G = wheel_geometry(p_, geo_, pose(q, cs, kWheelset), s);
  MbWheel w;
  w.lift = G.lift;
  w.lateral = G.lateral;
  const int W = 3 * kWheelset;
  // the same contact laws as forces(), here resolved into the force of the rail on the wheel
  const double vcx = v[W] - v[W + 2] * G.rz, vcz = v[W + 1] + v[W + 2] * G.rx;
  const double V = p_.running_speed, mu = p_.friction_coefficient;
  double Fy = 0.0, Fz = 0.0;
  auto tangential = [&](double N, double tx, double tz, double attack) {
    if (f22_ <= 0.0 || mu <= 0.0 || N <= 0.0) return 0.0;
    const double F = creep(f22_, tx * vcx + tz * vcz - attack, V, mu, N);
    Fy += F * tx;
    Fz += F * tz;
    return F;
  };
  if (G.gap < 0.0 && G.eta <= p_.tread_outer_width) {
    const double rate = G.g[0] * v[W] + G.g[1] * v[W + 1] + G.g[2] * v[W + 2];
    w.normal = std::max(0.0, -kc_ * G.gap - cc_ * rate);
    Fy += w.normal * G.g[0];
    Fz += w.normal * G.g[1];
    w.tangential = tangential(w.normal, G.tx, G.tz, 0.0);
  }
  if (G.gapf < 0.0 && G.depth < geo_.flen) {
    const double rate = G.gf[0] * v[W] + G.gf[1] * v[W + 1] + G.gf[2] * v[W + 2];
    w.flange = std::max(0.0, -kf_ * G.gapf - cf_ * rate);
    Fy += w.flange * G.gf[0];
    Fz += w.flange * G.gf[1];
    tangential(w.flange, G.fx, G.fz, geo_.fslip);
  }
  w.tread_contact = w.normal > 0.0;
  // on the rail: −F; Q positive towards the field side (outward, +s), P positive downward
  w.Q = -s * Fy / nwheels_;
  w.P = Fz / nwheels_;
  return w;
}

double MultibodyModel::static_wheel_load() const { return 0.5 * total_mass() * p_.gravity / nwheels_; }

std::string MultibodyModel::describe() const {
  return fmt::format(
      "multibody ({}): planar car body + bogie + wheelset (y, z, roll each; bogies and wheelsets "
      "move alike), m = {:.6g} kg, total CG {:.4g} m, b = {:.4g} m, contact {:.3g} N/m per wheel, "
      "flange clearance {:.4g} m, flange angle {:g} deg, mu = {:.3g}, V = {:.4g} m/s, criteria lift "
      "{:.4g} m / lateral {:.4g} m{}{}, RK4 step <= {:.3g} s",
      id_.empty() ? "parameters given" : id_, total_mass(), total_cg_height(), p_.contact_half_span,
      p_.contact_stiffness, p_.flange_clearance, p_.flange_angle, p_.friction_coefficient,
      p_.running_speed, p_.lift_limit, p_.lateral_limit,
      p_.derailment_quotient_limit > 0 ? fmt::format(" / Q/P {:g}", p_.derailment_quotient_limit)
                                       : "",
      p_.unloading_limit > 0 ? fmt::format(" / dP/P {:g}", p_.unloading_limit) : "", p_.max_step);
}

std::vector<VehicleParameter> MultibodyModel::parameters() const {
  std::vector<VehicleParameter> v = prov_;
  v.push_back({"total_cg_height",
               "m",
               total_cg_height(),
               "derived",
               "mass-weighted CG height of car body, bogies and wheelsets at static equilibrium",
               {}});
  v.push_back({"static_wheel_load",
               "N",
               0.5 * total_mass() * p_.gravity / nwheels_,
               "derived",
               "vertical load per wheel at rest: total weight / (2 x wheels per side)",
               {}});
  v.push_back({"rigid_onset_acceleration",
               "m/s2",
               p_.gravity * p_.contact_half_span / total_cg_height(),
               "derived",
               "g b / h_total: lift-off of a rigid car with the same geometry (not a quiet bound "
               "for this model, which responds at any amplitude)",
               {}});
  return v;
}

MultibodyRun MultibodyModel::run(const RailMotion& rail, const MultibodyRunOptions& o) const {
  const auto& a = rail.acceleration;
  require(a.size() >= 2, "need at least 2 acceleration samples");
  require(std::isfinite(rail.dt) && rail.dt > 0.0, fmt::format("dt must be > 0, got {}", rail.dt));
  const std::vector<double>* az = o.vertical_acceleration;
  require(!az || az->size() == a.size(),
          "vertical acceleration must have as many samples as lateral");
  for (double x : a) require(std::isfinite(x), "non-finite rail acceleration");
  const double dt = rail.dt;
  const std::size_t n = a.size();
  const double h = step_for(dt);
  const auto nsub = static_cast<std::size_t>(std::llround(dt / h));

  MultibodyRun R;
  MbVector q = o.initial_q ? *o.initial_q : q0_;
  MbVector v = o.initial_v ? *o.initial_v : MbVector{};
  if (o.keep_histories) {
    for (auto* hv : {&R.lift_left, &R.lift_right, &R.lateral_left, &R.lateral_right, &R.car_roll,
                     &R.bogie_roll, &R.wheelset_roll, &R.car_lateral, &R.Q_left, &R.Q_right,
                     &R.P_left, &R.P_right})
      hv->assign(n, 0.0);
  }
  if (o.record_energy) R.energy.assign(n, 0.0);
  const double llim = p_.lift_limit, ylim = p_.lateral_limit;
  const double qlim = p_.derailment_quotient_limit, ulim = p_.unloading_limit;
  const double P0 = static_wheel_load();
  R.static_wheel_load = P0;
  R.min_P[0] = R.min_P[1] = std::numeric_limits<double>::infinity();
  double peak_lift = 0.0, peak_lat = 0.0, t_lift = 0.0, t_lat = 0.0;
  double peak_qp = 0.0, peak_unl = 0.0, t_qp = 0.0, t_unl = 0.0;
  bool contact[2] = {true, true};
  bool done = false;
  auto energy = [&](const MbVector& qq, const MbVector& vv) {
    double T = 0.0;
    for (int i = 0; i < kMbDof; ++i) T += 0.5 * m_[i] * vv[i] * vv[i];
    return T + potential_energy(qq);
  };
  // cos and sin of q's roll angles, evaluated once per state: for the observation, the histories
  // and the next step's first stage (each evaluated them anew before: 15 sincos a step, now 12).
  RollTrig cs = roll_trig(q);
  auto record = [&](std::size_t i) {
    if (o.keep_histories) {
      const MbWheel L = wheel(q, cs, v, -1), Rw = wheel(q, cs, v, 1);
      R.lift_left[i] = L.lift;
      R.lift_right[i] = Rw.lift;
      R.lateral_left[i] = L.lateral;
      R.lateral_right[i] = Rw.lateral;
      R.car_roll[i] = q[2];
      R.bogie_roll[i] = q[5];
      R.wheelset_roll[i] = q[8];
      R.car_lateral[i] = q[0] + (rail.displacement.size() == n ? rail.displacement[i] : 0.0);
      R.Q_left[i] = L.Q;
      R.Q_right[i] = Rw.Q;
      R.P_left[i] = L.P;
      R.P_right[i] = Rw.P;
    }
    if (o.record_energy) R.energy[i] = energy(q, v);
  };
  // per step: peaks, contact events, stop conditions
  auto observe = [&](double t) {
    const Pose pw = pose(q, cs, kWheelset);
    const WheelGeo w[2] = {wheel_geometry<-1>(p_, geo_, pw), wheel_geometry<1>(p_, geo_, pw)};
    for (int k = 0; k < 2; ++k) {
      const double lift = std::max(0.0, w[k].lift), lat = std::abs(w[k].lateral);
      R.peak_lift[k] = std::max(R.peak_lift[k], lift);
      R.peak_lateral[k] = std::max(R.peak_lateral[k], lat);
      if (lift > peak_lift) {
        peak_lift = lift;
        t_lift = t;
        R.q_at_peak_lift = q;
      }
      if (lat > peak_lat) peak_lat = lat, t_lat = t;
      // wheel/rail forces (the contact laws of forces(), resolved per wheel)
      const MbWheel f = wheel(q, cs, v, 2 * k - 1);
      R.peak_Q[k] = std::max(R.peak_Q[k], f.Q);
      R.min_P[k] = std::min(R.min_P[k], std::max(0.0, f.P));
      const double qp = f.P > 0.0 ? f.Q / f.P : 0.0;
      const double unl = (P0 - std::max(0.0, f.P)) / P0;
      R.peak_quotient[k] = std::max(R.peak_quotient[k], qp);
      R.peak_unloading[k] = std::max(R.peak_unloading[k], unl);
      if (qp > peak_qp) peak_qp = qp, t_qp = t;
      if (unl > peak_unl) peak_unl = unl, t_unl = t;
      // in contact: tread or flange penetrated (the damper may momentarily cancel the spring)
      const bool c = (w[k].gap < 0.0 && w[k].eta <= p_.tread_outer_width) ||
                     (w[k].gapf < 0.0 && w[k].depth < geo_.flen);
      if (contact[k] && !c) ++R.contact_losses;
      if (!contact[k] && c) ++R.landings;
      contact[k] = c;
      // left the rail: beyond the tread and the flange, or fallen below the crown
      if (w[k].lateral > 0.3 || w[k].lateral < -0.3 || w[k].lift < -0.1) R.derailed = true;
    }
    R.peak_roll = std::max(R.peak_roll, std::abs(q[2]));
    // overturning: the total CG has passed over a contact point (no static restoring moment left)
    const double ycg = (m_[0] * q[0] + m_[3] * q[3] + m_[6] * q[6]) / total_mass();
    if (std::abs(ycg) >= p_.contact_half_span && !R.result.overturned) {
      R.result.overturned = true;
      R.result.overturn_time = t;
    }
    // the optional force criteria count only when they have a limit (edition/derivation data)
    const double rq = qlim > 0.0 ? peak_qp / qlim : 0.0, ru = ulim > 0.0 ? peak_unl / ulim : 0.0;
    const double ratio = o.stop_criterion == 0   ? peak_lift / llim
                         : o.stop_criterion == 1 ? peak_lat / ylim
                         : o.stop_criterion == 2 ? rq
                         : o.stop_criterion == 3
                             ? ru
                             : std::max(std::max(peak_lift / llim, peak_lat / ylim), std::max(rq, ru));
    if (R.result.overturned || R.derailed) done = true;
    if (o.stop_at_ratio > 0.0 && ratio >= o.stop_at_ratio) {
      R.result.stopped_early = true;
      done = true;
    }
  };

  record(0);
  MbVector k1q, k1v, k2q, k2v, k3q, k3v, k4q, k4v, qt, vt;
  auto acc = [&](const MbVector& qq, const MbVector& vv, double u, double w, MbVector& out) {
    out = forces(qq, vv, u, w);
    for (int i = 0; i < kMbDof; ++i) out[i] /= m_[i];
  };
  std::size_t steps = 0;
  for (std::size_t i = 0; i + 1 < n && !done; ++i) {
    const double u0 = a[i], du = (a[i + 1] - a[i]) / dt;
    const double w0 = az ? (*az)[i] : 0.0, dw = az ? ((*az)[i + 1] - (*az)[i]) / dt : 0.0;
    for (std::size_t k = 0; k < nsub && !done; ++k) {
      const double tau = h * static_cast<double>(k);
      const double ua = u0 + du * tau, um = ua + du * 0.5 * h, ub = ua + du * h;
      const double wa = w0 + dw * tau, wm = wa + dw * 0.5 * h, wb = wa + dw * h;
      k1q = v;
      k1v = forces(q, cs, v, ua, wa);
      for (int j = 0; j < kMbDof; ++j) k1v[j] /= m_[j];
      for (int j = 0; j < kMbDof; ++j)
        qt[j] = q[j] + 0.5 * h * k1q[j], vt[j] = v[j] + 0.5 * h * k1v[j];
      k2q = vt;
      acc(qt, vt, um, wm, k2v);
      for (int j = 0; j < kMbDof; ++j)
        qt[j] = q[j] + 0.5 * h * k2q[j], vt[j] = v[j] + 0.5 * h * k2v[j];
      k3q = vt;
      acc(qt, vt, um, wm, k3v);
      for (int j = 0; j < kMbDof; ++j) qt[j] = q[j] + h * k3q[j], vt[j] = v[j] + h * k3v[j];
      k4q = vt;
      acc(qt, vt, ub, wb, k4v);
      for (int j = 0; j < kMbDof; ++j) {
        q[j] += h / 6.0 * (k1q[j] + 2 * k2q[j] + 2 * k3q[j] + k4q[j]);
        v[j] += h / 6.0 * (k1v[j] + 2 * k2v[j] + 2 * k3v[j] + k4v[j]);
      }
      ++steps;
      for (int j = 0; j < kMbDof; ++j)
        if (!std::isfinite(q[j]) || !std::isfinite(v[j]))
          throw std::runtime_error("multibody: the integration diverged (non-finite state)");
      cs = roll_trig(q);
      observe(dt * static_cast<double>(i) + tau + h);
    }
    record(i + 1);
  }
  R.time_peak_lift = t_lift;
  auto& res = R.result;
  res.steps = steps;
  res.onsets = R.contact_losses;
  res.impacts = R.landings;
  res.criteria.push_back({"wheel_lift", "m", peak_lift, llim, peak_lift / llim, t_lift, {}});
  res.criteria.push_back(
      {"lateral_wheel_rail_displacement", "m", peak_lat, ylim, peak_lat / ylim, t_lat, {}});
  if (qlim > 0.0)
    res.criteria.push_back({"derailment_quotient", "-", peak_qp, qlim, peak_qp / qlim, t_qp, {}});
  if (ulim > 0.0)
    res.criteria.push_back({"wheel_unloading", "-", peak_unl, ulim, peak_unl / ulim, t_unl, {}});
  if (R.min_P[0] == std::numeric_limits<double>::infinity()) R.min_P[0] = R.min_P[1] = P0;
  if (o.keep_histories) {
    auto& h0 = res.criteria[0].history;
    auto& h1 = res.criteria[1].history;
    h0.resize(n);
    h1.resize(n);
    for (std::size_t k = 2; k < res.criteria.size(); ++k) res.criteria[k].history.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 2; k < res.criteria.size(); ++k) {
        double x[2];
        for (int sd = 0; sd < 2; ++sd) {
          const double Q = sd ? R.Q_right[i] : R.Q_left[i], P = sd ? R.P_right[i] : R.P_left[i];
          x[sd] = res.criteria[k].name == "derailment_quotient" ? (P > 0.0 ? Q / P : 0.0)
                                                                 : (P0 - std::max(0.0, P)) / P0;
        }
        res.criteria[k].history[i] = std::max(x[0], x[1]);
      }
      h0[i] = std::max(R.lift_left[i], R.lift_right[i]);
      h1[i] = std::abs(R.lateral_left[i]) > std::abs(R.lateral_right[i]) ? R.lateral_left[i]
                                                                         : R.lateral_right[i];
    }
  }
  for (const auto& c : res.criteria)
    if (c.ratio > res.max_ratio || res.governing.empty())
      res.max_ratio = c.ratio, res.governing = c.name;
  return R;
}

VehicleResult MultibodyModel::simulate(const RailMotion& rail,
                                       const VehicleRunOptions& options) const {
  MultibodyRunOptions o;
  o.keep_histories = options.keep_histories;
  o.stop_at_ratio = options.stop_at_ratio;
  return run(rail, o).result;
}

}  // namespace runsafe
