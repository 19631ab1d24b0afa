#include "runsafe/sdof.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <numbers>
#include <string>
#include <string_view>
#include <unsupported/Eigen/MatrixFunctions>

#include "runsafe/error.hpp"
#include "sdof_internal.hpp"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace runsafe {

SdofCoefficients sdof_coefficients(double period, double damping, double dt) {
  if (!std::isfinite(period) || period <= 0.0)
    throw Error(fmt::format("oscillator period must be a finite number > 0 s, got {}", period));
  if (!std::isfinite(damping) || damping < 0.0)
    throw Error(fmt::format("damping ratio must be a finite number >= 0, got {}", damping));
  if (!std::isfinite(dt) || dt <= 0.0)
    throw Error(fmt::format("time step must be a finite number > 0 s, got {}", dt));

  const double w = 2.0 * std::numbers::pi / period;
  const double theta = w * dt;
  // Non-dimensional state y = (ω u, u̇) makes the matrix balanced for any ω dt, so the Padé
  // exponential is accurate to rounding. exp([[Z, b, 0], [0, 0, 1], [0, 0, 0]]) holds
  // e^Z, φ₁(Z) b and φ₂(Z) b, the exact weights of a linearly varying force over the step.
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 1) = theta;
  m(1, 0) = -theta;
  m(1, 1) = -2.0 * damping * theta;
  m(1, 2) = 1.0;  // b = (0, 1): the force per unit mass enters the velocity equation
  m(2, 3) = 1.0;
  const Eigen::Matrix4d e = m.exp();

  SdofCoefficients c{};
  c.omega = w;
  c.damping = damping;
  c.a11 = e(0, 0);
  c.a12 = e(0, 1) / w;
  c.a21 = e(1, 0) * w;
  c.a22 = e(1, 1);
  // Force f = −a_g; x₁ = Φx₀ + dt(φ₁b − φ₂b) f₀ + dt φ₂b f₁.
  const double g1u = e(0, 2), g1v = e(1, 2), g2u = e(0, 3), g2v = e(1, 3);
  c.b0u = -dt * (g1u - g2u) / w;
  c.b1u = -dt * g2u / w;
  c.b0v = -dt * (g1v - g2v);
  c.b1v = -dt * g2v;
  return c;
}

