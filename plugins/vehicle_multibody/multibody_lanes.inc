// The multibody car's RK4 integrator on MB_LANES independent runs at once (one run per SIMD lane),
// included once per instruction-set path by multibody_batch.cpp inside that path's target region
// and namespace. Every expression is that of multibody_forces.cpp and multibody_run.cpp, written
// on lane vectors in the same order (the build has -ffp-contract=off), and every branch of a force
// law is a per-lane select of the two results, so each lane's numbers are the one-at-a-time run's
// to the bit. sin/cos are libm's, lane by lane, so the trigonometry too is the scalar path's.

using V = double __attribute__((vector_size(8 * MB_LANES)));
using M = long long __attribute__((vector_size(8 * MB_LANES)));
constexpr int L = MB_LANES;
using VV = std::array<V, kMbDof>;

[[gnu::always_inline]] inline V splat(double x) {
  V r;
  for (int i = 0; i < L; ++i) r[i] = x;
  return r;
}
// m ? a : b per lane (m from a comparison: all ones or all zeros). The builtin bit cast, not
// std::bit_cast: a library template outside the path's target region may not return a vector
// wider than the baseline's registers (clang refuses it).
[[gnu::always_inline]] inline V sel(M m, V a, V b) {
  return __builtin_bit_cast(V, (__builtin_bit_cast(M, a) & m) | (__builtin_bit_cast(M, b) & ~m));
}
// std::max(a, b) = a < b ? b : a, std::min(a, b) = b < a ? b : a (libstdc++), std::abs, std::clamp
[[gnu::always_inline]] inline V vmax(V a, V b) { return sel(a < b, b, a); }
[[gnu::always_inline]] inline V vabs(V a) {
  return __builtin_bit_cast(V, __builtin_bit_cast(M, a) & ~__builtin_bit_cast(M, splat(-0.0)));
}
[[gnu::always_inline]] inline V vcopysign(V mag, V sgn) {
  const M sign = __builtin_bit_cast(M, splat(-0.0));
  return __builtin_bit_cast(V, (__builtin_bit_cast(M, mag) & ~sign) | (__builtin_bit_cast(M, sgn) & sign));
}
[[gnu::always_inline]] inline V vclamp(V x, V lo, V hi) { return sel(x < lo, lo, sel(hi < x, hi, x)); }

struct PoseV {
  V y, z, c, s;
  V px(V ax, V az) const { return y + c * ax - s * az; }
  V pz(V ax, V az) const { return z + s * ax + c * az; }
  V dx(V ax, V az) const { return -s * ax - c * az; }
  V dz(V ax, V az) const { return c * ax - s * az; }
};
using PosesV = std::array<PoseV, 3>;

// Poses of lane l's bodies from its coordinates (libm cos and sin, as pose() in multibody_geometry.hpp).
[[gnu::always_inline]] inline void pose_lane(PosesV& P, const VV& q, int l) {
  for (int b = 0; b < 3; ++b) {
    P[b].y[l] = q[3 * b][l];
    P[b].z[l] = q[3 * b + 1][l];
    P[b].c[l] = std::cos(q[3 * b + 2][l]);
    P[b].s[l] = std::sin(q[3 * b + 2][l]);
  }
}
[[gnu::always_inline]] inline PosesV poses_of(const VV& q) {
  PosesV P;
  for (int l = 0; l < L; ++l) pose_lane(P, q, l);
  return P;
}

