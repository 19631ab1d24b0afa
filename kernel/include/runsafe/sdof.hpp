#pragma once
/// \file sdof.hpp  Exact response of linear damped oscillators to piecewise-linear base excitation.
///
/// The oscillator obeys  ü + 2hω u̇ + ω² u = −a_g(t),  at rest at the first sample, with a_g linear
/// between samples. Over one step the state (u, u̇) advances by the exact state-transition
/// recurrence  x₁ = Φ x₀ + Γ₀ a_g,i + Γ₁ a_g,i+1  (the Nigam–Jennings scheme written in matrix form).
/// Φ = e^{A dt} and the Γ come from φ-functions of A dt evaluated with one matrix exponential of an
/// augmented, non-dimensional 4×4 matrix, so the coefficients are exact to rounding for every dt/T
/// and every h ≥ 0 (no small-step expansions, no sub-stepping).
///
/// Reproducibility: the hot loops exist in several instruction-set paths (AVX-512, AVX2+FMA and a
/// portable scalar one). Every path performs the same operations in the same order with the same
/// explicit fused multiply-adds, so all of them return bit-identical results: a trace made on one
/// x86-64 machine replays on any other.
#include <cstddef>
#include <new>
#include <span>
#include <vector>

#include "runsafe/motion.hpp"

namespace runsafe {

/// One-step recurrence coefficients of one oscillator (SI units).
struct SdofCoefficients {
  double a11, a12, a21, a22;  ///< Φ: state transition of (u, u̇)
  double b0u, b1u, b0v, b1v;  ///< Γ₀, Γ₁: weights of a_g at the start and end of the step
  double omega;               ///< circular natural frequency ω = 2π/T [rad/s]
  double damping;             ///< damping ratio h
};

/// Instruction-set path of the oscillator loops. All paths give bit-identical results; they
/// differ only in speed. `automatic` picks the widest path the CPU supports, or the one named by
/// the environment variable RUNSAFE_KERNEL_PATH (`scalar`, `x86-64-v3`, `x86-64-v4`) so that a
/// whole run can be replayed on a narrower path.
enum class KernelPath {
  automatic,  ///< the widest supported path (or RUNSAFE_KERNEL_PATH)
  scalar,     ///< portable: one oscillator at a time, std::fma (software fma without FMA hardware)
  x86_64_v3,  ///< AVX2 + FMA, 4 doubles per vector
  x86_64_v4,  ///< AVX-512 F/DQ, 8 doubles per vector
};

/// Name of a path as RUNSAFE_KERNEL_PATH spells it ("scalar", "x86-64-v3", "x86-64-v4", "automatic").
const char* kernel_path_name(KernelPath p) noexcept;
/// The paths this CPU can run, narrowest first (always starts with `scalar`).
std::vector<KernelPath> supported_kernel_paths();
/// The concrete path `automatic` resolves to. Throws Error when RUNSAFE_KERNEL_PATH names an
/// unknown path or one this CPU does not support.
KernelPath resolved_kernel_path();

/// Computes the exact coefficients for natural period `period` [s] > 0, damping `damping` ≥ 0,
/// step `dt` [s] > 0. Throws Error on invalid values.
SdofCoefficients sdof_coefficients(double period, double damping, double dt);

/// Peak absolute values of one oscillator's response (sampled at the record's instants).
struct SdofPeaks {
  double displacement = 0.0;           ///< max |u| [m]
  double velocity = 0.0;               ///< max |u̇| [m/s]
  double absolute_acceleration = 0.0;  ///< max |ü + a_g| [m/s²]
};

/// Full histories of one oscillator, one value per input sample.
struct SdofHistory {
  std::vector<double> displacement;           ///< u [m]
  std::vector<double> velocity;               ///< u̇ [m/s]
  std::vector<double> absolute_acceleration;  ///< ü + a_g = −(2hω u̇ + ω² u) [m/s²]
  SdofPeaks peaks;                            ///< peaks of the three histories
};

/// Response histories of one oscillator to `ground` (accelerations in m/s²). The histories use the
/// same arithmetic as OscillatorBank, so their peaks equal the bank's bit for bit.
SdofHistory sdof_response(const Motion& ground, double period, double damping,
                          KernelPath path = KernelPath::automatic);

/// A bank of oscillators sharing one damping ratio and time step, stepped together.
///
/// Build it once per (periods, damping, dt) and reuse it for any number of records: the
/// coefficients are computed in the constructor, the hot loop only multiplies and adds.
class OscillatorBank {
 public:
  /// Periods [s] must be > 0 and finite; damping ≥ 0; dt > 0.
  OscillatorBank(std::vector<double> periods, double damping, double dt);

  /// Peaks of every oscillator under the acceleration samples `ground` [m/s²] at the bank's dt.
  /// Each output span must have `size()` elements, or be empty when that peak is not wanted
  /// (asking for fewer peaks runs a leaner loop). Throws Error when a sample is not finite or the
  /// response overflows. `path` forces an instruction-set path (tests, benchmarks); the result is
  /// the same on every path.
  void peaks(std::span<const double> ground, std::span<double> displacement,
             std::span<double> velocity, std::span<double> absolute_acceleration,
             KernelPath path = KernelPath::automatic) const;

  /// Convenience overload returning one SdofPeaks per period.
  std::vector<SdofPeaks> peaks(std::span<const double> ground) const;

  /// Number of oscillators.
  std::size_t size() const noexcept { return periods_.size(); }
  /// Periods [s].
  const std::vector<double>& periods() const noexcept { return periods_; }
  /// Damping ratio.
  double damping() const noexcept { return damping_; }
  /// Time step [s].
  double dt() const noexcept { return dt_; }

 private:
  std::vector<double> periods_;
  double damping_;
  double dt_;
  // Whole cache lines for the coefficient arrays: the hot loop reads them with full-width vector
  // loads at every step, and a load split across two lines costs twice.
  template <class T>
  struct LineAllocator {
    using value_type = T;
    LineAllocator() = default;
    template <class U>
    LineAllocator(const LineAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) {
      return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64)));
    }
    void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t(64)); }
    template <class U>
    bool operator==(const LineAllocator<U>&) const noexcept { return true; }
  };
  // Structure-of-arrays coefficients, padded to a multiple of the widest vector (8 doubles).
  std::vector<double, LineAllocator<double>> c_[10];
  std::size_t padded_ = 0;
};

}  // namespace runsafe