namespace {

// Coefficient slots of one oscillator (structure-of-arrays in the bank, one array per slot).
// Φ; the forcing weights of the shifted state (ΦΓ₁ + Γ₀); Γ₁; ω²; 2hω (sdof_kernel.inc).
enum Coef { A11, A12, A21, A22, FU, FV, B1U, B1V, W2, CV, kCoefs };

// Which peaks a caller needs: fewer peaks, fewer operations per step.
enum Want : unsigned { kWantU = 1, kWantV = 2, kWantA = 4 };

// One bank evaluation: the record, the coefficients, where the peaks go (null: not wanted).
struct BankJob {
  const double* a;
  std::size_t n;
  const double* const* cf;
  std::size_t m;  // real oscillators (the arrays are padded beyond)
  unsigned want;
  double* du;
  double* dv;
  double* da;
  bool overflow = false;
};

// ---- The paths. Each one includes the same loop text (sdof_kernel.inc). ----------------------

namespace scalar {
struct Ops {
  using V = double;
  static constexpr std::size_t L = 1;
  static V zero() { return 0.0; }
  static V load(const double* p) { return *p; }
  static void store(double* p, V x) { *p = x; }
  static V set1(double x) { return x; }
  static V fma(V a, V b, V c) { return std::fma(a, b, c); }
  static V mul(V a, V b) { return a * b; }
  static V neg(V x) { return -x; }
  static V absmax(V p, V x) { return std::max(p, std::abs(x)); }
  // Blocking (sdof_kernel.inc, bank_run): 3 oscillators for one peak, 2 for more.
  template <unsigned W>
  static constexpr std::size_t block() { return (W == kWantU || W == kWantV) ? 3 : 2; }
  static constexpr std::size_t kMaxTail = 6;
  template <unsigned W>
  static constexpr bool packed() { return false; }
};
#include "sdof_kernel.inc"
}  // namespace scalar

// RUNSAFE_SCALAR_ONLY leaves the vector paths out (the fuzz build: the parsers are its target, and
// the instrumented vector code is the slowest file of the tree to compile).
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(RUNSAFE_SCALAR_ONLY)
#define RUNSAFE_HAVE_X86_PATHS 1
// Vector-typed helpers are internal and always inlined, so the psABI note GCC emits for them
// (passing AVX vectors without AVX enabled by default) does not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

// A region of functions compiled for one instruction set. GCC takes a target for a region with
// push_options; clang ignores that pragma and needs its own region attribute (it also applies it
// to the loop's lambdas, which are functions too).
#define RUNSAFE_PRAGMA(x) _Pragma(#x)
#if defined(__clang__)
#define RUNSAFE_TARGET_BEGIN(isa) \
  RUNSAFE_PRAGMA(clang attribute push(__attribute__((target(isa))), apply_to = function))
#define RUNSAFE_TARGET_END RUNSAFE_PRAGMA(clang attribute pop)
#else
#define RUNSAFE_TARGET_BEGIN(isa) RUNSAFE_PRAGMA(GCC push_options) RUNSAFE_PRAGMA(GCC target(isa))
#define RUNSAFE_TARGET_END RUNSAFE_PRAGMA(GCC pop_options)
#endif

// x86-64-v3: AVX2 + FMA, 16 registers. Two paths: the 4-lane vector path and the scalar path's
// hardware-FMA variant.
RUNSAFE_TARGET_BEGIN("avx2,fma,bmi,bmi2,lzcnt,movbe,popcnt,f16c")
namespace v3 {
struct Ops {
  using V = __m256d;
  static constexpr std::size_t L = 4;
  static V zero() { return _mm256_setzero_pd(); }
  static V load(const double* p) { return _mm256_loadu_pd(p); }
  static void store(double* p, V x) { _mm256_storeu_pd(p, x); }
  static V set1(double x) { return _mm256_set1_pd(x); }
  static V fma(V a, V b, V c) { return _mm256_fmadd_pd(a, b, c); }
  static V mul(V a, V b) { return _mm256_mul_pd(a, b); }
  static V neg(V x) { return _mm256_xor_pd(x, _mm256_set1_pd(-0.0)); }
  // |x| by clearing the sign bit; max of two non-negative finite values is exact on any path.
  static V absmax(V p, V x) { return _mm256_max_pd(p, _mm256_andnot_pd(_mm256_set1_pd(-0.0), x)); }
  // 16 ymm registers. One peak (u or u̇; 7 lanes): 3 vectors, the most whose state and peaks stay
  // in registers with the forcing broadcast (4 spill the state); the acceleration peak alone (3
  // live vectors per block): 3; two or three peaks: 2 (3 spill). With the loop's chain-first
  // order that is 0.95 of the 7-lane bound for one peak and 0.93 of the 10-lane bound for all
  // three on a Zen 5 core (0.86 and 0.79 in the earlier peaks-first order). Blocks of 4 or more
  // spill, so the rest of the bank is at most one block of 3.
  template <unsigned W>
  static constexpr std::size_t block() {
    return (W == kWantU || W == kWantV || W == kWantA) ? 3 : 2;
  }
  static constexpr std::size_t kMaxTail = 3;
  template <unsigned W>
  static constexpr bool packed() { return false; }
};
#include "sdof_kernel.inc"
}  // namespace v3

// The scalar path with the CPU's own FMA instruction (one lane per instruction, 16 xmm
// registers) instead of a call to libm's fma() per operation; both
// round exactly once, so they agree to the bit with each other and with the vector paths. The
// scalar path runs it whenever the CPU has AVX2 and FMA (this region's target). GCC's
// auto-vectorisation is off from here to the region's end: this is the one-lane path, its ceiling
// one lane per FMA.
#if !defined(__clang__)
#pragma GCC optimize("no-tree-vectorize", "no-tree-slp-vectorize")
#endif
namespace scalar_fma {
struct Ops {
  using V = double;
  static constexpr std::size_t L = 1;
  static V zero() { return 0.0; }
  static V load(const double* p) { return *p; }
  static void store(double* p, V x) { *p = x; }
  static V set1(double x) { return x; }
  static V fma(V a, V b, V c) { return __builtin_fma(a, b, c); }
  static V mul(V a, V b) { return a * b; }
  static V neg(V x) { return -x; }
  static V absmax(V p, V x) { return std::max(p, std::abs(x)); }
  // 3 oscillators a block; 2 for all three peaks. The u̇ peaks alone and all three peaks run in
  // bank_block_packed (below): 0.92 of the 7-lane bound and 0.97 of the 10-lane bound, against
  // 0.82-0.83 (blocks of 3) and 0.82-0.84 (the best of blocks of 2-6) in bank_block. The u
  // peaks alone, the acceleration alone and the other sets measured as fast or faster in
  // bank_block; u and u̇ together stay at 0.82 (0.73-0.80 packed; no caller asks for that set).
  // Zen 5 core, each against the FMA probe in the same process.
  template <unsigned W>
  static constexpr std::size_t block() {
    return W == (kWantU | kWantV | kWantA) ? 2 : 3;
  }
  template <unsigned W>
  static constexpr bool packed() {
    return W == kWantV || W == (kWantU | kWantV | kWantA);
  }
  static constexpr std::size_t kMaxTail = 3;
};
#include "sdof_kernel.inc"

// Peaks on the one-lane path, packed. bank_block keeps the state and each wanted peak of every
// oscillator in a register of its own; on 16 registers that spills (all three peaks: 5 values an
// oscillator, 0.84 of the bound at best, with 5 oscillators and 24 stack operands a trip), and
// this core loads at most about 2 floating-point operands a cycle, what the FMAs of an
// oscillator-step already take from memory, so every spilled operand costs FMA time. Here the
// multiply-adds stay one lane each, exactly bank_block's operations in its order, but the
// wanted peaks of the block are updated two at a time: one mask and one 2-lane max for each
// pair, half the registers. The pairs: |u| with |u̇| of one oscillator, then the acceleration
// peaks of neighbouring oscillators (measured faster than mixing the kinds).
template <unsigned W, std::size_t NV>
void bank_block_packed(const double* __restrict a, std::size_t n,
                       const double* const* __restrict cf, std::size_t off,
                       double* __restrict out) {
  using P = __m128d;  // one-lane values in the low lane; peaks in both lanes
  constexpr bool wu = (W & kWantU) != 0, wv = (W & kWantV) != 0, wa = (W & kWantA) != 0;
  constexpr std::size_t NUV = std::size_t{wu} + wv;  // wanted peaks of u, u̇ per oscillator
  constexpr std::size_t NW = NUV + wa;                // all wanted peaks per oscillator
  constexpr std::size_t NP = (NW * NV + 1) / 2;       // packed peak registers
  // Where peak s (0: u, 1: u̇, 2: acceleration) of oscillator q is in the list that is paired.
  auto slot = [](std::size_t q, int s) constexpr {
    return s == 2 ? NUV * NV + q : q * NUV + (s == 1 && wu ? 1 : 0);
  };
  const double* __restrict c[kCoefs];
  for (int k = 0; k < kCoefs; ++k) c[k] = cf[k] + off;
  auto ld = [&](int k, std::size_t q) __attribute__((always_inline)) {
    return _mm_load_sd(c[k] + q);
  };
  const P sign = _mm_set1_pd(-0.0);
  // max(|x|, p) per lane: maxpd returns its second operand unless the first is greater, as
  // std::max(p, |x|) of bank_block does.
  auto absmax = [&](P p, P x) __attribute__((always_inline)) {
    return _mm_max_pd(_mm_andnot_pd(sign, x), p);
  };
  P y1[NV], y2[NV], pk[NP];
#pragma GCC unroll 8
  for (std::size_t q = 0; q < NV; ++q) y1[q] = y2[q] = _mm_setzero_pd();
#pragma GCC unroll 8
  for (std::size_t k = 0; k < NP; ++k) pk[k] = _mm_setzero_pd();
  auto peaks = [&](const P g) __attribute__((always_inline)) {
    P x[2 * NP];  // the wanted values of this step, oscillator by oscillator
#pragma GCC unroll 8
    for (std::size_t q = 0; q < NV; ++q) {
      const P u = _mm_fmadd_sd(g, ld(B1U, q), y1[q]);
      const P v = _mm_fmadd_sd(g, ld(B1V, q), y2[q]);
      if constexpr (wu) x[slot(q, 0)] = u;
      if constexpr (wv) x[slot(q, 1)] = v;
      if constexpr (wa) x[slot(q, 2)] = _mm_fmadd_sd(ld(W2, q), u, _mm_mul_sd(ld(CV, q), v));
      // The pairs of u, u̇ peaks complete with this oscillator, at once (measured faster than
      // all pairs after the loop).
#pragma GCC unroll 8
      for (std::size_t k = q * NUV / 2; k < (q + 1) * NUV / 2; ++k)
        pk[k] = absmax(pk[k], _mm_unpacklo_pd(x[2 * k], x[2 * k + 1]));
    }
    if constexpr (NW * NV % 2 != 0) x[2 * NP - 1] = _mm_setzero_pd();
#pragma GCC unroll 8
    for (std::size_t k = NV * NUV / 2; k < NP; ++k)
      pk[k] = absmax(pk[k], _mm_unpacklo_pd(x[2 * k], x[2 * k + 1]));
  };
  auto step = [&](const P g, const bool with_peaks) __attribute__((always_inline)) {
    P n1[NV], n2[NV];  // chain first, as in bank_block
#pragma GCC unroll 8
    for (std::size_t q = 0; q < NV; ++q) {
      n1[q] = _mm_fmadd_sd(y1[q], ld(A11, q),
                           _mm_fmadd_sd(y2[q], ld(A12, q), _mm_mul_sd(g, ld(FU, q))));
      n2[q] = _mm_fmadd_sd(y1[q], ld(A21, q),
                           _mm_fmadd_sd(y2[q], ld(A22, q), _mm_mul_sd(g, ld(FV, q))));
    }
    if (with_peaks) peaks(g);
#pragma GCC unroll 8
    for (std::size_t q = 0; q < NV; ++q) {
      y1[q] = n1[q];
      y2[q] = n2[q];
    }
  };
  if (n >= 2) {
    const P g0 = _mm_load_sd(a);
#pragma GCC unroll 8
    for (std::size_t q = 0; q < NV; ++q) {  // y₀ = −Γ₁g₀
      y1[q] = _mm_mul_sd(_mm_xor_pd(ld(B1U, q), sign), g0);
      y2[q] = _mm_mul_sd(_mm_xor_pd(ld(B1V, q), sign), g0);
    }
    step(g0, false);
#pragma GCC unroll 2
    for (std::size_t i = 1; i + 1 < n; ++i) step(_mm_load_sd(a + i), true);
    peaks(_mm_load_sd(a + n - 1));
  }
  alignas(16) double flat[2 * NP];
  for (std::size_t k = 0; k < NP; ++k) _mm_store_pd(flat + 2 * k, pk[k]);
  for (std::size_t q = 0; q < NV; ++q) {
    out[q] = wu ? flat[slot(q, 0)] : 0.0;  // a peak not wanted is 0, as in bank_block
    out[NV + q] = wv ? flat[slot(q, 1)] : 0.0;
    out[2 * NV + q] = wa ? flat[slot(q, 2)] : 0.0;
    out[3 * NV + q] = _mm_cvtsd_f64(y1[q]);
    out[4 * NV + q] = _mm_cvtsd_f64(y2[q]);
  }
}
}  // namespace scalar_fma
RUNSAFE_TARGET_END

// x86-64-v4: AVX-512, 32 registers.
RUNSAFE_TARGET_BEGIN("avx512f,avx512dq,avx512vl,avx512bw,avx512cd,avx2,fma,bmi,bmi2,lzcnt,movbe,popcnt,f16c")
namespace v4 {
struct Ops {
  using V = __m512d;
  static constexpr std::size_t L = 8;
  static V zero() { return _mm512_setzero_pd(); }
  static V load(const double* p) { return _mm512_loadu_pd(p); }
  static void store(double* p, V x) { _mm512_storeu_pd(p, x); }
  static V set1(double x) { return _mm512_set1_pd(x); }
  static V fma(V a, V b, V c) { return _mm512_fmadd_pd(a, b, c); }
  static V mul(V a, V b) { return _mm512_mul_pd(a, b); }
  static V neg(V x) { return _mm512_xor_pd(x, _mm512_set1_pd(-0.0)); }
  // VRANGEPD, imm 0b1011: max(|p|, |x|) with the sign cleared, in one instruction.
  static V absmax(V p, V x) { return _mm512_range_pd(p, x, 0x0B); }
  // 32 zmm registers: 3 vectors for any set of peaks (all three peaks: 0.96 of the 10-lane
  // bound on a Zen 5 core, against 0.91 with 2); the rest in one block of up to 6.
  template <unsigned W>
  static constexpr std::size_t block() { return 3; }
  static constexpr std::size_t kMaxTail = 6;
  template <unsigned W>
  static constexpr bool packed() { return false; }
};
#include "sdof_kernel.inc"
}  // namespace v4
RUNSAFE_TARGET_END
#pragma GCC diagnostic pop
#endif

bool cpu_has(KernelPath p) {
  switch (p) {
    case KernelPath::scalar: return true;
#ifdef RUNSAFE_HAVE_X86_PATHS
    case KernelPath::x86_64_v3:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case KernelPath::x86_64_v4:
      return cpu_has(KernelPath::x86_64_v3) && __builtin_cpu_supports("avx512f") &&
             __builtin_cpu_supports("avx512dq");
#endif
    default: return false;
  }
}

KernelPath widest_path() {
  for (auto p : {KernelPath::x86_64_v4, KernelPath::x86_64_v3})
    if (cpu_has(p)) return p;
  return KernelPath::scalar;
}

// RUNSAFE_KERNEL_PATH, read once; an invalid value is reported on every use, not ignored.
struct Resolved {
  KernelPath path = KernelPath::scalar;
  std::string error;
};
const Resolved& resolved() {
  static const Resolved r = [] {
    Resolved x;
    const char* env = std::getenv("RUNSAFE_KERNEL_PATH");
    if (env == nullptr || *env == '\0' || std::string_view(env) == "automatic") {
      x.path = widest_path();
      return x;
    }
    for (auto p : {KernelPath::scalar, KernelPath::x86_64_v3, KernelPath::x86_64_v4})
      if (std::string_view(env) == kernel_path_name(p)) {
        if (!cpu_has(p))
          x.error = fmt::format("RUNSAFE_KERNEL_PATH={}: this CPU does not support that path", env);
        x.path = p;
        return x;
      }
    x.error = fmt::format(
        "RUNSAFE_KERNEL_PATH={}: unknown path (expected scalar, x86-64-v3, x86-64-v4 or automatic)",
        env);
    return x;
  }();
  return r;
}

KernelPath concrete(KernelPath p) {
  if (p == KernelPath::automatic) return resolved_kernel_path();
  if (!cpu_has(p))
    throw Error(fmt::format("kernel path {} is not supported by this CPU", kernel_path_name(p)));
  return p;
}

std::atomic<bool> g_portable_scalar{false};

// The scalar path's hardware-FMA variant is used when the CPU has it (and a test has not asked
// for the portable one).
bool scalar_hw_fma() {
#ifdef RUNSAFE_HAVE_X86_PATHS
  static const bool has = cpu_has(KernelPath::x86_64_v3);
  return has && !g_portable_scalar.load(std::memory_order_relaxed);
#else
  return false;
#endif
}

void run_bank(KernelPath p, BankJob& j) {
  switch (concrete(p)) {
#ifdef RUNSAFE_HAVE_X86_PATHS
    case KernelPath::x86_64_v4: v4::bank(j); return;
    case KernelPath::x86_64_v3: v3::bank(j); return;
#endif
    default:
#ifdef RUNSAFE_HAVE_X86_PATHS
      if (scalar_hw_fma()) return scalar_fma::bank(j);
#endif
      scalar::bank(j);
      return;
  }
}

void run_history(KernelPath p, const double* a, std::size_t n, const double* c, double* u,
                 double* v, double* acc) {
  switch (concrete(p)) {
#ifdef RUNSAFE_HAVE_X86_PATHS
    case KernelPath::x86_64_v4: v4::history(a, n, c, u, v, acc); return;
    case KernelPath::x86_64_v3: v3::history(a, n, c, u, v, acc); return;
#endif
    default:
#ifdef RUNSAFE_HAVE_X86_PATHS
      if (scalar_hw_fma()) return scalar_fma::history(a, n, c, u, v, acc);
#endif
      scalar::history(a, n, c, u, v, acc);
      return;
  }
}

void run_history_acc(KernelPath p, const double* a, std::size_t n, const double* c, double* acc) {
  switch (concrete(p)) {
#ifdef RUNSAFE_HAVE_X86_PATHS
    case KernelPath::x86_64_v4: v4::history_acc(a, n, c, acc); return;
    case KernelPath::x86_64_v3: v3::history_acc(a, n, c, acc); return;
#endif
    default:
#ifdef RUNSAFE_HAVE_X86_PATHS
      if (scalar_hw_fma()) return scalar_fma::history_acc(a, n, c, acc);
#endif
      scalar::history_acc(a, n, c, acc);
      return;
  }
}

void fill(double* c, const SdofCoefficients& s) {
  c[A11] = s.a11;
  c[A12] = s.a12;
  c[A21] = s.a21;
  c[A22] = s.a22;
  // ΦΓ₁ + Γ₀ in extended precision, rounded once.
  using ld = long double;
  c[FU] = static_cast<double>(ld(s.a11) * ld(s.b1u) + ld(s.a12) * ld(s.b1v) + ld(s.b0u));
  c[FV] = static_cast<double>(ld(s.a21) * ld(s.b1u) + ld(s.a22) * ld(s.b1v) + ld(s.b0v));
  c[B1U] = s.b1u;
  c[B1V] = s.b1v;
  c[W2] = s.omega * s.omega;
  c[CV] = 2.0 * s.damping * s.omega;
}

constexpr std::size_t kPad = 8;  // the widest vector

}  // namespace

