// Planar multibody car: its parameters, the assembled model and its static equilibrium.
// docs/vehicle-models.md §5. Forces: multibody_forces.cpp; RK4 run loop: multibody_run.cpp.
#include "multibody.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "multibody_geometry.hpp"

namespace runsafe {
using namespace multibody_detail;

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

}  // namespace runsafe
