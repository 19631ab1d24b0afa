#pragma once
/// \file sdof.hpp  Exact response of linear damped oscillators to piecewise-linear base excitation.
///
/// The oscillator obeys  ü + 2hω u̇ + ω² u = −a_g(t),  at rest at the first sample, with a_g linear
/// between samples. Over one step the state (u, u̇) advances by the exact state-transition
/// recurrence  x₁ = Φ x₀ + Γ₀ a_g,i + Γ₁ a_g,i+1  (the Nigam–Jennings scheme written in matrix form).
/// Φ = e^{A dt} and the Γ come from φ-functions of A dt evaluated with one matrix exponential of an
/// augmented, non-dimensional 4×4 matrix, so the coefficients are exact to rounding for every dt/T
/// and every h ≥ 0 (no small-step expansions, no sub-stepping).
#include <cstddef>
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

/// Response histories of one oscillator to `ground` (accelerations in m/s²).
SdofHistory sdof_response(const Motion& ground, double period, double damping);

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
  /// (asking for one peak only runs a leaner loop).
  void peaks(std::span<const double> ground, std::span<double> displacement,
             std::span<double> velocity, std::span<double> absolute_acceleration) const;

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
  // Structure-of-arrays coefficients, padded to a multiple of the block width.
  std::vector<double> c_[10];
  std::size_t padded_ = 0;
};

}  // namespace runsafe
