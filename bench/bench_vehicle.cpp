// Multibody vehicle (plugin "multibody", Manchester coach): one 40 s simulation (a 1 Hz, 2 m/s²
// sinusoid that does not reach a limit, so the run goes the full length), simulations per second
// on 1 and 2 threads, the same 40 s simulation one at a time against batched in SIMD lanes
// (MultibodyModel::run_batch, every lane path the CPU has, in one process), and the whole paper11
// derivation (both criteria; SI_L and PV_L share k) one at a time and batched (then the number of
// its 539 points that differ from the one-at-a-time derivation's, which must be 0).
//   build/bench/bench_vehicle --benchmark_counters_tabular=true
//   build/bench/bench_vehicle --benchmark_filter=Single   (only the 40 s simulation)
//   build/bench/bench_vehicle --benchmark_filter=Lanes    (one at a time against batched)
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <thread>

#include "multibody.hpp"
#include "runsafe/derive.hpp"
#include "runsafe/derive_job.hpp"
#include "runsafe/plugin.hpp"
#include "runsafe/vehicle_api.hpp"

using namespace runsafe;

namespace {

std::shared_ptr<const VehicleModel> multibody() {
  static PluginRegistry reg = [] {
    PluginRegistry r;
    r.add_builtins();
    return r;
  }();
  const Plugin* p = reg.find("multibody", "vehicle");
  if (!p) return nullptr;
  return p->create_vehicle("{}");
}

RailMotion sine40() {
  RailMotion r;
  r.dt = 0.01;
  r.acceleration.resize(4001);
  for (std::size_t i = 0; i < r.acceleration.size(); ++i)
    r.acceleration[i] = 2.0 * std::sin(2 * std::numbers::pi * 0.01 * static_cast<double>(i));
  return r;
}

// The CPU model and the lane path `automatic` resolves to, in the benchmark's context block.
const bool kContext = [] {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model = "unknown";
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  benchmark::AddCustomContext("cpu_model", model);
  try {
    benchmark::AddCustomContext("multibody_lane_path", mb_lane_path_name(mb_resolved_lane_path()));
  } catch (const std::exception& e) {
    benchmark::AddCustomContext("multibody_lane_path", e.what());
  }
  return true;
}();

void BM_Single40s(benchmark::State& state) {
  const auto model = multibody();
  if (!model) return state.SkipWithError("multibody plugin not built in");
  const RailMotion r = sine40();
  std::size_t steps = 0;
  for (auto _ : state) {
    const VehicleResult res = model->simulate(r, {});
    steps = res.steps;
    benchmark::DoNotOptimize(res.max_ratio);
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["ns_per_step"] =
      benchmark::Counter(static_cast<double>(steps) * state.iterations(),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Single40s)->Unit(benchmark::kMillisecond);

// Simulations per second with N threads, each running its own 40 s simulations (wall clock).
void BM_Throughput(benchmark::State& state) {
  const auto model = multibody();
  if (!model) return state.SkipWithError("multibody plugin not built in");
  const RailMotion r = sine40();
  const auto nt = static_cast<unsigned>(state.range(0));
  const int per_thread = 8;
  // process CPU time of all threads: the cost per simulation without the other processes' share
  const std::clock_t c0 = std::clock();
  for (auto _ : state) {
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < nt; ++t)
      pool.emplace_back([&] {
        for (int i = 0; i < per_thread; ++i)
          benchmark::DoNotOptimize(model->simulate(r, {}).max_ratio);
      });
    for (auto& th : pool) th.join();
  }
  const double sims = static_cast<double>(nt * per_thread) * static_cast<double>(state.iterations());
  state.counters["simulations_per_s"] = benchmark::Counter(sims, benchmark::Counter::kIsRate);
  state.counters["cpu_ms_per_simulation"] =
      1e3 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC / sims;
}
BENCHMARK(BM_Throughput)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// 40 s simulations one at a time (run()) and batched (run_batch() on path `range(0)`: 0 one at a
// time, 1 baseline, 2 x86-64-v3, 3 x86-64-v4), 16 per iteration on one thread, of the car
// `range(1)` (0 the coach, 1 the Japanese-type car); the counters give the CPU time per
// simulation, so the ratio of two rows is the batch's speed-up in this process.
void BM_Lanes(benchmark::State& state) {
  static const char* const kCars[] = {"manchester-coach", "shinkansen-200-type"};
  static const MultibodyModel coach(
      load_vehicle_file(std::filesystem::path(RUNSAFE_SOURCE_DIR) / "vehicles/manchester-coach.yaml").values);
  static const MultibodyModel japanese(
      load_vehicle_file(std::filesystem::path(RUNSAFE_SOURCE_DIR) / "vehicles/shinkansen-200-type.yaml").values);
  const MultibodyModel& model = state.range(1) == 1 ? japanese : coach;
  const char* car = kCars[state.range(1) == 1];
  const RailMotion r = sine40();
  const int n = 16;
  const auto mode = state.range(0);
  const MbLanePath path = mode == 1   ? MbLanePath::baseline
                          : mode == 2 ? MbLanePath::x86_64_v3
                                      : MbLanePath::x86_64_v4;
  if (mode > 0) try {
      state.SetLabel(fmt::format("{}: batched, {} lanes, path {}", car, mb_lane_count(path), mb_lane_path_name(path)));
    } catch (const std::exception& e) {
      return state.SkipWithError(e.what());
    }
  else
    state.SetLabel(fmt::format("{}: one at a time (run)", car));
  const std::vector<MultibodyBatchRun> runs(n, MultibodyBatchRun{r.acceleration, 0.0, -1});
  double check = 0.0;
  std::size_t steps = 0;  // of the last simulation (20,000 when it runs the full 40 s)
  for (auto _ : state) {
    if (mode == 0) {
      for (int i = 0; i < n; ++i) {
        const MultibodyRun x = model.run(r, {});
        check += x.result.max_ratio;
        steps = x.result.steps;
      }
    } else {
      for (const MultibodyRun& x : model.run_batch(runs, r.dt, path)) check += x.result.max_ratio, steps = x.result.steps;
    }
    benchmark::DoNotOptimize(check);
  }
  state.counters["steps"] = static_cast<double>(steps);
  // CPU seconds per simulation (printed with an SI prefix: 9.5m = 9.5 ms)
  state.counters["cpu_s_per_simulation"] = benchmark::Counter(
      static_cast<double>(n) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["simulations_per_s"] =
      benchmark::Counter(static_cast<double>(n) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Lanes)->ArgsProduct({{0, 1, 2, 3}, {0, 1}})->Unit(benchmark::kMillisecond);

void BM_DerivePaper11Multibody(benchmark::State& state) {
  const auto model = multibody();
  if (!model) return state.SkipWithError("multibody plugin not built in");
  const auto set =
      load_motion_set(std::filesystem::path(RUNSAFE_SOURCE_DIR) / "motion_sets/paper11.yaml");
  // the shipped records (paths relative to the manifest), as the shipped multibody editions
  const auto prepared =
      prepare_motion_set(set, {}, std::filesystem::path(RUNSAFE_SOURCE_DIR) / "ground_classes");
  std::vector<Motion> motions;
  std::vector<std::string> labels;
  for (const auto& m : prepared.motions) {
    motions.push_back(m.motion);
    labels.push_back(m.entry.label);
  }
  DeriveOptions o;
  o.si.normalisation = SiNormalisation::per_range;
  o.threads = static_cast<unsigned>(state.range(0));
  // the search of the shipped multibody editions (their provenance.command)
  o.search.max_jump = 3.0;
  o.search.rel_tol = 2e-3;
  o.search.probe_above = {1.05, 1.2};
  o.governing = vehicle_governing_fn(model);
  const VehicleRatioFn ratio = vehicle_ratio_fn(model);
  // range(1) = 1: the vehicle runs batched (range(2) > 0: that many searches per thread) in SIMD lanes (MultibodyModel::run_batch, the
  // automatic lane path) through DeriveOptions::vehicle_batch, the same car as the plugin's
  const bool batched = state.range(1) == 1;
  static const std::unique_ptr<MultibodyModel> direct =
      make_multibody_model("{}", std::string(RUNSAFE_SOURCE_DIR) + "/vehicles");
  if (batched) {
    if (state.range(2) > 0) o.batch_searches = static_cast<unsigned>(state.range(2));
    o.vehicle_batch = [](std::span<const VehicleBatchRun> runs, std::span<VehicleBatchResult> out) {
      std::vector<MultibodyBatchRun> b;
      b.reserve(runs.size());
      for (const auto& r : runs) b.push_back({r.acceleration, r.stop_at_ratio, -1, r.dt});
      const std::vector<MultibodyRun> res = direct->run_batch(b, 0.0);
      for (std::size_t i = 0; i < res.size(); ++i) out[i] = {res[i].result.max_ratio, res[i].result.governing};
    };
    state.SetLabel(fmt::format("batched, lane path {}, {} searches per thread", mb_lane_path_name(mb_resolved_lane_path()),
                               o.batch_searches));
  } else {
    state.SetLabel("one at a time");
  }
  Derivation d;
  for (auto _ : state) {
    d = derive_limits(motions, labels, ratio, o);
    benchmark::DoNotOptimize(d.envelope.data());
  }
  // the batched derivation against the one-at-a-time one run before it in this process
  static std::vector<DerivePoint> reference;
  if (!batched) reference = d.points;
  if (batched && reference.size() == d.points.size()) {
    std::size_t differ = 0;
    for (std::size_t i = 0; i < d.points.size(); ++i)
      differ += d.points[i].k != reference[i].k || d.points[i].governing != reference[i].governing ||
                d.points[i].vehicle_runs != reference[i].vehicle_runs;
    state.counters["points_differing"] = static_cast<double>(differ);
  }
  state.counters["motions"] = static_cast<double>(motions.size());
  state.counters["vehicle_runs"] = static_cast<double>(d.vehicle_runs);
  state.counters["cpu_structure_s"] = d.timing.structure_s;
  state.counters["cpu_si_s"] = d.timing.si_s;
  state.counters["cpu_vehicle_s"] = d.timing.vehicle_s;
  state.counters["wall_s"] = d.timing.wall_s;
  state.counters["mean_cov_si"] = d.mean_si_cov;
  state.counters["mean_cov_pv"] = d.mean_pv_cov;
}
BENCHMARK(BM_DerivePaper11Multibody)
    ->Args({2, 0, 0})
    ->Args({2, 1, 0})
    ->Args({2, 1, 32})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
