// Oscillator-bank throughput: a 241-period bank (0.1–2.5 s, h = 0.05) stepped over a 30,000-point
// record and over the JMA Kobe NS record, against a plain scalar loop measured in the same run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "runsafe/plain_text.hpp"
#include "runsafe/sdof.hpp"
#include "runsafe/si.hpp"
#include "runsafe/spectrum.hpp"

using namespace runsafe;

namespace {

std::vector<double> synthetic(std::size_t n) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> d(0.0, 1.0);
  std::vector<double> a(n);
  for (auto& x : a) x = d(rng);
  return a;
}

const std::vector<double>& record30k() {
  static const auto a = synthetic(30000);
  return a;
}

const std::vector<double>* kobe() {
  static std::vector<double> a;
  static bool tried = false;
  if (!tried) {
    tried = true;
    const std::filesystem::path p =
        std::filesystem::path(RUNSAFE_SOURCE_DIR) / "data/records/kobe1995_jma_kobe_ns/kob.ns";
    if (std::filesystem::exists(p)) {
      const Motion m = read_plain_text(p, {});
      a.assign(m.samples().begin(), m.samples().end());
    }
  }
  return a.empty() ? nullptr : &a;
}

const std::vector<double>& grid() {
  static const auto p = period_grid(0.1, 2.5, 0.01);
  return p;
}

// The baseline: one oscillator at a time, scalar recurrence, the same exact coefficients.
void scalar_spectrum(const std::vector<double>& a, double dt, std::vector<double>& sd) {
  const auto& p = grid();
  for (std::size_t k = 0; k < p.size(); ++k) {
    const SdofCoefficients c = sdof_coefficients(p[k], 0.05, dt);
    double u = 0, v = 0, m = 0;
    for (std::size_t i = 0; i + 1 < a.size(); ++i) {
      const double un = c.a11 * u + c.a12 * v + c.b0u * a[i] + c.b1u * a[i + 1];
      const double vn = c.a21 * u + c.a22 * v + c.b0v * a[i] + c.b1v * a[i + 1];
      u = un;
      v = vn;
      m = std::max(m, std::abs(u));
    }
    sd[k] = m;
  }
}

void report(benchmark::State& st, std::size_t n) {
  st.counters["osc_steps_per_s"] = benchmark::Counter(
      static_cast<double>(grid().size() * (n - 1)), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ScalarLoop_30k(benchmark::State& st) {
  const auto& a = record30k();
  std::vector<double> sd(grid().size());
  for (auto _ : st) {
    scalar_spectrum(a, 0.01, sd);
    benchmark::DoNotOptimize(sd.data());
  }
  report(st, a.size());
}

void BM_Bank_30k(benchmark::State& st) {
  const auto& a = record30k();
  const OscillatorBank bank(grid(), 0.05, 0.01);
  std::vector<double> d(grid().size()), v(d.size()), s(d.size());
  for (auto _ : st) {
    bank.peaks(a, d, v, s);
    benchmark::DoNotOptimize(d.data());
  }
  report(st, a.size());
}

void BM_BankWithSetup_30k(benchmark::State& st) {  // includes computing the 241 coefficient sets
  const auto& a = record30k();
  std::vector<double> d(grid().size()), v(d.size()), s(d.size());
  for (auto _ : st) {
    const OscillatorBank bank(grid(), 0.05, 0.01);
    bank.peaks(a, d, v, s);
    benchmark::DoNotOptimize(d.data());
  }
  report(st, a.size());
}

void BM_ScalarLoop_KobeNS(benchmark::State& st) {
  const auto* a = kobe();
  if (!a) return st.SkipWithError("data/records/kobe1995_jma_kobe_ns/kob.ns not found");
  std::vector<double> sd(grid().size());
  for (auto _ : st) {
    scalar_spectrum(*a, 0.02, sd);
    benchmark::DoNotOptimize(sd.data());
  }
  report(st, a->size());
}

void BM_Bank_KobeNS(benchmark::State& st) {
  const auto* a = kobe();
  if (!a) return st.SkipWithError("data/records/kobe1995_jma_kobe_ns/kob.ns not found");
  const OscillatorBank bank(grid(), 0.05, 0.02);
  std::vector<double> d(grid().size()), v(d.size()), s(d.size());
  for (auto _ : st) {
    bank.peaks(*a, d, v, s);
    benchmark::DoNotOptimize(d.data());
  }
  report(st, a->size());
}

void BM_BankSdOnly_30k(benchmark::State& st) {  // the SI (PSV) path: displacement peaks only
  const auto& a = record30k();
  const OscillatorBank bank(grid(), 0.05, 0.01);
  std::vector<double> d(grid().size());
  for (auto _ : st) {
    bank.peaks(a, d, {}, {});
    benchmark::DoNotOptimize(d.data());
  }
  report(st, a.size());
}

void BM_FullSI_30k(benchmark::State& st) {  // one complete SI from samples, bank setup included
  const Motion m(record30k(), 0.01);
  for (auto _ : st) benchmark::DoNotOptimize(spectral_intensity(m, housner_si(0.05)).value_si);
}

}  // namespace

BENCHMARK(BM_ScalarLoop_30k)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Bank_30k)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BankWithSetup_30k)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScalarLoop_KobeNS)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Bank_KobeNS)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BankSdOnly_30k)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FullSI_30k)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