void detail::use_portable_scalar_kernel(bool on) {
  g_portable_scalar.store(on, std::memory_order_relaxed);
}

const char* kernel_path_name(KernelPath p) noexcept {
  switch (p) {
    case KernelPath::automatic: return "automatic";
    case KernelPath::scalar: return "scalar";
    case KernelPath::x86_64_v3: return "x86-64-v3";
    case KernelPath::x86_64_v4: return "x86-64-v4";
  }
  return "?";
}

std::vector<KernelPath> supported_kernel_paths() {
  std::vector<KernelPath> r;
  for (auto p : {KernelPath::scalar, KernelPath::x86_64_v3, KernelPath::x86_64_v4})
    if (cpu_has(p)) r.push_back(p);
  return r;
}

KernelPath resolved_kernel_path() {
  const Resolved& r = resolved();
  if (!r.error.empty()) throw Error(r.error);
  return r.path;
}

void sdof_absolute_acceleration(std::span<const double> ground, double dt, double period,
                                double damping, std::span<double> out, KernelPath path) {
  if (out.size() != ground.size())
    throw Error("sdof_absolute_acceleration: output size differs from the record's");
  if (ground.empty()) return;
  double c[kCoefs];
  fill(c, sdof_coefficients(period, damping, dt));
  run_history_acc(path, ground.data(), ground.size(), c, out.data());
}

