#pragma once
/// \file messages.hpp  The engine's messages for people, by stable id, in English and Japanese,
/// and the Japanese titles of editions.
///
/// English is the reference text: the engine writes it into traces (warnings, indicative reasons,
/// verdict messages) and hashes it; nothing here changes a trace. `--lang ja` (report, summary,
/// nomogram, web page) shows the Japanese text of the same message: the English text is recognised
/// against the catalogue's English template (its arguments read back) and the Japanese template is
/// filled with them. A text the catalogue does not know is shown in English, marked as such.
/// The catalogue also holds the common input errors (`error.*`), the `strict:` verdicts
/// (`strict.*`), the provision plugins' texts (`plugin.*`), the CLI's hints (`hint.*`) and the
/// data files' schema errors, path refusals and plugin failures (src/report/messages_data.cpp); a
/// location ("file:line: ") or option ("--teq: ") before a message is kept (docs/cli.md, "Languages").
///
///   translate_message("limit derived by runsafe, not the printed standard", Language::ja, {{"index", "SI"}})
///     // "限界SIは runsafe が導出した値で、設計標準の原典値ではない"
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "runsafe/summary.hpp"

namespace runsafe {

/// The arguments of a message: name → text (numbers already formatted as the English text has them).
using MessageArgs = std::vector<std::pair<std::string, std::string>>;

/// The ids of the catalogue, in its order (e.g. "warning.pga_range", "reason.limit.derived").
std::vector<std::string> message_ids();

/// Message `id` in `lang` with `args` (and `context`, e.g. {"index", "PV"}) filled in. Throws Error
/// for an unknown id or an argument the template needs and is not given.
std::string message_text(std::string_view id, const MessageArgs& args, Language lang = Language::en,
                         const MessageArgs& context = {});

/// A message recognised in an English text: its id and its arguments.
struct RecognisedMessage {
  std::string id;
  MessageArgs args;
};
/// The catalogue's message that `english` is (its English template matched in full), or none.
std::optional<RecognisedMessage> recognise_message(std::string_view english);

/// `english` in `lang`: itself for English; for Japanese the catalogue's text (a leading "label: "
/// of a motion kept as "label："), else "(英語) " + the English text.
std::string translate_message(std::string_view english, Language lang, const MessageArgs& context = {});

/// A response definition (ResponseDefinition::describe, SiDefinition::describe: "SI = 1/2.4 ·
/// ∫_0.1^2.5 PSV(T; h=0.05) dT, trapezoid, ΔT=0.01 s [cm/s]; crest SDOF h = 0.05") in `lang`: for
/// Japanese its words translated, the formula, numbers and symbols kept.
std::string response_definition_text(std::string_view english, Language lang);

/// The title of edition `id` to show in `lang`. English: `english`. Japanese: the entry of the
/// translations file `<editions_dir>/translations/ja.yaml` (read confined to that directory; the
/// engine's own directory, so `--provisions DIR` never gets the shipped titles; a presentation catalogue, not
/// verdict data: it is no edition file and no trace hashes it), labelled "（runsafe による訳）" when
/// its source is runsafe's own translation; without an entry, `english` + "（和訳なし）". A
/// malformed translations file is an InputError (file, line, field). `editions_dir` empty: the
/// default editions directory (runsafe/paths.hpp).
std::string edition_title(const std::string& id, const std::string& english, Language lang,
                          const std::filesystem::path& editions_dir = {});

}  // namespace runsafe
