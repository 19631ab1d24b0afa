// Full derivation of SI_L and PV_L (the paper's Fig. 6): the paper11 motion set (whatever of it is
// available: 8 records from ../shared plus the shipped design motions) × 49 T_eq (0.1–2.5 s), the
// rigid-rocking vehicle through the built-in plugin registry, 2 threads. One derivation yields
// both indices (SI_L = k·SI, PV_L = k·PV with the same k). Counters: vehicle simulations and the
// thread-CPU split between structure response (+ high-pass), SI/PV and vehicle simulation.
//   build-h5/bench/bench_derive --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <filesystem>

#include "runsafe/derive.hpp"
#include "runsafe/derive_job.hpp"
#include "runsafe/plugin.hpp"
#include "runsafe/vehicle_api.hpp"

using namespace runsafe;

namespace {

void BM_DerivePaper11(benchmark::State& state) {
  // the shipped set and its shipped records (paths relative to the motion-set file)
  const auto set = load_motion_set(std::filesystem::path(RUNSAFE_SOURCE_DIR) / "motion_sets/paper11.yaml");
  const auto prepared =
      prepare_motion_set(set, {}, std::filesystem::path(RUNSAFE_SOURCE_DIR) / "ground_classes");
  std::vector<Motion> motions;
  std::vector<std::string> labels;
  for (const auto& m : prepared.motions) {
    motions.push_back(m.motion);
    labels.push_back(m.entry.label);
  }
  PluginRegistry reg;
  reg.add_builtins();
  const Plugin* p = reg.find("rigid-rocking", "vehicle");
  if (!p) {
    state.SkipWithError("rigid-rocking plugin not built in");
    return;
  }
  const std::shared_ptr<const VehicleModel> model = p->create_vehicle("{}");
  DeriveOptions o;
  o.si.normalisation = SiNormalisation::per_range;
  o.threads = static_cast<unsigned>(state.range(0));
  for (const auto& q : model->parameters())
    if (q.name == "onset_acceleration") o.search.quiet_acceleration = q.value;
  const VehicleRatioFn ratio = vehicle_ratio_fn(model);
  Derivation d;
  for (auto _ : state) {
    d = derive_limits(motions, labels, ratio, o);
    benchmark::DoNotOptimize(d.envelope.data());
  }
  state.counters["motions"] = static_cast<double>(motions.size());
  state.counters["teq"] = static_cast<double>(d.teq.size());
  state.counters["vehicle_runs"] = static_cast<double>(d.vehicle_runs);
  state.counters["cpu_structure_s"] = d.timing.structure_s;
  state.counters["cpu_si_pv_s"] = d.timing.si_s;
  state.counters["cpu_vehicle_s"] = d.timing.vehicle_s;
  state.counters["mean_cov_si"] = d.mean_si_cov;
  state.counters["mean_cov_pv"] = d.mean_pv_cov;
}
BENCHMARK(BM_DerivePaper11)->Arg(2)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
