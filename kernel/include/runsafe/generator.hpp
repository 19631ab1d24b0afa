#pragma once
/// \file generator.hpp  Spectrum-compatible design motions: a specified PRNG, a time envelope,
/// iterative Fourier-amplitude correction and a baseline correction (docs/ground-classes.md).
///
/// Determinism: every random number comes from Xoshiro256StarStar seeded through SplitMix64 (both
/// implemented here from their published definitions), transformed by our own code — no std::
/// distributions, no threads. The same seed, settings and generator version give the same samples
/// with the same binary; the CSV writer rounds to 1e-4 gal so that last-ulp differences between
/// maths libraries almost never change the file (`runsafe motions check` re-verifies the spectrum,
/// not only the bytes).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "runsafe/ground.hpp"
#include "runsafe/motion.hpp"

namespace runsafe {

/// Generator algorithm version, written into every motion file; bump it whenever the output of
/// any seed changes.
inline constexpr const char* kGeneratorVersion = "runsafe-specgen/1";

/// SplitMix64 (Steele, Lea & Flood 2014; constants of Vigna's reference splitmix64.c): used only
/// to expand a 64-bit seed into xoshiro state.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) noexcept : x_(seed) {}
  /// Next 64-bit output.
  std::uint64_t next() noexcept;

 private:
  std::uint64_t x_;
};

/// xoshiro256** 1.0 (Blackman & Vigna 2018, reference xoshiro256starstar.c).
class Xoshiro256StarStar {
 public:
  /// State = four consecutive SplitMix64(seed) outputs (the seeding the authors recommend).
  explicit Xoshiro256StarStar(std::uint64_t seed) noexcept;
  /// State given directly (must not be all zero).
  explicit Xoshiro256StarStar(const std::array<std::uint64_t, 4>& state) noexcept : s_(state) {}
  /// Next 64-bit output.
  std::uint64_t next() noexcept;
  /// Uniform double in [0, 1): the top 53 bits times 2^−53 (exact, no rounding).
  double uniform() noexcept;
  /// Standard normal by the Box–Muller transform of two uniforms (u1 mapped to (0, 1]); one
  /// value per call, the second of the pair is discarded (simple, stateless).
  double normal() noexcept;

 private:
  std::array<std::uint64_t, 4> s_;
};

/// Time envelope: quadratic rise (t/rise)², constant strong part, then a decay
/// (e^{−cτ} − e^{−c·decay}) / (1 − e^{−c·decay}) with c = 4/decay, which reaches 0 at the end.
struct Envelope {
  double rise = 0.0;    ///< [s]
  double strong = 0.0;  ///< [s]
  double decay = 0.0;   ///< [s]
  /// rise + strong + decay [s].
  double total() const noexcept { return rise + strong + decay; }
  /// Envelope value in [0, 1] at time t [s].
  double at(double t) const noexcept;
};

/// Documented default envelope of a level ("L1": 3/12/25 s, "L2-II": 2/8/30 s; both 40 s).
/// Throws Error for other levels (give the envelope explicitly).
Envelope default_envelope(const std::string& level_id);

/// Acceptance of a motion against its target (defaults: the issue's −10 %/+30 % over 0.1–3.0 s).
struct AcceptanceCriteria {
  double t1 = 0.1, t2 = 3.0, step = 0.01;  ///< check periods [s]
  double low = 0.90, high = 1.30;          ///< allowed ratio SA/target of each motion
  double set_tolerance = 0.10;             ///< allowed |mean ratio − 1| of the set
};

/// Result of checking one motion.
struct Acceptance {
  double min_ratio = 0.0, min_period = 0.0;  ///< lowest SA/target and its period [s]
  double max_ratio = 0.0, max_period = 0.0;  ///< highest SA/target and its period [s]
  double worst_period = 0.0;                 ///< period of the largest |ln(SA/target)| [s]
  double worst_ratio = 0.0;                  ///< SA/target there
  double final_velocity = 0.0;               ///< velocity at the end (trapezoid) [m/s]
  double final_displacement = 0.0;           ///< displacement at the end [m]
  double pga = 0.0;                          ///< [m/s²]
  bool pass = false;
};

/// Result of checking a set (the mean ratio per period).
struct SetAcceptance {
  std::vector<Acceptance> motions;
  double mean_min = 0.0, mean_max = 0.0;  ///< extreme mean ratios
  double worst_period = 0.0;              ///< period of the largest |mean ratio − 1| [s]
  double worst_mean = 0.0;
  bool pass = false;  ///< every motion passes and the mean is within the set tolerance
};

/// Ratios SA(T)/target(T) at the check periods, for reports.
std::vector<double> spectrum_ratios(const Motion& m, const TargetSpectrum& target,
                                    const std::vector<double>& periods);
/// Checks one motion.
Acceptance check_motion(const Motion& m, const TargetSpectrum& target,
                        const AcceptanceCriteria& c = {});
/// Checks a set (at least one motion, all with the same dt).
SetAcceptance check_set(const std::vector<Motion>& ms, const TargetSpectrum& target,
                        const AcceptanceCriteria& c = {});

/// Settings of the generator.
struct GeneratorSettings {
  double dt = 0.01;         ///< [s]
  Envelope envelope;        ///< time envelope (default_envelope(level) in the CLI)
  int max_iterations = 40;  ///< Fourier-amplitude corrections per candidate at most
  int candidates = 6;       ///< phase draws tried at most; the best-matching one is kept
  double aim = 1.02;        ///< the correction aims at aim·target (the band is asymmetric)
  double band_t1 = 0.05;  ///< corrected period band [s]; shorter periods keep their start amplitude
  double band_t2 = 6.0;   ///< [s]; longer periods use the ratio at band_t2
  double f_min = 0.1;     ///< no Fourier content below this frequency [Hz]
  /// A candidate stops once its worst check ratio uses no more of the allowed band (−10 % below,
  /// +10 % above, log scale) than stop_low / stop_high would; the best pass is kept anyway.
  double stop_low = 0.95;
  double stop_high = 1.05;
  AcceptanceCriteria criteria;  ///< check periods for the stop rule and the final report
};

/// One generated motion with its report.
struct GeneratedMotion {
  Motion motion;
  std::uint64_t seed = 0;
  std::size_t index = 0;
  int iterations = 0;
  Acceptance acceptance;
};

/// Generates motion number `index` of the set for `seed` (motion i is independent of the set
/// size: its xoshiro state is SplitMix64 outputs 4i … 4i+3 of the seed).
GeneratedMotion generate_motion(const TargetSpectrum& target, const GeneratorSettings& s,
                                std::uint64_t seed, std::size_t index);

}  // namespace runsafe
