#pragma once
/// \file si.hpp  Spectral intensity as one explicit, recorded definition.
///
/// SI = c · ∫_{T1}^{T2} S(T; h) dT, with S the pseudo-velocity (PSV = ω·SD) or the relative
/// velocity (SV) spectrum, integrated by the trapezoid rule on a uniform grid of step ΔT, and
/// c = 1 (Housner: SI in m, shown in cm) or c = 1/(T2 − T1) (mean velocity: m/s, shown in cm/s =
/// kine). Each choice moves SI by 10–50 %, so every result carries its definition.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "runsafe/motion.hpp"
#include "runsafe/sdof.hpp"
#include "runsafe/spectrum.hpp"

namespace runsafe {

/// Normalisation constant c of the SI functional.
enum class SiNormalisation {
  none,       ///< c = 1; SI has the unit of S·T (m; reported in cm)
  per_range,  ///< c = 1/(T2 − T1); SI is a mean velocity (m/s; reported in cm/s = kine)
};

/// A complete SI definition. Equality compares every field.
struct SiDefinition {
  std::string name = "custom";  ///< label for reports ("housner", "jp-si", an edition's id, ...)
  SpectrumKind spectrum = SpectrumKind::PSV;  ///< PSV or SV
  double damping = 0.05;                      ///< h of the SI oscillators
  double t1 = 0.1;                            ///< lower period [s]
  double t2 = 2.5;                            ///< upper period [s]
  double step = 0.01;                         ///< period step [s]
  SiNormalisation normalisation = SiNormalisation::none;
  std::string rule = "trapezoid";  ///< integration rule (only the trapezoid is offered)

  /// Throws Error unless spectrum ∈ {PSV, SV}, h ≥ 0, 0 < t1 < t2, the step divides the range.
  void validate() const;
  /// The normalisation constant c [1/s or 1].
  double factor() const noexcept;
  /// Display unit of the value: "cm" (c = 1) or "cm/s" (c = 1/(T2−T1)).
  const char* display_unit() const noexcept;
  /// One-line text, e.g. "SI = 1/2.4 · ∫_0.1^2.5 SV(T; h=0.20) dT, trapezoid, ΔT=0.01 s".
  std::string describe() const;
  bool operator==(const SiDefinition&) const = default;
};

/// Housner's spectrum intensity: PSV, damping `h`, 0.1–2.5 s, c = 1, ΔT = 0.01 s.
SiDefinition housner_si(double h = 0.05);
/// The Japanese "SI value" (gas-sensor / road-bridge use): SV, h = 0.20, 0.1–2.5 s, c = 1/2.4.
SiDefinition japanese_si();

/// An SI value with the definition that produced it.
struct SiResult {
  double value_si = 0.0;   ///< in m (c = 1) or m/s (c = 1/(T2−T1))
  SiDefinition definition;
  /// The value in the display unit (cm or cm/s).
  double display_value() const noexcept { return value_si * 100.0; }
};

/// SI of `motion` under `def`.
SiResult spectral_intensity(const Motion& motion, const SiDefinition& def);
/// SI from a precomputed spectrum whose periods are exactly def's grid (throws Error otherwise).
SiResult spectral_intensity(const Spectrum& spectrum, const SiDefinition& def);

/// Reusable SI evaluator: builds the oscillator bank once for (definition, dt).
class SiEvaluator {
 public:
  SiEvaluator(SiDefinition def, double dt);
  /// SI of acceleration samples [m/s²] at the evaluator's dt.
  SiResult operator()(std::span<const double> acceleration) const;
  const SiDefinition& definition() const noexcept { return def_; }
  double dt() const noexcept { return dt_; }

 private:
  SiDefinition def_;
  double dt_;
  std::vector<double> periods_;
  std::vector<double> weights_;  // trapezoid weights × c, applied to the chosen ordinate
  std::shared_ptr<const OscillatorBank> bank_;
};

}  // namespace runsafe
