#pragma once
/// \file spectrum.hpp  Elastic response spectra on a period grid.
#include <string>
#include <vector>

#include "runsafe/motion.hpp"

namespace runsafe {

/// The five ordinates computed for every period.
enum class SpectrumKind {
  SD,   ///< relative displacement, max |u| [m]
  SV,   ///< relative velocity, max |u̇| [m/s]
  PSV,  ///< pseudo-velocity ω·SD [m/s]
  PSA,  ///< pseudo-acceleration ω²·SD [m/s²]
  SA    ///< absolute acceleration, max |ü + a_g| [m/s²]
};

/// "SD", "SV", "PSV", "PSA", "SA".
const char* spectrum_kind_name(SpectrumKind k) noexcept;
/// Inverse of spectrum_kind_name (case-insensitive); throws Error.
SpectrumKind parse_spectrum_kind(const std::string& s);

/// A response spectrum: periods with all five ordinates (SI units).
struct Spectrum {
  double damping = 0.05;
  std::vector<double> periods;
  std::vector<double> sd, sv, psv, psa, sa;
  /// The ordinate array for `k`.
  const std::vector<double>& ordinate(SpectrumKind k) const noexcept;
};

/// Uniform period grid t1, t1+step, ..., t2. Throws Error unless (t2−t1)/step is a whole number
/// (to 1e-9) and 0 < t1 < t2, step > 0. Periods are t1 + k·step (no accumulated rounding).
std::vector<double> period_grid(double t1, double t2, double step);
/// Most periods a grid may have (period_grid throws beyond): 0.1-2.5 s at 0.01 s is 241; a step
/// such as 1e-300 is a slip, not a finer integral (it would overflow the count).
inline constexpr double kMaxPeriodGridPoints = 1e6;

/// Spectrum of `ground` at `periods` with damping `damping`.
Spectrum response_spectrum(const Motion& ground, const std::vector<double>& periods, double damping);

}  // namespace runsafe
