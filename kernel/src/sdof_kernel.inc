// The oscillator hot loops, written once and included by sdof.cpp once per instruction set, each
// time inside a namespace that defines `Ops` (vector type V, lane count L and the six operations
// below) and under that instruction set's `#pragma GCC target`. Every path performs, for every
// oscillator, exactly the operations below in this order, each one rounded once (explicit fused
// multiply-adds, no compiler contraction: the kernel is compiled with -ffp-contract=off), so the
// paths agree to the bit.
//
// The state is advanced in the shifted form y = x − Γ₁·a_g (x = (u, u̇)): with x₁ = Φx₀ + Γ₀g₀ + Γ₁g₁
// this gives y₁ = Φy₀ + (ΦΓ₁ + Γ₀)g₀, exactly the same recurrence with one forcing term instead of
// two, and x is recovered as y + Γ₁g. Per oscillator and step:
//   y1' = fma(a11, y1, fma(a12, y2, fu·g0))       y2' = fma(a21, y1, fma(a22, y2, fv·g0))
//   u'  = fma(b1u, g1, y1')                       v'  = fma(b1v, g1, y2')
//   peaks: max(peak, |u'|), max(peak, |v'|), max(peak, |fma(ω², u', 2hω·v')|)
// i.e. 7 multiply-add lanes per oscillator-step for one of u, u̇ (8 for both), 2 more for the
// acceleration, instead of 8 (+2) for the unshifted form.

// Steps NV vectors of oscillators (NV·L oscillators starting at `off`) over the whole record with
// the state held in registers; writes the wanted peaks and the final state of each lane.
template <unsigned W, std::size_t NV>
__attribute__((always_inline)) inline void bank_block(const double* __restrict a, std::size_t n,
                                                      const double* const* __restrict cf,
                                                      std::size_t off, double* __restrict out) {
  using V = Ops::V;
  constexpr std::size_t L = Ops::L;
  V y1[NV], y2[NV], u[NV], v[NV], pu[NV], pv[NV], pa[NV];
  for (std::size_t q = 0; q < NV; ++q)
    y1[q] = y2[q] = u[q] = v[q] = pu[q] = pv[q] = pa[q] = Ops::zero();
  const double* c11 = cf[A11] + off;
  const double* c12 = cf[A12] + off;
  const double* c21 = cf[A21] + off;
  const double* c22 = cf[A22] + off;
  const double* cfu = cf[FU] + off;
  const double* cfv = cf[FV] + off;
  const double* c1u = cf[B1U] + off;
  const double* c1v = cf[B1V] + off;
  const double* cw2 = cf[W2] + off;
  const double* ccv = cf[CV] + off;
  // The state's recurrence (2 dependent FMAs a step) is the critical path; the peaks hang off it.
  // Each step is written chain first: the next state from y_k, then the peaks of x_k = y_k + Γ₁g_k
  // from the same y_k, so that the out-of-order core, which issues the oldest ready operation
  // first, never holds the chain back behind the peaks.
  auto peaks = [&](const std::size_t q, const V g) __attribute__((always_inline)) {
    const std::size_t o = q * L;
    if constexpr ((W & (kWantU | kWantA)) != 0) u[q] = Ops::fma(g, Ops::load(c1u + o), y1[q]);
    if constexpr ((W & (kWantV | kWantA)) != 0) v[q] = Ops::fma(g, Ops::load(c1v + o), y2[q]);
    if constexpr ((W & kWantU) != 0) pu[q] = Ops::absmax(pu[q], u[q]);
    if constexpr ((W & kWantV) != 0) pv[q] = Ops::absmax(pv[q], v[q]);
    if constexpr ((W & kWantA) != 0)
      pa[q] = Ops::absmax(
          pa[q], Ops::fma(Ops::load(cw2 + o), u[q], Ops::mul(Ops::load(ccv + o), v[q])));
  };
  auto step = [&](const V g, const bool with_peaks) __attribute__((always_inline)) {
    for (std::size_t q = 0; q < NV; ++q) {
      const std::size_t o = q * L;
      // (State first, coefficient second: lets GCC accumulate into the temporary.)
      const V n1 = Ops::fma(y1[q], Ops::load(c11 + o),
                            Ops::fma(y2[q], Ops::load(c12 + o), Ops::mul(g, Ops::load(cfu + o))));
      const V n2 = Ops::fma(y1[q], Ops::load(c21 + o),
                            Ops::fma(y2[q], Ops::load(c22 + o), Ops::mul(g, Ops::load(cfv + o))));
      if (with_peaks) peaks(q, g);
      y1[q] = n1;
      y2[q] = n2;
    }
  };
  if (n >= 2) {
    const V g0 = Ops::set1(a[0]);
    for (std::size_t q = 0; q < NV; ++q) {  // y₀ = x₀ − Γ₁g₀ with x₀ = 0
      y1[q] = Ops::mul(Ops::neg(Ops::load(c1u + q * L)), g0);
      y2[q] = Ops::mul(Ops::neg(Ops::load(c1v + q * L)), g0);
    }
    step(g0, false);  // no peak of x₀ = 0 (y₀ + Γ₁g₀ would be a rounding residue, not 0)
#pragma GCC unroll 2
    for (std::size_t i = 1; i + 1 < n; ++i) step(Ops::set1(a[i]), true);
    for (std::size_t q = 0; q < NV; ++q) peaks(q, Ops::set1(a[n - 1]));
  }
  constexpr std::size_t B = NV * L;
  for (std::size_t q = 0; q < NV; ++q) {
    Ops::store(out + 0 * B + q * L, pu[q]);
    Ops::store(out + 1 * B + q * L, pv[q]);
    Ops::store(out + 2 * B + q * L, pa[q]);
    Ops::store(out + 3 * B + q * L, y1[q]);
    Ops::store(out + 4 * B + q * L, y2[q]);
  }
}

