// Oscillator-bank throughput: a 241-period bank (0.1–2.5 s, h = 0.05) stepped over a 30,000-point
// record and over the JMA Kobe NS record, against a plain scalar loop measured in the same run and
// against the core's multiply-add ceiling (bench_fma_peak.hpp, measured in the same process):
// `of_ceiling` is the fraction of that ceiling each kernel figure reaches. BM_FmaPeak and BM_Clock
// report the ceiling's two ingredients as benchmarks of their own (with repetitions, medians).
// Also: each instruction-set path forced (they return the same bits; this is what each costs),
// and the scaling in record length (2,500 … 1,000,000 points) and in the number of periods.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <filesystem>
#include <random>
#include <span>

#include "bench_fma_peak.hpp"
#include "runsafe/plain_text.hpp"
#include "runsafe/sdof.hpp"
#include "runsafe/si.hpp"
#include "runsafe/spectrum.hpp"

#include <fmt/format.h>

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

// Oscillator-steps per second against the ceiling of the path that ran (its FMA width, measured
// in this process): `of_ceiling` in the plain-update accounting (8 lanes per step; 10 with the
// absolute-acceleration peak), `of_bound` against the lanes the shifted form executes (7 for one
// of SD, SV; 8 for both; 10 with SA). The label names the path and the ceiling divided by.
enum Peaks : unsigned { kSd = 1, kSv = 2, kSa = 4 };
void report(benchmark::State& st, std::size_t n, unsigned peaks = kSd, std::size_t periods = 0,
            KernelPath path = KernelPath::automatic, const std::string& label = "") {
  const double steps = static_cast<double>((periods ? periods : grid().size()) * (n - 1));
  st.counters["osc_steps_per_s"] =
      benchmark::Counter(steps, benchmark::Counter::kIsIterationInvariantRate);
  if (path == KernelPath::automatic) path = resolved_kernel_path();
  const bench::FmaPeak& f = bench::process_fma_peak(path);
  const bool acc = (peaks & kSa) != 0;
  const double lanes = acc ? 10.0 : (peaks == (kSd | kSv) ? 8.0 : 7.0);
  if (f.fma_lanes_per_s > 0) {
    st.counters["of_ceiling"] = benchmark::Counter(
        steps / f.ceiling(acc), benchmark::Counter::kIsIterationInvariantRate);
    st.counters["of_bound"] = benchmark::Counter(
        steps / f.bound(lanes), benchmark::Counter::kIsIterationInvariantRate);
  }
  st.SetLabel(fmt::format("{}{} path {}, ceiling {:.2f} G steps/s ({}-bit FMA {:.1f} GFLOP/s, "
                          "{:.2f} GHz; {:g}-lane bound {:.2f})",
                          label, label.empty() ? "" : ";", kernel_path_name(path),
                          f.ceiling(acc) * 1e-9, f.vector_bits, f.gflops(), f.ghz, lanes,
                          f.bound(lanes) * 1e-9));
}

// ---- The ceiling --------------------------------------------------------------------------------