SdofHistory sdof_response(const Motion& ground, double period, double damping, KernelPath path) {
  const SdofCoefficients s = sdof_coefficients(period, damping, ground.dt());
  double c[kCoefs];
  fill(c, s);
  const auto a = ground.samples();
  const std::size_t n = a.size();
  SdofHistory h;
  if (n == 0) return h;
  h.displacement.resize(n);
  h.velocity.resize(n);
  h.absolute_acceleration.resize(n);
  run_history(path, a.data(), n, c, h.displacement.data(), h.velocity.data(),
              h.absolute_acceleration.data());
  for (std::size_t i = 0; i < n; ++i) {
    h.peaks.displacement = std::max(h.peaks.displacement, std::abs(h.displacement[i]));
    h.peaks.velocity = std::max(h.peaks.velocity, std::abs(h.velocity[i]));
    h.peaks.absolute_acceleration =
        std::max(h.peaks.absolute_acceleration, std::abs(h.absolute_acceleration[i]));
  }
  return h;
}

OscillatorBank::OscillatorBank(std::vector<double> periods, double damping, double dt)
    : periods_(std::move(periods)), damping_(damping), dt_(dt) {
  if (periods_.empty()) throw Error("oscillator bank needs at least one period");
  padded_ = (periods_.size() + kPad - 1) / kPad * kPad;
  for (auto& c : c_) c.assign(padded_, 0.0);  // padding oscillators have zero coefficients
  for (std::size_t k = 0; k < periods_.size(); ++k) {
    double one[kCoefs];
    fill(one, sdof_coefficients(periods_[k], damping, dt));
    for (int i = 0; i < kCoefs; ++i) c_[i][k] = one[i];
  }
}