// A path whose Ops::packed<W>() is true steps its blocks with those peaks here instead (defined
// by that path in sdof.cpp; the same operations per oscillator, the same output layout).
template <unsigned W, std::size_t NV>
void bank_block_packed(const double* __restrict a, std::size_t n,
                       const double* const* __restrict cf, std::size_t off,
                       double* __restrict out);

// Runs one block of NV vectors and copies its real oscillators out.
template <unsigned W, std::size_t NV>
void bank_run_block(BankJob& j, std::size_t off) {
  constexpr std::size_t B = NV * Ops::L;
  alignas(64) double out[5 * B];
  if constexpr (Ops::template packed<W>())
    bank_block_packed<W, NV>(j.a, j.n, j.cf, off, out);
  else
    bank_block<W, NV>(j.a, j.n, j.cf, off, out);
  const std::size_t real = std::min(B, j.m - off);
  for (std::size_t k = 0; k < real; ++k) {
    if (j.du) j.du[off + k] = out[k];
    if (j.dv) j.dv[off + k] = out[B + k];
    if (j.da) j.da[off + k] = out[2 * B + k];
    // A non-finite state stays non-finite to the end of the record, so the final state and the
    // peaks tell whether anything overflowed on the way.
    if (!std::isfinite(out[3 * B + k]) || !std::isfinite(out[4 * B + k]) ||
        !std::isfinite(out[k]) || !std::isfinite(out[B + k]) || !std::isfinite(out[2 * B + k]))
      j.overflow = true;
  }
}

// The whole bank: blocks of NV vectors, then the rest in one block of at most Ops::kMaxTail
// vectors, so that at most one vector is padding. NV is chosen per instruction set and per set
// of wanted peaks (Ops::block<W>(), measured: sdof.cpp): enough independent vectors to cover the
// 2-FMA latency of the state chain, few enough that the state, the peaks and the coefficients
// of each vector stay in registers (16 on AVX2, 32 on AVX-512).
template <unsigned W, std::size_t R>
void bank_tail(BankJob& j, std::size_t off, std::size_t r) {
  if constexpr (R > 0) {
    if (r == R) return bank_run_block<W, R>(j, off);
    bank_tail<W, R - 1>(j, off, r);
  }
}

template <unsigned W>
void bank_run(BankJob& j) {
  constexpr std::size_t NV = Ops::template block<W>();
  constexpr std::size_t T = Ops::kMaxTail < NV ? NV : Ops::kMaxTail;
  const std::size_t nvec = (j.m + Ops::L - 1) / Ops::L;
  std::size_t v = 0;
  for (; nvec - v > T; v += NV) bank_run_block<W, NV>(j, v * Ops::L);
  bank_tail<W, T>(j, v * Ops::L, nvec - v);
}

void bank(BankJob& j) {
  switch (j.want) {
    case kWantU: bank_run<kWantU>(j); break;
    case kWantV: bank_run<kWantV>(j); break;
    case kWantA: bank_run<kWantA>(j); break;
    case kWantU | kWantV: bank_run<kWantU | kWantV>(j); break;
    default: bank_run<kWantU | kWantV | kWantA>(j); break;
  }
}

// One oscillator with full histories: the same scalar operations as a bank lane.
void history(const double* a, std::size_t n, const double* c, double* u, double* v, double* acc) {
  u[0] = v[0] = acc[0] = 0.0;
  if (n < 2) return;
  double y1 = (-c[B1U]) * a[0], y2 = (-c[B1V]) * a[0];
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double g0 = a[i], g1 = a[i + 1];
    const double n1 = std::fma(c[A11], y1, std::fma(c[A12], y2, c[FU] * g0));
    const double n2 = std::fma(c[A21], y1, std::fma(c[A22], y2, c[FV] * g0));
    y1 = n1;
    y2 = n2;
    const double x = std::fma(c[B1U], g1, n1), y = std::fma(c[B1V], g1, n2);
    u[i + 1] = x;
    v[i + 1] = y;
    acc[i + 1] = -std::fma(c[W2], x, c[CV] * y);
  }
}

// The absolute-acceleration history alone: the same operations as history().
void history_acc(const double* a, std::size_t n, const double* c, double* acc) {
  acc[0] = 0.0;
  if (n < 2) return;
  double y1 = (-c[B1U]) * a[0], y2 = (-c[B1V]) * a[0];
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double g0 = a[i], g1 = a[i + 1];
    const double n1 = std::fma(c[A11], y1, std::fma(c[A12], y2, c[FU] * g0));
    const double n2 = std::fma(c[A21], y1, std::fma(c[A22], y2, c[FV] * g0));
    y1 = n1;
    y2 = n2;
    const double x = std::fma(c[B1U], g1, n1), y = std::fma(c[B1V], g1, n2);
    acc[i + 1] = -std::fma(c[W2], x, c[CV] * y);
  }
}
