// Batched multibody runs: several independent runs advanced together in SIMD lanes (issue 24
// item 2). The lane arithmetic is multibody_lanes.inc, compiled once per instruction-set path;
// the per-run bookkeeping (peaks, contact events, stops, the summary) is here, lane by lane, as
// run() does it. The file is built with -ffp-contract=off (CMakeLists.txt): with FMA enabled in a
// path's region the compiler would otherwise fuse a·b + c and change the bits.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <type_traits>

#include "multibody.hpp"

namespace runsafe {
namespace {

// The model's constants as the lanes read them (MultibodyModel's private members).
struct LaneModel {
  const MultibodyParameters* p = nullptr;
  const MbGeometry* k = nullptr;
  double m[kMbDof] = {}, q0[kMbDof] = {};
  double k2z = 0, c2z = 0, k2y = 0, c2y = 0, k1z = 0, c1z = 0, k1y = 0, c1y = 0;
  double kbs = 0, kar = 0, free2 = 0, free1 = 0, kc = 0, cc = 0, kf = 0, cf = 0, f22 = 0, nwheels = 0;
  double P0 = 0;
};

// A run's input step, integration step and integration steps per input step.
struct LaneStep {
  double dt = 0.0, h = 0.0;
  std::size_t nsub = 0;
};

// What observe() reads of one wheel.
struct LaneWheel {
  double lift, lateral, gap, eta, gapf, depth, Q, P;
};

// One lane's run: position in its input and the bookkeeping of run()'s observe().
struct LaneRun {
  bool active = false;
  std::span<const double> a;
  const MultibodyBatchRun* in = nullptr;
  MultibodyRun* R = nullptr;
  std::size_t i = 0, k = 0, steps = 0;
  double dt = 0.0, h = 0.0;  // the input's step and the integration step (step_for(dt))
  std::size_t nsub = 0;      // integration steps per input step
  double u0 = 0.0, du = 0.0;
  double peak_lift = 0.0, peak_lat = 0.0, t_lift = 0.0, t_lat = 0.0;
  double peak_qp = 0.0, peak_unl = 0.0, t_qp = 0.0, t_unl = 0.0;
  bool contact[2] = {true, true};
  bool done = false;

  void start(const LaneModel& M, const MultibodyBatchRun& run, double run_dt, double run_h, std::size_t run_nsub,
             MultibodyRun& out) {
    active = true;
    in = &run;
    dt = run_dt;
    h = run_h;
    nsub = run_nsub;
    a = run.acceleration;
    R = &out;
    R->static_wheel_load = M.P0;
    R->min_P[0] = R->min_P[1] = std::numeric_limits<double>::infinity();
    u0 = a[0];
    du = (a[1] - a[0]) / dt;
  }