struct DirV {
  V d, dd;
  V J[6];
};
template <int A, int B, bool vertical>
[[gnu::always_inline]] inline DirV directional(const PosesV& P, const VV& v, double aAxs, double aAzs,
                                               double aBxs, double aBzs) {
  const PoseV &pa = P[A], &pb = P[B];
  const V aAx = splat(aAxs), aAz = splat(aAzs), aBx = splat(aBxs), aBz = splat(aBzs);
  const V ex = vertical ? -pb.s : pb.c, ez = vertical ? pb.c : pb.s;
  const V dex = vertical ? -pb.c : -pb.s, dez = vertical ? -pb.s : pb.c;
  const V rx = pa.px(aAx, aAz) - pb.px(aBx, aBz), rz = pa.pz(aAx, aAz) - pb.pz(aBx, aBz);
  DirV r;
  r.d = ex * rx + ez * rz;
  r.J[0] = ex;
  r.J[1] = ez;
  r.J[2] = ex * pa.dx(aAx, aAz) + ez * pa.dz(aAx, aAz);
  r.J[3] = -ex;
  r.J[4] = -ez;
  r.J[5] = dex * rx + dez * rz - (ex * pb.dx(aBx, aBz) + ez * pb.dz(aBx, aBz));
  r.dd = splat(0.0);
  for (int k = 0; k < 3; ++k) r.dd += r.J[k] * v[3 * A + k] + r.J[3 + k] * v[3 * B + k];
  return r;
}
template <int A, int B>
[[gnu::always_inline]] inline void apply(VV& Q, const DirV& e, V f) {
  for (int k = 0; k < 3; ++k) {
    Q[3 * A + k] -= f * e.J[k];
    Q[3 * B + k] -= f * e.J[3 + k];
  }
}

struct WheelGeoV {
  V gap, g[3], eta, lift, lateral, gapf, gf[3], depth, rx, rz, tx, tz, fx, fz;
};
template <int s>
[[gnu::always_inline]] inline WheelGeoV wheel_geometry(const LaneModel& M0, const PoseV& w) {
  const MultibodyParameters& p = *M0.p;
  const MbGeometry& k = *M0.k;
  const double b = p.contact_half_span, r0 = p.wheel_radius, lam = p.tread_conicity;
  const double kap = k.kap;
  const double Xx = s * b, Xz = 0.0;
  const double sd = s;  // the scalar code's int s, converted where it meets a double
  WheelGeoV G;
  G.rx = Xx - w.y;
  G.rz = Xz - w.z;
  const double nbx = k.nbx[s > 0], nbz = k.nbz;
  const V nx = w.c * nbx - w.s * nbz, nz = w.s * nbx + w.c * nbz;
  G.gap = nx * (w.y - Xx) + nz * (w.z - Xz) + k.gap0[s > 0];
  G.g[0] = nx;
  G.g[1] = nz;
  G.g[2] = (-w.s * nbx - w.c * nbz) * (w.y - Xx) + (w.c * nbx - w.s * nbz) * (w.z - Xz);
  G.tx = (w.c * sd - w.s * lam) / kap;
  G.tz = (w.s * sd + w.c * lam) / kap;
  const V den = sd * w.c - lam * w.s;
  G.eta = sel(vabs(den) > 1e-12, (Xx - w.y - w.c * sd * b - w.s * r0) / den, splat(1e9));
  G.lift = w.z + w.s * sd * (b + G.eta) + w.c * (-r0 + lam * G.eta) - Xz;
  G.lateral = w.px(splat(s * b), splat(-r0)) - Xx;
  const double fs = k.fsin, fc = k.fcos;
  const double nfbx = s * fs, nfbz = -fc;
  const V nfx = w.c * nfbx - w.s * nfbz, nfz = w.s * nfbx + w.c * nfbz;
  G.gapf = nfx * (Xx - w.y) + nfz * (Xz - w.z) - k.gapf0;
  G.gf[0] = -nfx;
  G.gf[1] = -nfz;
  G.gf[2] = (-w.s * nfbx - w.c * nfbz) * (Xx - w.y) + (w.c * nfbx - w.s * nfbz) * (Xz - w.z);
  const double ubx = s * fc, ubz = fs;
  G.fx = w.c * ubx - w.s * ubz;
  G.fz = w.s * ubx + w.c * ubz;
  const V pfx = w.px(splat(s * (b - p.flange_clearance)), splat(-r0)),
          pfz = w.pz(splat(s * (b - p.flange_clearance)), splat(-r0));
  G.depth = G.fx * (pfx - Xx) + G.fz * (pfz - Xz);
  return G;
}

// creep(): −clamp(f22·slip/V, −μN, μN)
[[gnu::always_inline]] inline V creep(double f22, V slip, double Vr, double mu, V N) {
  const V lin = f22 * slip / Vr, cap = mu * N;
  return -vclamp(lin, -cap, cap);
}

