#include "runsafe/motion.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fmt/format.h>

#include "runsafe/error.hpp"

namespace runsafe {

std::string_view unit_name(AccelUnit u) noexcept {
  switch (u) {
    case AccelUnit::mps2: return "m/s2";
    case AccelUnit::gal: return "gal";
    case AccelUnit::g: return "g";
  }
  return "?";
}

AccelUnit parse_accel_unit(std::string_view text) {
  std::string s(text);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  if (s == "gal" || s == "cm/s2" || s == "cm/s^2" || s == "cm/s/s" || s == "cm/sec2" ||
      s == "cm/sec^2")
    return AccelUnit::gal;
  if (s == "m/s2" || s == "m/s^2" || s == "mps2" || s == "m/s/s") return AccelUnit::mps2;
  if (s == "g") return AccelUnit::g;
  throw Error(fmt::format("unknown acceleration unit '{}' (expected gal, cm/s2, m/s2 or g)", text));
}

Motion::Motion(std::vector<double> samples, double dt, AccelUnit unit, double t0,
               Provenance provenance)
    : a_(std::move(samples)), dt_(dt), t0_(t0), prov_(std::move(provenance)) {
  if (prov_.unit.empty()) prov_.unit = std::string(unit_name(unit));
  const std::string where = prov_.source.empty() ? std::string("motion") : prov_.source;
  if (!std::isfinite(dt) || dt <= 0.0)
    throw Error(fmt::format("{}: time step dt must be a finite number > 0, got {}", where, dt));
  if (!std::isfinite(t0)) throw Error(fmt::format("{}: start time must be finite, got {}", where, t0));
  if (a_.size() < 2)
    throw Error(fmt::format("{}: a motion needs at least 2 samples, got {}", where, a_.size()));
  const double f = to_mps2(unit);
  for (std::size_t i = 0; i < a_.size(); ++i) {
    const double v = a_[i];
    if (!std::isfinite(v))
      throw Error(fmt::format("{}: sample {} (t = {} s) is not a finite number ({})", where, i,
                              t0 + dt * static_cast<double>(i), v));
    a_[i] = v * f;
    // a finite value in g can overflow in m/s2 (fuzz_eqsig_txt: 2.42e307 g)
    if (!std::isfinite(a_[i]))
      throw Error(fmt::format("{}: sample {} (t = {} s) = {} {} is too large to be an acceleration (not a finite "
                              "number in m/s2)",
                              where, i, t0 + dt * static_cast<double>(i), v, unit_name(unit)));
  }
}

std::vector<double> Motion::samples_in(AccelUnit unit) const {
  std::vector<double> out(a_);
  const double f = 1.0 / to_mps2(unit);
  for (auto& x : out) x *= f;
  return out;
}

double Motion::pga() const noexcept {
  double m = 0.0;
  for (double x : a_) m = std::max(m, std::abs(x));
  return m;
}

std::string pga_plausibility_warning(const Motion& m, const std::string& label) {
  const double pga_gal = m.pga() * 100.0;
  if (pga_gal >= kPlausiblePgaMinGal && pga_gal <= kPlausiblePgaMaxGal) return {};
  const auto& p = m.provenance();
  const std::string who = label.empty() ? (p.source.empty() ? std::string("the motion") : p.source) : label;
  const std::string origin = p.unit_origin == "header"   ? "stated in the file"
                             : p.unit_origin == "option" ? "given by the caller"
                                                         : "of the motion";
  return fmt::format("PGA {:.4g} gal of {} is outside the plausible range of a design check ({:g}-{:g} gal): "
                     "check its unit (values read as {}, {})",
                     pga_gal, who, kPlausiblePgaMinGal, kPlausiblePgaMaxGal, p.unit.empty() ? "m/s2" : p.unit,
                     origin);
}

}  // namespace runsafe