void OscillatorBank::peaks(std::span<const double> ground, std::span<double> displacement,
                           std::span<double> velocity, std::span<double> absolute_acceleration,
                           KernelPath path) const {
  const std::size_t m = periods_.size();
  for (auto sp : {displacement, velocity, absolute_acceleration})
    if (!sp.empty() && sp.size() != m)
      throw Error(fmt::format("oscillator bank of {} periods: each output span must have that size "
                              "(or be empty when not wanted)", m));
  for (double x : ground)
    if (!std::isfinite(x)) throw Error("oscillator bank: input acceleration is not finite");
  const double* cf[kCoefs];
  for (int i = 0; i < kCoefs; ++i) cf[i] = c_[i].data();
  BankJob j{ground.data(), ground.size(), cf, m, 0u, nullptr, nullptr, nullptr};
  if (!displacement.empty()) j.want |= kWantU, j.du = displacement.data();
  if (!velocity.empty()) j.want |= kWantV, j.dv = velocity.data();
  if (!absolute_acceleration.empty()) j.want |= kWantA, j.da = absolute_acceleration.data();
  if (j.want == 0) return;
  run_bank(path, j);
  if (j.overflow)
    throw Error("oscillator bank: the response overflowed (input accelerations far too large)");
}

std::vector<SdofPeaks> OscillatorBank::peaks(std::span<const double> ground) const {
  const std::size_t m = periods_.size();
  std::vector<double> d(m), v(m), a(m);
  peaks(ground, d, v, a);
  std::vector<SdofPeaks> out(m);
  for (std::size_t k = 0; k < m; ++k) out[k] = {d[k], v[k], a[k]};
  return out;
}

}  // namespace runsafe
