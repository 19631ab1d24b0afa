// Planar multibody car: the generalised forces (suspension, bump stop, anti-roll bar, wheel/rail
// contact with creep), the potential energy and the per-wheel forces. docs/vehicle-models.md §5.2.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "multibody.hpp"
#include "multibody_geometry.hpp"

namespace runsafe {
using namespace multibody_detail;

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

}  // namespace runsafe
