// Batched multibody runs (MultibodyModel::run_batch, SIMD lanes) against run() one at a time:
// every number of every run equal to the bit, on every lane path this CPU has, with lift, flange
// contact, early stops, derailment/overturning, runs of different lengths and more runs than
// lanes (a lane takes the next run when its own ends).
#include <fmt/format.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "batch_inputs.hpp"
#include "multibody.hpp"
#include "runsafe/derive.hpp"

using namespace runsafe;
using runsafe::test::ramped_sine;
using runsafe::test::same_bits;

namespace {

// Every field run_batch() fills, compared bit for bit; the first difference is named.
std::string difference(const MultibodyRun& x, const MultibodyRun& y) {
  auto d = [](const char* what, double a, double b) {
    return same_bits(a, b) ? std::string() : fmt::format("{}: {:a} vs {:a}", what, a, b);
  };
  std::string e;
  auto add = [&](const std::string& s) {
    if (e.empty()) e = s;
  };
  const VehicleResult &a = x.result, &b = y.result;
  if (a.criteria.size() != b.criteria.size()) return "criteria count";
  for (std::size_t c = 0; c < a.criteria.size(); ++c) {
    if (a.criteria[c].name != b.criteria[c].name) add("criterion name");
    add(d("criterion peak", a.criteria[c].peak, b.criteria[c].peak));
    add(d("criterion ratio", a.criteria[c].ratio, b.criteria[c].ratio));
    add(d("criterion limit", a.criteria[c].limit, b.criteria[c].limit));
    add(d("criterion time", a.criteria[c].time_of_peak, b.criteria[c].time_of_peak));
  }
  add(d("max_ratio", a.max_ratio, b.max_ratio));
  if (a.governing != b.governing) add("governing");
  if (a.overturned != b.overturned) add("overturned");
  add(d("overturn_time", a.overturn_time, b.overturn_time));
  if (a.stopped_early != b.stopped_early) add("stopped_early");
  if (a.onsets != b.onsets || a.impacts != b.impacts) add("event counts");
  if (a.steps != b.steps) add(fmt::format("steps {} vs {}", a.steps, b.steps));
  for (int s = 0; s < 2; ++s) {
    add(d("peak_lift", x.peak_lift[s], y.peak_lift[s]));
    add(d("peak_lateral", x.peak_lateral[s], y.peak_lateral[s]));
    add(d("peak_Q", x.peak_Q[s], y.peak_Q[s]));
    add(d("min_P", x.min_P[s], y.min_P[s]));
    add(d("peak_quotient", x.peak_quotient[s], y.peak_quotient[s]));
    add(d("peak_unloading", x.peak_unloading[s], y.peak_unloading[s]));
  }
  add(d("peak_roll", x.peak_roll, y.peak_roll));
  add(d("static_wheel_load", x.static_wheel_load, y.static_wheel_load));
  add(d("time_peak_lift", x.time_peak_lift, y.time_peak_lift));
  if (x.contact_losses != y.contact_losses || x.landings != y.landings) add("contact losses/landings");
  if (x.derailed != y.derailed) add("derailed");
  for (int j = 0; j < kMbDof; ++j) add(d("q_at_peak_lift", x.q_at_peak_lift[j], y.q_at_peak_lift[j]));
  return e;
}

std::vector<MbLanePath> paths() {
  std::vector<MbLanePath> v;
  for (auto p : {MbLanePath::baseline, MbLanePath::x86_64_v3, MbLanePath::x86_64_v4}) try {
      mb_lane_count(p);
      v.push_back(p);
    } catch (const std::invalid_argument&) {  // not on this CPU
    }
  return v;
}

// The runs of `inputs` one at a time and batched on every path: equal to the bit.
void check_batch(const MultibodyModel& m, const std::vector<std::vector<double>>& inputs,
                 const std::vector<MultibodyBatchRun>& runs, double dt) {
  std::vector<MultibodyRun> one;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    RailMotion rail;
    rail.dt = dt;
    rail.acceleration = inputs[r];
    MultibodyRunOptions o;
    o.stop_at_ratio = runs[r].stop_at_ratio;
    o.stop_criterion = runs[r].stop_criterion;
    one.push_back(m.run(rail, o));
  }
  for (MbLanePath p : paths()) {
    const std::vector<MultibodyRun> batch = m.run_batch(runs, dt, p);
    REQUIRE(batch.size() == runs.size());
    for (std::size_t r = 0; r < runs.size(); ++r) {
      INFO("path " << mb_lane_path_name(p) << ", run " << r);
      CHECK(difference(one[r], batch[r]) == "");
    }
  }
}

MultibodyParameters file(const std::string& name) {
  return load_vehicle_file(std::string(RUNSAFE_SOURCE_DIR) + "/vehicles/" + name).values;
}

}  // namespace

