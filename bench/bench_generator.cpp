// Spectrum-compatible generator: one motion (G3 L1) and the full shipped set (G0–G5 × L1, L2-II ×
// 3 motions = 36) generated in-process with the shipped seeds, as `ground_classes/regenerate.sh`
// does through the CLI. The budget for the full set is 30 s.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "runsafe/generator.hpp"
#include "runsafe/ground.hpp"

using namespace runsafe;

namespace {

const GroundCatalog& catalog() {
  static const GroundCatalog c =
      GroundCatalog::load(std::filesystem::path(RUNSAFE_SOURCE_DIR) / "ground_classes");
  return c;
}

void BM_OneMotion_G3_L1(benchmark::State& st) {
  const auto& l = catalog().at("G3").level("L1");
  GeneratorSettings s;
  s.envelope = default_envelope(l.id);
  for (auto _ : st) benchmark::DoNotOptimize(generate_motion(l.target, s, l.seed, 0));
}
BENCHMARK(BM_OneMotion_G3_L1)->Unit(benchmark::kMillisecond);

void BM_FullShippedSet_36(benchmark::State& st) {
  int n = 0;
  for (auto _ : st) {
    for (const auto& g : catalog().classes())
      for (const auto& l : g.levels) {
        GeneratorSettings s;
        s.envelope = default_envelope(l.id);
        for (std::size_t i = 0; i < 3; ++i) {
          benchmark::DoNotOptimize(generate_motion(l.target, s, l.seed, i));
          ++n;
        }
      }
  }
  st.counters["motions"] = static_cast<double>(n) / static_cast<double>(st.iterations());
}
BENCHMARK(BM_FullShippedSet_36)->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