// MultibodyModel::forces() on lanes, from the poses of q.
[[gnu::always_inline]] inline VV forces(const LaneModel& M0, const PosesV& P, const VV& q, const VV& v,
                                        V ua) {
  const MultibodyParameters& p = *M0.p;
  const MbGeometry& k = *M0.k;
  VV Q;
  for (auto& x : Q) x = splat(0.0);
  const double g = p.gravity + 0.0;  // run(): g + az with az = 0 (no vertical input in a batch)
  for (int b = 0; b < 3; ++b) {
    Q[3 * b] -= M0.m[3 * b] * ua;
    Q[3 * b + 1] -= splat(M0.m[3 * b + 1] * g);
  }
  auto suspension = [&](auto side) {
    constexpr int s = decltype(side)::value;
    const double x2 = s * p.secondary_semi_span, x1 = s * p.primary_semi_span;
    const DirV v2 = directional<kCarBody, kBogie, true>(P, v, x2, k.sec_v_a, x2, k.sec_v_b);
    apply<kCarBody, kBogie>(Q, v2, M0.k2z * (v2.d - M0.free2) + M0.c2z * v2.dd);
    const DirV l2 = directional<kCarBody, kBogie, false>(P, v, x2, k.sec_l_a, x2, k.sec_l_b);
    apply<kCarBody, kBogie>(Q, l2, M0.k2y * l2.d + M0.c2y * l2.dd);
    const DirV v1 = directional<kBogie, kWheelset, true>(P, v, x1, k.pri_v_a, x1, k.pri_v_b);
    apply<kBogie, kWheelset>(Q, v1, M0.k1z * (v1.d - M0.free1) + M0.c1z * v1.dd);
    const DirV l1 = directional<kBogie, kWheelset, false>(P, v, x1, k.pri_l_a, x1, k.pri_l_b);
    apply<kBogie, kWheelset>(Q, l1, M0.k1y * l1.d + M0.c1y * l1.dd);
  };
  suspension(std::integral_constant<int, -1>{});
  suspension(std::integral_constant<int, 1>{});
  if (M0.kbs > 0.0) {
    const DirV bs = directional<kCarBody, kBogie, false>(P, v, 0.0, k.sec_l_a, 0.0, k.sec_l_b);
    const V over = vabs(bs.d) - p.bump_stop_clearance;
    const M on = over > 0.0;
    const V f = vcopysign(M0.kbs * over, bs.d);
    for (int j = 0; j < 3; ++j) {
      Q[3 * kCarBody + j] = sel(on, Q[3 * kCarBody + j] - f * bs.J[j], Q[3 * kCarBody + j]);
      Q[3 * kBogie + j] = sel(on, Q[3 * kBogie + j] - f * bs.J[3 + j], Q[3 * kBogie + j]);
    }
  }
  if (M0.kar > 0.0) {
    const V Mr = M0.kar * (q[3 * kCarBody + 2] - q[3 * kBogie + 2]);
    Q[3 * kCarBody + 2] -= Mr;
    Q[3 * kBogie + 2] += Mr;
  }
  const double Vr = p.running_speed, mu = p.friction_coefficient;
  const bool creeps = !(M0.f22 <= 0.0 || mu <= 0.0);
  constexpr int W = 3 * kWheelset;
  auto contact = [&](auto side) {
    constexpr int s = decltype(side)::value;
    const WheelGeoV G = wheel_geometry<s>(M0, P[kWheelset]);
    const V vcx = v[W] - v[W + 2] * G.rz, vcz = v[W + 1] + v[W + 2] * G.rx;
    auto tangential = [&](M on, V N, V tx, V tz, double attack) {
      if (!creeps) return;
      on &= N > 0.0;
      const V F = creep(M0.f22, tx * vcx + tz * vcz - attack, Vr, mu, N);
      Q[W] = sel(on, Q[W] + F * tx, Q[W]);
      Q[W + 1] = sel(on, Q[W + 1] + F * tz, Q[W + 1]);
      Q[W + 2] = sel(on, Q[W + 2] + (G.rx * F * tz - G.rz * F * tx), Q[W + 2]);
    };
    const M tread = (G.gap < 0.0) & (G.eta <= p.tread_outer_width);
    {
      const V rate = G.g[0] * v[W] + G.g[1] * v[W + 1] + G.g[2] * v[W + 2];
      const V N = vmax(splat(0.0), -M0.kc * G.gap - M0.cc * rate);
      for (int j = 0; j < 3; ++j) Q[W + j] = sel(tread, Q[W + j] + N * G.g[j], Q[W + j]);
      tangential(tread, N, G.tx, G.tz, 0.0);
    }
    const M flange = (G.gapf < 0.0) & (G.depth < k.flen);
    {
      const V rate = G.gf[0] * v[W] + G.gf[1] * v[W + 1] + G.gf[2] * v[W + 2];
      const V N = vmax(splat(0.0), -M0.kf * G.gapf - M0.cf * rate);
      for (int j = 0; j < 3; ++j) Q[W + j] = sel(flange, Q[W + j] + N * G.gf[j], Q[W + j]);
      tangential(flange, N, G.fx, G.fz, k.fslip);
    }
  };
  contact(std::integral_constant<int, -1>{});
  contact(std::integral_constant<int, 1>{});
  return Q;
}

