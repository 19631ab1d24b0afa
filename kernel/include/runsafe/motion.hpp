#pragma once
/// \file motion.hpp  A uniformly sampled acceleration record with its provenance.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "runsafe/units.hpp"

namespace runsafe {

/// Where a motion came from; copied into every trace that uses it.
struct Provenance {
  std::string source;       ///< file path, generator id or "built-in demo"
  std::string format;       ///< reader that produced it ("plain", "knet", "peer-at2", ...)
  std::string station;      ///< station code or name, if known
  std::string component;    ///< component ("NS", "EW", "090", ...), if known
  std::string event;        ///< event or origin time, if known
  std::string sha256;       ///< SHA-256 of the source file, hex; empty for computed motions
  std::string notes;        ///< processing applied (scaling, filtering), appended by the kernel
  std::string unit;         ///< unit the values were given in ("gal", "g", "m/s2"; set on construction)
  /// Where that unit came from: "header" (stated in the file), "option" (given by the caller for a
  /// file that states none, or overriding a plain file's comment), or empty (computed motions).
  std::string unit_origin;
};

/// Ground or crest acceleration sampled at a constant step, stored in m/s².
///
/// Construction validates: dt must be finite and > 0, at least 2 samples, every sample finite.
/// Between samples the acceleration is taken as linear (the exact SDOF recurrence relies on it).
class Motion {
 public:
  /// Builds from samples given in `unit`; throws Error naming the offending value.
  Motion(std::vector<double> samples, double dt, AccelUnit unit = AccelUnit::mps2, double t0 = 0.0,
         Provenance provenance = {});

  /// Samples in m/s².
  std::span<const double> samples() const noexcept { return a_; }
  /// Samples converted to `unit`.
  std::vector<double> samples_in(AccelUnit unit) const;
  /// Time step [s].
  double dt() const noexcept { return dt_; }
  /// Time of the first sample [s].
  double t0() const noexcept { return t0_; }
  /// Number of samples.
  std::size_t size() const noexcept { return a_.size(); }
  /// Duration (n − 1)·dt [s].
  double duration() const noexcept { return dt_ * static_cast<double>(a_.size() - 1); }
  /// Peak absolute acceleration [m/s²].
  double pga() const noexcept;
  /// Provenance of the record.
  const Provenance& provenance() const noexcept { return prov_; }
  /// Mutable provenance, for processing steps that annotate it.
  Provenance& provenance() noexcept { return prov_; }

 private:
  std::vector<double> a_;
  double dt_;
  double t0_;
  Provenance prov_;
};

/// The PGA range [gal] a motion used in a design check is expected to lie in (docs/records.md,
/// "Plausible PGA"). It is runsafe's choice to catch unit mistakes (a record in m/s² read as gal
/// is 100 times too weak, one in g read as gal about 1000 times), not a physical bound.
inline constexpr double kPlausiblePgaMinGal = 50.0;
inline constexpr double kPlausiblePgaMaxGal = 3000.0;

/// A warning in words when the motion's PGA lies outside [kPlausiblePgaMinGal,
/// kPlausiblePgaMaxGal], naming the unit the values were read in and where it came from; empty
/// when the PGA is plausible.
std::string pga_plausibility_warning(const Motion& motion, const std::string& label = {});

}  // namespace runsafe