void BM_Clock(benchmark::State& st) {  // dependent integer adds: one per cycle
  for (auto _ : st) benchmark::DoNotOptimize(bench::add_chain(1000));
  st.counters["GHz"] = benchmark::Counter(1e6 * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

// Independent FMA chains at the width of the path in use (RUNSAFE_KERNEL_PATH or the widest).
void BM_FmaPeak(benchmark::State& st) {
#if defined(__x86_64__)
  const KernelPath path = resolved_kernel_path();
  const int bits = bench::path_vector_bits(path);
  const bool ok = bits == 512 ? __builtin_cpu_supports("avx512f")
                  : bits == 256 ? __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")
                                : __builtin_cpu_supports("fma");
  if (!ok) return st.SkipWithError("no FMA instructions of that width on this CPU");
  const double lanes = bits == 512 ? 24.0 * 8 : bits == 256 ? 12.0 * 4 : 12.0;
  for (auto _ : st)
    benchmark::DoNotOptimize(bits == 512   ? bench::fma_chains_512(10000)
                             : bits == 256 ? bench::fma_chains_256(10000)
                                           : bench::fma_chains_64(10000));
  const double per_iter = 10000 * lanes;
  st.counters["GFLOPs"] =
      benchmark::Counter(2 * per_iter * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  // The ceilings this implies for the bank: 8 lanes per oscillator-step (plain update), 7 (the
  // shifted form, one peak), 10 with the acceleration.
  st.counters["ceiling_G_steps"] =
      benchmark::Counter(per_iter / 8 * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  st.counters["bound7_G_steps"] =
      benchmark::Counter(per_iter / 7 * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  st.counters["ceiling_G_steps_acc"] =
      benchmark::Counter(per_iter / 10 * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  st.SetLabel(fmt::format("{}-bit, path {}", bits, kernel_path_name(path)));
#else
  st.SkipWithError("x86-64 only");
#endif
}

void BM_ScalarLoop_30k(benchmark::State& st) {
  const auto& a = record30k();
  std::vector<double> sd(grid().size());
  for (auto _ : st) {
    scalar_spectrum(a, 0.01, sd);
    benchmark::DoNotOptimize(sd.data());
  }
  report(st, a.size(), kSd, 0, KernelPath::scalar, "plain loop, not the kernel");
}

void BM_Bank_30k(benchmark::State& st) {
  const auto& a = record30k();
  const OscillatorBank bank(grid(), 0.05, 0.01);
  std::vector<double> d(grid().size()), v(d.size()), s(d.size());
  for (auto _ : st) {
    bank.peaks(a, d, v, s);
    benchmark::DoNotOptimize(d.data());
  }
  report(st, a.size(), kSd | kSv | kSa);
}

void BM_BankWithSetup_30k(benchmark::State& st) {  // includes computing the 241 coefficient sets
  const auto& a = record30k();
  std::vector<double> d(grid().size()), v(d.size()), s(d.size());
  for (auto _ : st) {
    const OscillatorBank bank(grid(), 0.05, 0.01);
    bank.peaks(a, d, v, s);
    benchmark::DoNotOptimize(d.data());
  }
  report(st, a.size(), kSd | kSv | kSa);
}

void BM_ScalarLoop_KobeNS(benchmark::State& st) {
  const auto* a = kobe();
  if (!a) return st.SkipWithError("data/records/kobe1995_jma_kobe_ns/kob.ns not found");
  std::vector<double> sd(grid().size());
  for (auto _ : st) {
    scalar_spectrum(*a, 0.02, sd);
    benchmark::DoNotOptimize(sd.data());
  }
  report(st, a->size(), kSd, 0, KernelPath::scalar, "plain loop, not the kernel");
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
  report(st, a->size(), kSd | kSv | kSa);
}

void BM_BankSdOnly_KobeNS(benchmark::State& st) {
  const auto* a = kobe();
  if (!a) return st.SkipWithError("data/records/kobe1995_jma_kobe_ns/kob.ns not found");
  const OscillatorBank bank(grid(), 0.05, 0.02);
  std::vector<double> d(grid().size());
  for (auto _ : st) {
    bank.peaks(*a, d, {}, {});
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

void BM_BankSvOnly_30k(benchmark::State& st) {  // the JR SI path: velocity peaks only
  const auto& a = record30k();
  const OscillatorBank bank(grid(), 0.05, 0.01);
  std::vector<double> v(grid().size());
  for (auto _ : st) {
    bank.peaks(a, {}, v, {});
    benchmark::DoNotOptimize(v.data());
  }
  report(st, a.size(), kSv);
}

// Each instruction-set path forced: arg 0 = scalar, 1 = x86-64-v3, 2 = x86-64-v4; arg 1: 0 = SD
// only (the PSV-SI path), 1 = all three peaks (spectra), 2 = SV only (the SV-SI path).
void BM_BankPath_30k(benchmark::State& st) {
  const KernelPath p = st.range(0) == 0   ? KernelPath::scalar
                       : st.range(0) == 1 ? KernelPath::x86_64_v3
                                          : KernelPath::x86_64_v4;
  const auto sup = supported_kernel_paths();
  if (std::find(sup.begin(), sup.end(), p) == sup.end())
    return st.SkipWithError("path not supported by this CPU");
  const unsigned peaks = st.range(1) == 0 ? kSd : st.range(1) == 1 ? kSd | kSv | kSa : kSv;
  const auto& a = record30k();
  const OscillatorBank bank(grid(), 0.05, 0.01);
  std::vector<double> d(grid().size()), v(d.size()), s(d.size());
  const auto want = [](std::vector<double>& x, bool w) {
    return w ? std::span<double>(x) : std::span<double>();
  };
  for (auto _ : st) {
    bank.peaks(a, want(d, peaks & kSd), want(v, peaks & kSv), want(s, peaks & kSa), p);
    benchmark::DoNotOptimize(d.data());
    benchmark::DoNotOptimize(v.data());
  }
  report(st, a.size(), peaks, 0, p,
         peaks == kSd ? "SD only" : peaks == kSv ? "SV only" : "all peaks");
}

// Scaling in record length: SD peaks of the 241-period bank over 2,500 … 1,000,000 points.
void BM_BankSdOnly_Length(benchmark::State& st) {
  const auto n = static_cast<std::size_t>(st.range(0));
  const auto a = synthetic(n);
  const OscillatorBank bank(grid(), 0.05, 0.01);
  std::vector<double> d(grid().size());
  for (auto _ : st) {
    bank.peaks(a, d, {}, {});
    benchmark::DoNotOptimize(d.data());
  }
  report(st, n);
}

// Scaling in the number of periods: 8 … 1,024 periods spread over 0.05–5 s, 30,000 points.
void BM_BankSdOnly_Periods(benchmark::State& st) {
  const auto m = static_cast<std::size_t>(st.range(0));
  std::vector<double> p(m);
  for (std::size_t k = 0; k < m; ++k)
    p[k] = 0.05 + (5.0 - 0.05) * static_cast<double>(k) / static_cast<double>(std::max<std::size_t>(m - 1, 1));
  const auto& a = record30k();
  const OscillatorBank bank(p, 0.05, 0.01);
  std::vector<double> d(m);
  for (auto _ : st) {
    bank.peaks(a, d, {}, {});
    benchmark::DoNotOptimize(d.data());
  }
  report(st, a.size(), kSd, m);
}

void BM_FullSI_30k(benchmark::State& st) {  // one complete SI from samples, bank setup included
  const Motion m(record30k(), 0.01);
  for (auto _ : st) benchmark::DoNotOptimize(spectral_intensity(m, housner_si(0.05)).value_si);
}

}  // namespace

BENCHMARK(BM_Clock);
BENCHMARK(BM_FmaPeak);
BENCHMARK(BM_ScalarLoop_30k)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Bank_30k)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BankWithSetup_30k)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScalarLoop_KobeNS)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Bank_KobeNS)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BankSdOnly_30k)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BankSdOnly_KobeNS)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BankSvOnly_30k)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BankPath_30k)->ArgsProduct({{0, 1, 2}, {0, 1, 2}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BankSdOnly_Length)
    ->Arg(2500)->Arg(10000)->Arg(40000)->Arg(160000)->Arg(640000)->Arg(1000000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BankSdOnly_Periods)
    ->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Arg(128)->Arg(241)->Arg(512)->Arg(1024)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FullSI_30k)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
