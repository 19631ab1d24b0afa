#include "runsafe/si.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <span>
#include <vector>

#include "runsafe/error.hpp"
#include "runsafe/sdof.hpp"

namespace runsafe {

void SiDefinition::validate() const {
  if (spectrum != SpectrumKind::PSV && spectrum != SpectrumKind::SV)
    throw Error(fmt::format("SI definition '{}': the spectrum must be PSV or SV, got {}", name,
                            spectrum_kind_name(spectrum)));
  if (!(damping >= 0.0 && damping < 1.0))  // a ratio: 5 for 5 % is a slip
    throw Error(fmt::format("SI definition '{}': damping must be a ratio in [0, 1) (0.05 = 5 %), got {}", name,
                            damping));
  if (rule != "trapezoid")
    throw Error(fmt::format("SI definition '{}': rule must be 'trapezoid', got '{}'", name, rule));
  (void)period_grid(t1, t2, step);  // throws with the reason
}

double SiDefinition::factor() const noexcept {
  return normalisation == SiNormalisation::per_range ? 1.0 / (t2 - t1) : 1.0;
}

const char* SiDefinition::display_unit() const noexcept {
  return normalisation == SiNormalisation::per_range ? "cm/s" : "cm";
}

std::string SiDefinition::describe() const {
  const std::string c =
      normalisation == SiNormalisation::per_range ? fmt::format("1/{:g} · ", t2 - t1) : "";
  // Two decimals ("h=0.05", "h=0.20") unless that would round the damping (h = 0.025 stays 0.025).
  const bool two = std::abs(damping * 100.0 - std::round(damping * 100.0)) < 1e-9;
  const std::string hs = two ? fmt::format("{:.2f}", damping) : fmt::format("{:g}", damping);
  return fmt::format("SI = {}∫_{:g}^{:g} {}(T; h={}) dT, {}, ΔT={:g} s [{}]", c, t1, t2,
                     spectrum_kind_name(spectrum), hs, rule, step, display_unit());
}

SiDefinition housner_si(double h) {
  SiDefinition d;
  d.name = "housner";
  d.spectrum = SpectrumKind::PSV;
  d.damping = h;
  d.normalisation = SiNormalisation::none;
  return d;
}

SiDefinition japanese_si() {
  SiDefinition d;
  d.name = "jp-si";
  d.spectrum = SpectrumKind::SV;
  d.damping = 0.20;
  d.normalisation = SiNormalisation::per_range;
  return d;
}

namespace {
std::vector<double> trapezoid_weights(const SiDefinition& def, std::size_t n) {
  std::vector<double> w(n, def.step * def.factor());
  w.front() *= 0.5;
  w.back() *= 0.5;
  return w;
}
}  // namespace

SiResult spectral_intensity(const Spectrum& spectrum, const SiDefinition& def) {
  def.validate();
  const auto grid = period_grid(def.t1, def.t2, def.step);
  if (grid.size() != spectrum.periods.size())
    throw Error("spectral_intensity: spectrum periods do not match the SI definition's grid");
  for (std::size_t k = 0; k < grid.size(); ++k)
    if (std::abs(grid[k] - spectrum.periods[k]) > 1e-12 * grid[k])
      throw Error("spectral_intensity: spectrum periods do not match the SI definition's grid");
  if (std::abs(spectrum.damping - def.damping) > 1e-15)
    throw Error("spectral_intensity: spectrum damping differs from the SI definition's");
  const auto w = trapezoid_weights(def, grid.size());
  const auto& s = spectrum.ordinate(def.spectrum);
  double sum = 0.0;
  for (std::size_t k = 0; k < grid.size(); ++k) sum += w[k] * s[k];
  return {sum, def};
}

SiResult spectral_intensity(const Motion& motion, const SiDefinition& def) {
  return SiEvaluator(def, motion.dt())(motion.samples());
}

SiEvaluator::SiEvaluator(SiDefinition def, double dt) : def_(std::move(def)), dt_(dt) {
  def_.validate();
  periods_ = period_grid(def_.t1, def_.t2, def_.step);
  weights_ = trapezoid_weights(def_, periods_.size());
  if (def_.spectrum == SpectrumKind::PSV)  // PSV = ω·SD: fold ω into the weight
    for (std::size_t k = 0; k < periods_.size(); ++k)
      weights_[k] *= 2.0 * std::numbers::pi / periods_[k];
  bank_ = std::make_shared<const OscillatorBank>(periods_, def_.damping, dt);
}

SiResult SiEvaluator::operator()(std::span<const double> acceleration) const {
  const std::size_t m = periods_.size();
  // Per-thread scratch for the peaks: hot callers (nomogram workers) evaluate thousands of SIs
  // per thread, and a fresh vector each time would be an allocation per call.
  thread_local std::vector<double> scratch;
  scratch.resize(m);
  const std::span<double> s(scratch.data(), m);
  if (def_.spectrum == SpectrumKind::PSV)
    bank_->peaks(acceleration, s, {}, {});
  else
    bank_->peaks(acceleration, {}, s, {});
  double sum = 0.0;
  for (std::size_t k = 0; k < m; ++k) sum += weights_[k] * s[k];
  return {sum, def_};
}

}  // namespace runsafe