// MultibodyModel::wheel() on lanes: the per-wheel forces Q and P on the rail of side s.
template <int s>
[[gnu::always_inline]] inline void wheel_forces(const LaneModel& M0, const WheelGeoV& G, const VV& v, V& Qw,
                                                V& Pw) {
  const MultibodyParameters& p = *M0.p;
  constexpr int W = 3 * kWheelset;
  const V vcx = v[W] - v[W + 2] * G.rz, vcz = v[W + 1] + v[W + 2] * G.rx;
  const double Vr = p.running_speed, mu = p.friction_coefficient;
  const bool creeps = !(M0.f22 <= 0.0 || mu <= 0.0);
  V Fy = splat(0.0), Fz = splat(0.0);
  auto tangential = [&](M on, V N, V tx, V tz, double attack) {
    if (!creeps) return;
    on &= N > 0.0;
    const V F = creep(M0.f22, tx * vcx + tz * vcz - attack, Vr, mu, N);
    Fy = sel(on, Fy + F * tx, Fy);
    Fz = sel(on, Fz + F * tz, Fz);
  };
  const M tread = (G.gap < 0.0) & (G.eta <= p.tread_outer_width);
  {
    const V rate = G.g[0] * v[W] + G.g[1] * v[W + 1] + G.g[2] * v[W + 2];
    const V N = vmax(splat(0.0), -M0.kc * G.gap - M0.cc * rate);
    Fy = sel(tread, Fy + N * G.g[0], Fy);
    Fz = sel(tread, Fz + N * G.g[1], Fz);
    tangential(tread, N, G.tx, G.tz, 0.0);
  }
  const M flange = (G.gapf < 0.0) & (G.depth < M0.k->flen);
  {
    const V rate = G.gf[0] * v[W] + G.gf[1] * v[W + 1] + G.gf[2] * v[W + 2];
    const V N = vmax(splat(0.0), -M0.kf * G.gapf - M0.cf * rate);
    Fy = sel(flange, Fy + N * G.gf[0], Fy);
    Fz = sel(flange, Fz + N * G.gf[1], Fz);
    tangential(flange, N, G.fx, G.fz, M0.k->fslip);
  }
  Qw = static_cast<double>(-s) * Fy / M0.nwheels;
  Pw = Fz / M0.nwheels;
}

