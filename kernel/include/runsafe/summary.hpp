#pragma once
/// \file summary.hpp  Plain-text presentation of a trace for people: display rounding (full
/// precision stays in the JSON), booleans as yes/no, no unit on dimensionless numbers, plurals,
/// and the verdict headline that always says when a verdict is only indicative.
///
///   fmt::print("verdict   {}\n", verdict_headline(trace));   // "FAIL — indicative: limit derived ..."
#include <cstddef>
#include <filesystem>
#include <string>

#include "runsafe/trace.hpp"

namespace runsafe {

/// Language of the words of reports and the verdict summary.
enum class Language { en, ja };
/// "en" → en, "ja" → ja; throws Error naming the choices otherwise.
Language parse_language(const std::string& text);

/// How numbers are shown.
struct DisplayOptions {
  int precision = 4;  ///< significant digits (1 … 17)
  Language lang = Language::en;
  /// The edition directory whose translations/ja.yaml gives the Japanese titles (the engine's
  /// editions().directory(); empty: the default directory).
  std::filesystem::path editions_dir;
};

/// `v` to `significant` digits, without exponent notation for ordinary magnitudes and without
/// trailing zeros: 113.05894 → "113.1", 87.0742 → "87.07", 0.8 → "0.8", 1234.6 → "1235".
std::string display_number(double v, int significant = 4);
/// A trace quantity for people: "yes"/"no" for booleans (applicable, pass, unit "bool"), no unit
/// for dimensionless values (unit "1"), else "value unit".
std::string display_quantity(const TraceQuantity& q, const DisplayOptions& o = {});
/// "1 motion", "3 motions": `count` and the singular or plural noun.
std::string plural(std::size_t count, const std::string& singular, const std::string& plural_form = {});

/// "PASS", "FAIL", "NOT APPLICABLE", "ERROR" (ja: 合格, 不合格, 適用外, エラー).
std::string verdict_word(const std::string& status, Language lang = Language::en);
/// The verdict in one line: "FAIL", or "FAIL — indicative: limit derived by runsafe, not the
/// printed standard; G3 L1 design spectrum ..." when the trace is indicative.
std::string verdict_headline(const Trace& trace, Language lang = Language::en);
/// One of the trace's indicative reasons in `lang`: in Japanese, the standard's terms (限界SI,
/// 地盤種別, 設計スペクトル) for the engine's reasons; a reason it does not know stays as written.
std::string indicative_reason(const Trace& trace, const std::string& reason, Language lang);
/// The comparison at display precision: "SI = 113.1 cm/s > SI_L = 87.07 cm/s"; for a verdict that
/// is not decided, the trace's message.
std::string verdict_comparison(const Trace& trace, const DisplayOptions& o = {});
/// The record a motion was, in one line: "PGA 243.1 gal, dt 0.01 s, 40.95 s (4,096 samples), read in
/// gal (stated in the file)"; empty for a trace written before motions were described.
std::string motion_description(const TraceMotion& motion, const DisplayOptions& o = {});
/// True when a clause reference carries no clause number ("clause TBD", "clause not known").
bool clause_unknown(const std::string& clause);

}  // namespace runsafe
