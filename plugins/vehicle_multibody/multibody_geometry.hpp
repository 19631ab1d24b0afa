#pragma once
// Planar multibody car: the poses of the bodies, the directional spring/damper elements and the
// wheel/rail contact geometry, shared by the force evaluation (multibody_forces.cpp) and the run
// loop (multibody_run.cpp). Internal to the plugin. docs/vehicle-models.md §5.2.
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "multibody.hpp"

namespace runsafe::multibody_detail {

inline void require(bool ok, const std::string& what) {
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
inline Pose pose(const MbVector& q, int b) {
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
inline Poses poses(const MbVector& q) {
  return {pose(q, 0), pose(q, 1), pose(q, 2)};
}
// The same poses from cos and sin evaluated before (MultibodyModel::roll_trig, the same calls).
inline Pose pose(const MbVector& q, const std::array<double, 6>& cs, int b) {
  return {q[3 * b], q[3 * b + 1], cs[2 * b], cs[2 * b + 1]};
}
inline Poses poses(const MbVector& q, const std::array<double, 6>& cs) {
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
inline WheelGeo wheel_geometry(const MultibodyParameters& p, const MbGeometry& k, const Pose& w,
                               int s) {
  return s < 0 ? wheel_geometry<-1>(p, k, w) : wheel_geometry<1>(p, k, w);
}

// Linear creep f·v/V saturated at μN (Kalker linear theory with Coulomb saturation).
inline double creep(double f22, double slip, double V, double mu, double N) {
  const double lin = f22 * slip / V, cap = mu * N;
  return -std::clamp(lin, -cap, cap);
}

}  // namespace runsafe::multibody_detail