TEST_CASE("batched runs equal one-at-a-time runs bit for bit on every lane path") {
  const double dt = 0.01;
  SECTION("coach: lift and flange, early stops, derailment, different lengths, refilled lanes") {
    MultibodyParameters p = file("manchester-coach.yaml");
    p.derailment_quotient_limit = 0.8;  // the optional criteria on too, so that every branch runs
    p.unloading_limit = 0.6;
    const MultibodyModel m(p);
    std::vector<std::vector<double>> in = {
        ramped_sine(2.15, 0.3, dt, 16.0),  // lift, landings, flange contact, full length
        ramped_sine(3.0, 1.0, dt, 10.0),   // stops early (at ratio 0.2)
        ramped_sine(9.0, 0.4, dt, 12.0),   // leaves the rail or overturns
        {0.5, -0.25, 0.125},               // three samples
        ramped_sine(1.0, 2.0, dt, 6.0),    // small response, full length
        ramped_sine(2.6, 0.5, dt, 9.0),    // stops on the lift criterion alone
        ramped_sine(2.6, 0.5, dt, 9.0),    // ... on the lateral one
        ramped_sine(2.6, 0.5, dt, 9.0),    // ... on Q/P
        ramped_sine(2.6, 0.5, dt, 9.0),    // ... on ΔP/P
        ramped_sine(2.15, 0.3, dt, 5.0),
    };
    std::vector<MultibodyBatchRun> runs;
    for (const auto& a : in) runs.push_back({a, 0.0, -1});
    runs[1].stop_at_ratio = 0.2;
    for (int c = 0; c < 4; ++c) runs[5 + c].stop_at_ratio = c == 1 ? 0.05 : 0.5, runs[5 + c].stop_criterion = c;
    check_batch(m, in, runs, dt);
    // what the runs were meant to exercise did happen
    const std::vector<MultibodyRun> b = m.run_batch(runs, dt);
    CHECK(b[0].contact_losses > 0);
    CHECK(b[0].landings > 0);
    CHECK(b[0].peak_lateral[0] + b[0].peak_lateral[1] > 2 * p.flange_clearance);
    CHECK(b[1].result.stopped_early);
    CHECK((b[2].derailed || b[2].result.overturned));
    CHECK(b[2].result.steps < 1200 * 5);
    CHECK(b[3].result.steps == 2 * 5);
    for (int c = 0; c < 4; ++c) CHECK(b[5 + c].result.stopped_early);
  }
  SECTION("runs of different steps in one batch, each at its own (the longest taken first)") {
    const MultibodyModel m(file("manchester-coach.yaml"));
    const std::vector<double> steps = {0.01, 0.005, 0.02, 0.01, 0.005, 0.0125};
    std::vector<std::vector<double>> in;
    std::vector<MultibodyBatchRun> runs;
    for (std::size_t r = 0; r < steps.size(); ++r) in.push_back(ramped_sine(1.5 + 0.3 * r, 0.5 + 0.1 * r, steps[r], 4.0 + r));
    for (std::size_t r = 0; r < steps.size(); ++r) runs.push_back({in[r], r % 2 ? 1.0 : 0.0, -1, steps[r]});
    runs[3].dt = 0.0;  // the batch's dt
    for (MbLanePath p : paths()) {
      const std::vector<MultibodyRun> batch = m.run_batch(runs, 0.01, p);
      REQUIRE(batch.size() == runs.size());
      for (std::size_t r = 0; r < runs.size(); ++r) {
        INFO("path " << mb_lane_path_name(p) << ", run " << r << ", dt " << steps[r]);
        RailMotion rail;
        rail.dt = steps[r];
        rail.acceleration = in[r];
        MultibodyRunOptions o;
        o.stop_at_ratio = runs[r].stop_at_ratio;
        CHECK(difference(m.run(rail, o), batch[r]) == "");
      }
    }
    runs[2].dt = -0.01;
    CHECK_THROWS_AS(m.run_batch(runs, 0.01), std::invalid_argument);
  }
  SECTION("Japanese-type car: anti-roll bar, bump stop, finite flange angle") {
    const MultibodyModel m(file("shinkansen-200-type.yaml"));
    std::vector<std::vector<double>> in = {ramped_sine(2.5, 0.9, dt, 10.0), ramped_sine(4.0, 0.6, dt, 8.0),
                                           ramped_sine(1.5, 1.8, dt, 6.0)};
    std::vector<MultibodyBatchRun> runs;
    for (const auto& a : in) runs.push_back({a, 1.0, -1});
    check_batch(m, in, runs, dt);
  }
}

TEST_CASE("batched runs: bad input is refused like run()'s, the paths are named") {
  const MultibodyModel m(file("manchester-coach.yaml"));
  const std::vector<double> one = {1.0}, bad = {0.0, std::nan("")}, ok = {0.0, 1.0};
  CHECK_THROWS_AS(m.run_batch(std::vector<MultibodyBatchRun>{{ok}, {one}}, 0.01), std::invalid_argument);
  CHECK_THROWS_AS(m.run_batch(std::vector<MultibodyBatchRun>{{bad}}, 0.01), std::invalid_argument);
  CHECK_THROWS_AS(m.run_batch(std::vector<MultibodyBatchRun>{{ok}}, 0.0), std::invalid_argument);
  CHECK(m.run_batch({}, 0.01).empty());
  CHECK(std::string(mb_lane_path_name(mb_resolved_lane_path())) != "automatic");
  CHECK(mb_lane_count(MbLanePath::baseline) == 1);
}