  // run()'s observe(t) with the wheels at the new state
  void observe(const LaneModel& M, double t, const LaneWheel (&w)[2], const double (&q)[kMbDof]) {
    const MultibodyParameters& p = *M.p;
    const double llim = p.lift_limit, ylim = p.lateral_limit;
    const double qlim = p.derailment_quotient_limit, ulim = p.unloading_limit;
    const double P0 = M.P0;
    for (int s = 0; s < 2; ++s) {
      const double lift = std::max(0.0, w[s].lift), lat = std::abs(w[s].lateral);
      R->peak_lift[s] = std::max(R->peak_lift[s], lift);
      R->peak_lateral[s] = std::max(R->peak_lateral[s], lat);
      if (lift > peak_lift) {
        peak_lift = lift;
        t_lift = t;
        std::copy(std::begin(q), std::end(q), R->q_at_peak_lift.begin());
      }
      if (lat > peak_lat) peak_lat = lat, t_lat = t;
      R->peak_Q[s] = std::max(R->peak_Q[s], w[s].Q);
      R->min_P[s] = std::min(R->min_P[s], std::max(0.0, w[s].P));
      const double qp = w[s].P > 0.0 ? w[s].Q / w[s].P : 0.0;
      const double unl = (P0 - std::max(0.0, w[s].P)) / P0;
      R->peak_quotient[s] = std::max(R->peak_quotient[s], qp);
      R->peak_unloading[s] = std::max(R->peak_unloading[s], unl);
      if (qp > peak_qp) peak_qp = qp, t_qp = t;
      if (unl > peak_unl) peak_unl = unl, t_unl = t;
      const bool c = (w[s].gap < 0.0 && w[s].eta <= p.tread_outer_width) ||
                     (w[s].gapf < 0.0 && w[s].depth < M.k->flen);
      if (contact[s] && !c) ++R->contact_losses;
      if (!contact[s] && c) ++R->landings;
      contact[s] = c;
      if (w[s].lateral > 0.3 || w[s].lateral < -0.3 || w[s].lift < -0.1) R->derailed = true;
    }
    R->peak_roll = std::max(R->peak_roll, std::abs(q[2]));
    const double total = M.m[0] + M.m[3] + M.m[6];
    const double ycg = (M.m[0] * q[0] + M.m[3] * q[3] + M.m[6] * q[6]) / total;
    if (std::abs(ycg) >= p.contact_half_span && !R->result.overturned) {
      R->result.overturned = true;
      R->result.overturn_time = t;
    }
    const double rq = qlim > 0.0 ? peak_qp / qlim : 0.0, ru = ulim > 0.0 ? peak_unl / ulim : 0.0;
    const int crit = in->stop_criterion;
    const double ratio = crit == 0   ? peak_lift / llim
                         : crit == 1 ? peak_lat / ylim
                         : crit == 2 ? rq
                         : crit == 3 ? ru
                                     : std::max(std::max(peak_lift / llim, peak_lat / ylim), std::max(rq, ru));
    if (R->result.overturned || R->derailed) done = true;
    if (in->stop_at_ratio > 0.0 && ratio >= in->stop_at_ratio) {
      R->result.stopped_early = true;
      done = true;
    }
  }

  // Next sub-step; true when the run has ended (stopped, or its last sample reached).
  bool advance() {
    if (done) return true;
    if (++k < nsub) return false;
    k = 0;
    ++i;
    if (i + 1 >= a.size()) return true;
    u0 = a[i];
    du = (a[i + 1] - a[i]) / dt;
    return false;
  }

  // run()'s summary (no histories in a batch)
  void finish(const LaneModel& M) {
    const MultibodyParameters& p = *M.p;
    const double llim = p.lift_limit, ylim = p.lateral_limit;
    const double qlim = p.derailment_quotient_limit, ulim = p.unloading_limit;
    R->time_peak_lift = t_lift;
    auto& res = R->result;
    res.steps = steps;
    res.onsets = R->contact_losses;
    res.impacts = R->landings;
    res.criteria.push_back({"wheel_lift", "m", peak_lift, llim, peak_lift / llim, t_lift, {}});
    res.criteria.push_back({"lateral_wheel_rail_displacement", "m", peak_lat, ylim, peak_lat / ylim, t_lat, {}});
    if (qlim > 0.0) res.criteria.push_back({"derailment_quotient", "-", peak_qp, qlim, peak_qp / qlim, t_qp, {}});
    if (ulim > 0.0) res.criteria.push_back({"wheel_unloading", "-", peak_unl, ulim, peak_unl / ulim, t_unl, {}});
    if (R->min_P[0] == std::numeric_limits<double>::infinity()) R->min_P[0] = R->min_P[1] = M.P0;
    for (const auto& c : res.criteria)
      if (c.ratio > res.max_ratio || res.governing.empty()) res.max_ratio = c.ratio, res.governing = c.name;
  }
};

// Vector-typed helpers are internal and always inlined, so the psABI note GCC emits for them
// (passing 256/512-bit vectors without AVX enabled by default) does not apply. GCC emits it at the
// end of the file, so it stays off to the end.
#pragma GCC diagnostic ignored "-Wpsabi"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(RUNSAFE_SCALAR_ONLY)
#define RUNSAFE_MB_X86_PATHS 1
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2,fma,bmi,bmi2,lzcnt,movbe,popcnt,f16c"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2,fma,bmi,bmi2,lzcnt,movbe,popcnt,f16c")
#endif
namespace v3 {
#define MB_LANES 4
#include "multibody_lanes.inc"
#undef MB_LANES
}  // namespace v3
#if defined(__clang__)
#pragma clang attribute pop
#pragma clang attribute push(__attribute__((target("avx512f,avx512dq,avx512vl,avx512bw,avx512cd,avx2,fma,bmi,bmi2,lzcnt,movbe,popcnt,f16c"))), apply_to = function)
#else
#pragma GCC pop_options
#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512vl,avx512bw,avx512cd,avx2,fma,bmi,bmi2,lzcnt,movbe,popcnt,f16c")
#endif
namespace v4 {
#define MB_LANES 8
#include "multibody_lanes.inc"
#undef MB_LANES
}  // namespace v4
#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif
#endif

bool cpu_has(MbLanePath p) {
#ifdef RUNSAFE_MB_X86_PATHS
  switch (p) {
    case MbLanePath::baseline: return true;
    case MbLanePath::x86_64_v3:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
             __builtin_cpu_supports("bmi2");
    case MbLanePath::x86_64_v4:
      return cpu_has(MbLanePath::x86_64_v3) && __builtin_cpu_supports("avx512f") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx512bw");
    case MbLanePath::automatic: return true;
  }
  return false;
#else
  return p == MbLanePath::baseline || p == MbLanePath::automatic;
#endif
}

MbLanePath concrete(MbLanePath p) {
  if (p == MbLanePath::automatic) return mb_resolved_lane_path();
  if (!cpu_has(p))
    throw std::invalid_argument(
        fmt::format("multibody: lane path {} is not supported by this CPU", mb_lane_path_name(p)));
  return p;
}

}  // namespace

