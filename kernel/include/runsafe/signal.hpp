#pragma once
/// \file signal.hpp  Signal processing on motions: scaling, baseline, filtering, integration, FFT.
#include <span>
#include <string>
#include <vector>

#include "runsafe/motion.hpp"

namespace runsafe {

/// Returns `m` scaled so that its PGA equals `target_mps2` (the paper normalises to 100 gal = 1 m/s²).
/// Throws Error if the motion is identically zero.
Motion scale_to_pga(const Motion& m, double target_mps2);
/// Returns `m` multiplied by `factor`.
Motion scale(const Motion& m, double factor);
/// Subtracts the mean.
Motion remove_mean(const Motion& m);
/// Subtracts the least-squares straight line a + b·t.
Motion remove_linear_trend(const Motion& m);
/// Appends `before` and `after` zero samples (before shifts t0 back by before·dt).
Motion zero_pad(const Motion& m, std::size_t before, std::size_t after);

/// Zero-phase Butterworth high-pass, applied in the frequency domain (acausal, as PEER processing):
/// the FFT of the zero-padded record is multiplied by |H(f)| = 1/√(1 + (fc/f)^(2n)), the amplitude of
/// an n-th-order Butterworth high-pass, which has no phase shift. Padding: at least
/// 1.5·n/fc seconds of zeros on each side (PEER's rule of thumb) rounded up so the FFT length is a
/// power of two; the padding is removed afterwards. Throws Error if order < 1 or fc ≤ 0 or fc ≥ Nyquist.
Motion highpass_butterworth(const Motion& m, double corner_hz, int order = 4);

/// Cumulative trapezoid integral of `x` sampled at `dt`, starting from `initial`.
std::vector<double> integrate_trapezoid(std::span<const double> x, double dt, double initial = 0.0);

/// Baseline handling before integrating acceleration to velocity (recorded in traces).
enum class Baseline { none, mean, linear };
/// "none", "mean", "linear".
const char* baseline_name(Baseline b) noexcept;
/// Parses a Baseline name; throws Error.
Baseline parse_baseline(const std::string& s);

/// Ground velocity [m/s] from acceleration after the chosen baseline correction.
std::vector<double> velocity(const Motion& m, Baseline baseline = Baseline::none);
/// Ground displacement [m] (double trapezoid integration after the baseline correction).
std::vector<double> displacement(const Motion& m, Baseline baseline = Baseline::none);

/// One-sided Fourier amplitude spectrum |X(f)|·dt [m/s] at f_k = k/(N·dt), k = 0..N/2, with the
/// record zero-padded to N = the next power of two ≥ its length (Eigen's FFT module).
struct FourierSpectrum {
  std::vector<double> frequency;  ///< [Hz]
  std::vector<double> amplitude;  ///< [m/s]
};
FourierSpectrum fourier_amplitude(const Motion& m);

/// Peak ground velocity: max |v| of the trapezoid-integrated record [m/s].
double pgv(const Motion& m, Baseline baseline = Baseline::none);

}  // namespace runsafe
