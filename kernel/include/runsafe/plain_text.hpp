#pragma once
/// \file plain_text.hpp  Reader for plain text / CSV records (one or two columns).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "runsafe/motion.hpp"

namespace runsafe {

/// Options for plain records. Two columns are (t, a); one column needs `dt`.
struct PlainTextOptions {
  AccelUnit unit = AccelUnit::gal;  ///< unit of the acceleration column
  std::optional<double> dt;         ///< required for one-column files; checked against t if given
  int column = -1;                  ///< 0-based acceleration column; −1: last column
  /// Take the unit from a header comment such as "# Time (s),Acceleration (g's)" when present
  /// (then `unit` is only the fallback); the unit used is stated in Provenance::notes.
  bool detect_unit = false;
  /// With detect_unit: a file without a unit comment is an error (no silent default), instead of
  /// being read in `unit`.
  bool unit_required = false;
};

/// Parses plain text: lines starting with '#', '%' or '//' and blank lines are comments;
/// fields are separated by commas, semicolons, tabs or spaces. A two-column file must have a
/// uniform time step (to 1e-6 relative). Errors name the file and line.
Motion read_plain_text(const std::filesystem::path& file, const PlainTextOptions& options);
/// Same, from text already in memory; `name` is used in messages and provenance. The samples
/// are parsed straight into the motion's one vector (no copy of the text, no regrowth).
Motion parse_plain_text(std::string_view text, const std::string& name,
                        const PlainTextOptions& options);

}  // namespace runsafe
