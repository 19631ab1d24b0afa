#include "runsafe/sdof.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "runsafe/error.hpp"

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

SdofHistory sdof_response(const Motion& ground, double period, double damping) {
  const SdofCoefficients c = sdof_coefficients(period, damping, ground.dt());
  const auto a = ground.samples();
  const std::size_t n = a.size();
  SdofHistory h;
  h.displacement.assign(n, 0.0);
  h.velocity.assign(n, 0.0);
  h.absolute_acceleration.assign(n, 0.0);
  const double w2 = c.omega * c.omega, cv = 2.0 * damping * c.omega;
  double u = 0.0, v = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double un = c.a11 * u + c.a12 * v + c.b0u * a[i] + c.b1u * a[i + 1];
    const double vn = c.a21 * u + c.a22 * v + c.b0v * a[i] + c.b1v * a[i + 1];
    u = un;
    v = vn;
    h.displacement[i + 1] = u;
    h.velocity[i + 1] = v;
    h.absolute_acceleration[i + 1] = -(w2 * u + cv * v);
  }
  for (std::size_t i = 0; i < n; ++i) {
    h.peaks.displacement = std::max(h.peaks.displacement, std::abs(h.displacement[i]));
    h.peaks.velocity = std::max(h.peaks.velocity, std::abs(h.velocity[i]));
    h.peaks.absolute_acceleration =
        std::max(h.peaks.absolute_acceleration, std::abs(h.absolute_acceleration[i]));
  }
  return h;
}

namespace {

// Vector-typed helpers are internal and always inlined, so the psABI note GCC emits for them
// (passing AVX vectors without AVX enabled in the default clone) does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

// The hot loop uses GCC/Clang vector extensions: explicit 4-wide double vectors that the compiler
// lowers to AVX-512, AVX2 or SSE2 depending on the clone chosen at load time.
typedef double v4 __attribute__((vector_size(32)));
constexpr std::size_t kLanes = 4;
constexpr std::size_t kVecs = 4;  // 16 oscillators per block: enough independent chains
constexpr std::size_t kBlock = kLanes * kVecs;

enum Coef { A11, A12, A21, A22, B0U, B1U, B0V, B1V, W2, CV };

inline v4 load(const double* p) {
  v4 r;
  std::memcpy(&r, p, sizeof r);
  return r;
}
inline void store(double* p, v4 x) { std::memcpy(p, &x, sizeof x); }
inline v4 vmax(v4 a, v4 b) { return a > b ? a : b; }
inline v4 vabs(v4 x) { return vmax(x, -x); }

// Which peaks a caller needs: fewer peaks, fewer operations per step.
enum Want : unsigned { kWantU = 1, kWantV = 2, kWantA = 4 };

// Steps one block of oscillators over the whole record with the state held in registers.
template <unsigned W>
__attribute__((always_inline)) inline void step_block_impl(const double* __restrict a,
                                                           std::size_t n,
                                                           const double* const* __restrict cf,
                                                           std::size_t off, double* mu, double* mv,
                                                           double* ma) {
  v4 u[kVecs], v[kVecs], pu[kVecs], pv[kVecs], pa[kVecs];
  v4 c[10][kVecs];
  for (std::size_t q = 0; q < kVecs; ++q) {
    u[q] = v[q] = pu[q] = pv[q] = pa[q] = v4{0.0, 0.0, 0.0, 0.0};
    for (int k = 0; k < 10; ++k) c[k][q] = load(cf[k] + off + q * kLanes);
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double g0 = a[i], g1 = a[i + 1];
    for (std::size_t q = 0; q < kVecs; ++q) {
      const v4 un = c[A11][q] * u[q] + c[A12][q] * v[q] + (c[B0U][q] * g0 + c[B1U][q] * g1);
      const v4 vn = c[A21][q] * u[q] + c[A22][q] * v[q] + (c[B0V][q] * g0 + c[B1V][q] * g1);
      u[q] = un;
      v[q] = vn;
      if constexpr ((W & kWantU) != 0) pu[q] = vmax(pu[q], vabs(un));
      if constexpr ((W & kWantV) != 0) pv[q] = vmax(pv[q], vabs(vn));
      if constexpr ((W & kWantA) != 0) pa[q] = vmax(pa[q], vabs(c[W2][q] * un + c[CV][q] * vn));
    }
  }
  for (std::size_t q = 0; q < kVecs; ++q) {
    store(mu + q * kLanes, pu[q]);
    store(mv + q * kLanes, pv[q]);
    store(ma + q * kLanes, pa[q]);
  }
}

#define RUNSAFE_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
RUNSAFE_CLONES void step_all(const double* a, std::size_t n, const double* const* cf,
                             std::size_t off, double* mu, double* mv, double* ma) {
  step_block_impl<kWantU | kWantV | kWantA>(a, n, cf, off, mu, mv, ma);
}
RUNSAFE_CLONES void step_u(const double* a, std::size_t n, const double* const* cf,
                           std::size_t off, double* mu, double* mv, double* ma) {
  step_block_impl<kWantU>(a, n, cf, off, mu, mv, ma);
}
RUNSAFE_CLONES void step_v(const double* a, std::size_t n, const double* const* cf,
                           std::size_t off, double* mu, double* mv, double* ma) {
  step_block_impl<kWantV>(a, n, cf, off, mu, mv, ma);
}
#undef RUNSAFE_CLONES

}  // namespace

