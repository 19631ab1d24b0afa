// Limit-magnification search and the derivation of SI_L / PV_L over a motion set (Fig. 6).
#include "runsafe/derive.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <fmt/format.h>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <time.h>

#include "runsafe/error.hpp"
#include "runsafe/spectrum.hpp"

namespace runsafe {

std::vector<double> default_teq_grid() { return period_grid(0.1, 2.5, 0.05); }

ResponseDefinition DeriveOptions::response(IndexKind index) const {
  ResponseDefinition r;
  r.index = index;
  r.si = si;
  r.structure_damping = structure_damping;
  if (si_from_filtered) r.input_filter = InputFilter{highpass_hz, highpass_order};
  r.pv_baseline = pv_baseline;
  if (index == IndexKind::PV) r.pv_velocity = pv_velocity;
  return r;
}

LimitSearch find_limit_magnification(std::span<const double> input, double dt,
                                     const VehicleRatioFn& vehicle, const LimitSearchOptions& o) {
  if (!(o.scan_factor > 1.0)) throw Error("limit search: scan_factor must be > 1");
  if (!(o.rel_tol > 0.0 && o.rel_tol < 0.1)) throw Error("limit search: rel_tol must be in (0, 0.1)");
  if (!(o.max_jump == 0.0 || (o.max_jump > 1.0 && o.max_jump <= 100.0)))
    throw Error("limit search: max_jump must be 0 (off) or in (1, 100]");
  LimitSearch res;
  double peak = 0.0;
  for (double x : input) peak = std::max(peak, std::abs(x));
  if (peak == 0.0) {
    res.status = "no-limit";
    res.note = "the vehicle input is identically zero";
    return res;
  }
  std::vector<double> buf(input.size());
  auto ratio = [&](double k) {
    ++res.vehicle_runs;
    for (std::size_t i = 0; i < input.size(); ++i) buf[i] = k * input[i];
    return vehicle(buf, dt, 1.0);  // only "reached or not" matters above 1: stop there
  };
  auto add_note = [&](const std::string& s) {
    res.status = "non-monotonic";
    res.note += (res.note.empty() ? "" : "; ") + s;
  };

  double k_lo = 0.0, k_hi = 0.0;
  // the last two runs below the limit with a ratio > 0 (guided search: secant in log k, log r)
  double kb1 = 0.0, rb1 = 0.0, kb2 = 0.0, rb2 = 0.0;
  auto below = [&](double k, double r) {
    if (r > 0.0) kb2 = kb1, rb2 = rb1, kb1 = k, rb1 = r;
  };
  const bool guided = o.max_jump > 1.0;
  const double k0 = o.quiet_acceleration > 0.0 ? o.quiet_acceleration / peak : 1.0;
  const double r0 = ratio(k0);
  if (r0 >= 1.0) {  // already at the limit: scan down to bracket
    k_hi = k0;
    for (;;) {
      const double k = k_hi / o.scan_factor;
      if (k < 1e-9 * k0) {
        res.status = "no-limit";
        res.note = "the limit is reached at every magnification tried";
        return res;
      }
      const double r = ratio(k);
      if (r < 1.0) {
        k_lo = k;
        below(k, r);
        break;
      }
      k_hi = k;
    }
  } else {  // scan up; a ratio that falls between scan points is reported
    k_lo = k0;
    double r_lo = r0;
    below(k0, r0);
    for (;;) {
      double f = o.scan_factor;
      if (o.max_jump > 1.0 && r_lo > 0.0) f = std::clamp(0.98 / r_lo, 1.02, std::max(1.02, o.max_jump));
      const double k = k_lo * f;
      if (k > o.k_max) {
        res.status = "no-limit";
        res.note = fmt::format("limit not reached up to k = {:g} (peak ratio {:.3g})", o.k_max, r_lo);
        return res;
      }
      const double r = ratio(k);
      if (r >= 1.0) {
        k_hi = k;
        break;
      }
      if (r_lo > 0.0 && r < r_lo * (1.0 - 1e-3))
        add_note(fmt::format("ratio fell from {:.4g} at k={:.4g} to {:.4g} at k={:.4g}", r_lo, k_lo, r, k));
      k_lo = k;
      r_lo = r;
      below(k, r);
    }
  }
  // Bisection; guided: aim just across the secant estimate (log k, log r) of ratio = 1 from the
  // last two runs below the limit when it lies inside the bracket (kept in its inner 90 %),
  // alternating sides, else (and after two results on the same side) the geometric midpoint.
  // The bracket only shrinks, as in bisection.
  bool last_above = true;
  int same_side = 0;
  while ((k_hi - k_lo) / k_hi > o.rel_tol) {
    const double w = k_hi - k_lo;
    // guided: the geometric midpoint of a wide bracket, or the secant estimate when it lies inside
    double trial = guided ? std::sqrt(k_lo * k_hi) : 0.5 * (k_lo + k_hi);
    if (guided && same_side < 2 && rb2 > 0.0 && rb1 > rb2 && kb1 > kb2) {
      const double slope = std::log(rb1 / rb2) / std::log(kb1 / kb2);
      const double est = kb1 * std::exp(-std::log(rb1) / slope);
      const double aim = est * (last_above ? 1.0 - o.rel_tol / 3.0 : 1.0 + o.rel_tol / 3.0);
      if (std::isfinite(aim) && aim > k_lo && aim < k_hi) trial = std::clamp(aim, k_lo + 0.05 * w, k_hi - 0.05 * w);
    }
    const double r = ratio(trial);
    const bool above = r >= 1.0;
    same_side = above == last_above ? same_side + 1 : 0;
    last_above = above;
    if (above) {
      k_hi = trial;
    } else {
      k_lo = trial;
      below(trial, r);
    }
  }
  res.k = k_hi;
  for (double f : o.probe_above) {
    const double r = ratio(res.k * f);
    if (r < 1.0)
      add_note(fmt::format("ratio back below 1 ({:.4g}) at {:g} x the limit magnification", r, f));
  }
  return res;
}

DesignCurve design_curve(const std::vector<double>& v, int passes) {
  if (v.size() < 3) throw Error("design curve: need at least 3 envelope values");
  if (passes < 1 || passes > 10000) throw Error("design curve: passes must be in [1, 10000]");
  for (double x : v)
    if (!(std::isfinite(x) && x > 0.0)) throw Error(fmt::format("design curve: envelope value {} is not > 0", x));
  const std::size_t n = v.size();
  std::vector<double> x(n), d(n), c(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = std::log(v[i]);
  d = x;
  for (int p = 0; p < passes; ++p) {
    for (std::size_t i = 0; i < n; ++i) c[i] = std::min(d[i], x[i]);
    // ends: odd reflection (ghost value 2c₀ − c₁), so the end value stays and a straight line
    // in log space is kept exactly
    d[0] = c[0];
    d[n - 1] = c[n - 1];
    for (std::size_t i = 1; i + 1 < n; ++i) d[i] = 0.25 * c[i - 1] + 0.5 * c[i] + 0.25 * c[i + 1];
  }
  double lift = 0.0;  // the largest excess over the envelope, removed by one downward shift
  for (std::size_t i = 0; i < n; ++i) lift = std::max(lift, d[i] - x[i]);
  DesignCurve out;
  out.passes = passes;
  out.shift = std::exp(-lift);
  out.values.resize(n);
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    // the shifted log value is ≤ x[i] by construction; min() keeps it so after rounding of exp()
    out.values[i] = std::min(v[i], std::exp(d[i] - lift));
    const double s = 1.0 - out.values[i] / v[i];
    out.max_shortfall = std::max(out.max_shortfall, s);
    sum += s;
  }
  out.mean_shortfall = sum / static_cast<double>(n);
  return out;
}

namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}
// CPU time of the calling thread [s]: the split stays meaningful on a loaded machine.
double thread_cpu() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Gathers the vehicle runs of the limit searches of one worker thread (each search in a thread
// of its own, blocked in run() until its result is known), their governing-criterion runs
// included, and runs them as one batch when every member waits, or when half of them do (so that
// a member busy with its structure response does not hold up the others). Only the grouping of
// runs depends on timing; each run's result does not (VehicleBatchFn's contract), so the points
// do not either.
class BatchGate {
 public:
  BatchGate(const VehicleBatchFn& batch, std::size_t members)
      : batch_(batch), live_(members), flush_at_(std::max<std::size_t>(1, members / 2)) {}

  VehicleBatchResult run(std::span<const double> a, double dt, double stop) {
    Request r;
    r.a = a;
    r.dt = dt;
    r.stop = stop;
    std::unique_lock<std::mutex> lock(mu_);
    pending_.push_back(&r);
    if (pending_.size() >= std::min(live_, flush_at_))
      flush(lock);
    else
      cv_.wait(lock, [&] { return r.done; });
    if (r.error) std::rethrow_exception(r.error);
    return std::move(r.result);
  }
  // A member has no more points: the others no longer wait for it.
  void leave() {
    std::unique_lock<std::mutex> lock(mu_);
    --live_;
    if (!pending_.empty() && pending_.size() >= std::min(live_, flush_at_)) flush(lock);
  }

 private:
  struct Request {
    std::span<const double> a;
    double dt = 0.0, stop = 0.0;
    VehicleBatchResult result;
    bool done = false;
    std::exception_ptr error;
  };
  // Runs the pending requests as one batch (whatever their dt: the vehicle may mix them in its
  // lanes) outside the lock; the caller's own is among them.
  void flush(std::unique_lock<std::mutex>& lock) {
    std::vector<Request*> batch;
    batch.swap(pending_);
    lock.unlock();
    std::vector<VehicleBatchRun> runs;
    for (const Request* r : batch) runs.push_back({r->a, r->dt, r->stop});
    std::vector<VehicleBatchResult> results(batch.size());
    try {
      batch_(runs, results);
      for (std::size_t k = 0; k < batch.size(); ++k) batch[k]->result = std::move(results[k]);
    } catch (...) {
      for (Request* r : batch) r->error = std::current_exception();
    }
    lock.lock();
    for (Request* r : batch) r->done = true;
    cv_.notify_all();
  }

  const VehicleBatchFn& batch_;
  std::size_t live_, flush_at_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<Request*> pending_;
};
}  // namespace