TEST_CASE("a derivation with the batched vehicle gives the same points, on 1 and 2 threads") {
  const auto set = load_motion_set(std::string(RUNSAFE_SOURCE_DIR) + "/motion_sets/paper11.yaml");
  const auto prepared = prepare_motion_set(set, {}, std::string(RUNSAFE_SOURCE_DIR) + "/ground_classes");
  REQUIRE(prepared.motions.size() >= 2);
  // two motions, their first 20 s (a short test; the search does not care)
  std::vector<Motion> motions;
  std::vector<std::string> labels;
  for (std::size_t i = 0; i < 2; ++i) {
    const Motion& g = prepared.motions[i].motion;
    const auto n = std::min<std::size_t>(g.samples().size(), static_cast<std::size_t>(20.0 / g.dt()));
    motions.emplace_back(std::vector<double>(g.samples().begin(), g.samples().begin() + static_cast<std::ptrdiff_t>(n)), g.dt());
    labels.push_back(prepared.motions[i].entry.label);
  }
  const MultibodyModel m(file("manchester-coach.yaml"));
  const VehicleRatioFn one = [&m](std::span<const double> a, double dt, double stop) {
    RailMotion r;
    r.acceleration.assign(a.begin(), a.end());
    r.dt = dt;
    MultibodyRunOptions o;
    o.stop_at_ratio = stop;
    return m.run(r, o).result.max_ratio;
  };
  const VehicleGoverningFn governing = [&m](std::span<const double> a, double dt) {
    RailMotion r;
    r.acceleration.assign(a.begin(), a.end());
    r.dt = dt;
    MultibodyRunOptions o;
    o.stop_at_ratio = 1.0;
    return m.run(r, o).result.governing;
  };
  std::atomic<std::size_t> batches{0}, batched_runs{0};
  const VehicleBatchFn batch = [&](std::span<const VehicleBatchRun> runs, std::span<VehicleBatchResult> out) {
    std::vector<MultibodyBatchRun> b;
    for (const auto& r : runs) b.push_back({r.acceleration, r.stop_at_ratio, -1, r.dt});
    const auto res = m.run_batch(b, 0.0);
    for (std::size_t i = 0; i < res.size(); ++i) out[i] = {res[i].result.max_ratio, res[i].result.governing};
    ++batches;
    batched_runs += runs.size();
  };
  DeriveOptions o;
  o.teq = {0.3, 1.2};
  o.si.normalisation = SiNormalisation::per_range;
  o.search.max_jump = 3.0;  // the shipped multibody editions' search (their provenance.command)
  o.search.rel_tol = 2e-3;
  o.search.probe_above = {1.05, 1.2};
  o.threads = 1;
  o.governing = governing;  // one more run per point, batched too
  const Derivation ref = derive_limits(motions, labels, one, o);
  // (threads, searches in flight per thread): one search alone, a gate with fewer members than
  // lanes, and the default
  for (auto [threads, searches] : {std::pair{1u, 1u}, {1u, 64u}, {2u, 3u}, {2u, 64u}}) {
      DeriveOptions ob = o;
      ob.threads = threads;
      ob.vehicle_batch = batch;
      ob.batch_searches = searches;
      const Derivation d = derive_limits(motions, labels, one, ob);
      REQUIRE(d.points.size() == ref.points.size());
      for (std::size_t i = 0; i < d.points.size(); ++i) {
        INFO("threads " << threads << ", searches " << searches << ", point " << i);
        CHECK(same_bits(d.points[i].k, ref.points[i].k));
        CHECK(same_bits(d.points[i].si_limit, ref.points[i].si_limit));
        CHECK(same_bits(d.points[i].pv_limit, ref.points[i].pv_limit));
        CHECK(d.points[i].status == ref.points[i].status);
        CHECK(d.points[i].note == ref.points[i].note);
        CHECK(d.points[i].vehicle_runs == ref.points[i].vehicle_runs);
        CHECK(d.points[i].governing == ref.points[i].governing);
      }
      for (std::size_t j = 0; j < d.envelope.size(); ++j) CHECK(same_bits(d.envelope[j].si_min, ref.envelope[j].si_min));
    }
  // every run batched, the governing-criterion runs (one per point with a limit) among them
  std::size_t with_limit = 0;
  for (const auto& p : ref.points) with_limit += p.status != "no-limit" && !p.governing.empty();
  CHECK(with_limit > 0);
  CHECK(batched_runs.load() == 4 * ref.vehicle_runs);
  CHECK(batches.load() < batched_runs.load());  // the runs did go in groups
}
