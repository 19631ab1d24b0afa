#pragma once
/// \file records.hpp  Reading strong-motion records of any supported format.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "runsafe/motion.hpp"

namespace runsafe {

/// How to read a record file.
struct RecordOptions {
  std::string format = "auto";        ///< "auto" (detect) or a format name from record_formats()
  std::optional<AccelUnit> unit;      ///< plain text: unit of the values (default gal)
  std::optional<double> dt;           ///< plain text, one column: the time step [s]
  int column = -1;                    ///< plain text: 0-based acceleration column (−1: last)
  std::string component;              ///< multi-component formats (JMA csv): "NS", "EW", "UD"
};

/// Names of the supported formats.
std::vector<std::string> record_formats();

/// Format detected from the file's contents (and name); "plain" when nothing else matches.
std::string detect_record_format(const std::filesystem::path& file);

/// Reads one component of a record as a Motion in m/s² with provenance (file SHA-256 included).
/// Errors name the file, the line and what was expected.
Motion read_record(const std::filesystem::path& file, const RecordOptions& options = {});

}  // namespace runsafe
