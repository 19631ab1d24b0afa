#pragma once
/// \file records.hpp  Reading strong-motion records of any supported format.
///
/// Formats (see docs/records.md): "peer-at2" (PEER NGA .AT2, g), "knet" (NIED K-NET/KiK-net
/// ASCII, counts × scale → gal, mean removed), "jma-csv" (JMA strong-motion csv, gal, NS/EW/UD),
/// "cosmos-v2" (COSMOS V2 corrected acceleration), "eqsig-txt" (name, "npts dt", one value a
/// line), "plain" (t,a or one column). Every reader is strict: a malformed file raises
/// InputError naming the file, the line and what was expected.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "runsafe/motion.hpp"

namespace runsafe {

/// How to read a record file.
struct RecordOptions {
  std::string format = "auto";        ///< "auto" (detect) or a format name from record_formats()
  std::optional<AccelUnit> unit;      ///< plain text: unit of the values (default: from a header
                                      ///< comment such as "Acceleration (g's)", else gal); other
                                      ///< formats state their unit and reject a different one
  std::optional<double> dt;           ///< plain text, one column: the time step [s]
  int column = -1;                    ///< plain text: 0-based acceleration column (−1: last)
  std::string component;              ///< JMA csv: "NS" (default), "EW", "UD"; single-component
                                      ///< formats: checked against the file's component if given
  bool nied_remove_mean = true;       ///< K-NET/KiK-net: subtract the record mean (NIED convention,
                                      ///< reproduces the header's Max. Acc.)
};

/// Names of the supported formats.
std::vector<std::string> record_formats();

/// Format detected from the file's contents (and name); "plain" when nothing else matches.
std::string detect_record_format(const std::filesystem::path& file);

/// Format detected from bytes already in memory (`name` is only used for messages).
std::string detect_record_format_bytes(std::string_view bytes, std::string_view name = {});

/// Reads one component of a record as a Motion in m/s² with provenance (file SHA-256 included).
/// Errors name the file, the line and what was expected. A time step outside the plausible range
/// of plausibility.hpp (0.001–0.05 s) is an InputError (a unit slip must not become a PASS).
Motion read_record(const std::filesystem::path& file, const RecordOptions& options = {});

/// Same as read_record, from the file's bytes in memory; `name` stands for the file in messages
/// and provenance. The entry point of the fuzz targets: only runsafe::Error may escape. No dt
/// plausibility check here (the engine checks a user motion's dt itself).
Motion parse_record(std::string_view bytes, std::string_view name, const RecordOptions& options = {});

}  // namespace runsafe