const char* mb_lane_path_name(MbLanePath p) noexcept {
  switch (p) {
    case MbLanePath::baseline: return "baseline";
    case MbLanePath::x86_64_v3: return "x86-64-v3";
    case MbLanePath::x86_64_v4: return "x86-64-v4";
    case MbLanePath::automatic: break;
  }
  return "automatic";
}

MbLanePath mb_resolved_lane_path() {
  // the kernel's switch (RUNSAFE_KERNEL_PATH, docs/performance.md), so one setting forces both
  const char* env = std::getenv("RUNSAFE_KERNEL_PATH");
  if (env != nullptr && *env != '\0' && std::string_view(env) != "automatic") {
    const std::string_view e(env);
    const MbLanePath p = e == "scalar"      ? MbLanePath::baseline
                         : e == "x86-64-v3" ? MbLanePath::x86_64_v3
                         : e == "x86-64-v4" ? MbLanePath::x86_64_v4
                                            : MbLanePath::automatic;
    if (p == MbLanePath::automatic)
      throw std::invalid_argument(fmt::format(
          "RUNSAFE_KERNEL_PATH={}: unknown path (expected scalar, x86-64-v3, x86-64-v4 or automatic)", e));
    if (!cpu_has(p))
      throw std::invalid_argument(fmt::format("RUNSAFE_KERNEL_PATH={}: this CPU does not support that path", e));
    return p;
  }
  for (auto p : {MbLanePath::x86_64_v4, MbLanePath::x86_64_v3})
    if (cpu_has(p)) return p;
  return MbLanePath::baseline;
}

int mb_lane_count(MbLanePath p) {
  const MbLanePath c = concrete(p);
  return c == MbLanePath::x86_64_v4 ? 8 : c == MbLanePath::x86_64_v3 ? 4 : 1;
}

