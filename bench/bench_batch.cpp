// Batch throughput: 100,000 rows with 1,000 distinct T_eq values (one shipped class with L1 design
// motions, the default edition), after the response curves are computed (target > 50,000 rows/s).
// Each iteration parses the CSV text, assesses every row and renders its CSV and JSON line.
//   BM_Batch_WarmEngine: a new BatchRunner per iteration (the engine's response cache is warm,
//                        so 1,000 full assessments with traces + 99,000 reused verdicts).
//   BM_Batch_WarmEngine_NoOutput: the same without rendering the output lines.
//   BM_Batch_ParseOnly:  the CSV parse alone.
//
//   cmake --build build --target bench_batch && build/bench/bench_batch
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cstdio>

#include "runsafe/batch.hpp"
#include "runsafe/ground.hpp"

namespace {

using namespace runsafe;

constexpr std::size_t kRows = 100000, kDistinct = 1000;

struct Setup {
  std::unique_ptr<Engine> engine;
  std::string csv;
  std::string why;
};

Setup& setup() {
  static Setup s = [] {
    Setup x;
    try {
      EngineOptions o;
      o.plugin_sources = PluginSources::builtin_only;
      x.engine = std::make_unique<Engine>(o);
      std::string cls;
      if (const GroundCatalog* g = x.engine->ground())
        for (const auto& c : g->classes())
          if (!c.level("L1").motions.empty()) {
            cls = c.id;
            break;
          }
      if (cls.empty()) throw std::runtime_error("no shipped ground class has L1 design motions yet");
      const Edition& e = x.engine->editions().at(x.engine->editions().default_edition());
      x.csv = "id,T_eq,ground_class,level,edition\n";
      for (std::size_t i = 0; i < kRows; ++i) {
        // 1,000 distinct periods spread over the edition's validity range.
        const std::size_t k = (i * 7919) % kDistinct;
        const double teq = e.teq_min + (e.teq_max - e.teq_min) * static_cast<double>(k) / (kDistinct - 1);
        x.csv += fmt::format("S{},{},{},L1,{}\n", i, teq, cls, e.id);
      }
      // Compute the responses once (what "after the response curves are computed" means).
      BatchRunner warm(*x.engine);
      warm.run(parse_batch_csv(x.csv), {});
    } catch (const std::exception& e) {
      x.why = e.what();
    }
    return x;
  }();
  return s;
}

void BM_Batch_WarmEngine(benchmark::State& state) {
  Setup& s = setup();
  if (!s.why.empty()) {
    state.SkipWithError(s.why.c_str());
    return;
  }
  // Output as the CLI writes it: lines gathered in a 1 MB buffer, written with fwrite (to
  // /dev/null here, so the disk is not measured).
  std::FILE* sink = std::fopen("/dev/null", "wb");
  std::size_t bytes = 0;
  for (auto _ : state) {
    const BatchInput in = parse_batch_csv(s.csv);
    BatchRunner runner(*s.engine);
    std::string csv, jsonl;
    csv.reserve(2u << 20);
    jsonl.reserve(2u << 20);
    bytes = 0;
    auto flush = [&](std::string& b) {
      bytes += b.size();
      std::fwrite(b.data(), 1, b.size(), sink);
      b.clear();
    };
    const BatchSummary sum = runner.run(in, [&](const BatchResult& r) {
      append_batch_csv_line(csv, r);
      append_batch_json_line(jsonl, r);
      if (csv.size() >= (1u << 20)) flush(csv);
      if (jsonl.size() >= (1u << 20)) flush(jsonl);
    });
    flush(csv);
    flush(jsonl);
    benchmark::DoNotOptimize(sum.pass);
  }
  if (sink) std::fclose(sink);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kRows));
  state.counters["output_MB"] = static_cast<double>(bytes) / 1e6;
}

// The same without rendering the output lines (what the assessment part costs).
void BM_Batch_WarmEngine_NoOutput(benchmark::State& state) {
  Setup& s = setup();
  if (!s.why.empty()) {
    state.SkipWithError(s.why.c_str());
    return;
  }
  for (auto _ : state) {
    const BatchInput in = parse_batch_csv(s.csv);
    BatchRunner runner(*s.engine);
    const BatchSummary sum = runner.run(in, [](const BatchResult&) {});
    benchmark::DoNotOptimize(sum.pass);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kRows));
}

void BM_Batch_ParseOnly(benchmark::State& state) {
  Setup& s = setup();
  if (!s.why.empty()) {
    state.SkipWithError(s.why.c_str());
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(parse_batch_csv(s.csv).rows.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kRows));
}

}  // namespace

BENCHMARK(BM_Batch_WarmEngine)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Batch_WarmEngine_NoOutput)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Batch_ParseOnly)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