// The runs in lanes; a lane whose run has ended takes the next one, so the lanes stay busy
// however the runs' lengths and early stops differ. Lanes without a run idle at rest.
// Each lane at its own step (runs of different dt share the lanes); the lanes take the runs in
// `order`.
void run_lanes(const LaneModel& M0, std::span<const MultibodyBatchRun> runs, const std::vector<LaneStep>& step,
               const std::vector<std::size_t>& order, std::vector<MultibodyRun>& out) {
  VV q, v;
  for (int j = 0; j < kMbDof; ++j) q[j] = splat(M0.q0[j]), v[j] = splat(0.0);
  LaneRun lane[L];
  V h = splat(0.0);  // each lane's integration step (an idle lane's 0: it stays at rest)
  std::size_t next = 0;
  auto load = [&](int l) {
    for (int j = 0; j < kMbDof; ++j) q[j][l] = M0.q0[j], v[j][l] = 0.0;
    lane[l] = LaneRun{};
    h[l] = 0.0;
    if (next < runs.size()) {
      const std::size_t r = order[next];
      lane[l].start(M0, runs[r], step[r].dt, step[r].h, step[r].nsub, out[r]);
      h[l] = step[r].h;
    }
    ++next;
  };
  for (int l = 0; l < L; ++l) load(l);
  PosesV P = poses_of(q);
  VV k1v, k2v, k3v, k4v, qt, vt;
  const V m[kMbDof] = {splat(M0.m[0]), splat(M0.m[1]), splat(M0.m[2]), splat(M0.m[3]), splat(M0.m[4]),
                       splat(M0.m[5]), splat(M0.m[6]), splat(M0.m[7]), splat(M0.m[8])};
  for (;;) {
    bool any = false;
    V ua, um, ub;
    for (int l = 0; l < L; ++l) {
      const LaneRun& r = lane[l];
      any = any || r.active;
      const double tau = r.h * static_cast<double>(r.k);
      ua[l] = r.u0 + r.du * tau;
      um[l] = ua[l] + r.du * 0.5 * r.h;
      ub[l] = ua[l] + r.du * r.h;
    }
    if (!any) break;
    const VV k1q = v;
    k1v = forces(M0, P, q, v, ua);
    for (int j = 0; j < kMbDof; ++j) k1v[j] /= m[j];
    for (int j = 0; j < kMbDof; ++j) qt[j] = q[j] + 0.5 * h * k1q[j], vt[j] = v[j] + 0.5 * h * k1v[j];
    const VV k2q = vt;
    k2v = forces(M0, poses_of(qt), qt, vt, um);
    for (int j = 0; j < kMbDof; ++j) k2v[j] /= m[j];
    for (int j = 0; j < kMbDof; ++j) qt[j] = q[j] + 0.5 * h * k2q[j], vt[j] = v[j] + 0.5 * h * k2v[j];
    const VV k3q = vt;
    k3v = forces(M0, poses_of(qt), qt, vt, um);
    for (int j = 0; j < kMbDof; ++j) k3v[j] /= m[j];
    for (int j = 0; j < kMbDof; ++j) qt[j] = q[j] + h * k3q[j], vt[j] = v[j] + h * k3v[j];
    const VV k4q = vt;
    k4v = forces(M0, poses_of(qt), qt, vt, ub);
    for (int j = 0; j < kMbDof; ++j) k4v[j] /= m[j];
    for (int j = 0; j < kMbDof; ++j) {
      q[j] += h / 6.0 * (k1q[j] + 2.0 * k2q[j] + 2.0 * k3q[j] + k4q[j]);
      v[j] += h / 6.0 * (k1v[j] + 2.0 * k2v[j] + 2.0 * k3v[j] + k4v[j]);
    }
    // what observe() reads: the wheel geometry and the wheel/rail forces at the new state
    P = poses_of(q);
    const WheelGeoV G[2] = {wheel_geometry<-1>(M0, P[kWheelset]), wheel_geometry<1>(M0, P[kWheelset])};
    V Qw[2], Pw[2];
    wheel_forces<-1>(M0, G[0], v, Qw[0], Pw[0]);
    wheel_forces<1>(M0, G[1], v, Qw[1], Pw[1]);
    for (int l = 0; l < L; ++l) {
      LaneRun& r = lane[l];
      if (!r.active) continue;
      double ql[kMbDof], vl[kMbDof];
      for (int j = 0; j < kMbDof; ++j) ql[j] = q[j][l], vl[j] = v[j][l];
      ++r.steps;
      for (int j = 0; j < kMbDof; ++j)
        if (!std::isfinite(ql[j]) || !std::isfinite(vl[j]))
          throw std::runtime_error("multibody: the integration diverged (non-finite state)");
      LaneWheel w[2];
      for (int s = 0; s < 2; ++s)
        w[s] = {G[s].lift[l], G[s].lateral[l], G[s].gap[l], G[s].eta[l], G[s].gapf[l], G[s].depth[l],
                Qw[s][l],     Pw[s][l]};
      const double tau = r.h * static_cast<double>(r.k);
      r.observe(M0, r.dt * static_cast<double>(r.i) + tau + r.h, w, ql);
      if (r.advance()) {
        r.finish(M0);
        load(l);
        pose_lane(P, q, l);
      }
    }
  }
}
