#pragma once
/// \file units.hpp  Acceleration units and physical constants.
#include <string>
#include <string_view>

namespace runsafe {

/// Standard gravity [m/s²] (CGPM 1901; the value PEER uses for records in g).
inline constexpr double kStandardGravity = 9.80665;

/// Units an acceleration record can be given in. Motions are stored in m/s².
enum class AccelUnit { mps2, gal, g };

/// Factor that converts a value in `u` to m/s².
constexpr double to_mps2(AccelUnit u) noexcept {
  switch (u) {
    case AccelUnit::mps2: return 1.0;
    case AccelUnit::gal: return 0.01;
    case AccelUnit::g: return kStandardGravity;
  }
  return 1.0;
}

/// Canonical name: "m/s2", "gal", "g".
std::string_view unit_name(AccelUnit u) noexcept;

/// Parses "gal", "cm/s2", "cm/s^2", "m/s2", "m/s^2", "mps2", "g" (case-insensitive); throws Error otherwise.
AccelUnit parse_accel_unit(std::string_view text);

}  // namespace runsafe