OscillatorBank::OscillatorBank(std::vector<double> periods, double damping, double dt)
    : periods_(std::move(periods)), damping_(damping), dt_(dt) {
  if (periods_.empty()) throw Error("oscillator bank needs at least one period");
  padded_ = (periods_.size() + kBlock - 1) / kBlock * kBlock;
  for (auto& c : c_) c.assign(padded_, 0.0);  // padding oscillators have zero coefficients
  for (std::size_t k = 0; k < periods_.size(); ++k) {
    const SdofCoefficients s = sdof_coefficients(periods_[k], damping, dt);
    c_[A11][k] = s.a11;
    c_[A12][k] = s.a12;
    c_[A21][k] = s.a21;
    c_[A22][k] = s.a22;
    c_[B0U][k] = s.b0u;
    c_[B1U][k] = s.b1u;
    c_[B0V][k] = s.b0v;
    c_[B1V][k] = s.b1v;
    c_[W2][k] = s.omega * s.omega;
    c_[CV][k] = 2.0 * damping * s.omega;
  }
}

void OscillatorBank::peaks(std::span<const double> ground, std::span<double> displacement,
                           std::span<double> velocity,
                           std::span<double> absolute_acceleration) const {
  const std::size_t m = periods_.size();
  for (auto sp : {displacement, velocity, absolute_acceleration})
    if (!sp.empty() && sp.size() != m)
      throw Error(fmt::format("oscillator bank of {} periods: each output span must have that size "
                              "(or be empty when not wanted)", m));
  for (double x : ground)
    if (!std::isfinite(x)) throw Error("oscillator bank: input acceleration is not finite");
  const double* cf[10];
  for (int i = 0; i < 10; ++i) cf[i] = c_[i].data();
  const bool wu = !displacement.empty(), wv = !velocity.empty(), wa = !absolute_acceleration.empty();
  auto* step = (wu && !wv && !wa) ? &step_u : (!wu && wv && !wa) ? &step_v : &step_all;
  double mu[kBlock], mv[kBlock], ma[kBlock];
  for (std::size_t off = 0; off < padded_; off += kBlock) {
    step(ground.data(), ground.size(), cf, off, mu, mv, ma);
    for (std::size_t j = 0; j < kBlock && off + j < m; ++j) {
      if (wu) displacement[off + j] = mu[j];
      if (wv) velocity[off + j] = mv[j];
      if (wa) absolute_acceleration[off + j] = ma[j];
    }
  }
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
