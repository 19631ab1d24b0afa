#pragma once
/// \file data_status.hpp  How far a data set (an edition's limit, a ground class's spectra) can be
/// trusted, from a closed list, and the words a verdict uses when it rests on data that is not
/// the printed standard ("indicative"). Definitions: docs/authoring-editions.md, "Data status".
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace runsafe {

/// Status of a data set. Only `printed` and `digitised` data give a verdict that is more than
/// indicative.
enum class DataStatus {
  printed,                 ///< typed in from the printed standard and checked against it
  digitised,               ///< digitised from a figure of the printed standard (with provenance)
  transcribed_unverified,  ///< taken from a third-party transcription, not checked against print
  reconstructed,           ///< rebuilt by runsafe from the method, not the printed numbers
  derived,                 ///< computed by runsafe (e.g. `runsafe derive`), not the standard's
  fixture,                 ///< test data, not design data
};

/// "printed", "digitised", "transcribed-unverified", "reconstructed", "derived", "fixture".
const char* to_string(DataStatus s) noexcept;
/// Parses one of the names of to_string(); nullopt for anything else.
std::optional<DataStatus> parse_data_status(std::string_view text) noexcept;
/// The accepted names, comma-separated (for messages).
std::string data_status_names();
/// True for printed and digitised data: a verdict on them is not indicative on their account.
bool design_grade(DataStatus s) noexcept;

/// Why a verdict on an edition's limit of status `s` is indicative, in words, e.g.
/// "limit derived by runsafe, not the printed standard"; empty for design-grade data.
std::string limit_status_reason(DataStatus s);
/// Same for the design spectra of `ground_class` at `level`, e.g. "G3 L1 spectrum transcribed by
/// a third party, not verified against the printed standard".
std::string spectrum_status_reason(DataStatus s, const std::string& ground_class, const std::string& level);

}  // namespace runsafe