std::vector<MultibodyRun> MultibodyModel::run_batch(std::span<const MultibodyBatchRun> runs, double dt,
                                                    MbLanePath path) const {
  require_batch(runs, dt);
  LaneModel M;
  M.p = &p_;
  M.k = &geo_;
  for (int j = 0; j < kMbDof; ++j) M.m[j] = m_[j], M.q0[j] = q0_[j];
  M.k2z = k2z_, M.c2z = c2z_, M.k2y = k2y_, M.c2y = c2y_;
  M.k1z = k1z_, M.c1z = c1z_, M.k1y = k1y_, M.c1y = c1y_;
  M.kbs = kbs_, M.kar = kar_, M.free2 = free2_, M.free1 = free1_;
  M.kc = kc_, M.cc = cc_, M.kf = kf_, M.cf = cf_, M.f22 = f22_, M.nwheels = nwheels_;
  M.P0 = static_wheel_load();
  std::vector<MultibodyRun> out(runs.size());
  if (runs.empty()) return out;
  // each run's steps (as run() computes them), and the order the lanes take the runs in: the
  // longest first, so that the lanes run out of work together rather than one long run last
  std::vector<LaneStep> step(runs.size());
  std::vector<std::size_t> order(runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r) {
    step[r].dt = runs[r].dt != 0.0 ? runs[r].dt : dt;
    step[r].h = step_for(step[r].dt);
    step[r].nsub = static_cast<std::size_t>(std::llround(step[r].dt / step[r].h));
    order[r] = r;
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return (runs[x].acceleration.size() - 1) * step[x].nsub > (runs[y].acceleration.size() - 1) * step[y].nsub;
  });
  // One run alone in the lanes would cost a whole vector of lanes a step: run() is cheaper (and
  // gives the same bits). The derivation's batches end with such runs as its searches finish.
  const MbLanePath lanes = concrete(path);  // throws when the CPU lacks the path
  switch (runs.size() == 1 ? MbLanePath::baseline : lanes) {
#ifdef RUNSAFE_MB_X86_PATHS
    case MbLanePath::x86_64_v4: v4::run_lanes(M, runs, step, order, out); break;
    case MbLanePath::x86_64_v3: v3::run_lanes(M, runs, step, order, out); break;
#endif
    default:
      // Without AVX2, four lanes in SSE2 registers measured slower than one run at a time (bench
      // BM_Lanes: 20.4 against 12.5 ms a simulation on Zen 5), so the baseline runs run().
      for (std::size_t r = 0; r < runs.size(); ++r) {
        RailMotion rail;
        rail.dt = step[r].dt;
        rail.acceleration.assign(runs[r].acceleration.begin(), runs[r].acceleration.end());
        MultibodyRunOptions o;
        o.stop_at_ratio = runs[r].stop_at_ratio;
        o.stop_criterion = runs[r].stop_criterion;
        out[r] = run(rail, o);
      }
      break;
  }
  return out;
}

std::size_t MultibodyModel::batch_width() const {
  return static_cast<std::size_t>(mb_lane_count(mb_resolved_lane_path()));
}

std::vector<VehicleResult> MultibodyModel::simulate_batch(std::span<const RailMotion> rails,
                                                          std::span<const VehicleRunOptions> options) const {
  if (rails.size() != options.size())
    throw std::invalid_argument("multibody: simulate_batch needs one VehicleRunOptions per RailMotion");
  std::vector<VehicleResult> out(rails.size());
  std::vector<bool> done(rails.size(), false);
  for (std::size_t i = 0; i < rails.size(); ++i) {
    if (done[i]) continue;
    if (options[i].keep_histories) {  // histories are run()'s alone
      out[i] = simulate(rails[i], options[i]);
      done[i] = true;
      continue;
    }
    // every later run without histories joins this batch, whatever its dt
    std::vector<std::size_t> group;
    std::vector<MultibodyBatchRun> runs;
    for (std::size_t j = i; j < rails.size(); ++j)
      if (!done[j] && !options[j].keep_histories) {
        if (!(std::isfinite(rails[j].dt) && rails[j].dt > 0.0))  // as simulate() refuses it
          throw std::invalid_argument(fmt::format("multibody: dt must be > 0, got {}", rails[j].dt));
        group.push_back(j);
        runs.push_back({rails[j].acceleration, options[j].stop_at_ratio, -1, rails[j].dt});
        done[j] = true;
      }
    std::vector<MultibodyRun> res = run_batch(runs, rails[i].dt);
    for (std::size_t k = 0; k < group.size(); ++k) out[group[k]] = std::move(res[k].result);
  }
  return out;
}

void MultibodyModel::require_batch(std::span<const MultibodyBatchRun> runs, double dt) const {
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const double d = runs[r].dt != 0.0 ? runs[r].dt : dt;
    if (!(std::isfinite(d) && d > 0.0))
      throw std::invalid_argument(fmt::format("multibody: batch run {}: dt must be > 0, got {}", r, d));
    if (runs[r].acceleration.size() < 2)
      throw std::invalid_argument(fmt::format("multibody: batch run {}: need at least 2 acceleration samples", r));
    for (double x : runs[r].acceleration)
      if (!std::isfinite(x))
        throw std::invalid_argument(fmt::format("multibody: batch run {}: non-finite rail acceleration", r));
  }
}

}  // namespace runsafe