void validate_derive_inputs(const std::vector<Motion>& motions, const std::vector<std::string>& labels,
                            const VehicleRatioFn& vehicle, DeriveOptions& options) {
  if (motions.empty()) throw Error("derive: the motion set is empty");
  if (labels.size() != motions.size()) throw Error("derive: one label per motion is required");
  if (!vehicle) throw Error("derive: no vehicle model");
  if (options.teq.empty()) options.teq = default_teq_grid();
  for (std::size_t j = 0; j < options.teq.size(); ++j)
    if (!(options.teq[j] > 0.0) || (j > 0 && options.teq[j] <= options.teq[j - 1]))
      throw Error(fmt::format("derive: T_eq grid must be positive and increasing (entry {})", j));
  if (!(options.structure_damping >= 0.0 && options.structure_damping < 1.0))
    throw Error("derive: structure damping must be in [0, 1)");
  if (options.threads == 0) options.threads = 1;
}

std::vector<DerivePoint> derive_points(const std::vector<Motion>& motions, const VehicleRatioFn& vehicle,
                                       const DeriveOptions& options,
                                       const std::vector<std::pair<std::size_t, std::size_t>>& which,
                                       DeriveTiming* timing) {
  const std::size_t total = which.size();
  for (const auto& [mi, j] : which)
    if (mi >= motions.size() || j >= options.teq.size())
      throw Error(fmt::format("derive: point (motion {}, T_eq index {}) outside the {} motions x {} T_eq",
                              mi, j, motions.size(), options.teq.size()));
  std::vector<DerivePoint> points(total);

  // SI and PV of the crest through the response definitions the edition will declare; one
  // evaluator (oscillator bank) per distinct dt, shared read-only by the workers. A point depends
  // only on its motion, its T_eq and the options (never on which other points are computed with
  // it), so any split of the points into work units gives the same numbers.
  const ResponseDefinition si_def = options.response(IndexKind::SI);
  const ResponseDefinition pv_def = options.response(IndexKind::PV);
  ResponseEvaluatorCache evaluators;
  std::map<double, std::pair<const ResponseEvaluator*, const ResponseEvaluator*>> index_of;  // dt → SI, PV
  for (const auto& [mi, j] : which) {
    const double dt = motions[mi].dt();
    if (!index_of.count(dt)) index_of.emplace(dt, std::pair{&evaluators.get(si_def, dt), &evaluators.get(pv_def, dt)});
  }

  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex mu;
  std::size_t done = 0;
  DeriveTiming sum;

  // the governing run through vehicle_fn's path: one at a time, or batched through a gate
  auto worker = [&](const VehicleRatioFn& vehicle_fn, const VehicleGoverningFn& governing_fn) {
    DeriveTiming local;
    for (;;) {
      const std::size_t t = next.fetch_add(1);
      if (t >= total || failed) break;
      try {
        const auto [mi, j] = which[t];
        const Motion& g = motions[mi];
        const double teq = options.teq[j];
        const double a = thread_cpu();
        const CrestResponse crest = si_def.crest(g, teq);
        const Motion input = highpass_butterworth(crest.absolute_acceleration, options.highpass_hz,
                                                  options.highpass_order);
        const double b = thread_cpu();
        DerivePoint p;
        p.motion = mi;
        p.teq = teq;
        const auto& [si_ev, pv_ev] = index_of.at(g.dt());
        p.si_crest = si_ev->index_of_crest(crest.absolute_acceleration);  // base units (m/s or m)
        p.pv_crest = pv_ev->index_of_response(crest);  // absolute or relative velocity
        const double c = thread_cpu();
        const LimitSearch s = find_limit_magnification(input.samples(), g.dt(), vehicle_fn, options.search);
        const double e = thread_cpu();
        for (double x : input.samples()) p.crest_peak = std::max(p.crest_peak, std::abs(x));
        p.k = s.k;
        p.status = s.status;
        p.note = s.note;
        p.vehicle_runs = s.vehicle_runs;
        p.si_limit = s.k * p.si_crest;
        p.pv_limit = s.k * p.pv_crest;
        if (governing_fn && s.status != "no-limit") {
          std::vector<double> at_k(input.samples().begin(), input.samples().end());
          for (double& x : at_k) x *= s.k;
          p.governing = governing_fn(at_k, g.dt());
          ++p.vehicle_runs;
        }
        const double e2 = thread_cpu();
        local.vehicle_s += e2 - e;
        points[t] = std::move(p);
        local.structure_s += b - a;
        local.si_s += c - b;
        local.vehicle_s += e - c;
        if (options.progress) {
          std::lock_guard<std::mutex> lock(mu);
          options.progress(++done, total);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
    std::lock_guard<std::mutex> lock(mu);
    sum.structure_s += local.structure_s;
    sum.si_s += local.si_s;
    sum.vehicle_s += local.vehicle_s;
  };
  const unsigned nthreads = static_cast<unsigned>(std::min<std::size_t>(std::max(options.threads, 1u), total));
  if (options.vehicle_batch) {
    // per worker thread a gate and its searches; a gate runs one batch at a time in the thread
    // of the search that completed it, so about `nthreads` threads compute at once
    const std::size_t members = std::max(1u, options.batch_searches);
    std::vector<std::unique_ptr<BatchGate>> gates;
    std::vector<std::thread> pool;
    for (unsigned i = 0; i < nthreads; ++i) {
      gates.push_back(std::make_unique<BatchGate>(options.vehicle_batch, members));
      BatchGate& gate = *gates.back();
      for (std::size_t m = 0; m < members; ++m)
        pool.emplace_back([&worker, &gate, &options] {
          const VehicleRatioFn through_gate = [&gate](std::span<const double> a, double dt, double stop) {
            return gate.run(a, dt, stop).ratio;
          };
          // the governing criterion: the same run as options.governing's (stop at ratio 1), batched
          VehicleGoverningFn governing_through_gate;
          if (options.governing)
            governing_through_gate = [&gate](std::span<const double> a, double dt) {
              return gate.run(a, dt, 1.0).governing;
            };
          worker(through_gate, governing_through_gate);
          gate.leave();
        });
    }
    for (auto& th : pool) th.join();
  } else if (nthreads <= 1) {
    worker(vehicle, options.governing);
  } else {
    std::vector<std::thread> pool;
    for (unsigned i = 0; i < nthreads; ++i) pool.emplace_back([&] { worker(vehicle, options.governing); });
    for (auto& th : pool) th.join();
  }
  if (error) std::rethrow_exception(error);
  if (timing) {
    timing->structure_s += sum.structure_s;
    timing->si_s += sum.si_s;
    timing->vehicle_s += sum.vehicle_s;
  }
  return points;
}

Derivation assemble_derivation(const std::vector<std::string>& labels, DeriveOptions options,
                               std::vector<DerivePoint> points, DeriveTiming timing) {
  Derivation d;
  d.labels = labels;
  d.teq = options.teq;
  const std::size_t nt = d.teq.size(), nm = labels.size();
  if (points.size() != nm * nt)
    throw Error(fmt::format("derive: {} points for {} motions x {} T_eq", points.size(), nm, nt));
  for (std::size_t t = 0; t < points.size(); ++t)
    if (points[t].motion != t / nt || points[t].teq != d.teq[t % nt])
      throw Error(fmt::format("derive: point {} is not motion {} at T_eq = {:g} s", t, t / nt, d.teq[t % nt]));
  d.points = std::move(points);
  d.timing = timing;

  // Envelope and stability statistics per T_eq (sample CoV, n − 1).
  double si_cov_sum = 0.0, pv_cov_sum = 0.0;
  std::size_t cov_rows = 0;
  for (std::size_t j = 0; j < nt; ++j) {
    EnvelopeRow row;
    row.teq = d.teq[j];
    std::vector<std::size_t> ok;
    for (std::size_t m = 0; m < nm; ++m)
      if (d.at(m, j).status != "no-limit") ok.push_back(m);
    row.n = ok.size();
    if (!ok.empty()) {
      auto stats = [&](auto get, double& mn, double& mean, double& cov, std::size_t& gov) {
        mn = get(d.at(ok[0], j));
        gov = ok[0];
        double sum = 0.0;
        for (std::size_t m : ok) {
          const double v = get(d.at(m, j));
          sum += v;
          if (v < mn) mn = v, gov = m;
        }
        mean = sum / static_cast<double>(ok.size());
        double ss = 0.0;
        for (std::size_t m : ok) ss += (get(d.at(m, j)) - mean) * (get(d.at(m, j)) - mean);
        cov = ok.size() > 1 ? std::sqrt(ss / static_cast<double>(ok.size() - 1)) / mean : 0.0;
      };
      stats([](const DerivePoint& p) { return p.si_limit; }, row.si_min, row.si_mean, row.si_cov,
            row.si_governing);
      stats([](const DerivePoint& p) { return p.pv_limit; }, row.pv_min, row.pv_mean, row.pv_cov,
            row.pv_governing);
      if (ok.size() > 1) {
        si_cov_sum += row.si_cov;
        pv_cov_sum += row.pv_cov;
        ++cov_rows;
      }
    }
    d.envelope.push_back(row);
  }
  if (cov_rows > 0) {
    d.mean_si_cov = si_cov_sum / static_cast<double>(cov_rows);
    d.mean_pv_cov = pv_cov_sum / static_cast<double>(cov_rows);
  }
  for (const auto& p : d.points) {
    d.vehicle_runs += p.vehicle_runs;
    if (p.status == "non-monotonic") ++d.non_monotonic;
    if (p.status == "no-limit") ++d.no_limit;
  }
  d.options = std::move(options);
  d.options.progress = nullptr;
  return d;
}

Derivation derive_limits(const std::vector<Motion>& motions, const std::vector<std::string>& labels,
                         const VehicleRatioFn& vehicle, DeriveOptions options) {
  validate_derive_inputs(motions, labels, vehicle, options);
  std::vector<std::pair<std::size_t, std::size_t>> all;  // motion-major, as Derivation::points
  for (std::size_t m = 0; m < motions.size(); ++m)
    for (std::size_t j = 0; j < options.teq.size(); ++j) all.emplace_back(m, j);
  const auto t_start = Clock::now();
  DeriveTiming timing;
  std::vector<DerivePoint> points = derive_points(motions, vehicle, options, all, &timing);
  timing.wall_s = seconds(t_start, Clock::now());
  return assemble_derivation(labels, std::move(options), std::move(points), timing);
}

}  // namespace runsafe
