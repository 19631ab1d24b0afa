#pragma once
// The computations and texts behind `check`, `compare`, `nomogram` and `report`, shared by those
// commands and by `runsafe serve` (serve/), so that a result over HTTP is the CLI's result: the
// same verdict summary, the same list of traces, the same option parsing, the same report context.
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "runsafe/engine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/messages.hpp"
#include "runsafe/nomogram.hpp"
#include "runsafe/report.hpp"
#include "runsafe/summary.hpp"

namespace runsafe::cli {

/// The edition's title as every verdict shows it, in `d.lang` (edition_title(): the translations
/// file's entry in Japanese). It is where the limit's basis is said in words: "derived by runsafe",
/// "reconstructed", "not the printed curve", and the car's calibration label ("calibrated to
/// published behaviour, not a manufacturer's data"). `check`'s summary, `compare`'s rows, `batch`'s
/// summary and the HTTP summary (the page's verdict and comparison column) all take it from here.
inline std::string verdict_edition_title(const std::string& edition, const std::string& english_title,
                                         const DisplayOptions& d) {
  return edition_title(edition, english_title, d.lang, d.editions_dir);
}
/// verdict_edition_title() of a verdict's trace (its edition and English title).
inline std::string verdict_edition_title(const Trace& t, const DisplayOptions& d) {
  return verdict_edition_title(t.request.edition, t.edition_title, d);
}

/// The text of data status `s` (the closed list of docs/authoring-editions.md; the catalogue's
/// data_status.* rows) in `lang`; a status outside that list as it is.
inline std::string data_status_text(const std::string& s, Language lang) {
  for (const char* k : {"printed", "digitised", "transcribed-unverified", "reconstructed", "derived", "fixture"})
    if (s == k) return message_text(std::string("data_status.") + k, {}, lang);
  return s;
}
/// Japanese name of a data status (data_status_text()).
inline std::string data_status_ja(const std::string& s) { return data_status_text(s, Language::ja); }

/// A verdict message or a warning of the trace in Japanese, by the message catalogue
/// (runsafe/messages.hpp); a text it does not know stays English, marked "(英語)".
inline std::string message_ja(const Trace& t, const std::string& text) {
  return translate_message(text, Language::ja, {{"index", t.index.empty() ? std::string("SI") : t.index}});
}

/// The verdict summary `runsafe check` prints on stdout, in `d.lang`, line by line from the
/// catalogue's check.* rows: edition, data status, vehicle, structure, the motions, response, limit,
/// verdict headline (with the "indicative" wording), the verdict's warnings and the trace line.
/// English also lists the plugin and the steps with their outputs; Japanese, in the standard's own
/// terms, only the steps' warnings, and gives the comparison after the verdict's warnings.
inline std::string verdict_summary(const Verdict& v, const DisplayOptions& d) {
  const Trace& t = v.trace;
  const bool ja = d.lang == Language::ja;
  const auto line = [&](const char* id, const MessageArgs& args = {}) { return message_text(id, args, d.lang) + "\n"; };
  const auto text = [&](const char* id, const MessageArgs& args = {}) { return message_text(id, args, d.lang); };
  // The Japanese names the index as the standard does (SI unless PV); the English as the trace has it.
  const std::string index = ja ? std::string(t.index == "PV" ? "PV" : "SI") : t.index;
  std::string o;
  // An edition that could not be found has no title: its id alone, not an empty " — " (nor, in
  // Japanese, the "no translation" mark of an empty title).
  const std::string title =
      t.edition_title.empty()
          ? std::string()
          : verdict_edition_title(t, {d.precision, d.lang, ja ? d.editions_dir : std::filesystem::path{}});
  // A request refused before it was read (a control character in an id) has no edition to name.
  if (!t.request.edition.empty())
    o += title.empty() ? line("check.edition", {{"edition", t.request.edition}})
                       : line("check.edition_titled", {{"edition", t.request.edition}, {"title", title}});
  if (!t.edition_status.empty()) {
    const std::string status = data_status_text(t.edition_status, d.lang);
    o += t.ground_status.empty()
             ? line("check.data", {{"status", status}, {"index", index}})
             : line("check.data_spectra", {{"status", status},
                                           {"index", index},
                                           {"ground", t.request.ground_class},
                                           {"level", t.request.level},
                                           {"spectra", data_status_text(t.ground_status, d.lang)}});
  }
  // The car the limit comes from, where the verdict is read (issue 21): the edition's basis.vehicle.
  if (!t.edition_vehicle.empty()) o += line("check.vehicle", {{"vehicle", t.edition_vehicle}});
  const std::string teq = fmt::format("{}", t.request.teq_s);
  if (t.request.user_motion) {
    std::string names = t.request.motion_source;
    for (const auto& m : t.request.more_motions) names += text("check.list_separator") + m.source;
    o += text(t.request.more_motions.empty() ? "check.structure.record" : "check.structure.records",
              {{"teq", teq}, {"names", names}});
    if (!t.request.level.empty()) o += text("check.structure.level", {{"level", t.request.level}});
    if (!t.request.ground_class.empty()) o += text("check.structure.site_class", {{"ground", t.request.ground_class}});
  } else {
    o += text("check.structure.design", {{"teq", teq}});
    if (!t.request.ground_class.empty()) o += text("check.structure.ground", {{"ground", t.request.ground_class}});
    if (!t.request.level.empty()) o += text("check.structure.level", {{"level", t.request.level}});
  }
  o += "\n";
  if (ja) {
    for (const auto& s : t.steps)
      for (const auto& w : s.warnings) o += line("check.step_warning", {{"warning", message_ja(t, w)}});
  } else {
    if (!t.plugin.name.empty())
      o += fmt::format("plugin    {} {} ({}, ABI {})\n", t.plugin.name, t.plugin.version,
                       t.plugin.builtin ? "built-in" : t.plugin.file, t.plugin.abi_version);
    // Clause references once per edition: when none is known, say so once instead of per step.
    const bool no_clauses = std::all_of(t.steps.begin(), t.steps.end(),
                                        [](const TraceStep& s) { return clause_unknown(s.clause); });
    if (no_clauses && !t.steps.empty()) o += "clauses   not known (the edition gives no clause numbers)\n";
    for (std::size_t i = 0; i < t.steps.size(); ++i) {
      const auto& s = t.steps[i];
      o += fmt::format("  {}. {}{}\n", i + 1, s.id, no_clauses ? std::string() : fmt::format(" — {}", s.clause));
      for (const auto& q : s.outputs) o += fmt::format("      {:<28} {}\n", q.name, display_quantity(q, d));
      for (const auto& w : s.warnings) o += line("check.step_warning", {{"warning", w}});
    }
  }
  // Every motion the verdict used, with what it was: a unit slip shows as an odd PGA here.
  for (const auto& m : t.motions)
    if (const std::string desc = motion_description(m, d); !desc.empty()) {
      const bool file = !m.file.empty() && m.file != m.label;
      const char* id = t.request.user_motion ? (file ? "check.motion.record_file" : "check.motion.record")
                                             : (file ? "check.motion.design_file" : "check.motion.design");
      o += line(id, {{"label", m.label}, {"file", m.file}, {"description", desc}});
    }
  if (v.status == VerdictStatus::pass || v.status == VerdictStatus::fail) {
    const std::string rule =
        t.combination == "max" || t.combination == "mean" ? text(("compare.rule." + t.combination).c_str())
        : ja                                              ? text("compare.rule.mean")
                                                          : t.combination;
    o += line("check.response", {{"index", index},
                                 {"response", display_number(v.response, d.precision)},
                                 {"unit", v.unit},
                                 {"rule", rule},
                                 {"motions", plural(t.motions.size(), "motion")},
                                 {"n", std::to_string(t.motions.size())}});
    o += line("check.limit", {{"index", index}, {"limit", display_number(v.limit, d.precision)}, {"unit", v.unit}});
    o += line("check.utilisation", {{"utilisation", display_number(v.utilisation, d.precision)},
                                    {"margin", display_number(v.margin, d.precision)},
                                    {"unit", v.unit}});
  }
  o += line("check.verdict", {{"headline", verdict_headline(t, d.lang)}});
  // An error is said once, on stderr (cmd_check): stdout only points there.
  const std::string under = t.status == "error"  ? line("check.error_on_stderr")
                            : t.message.empty() ? std::string()
                                                : line("check.continued", {{"text", verdict_comparison(t, d)}});
  if (!ja) o += under;
  // The plausibility warnings belong to the verdict: repeated beside it (issue 23).
  for (const auto& w : t.warnings) o += line("check.verdict_warning", {{"warning", ja ? message_ja(t, w) : w}});
  if (!t.warnings.empty() && (t.status == "pass" || t.status == "fail"))
    o += line("check.continued", {{"text", message_text("verdict.rests_on_warnings",
                                                        {{"verdict", verdict_word(t.status, d.lang)},
                                                         {"warnings", plural(t.warnings.size(), "plausibility warning")},
                                                         {"count", std::to_string(t.warnings.size())}},
                                                        d.lang)}});
  if (ja) o += under;
  o += line("check.trace", {{"steps", plural(t.steps.size(), "step")},
                            {"files", plural(t.data_files.size(), "data file")},
                            {"n", std::to_string(t.steps.size())},
                            {"n_files", std::to_string(t.data_files.size())},
                            {"sha256", t.request_sha256.substr(0, 16)}});
  return o;
}

/// `runsafe compare`: the structure through every edition of the catalog, in id order (only those
/// of `only`, in its order, when given: `compare --editions`; an unknown id is an Error listing the
/// known ones). With `motions`, the structure under that set of site records (combined by `rule`,
/// else by each edition's rule) instead of the class's design motions.
inline std::vector<Verdict> compare_editions(Engine& engine, const std::string& ground, const std::string& level,
                                             double teq, const std::vector<Motion>& motions = {},
                                             std::optional<Combination> rule = {},
                                             const std::vector<std::string>& only = {}) {
  for (const auto& id : only) (void)engine.editions().at(id);  // an unknown id: refused before any run
  std::vector<Verdict> verdicts;
  for (const auto& id : only.empty() ? engine.editions().ids() : only) {
    AssessmentRequest r;
    r.edition = id;
    r.ground_class = ground;
    r.level = level;
    r.teq_s = teq;
    if (!motions.empty()) {
      r.motion = motions.front();
      r.more_motions.assign(motions.begin() + 1, motions.end());
      r.combination = rule;
    }
    verdicts.push_back(engine.assess(r));
  }
  return verdicts;
}

/// The JSON list of the traces that `runsafe compare --json` writes.
inline std::string traces_json_array(const std::vector<Verdict>& verdicts) {
  std::string out = "[\n";
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    std::string t = to_json(verdicts[i].trace);
    while (!t.empty() && t.back() == '\n') t.pop_back();
    out += t + (i + 1 < verdicts.size() ? ",\n" : "\n");
  }
  out += "]\n";
  return out;
}

/// The words of a comparison's rows in `words.lang`, a row per verdict in their order (the words of
/// `runsafe compare --lang`): edition, status, verdict, headline, edition_title, indicative,
/// indicative_reasons, comparison (pass, fail) and message (a not-applicable or error row, by the
/// message catalogue; `shown` gives the message as the caller shows it, e.g. with relative paths).
/// `/api/compare?view=summary` answers these rows; the C and Python APIs' compare give the same.
inline nlohmann::json compare_rows_json(const std::vector<Verdict>& verdicts, const DisplayOptions& words,
                                        std::string (*shown)(const std::string&) = nullptr) {
  const Language lang = words.lang;
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& v : verdicts) {
    const Trace& t = v.trace;
    std::vector<std::string> reasons;
    for (const auto& x : t.indicative_reasons) reasons.push_back(indicative_reason(t, x, lang));
    const bool valued = v.status == VerdictStatus::pass || v.status == VerdictStatus::fail;
    rows.push_back(nlohmann::json{
        {"edition", t.request.edition},
        {"status", t.status},
        {"verdict", verdict_word(t.status, lang)},
        {"headline", verdict_headline(t, lang)},
        {"edition_title", verdict_edition_title(t, words)},
        {"indicative", t.indicative},
        {"indicative_reasons", reasons},
        {"comparison", valued && !t.message.empty() ? verdict_comparison(t, words) : std::string()},
        {"message", valued ? std::string() : translate_message(shown ? shown(v.message) : v.message, lang)}});
  }
  return rows;
}

/// "TEQ,VALUE" of `--mark` → the two numbers (a clear message otherwise); `option` names the
/// option or field in the message.
inline std::pair<double, double> parse_mark(const std::string& s, const std::string& option = "--mark") {
  const auto comma = s.find(',');
  double a = 0, b = 0;
  std::size_t ia = 0, ib = 0;
  try {
    if (comma == std::string::npos) throw std::invalid_argument("no comma");
    const std::string sa = s.substr(0, comma), sb = s.substr(comma + 1);
    a = std::stod(sa, &ia);
    b = std::stod(sb, &ib);
    if (ia != sa.size() || ib != sb.size()) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw Error(fmt::format("{}: expected TEQ,VALUE (e.g. 0.8,12.5), got \"{}\"", option, s));
  }
  if (!(a > 0.0) || !(b >= 0.0))
    throw Error(fmt::format("{}: T_eq must be > 0 and the value >= 0, got \"{}\"", option, s));
  return {a, b};
}

/// "SI" or "PV" of `--index`.
inline IndexKind parse_index(const std::string& s, const std::string& option = "--index") {
  if (s == "SI") return IndexKind::SI;
  if (s == "PV") return IndexKind::PV;
  throw Error(fmt::format("{}: expected SI or PV, got \"{}\"", option, s));
}

/// What `runsafe report` adds to a trace besides the title block: the replay and the figure.
struct ReportSetup {
  std::vector<std::string> classes;  ///< ground classes of the figure (empty: all)
  unsigned threads = 0;              ///< nomogram threads (0: all cores)
  bool no_figure = false, no_verify = false;
  bool motion_given = false;         ///< a user motion was given (for the replay note)
};

/// The replay and the figure of `runsafe report` (the context's title, precision and language are
/// left to the caller). `motion` reads the trace's user motion, if any (inside the replay: a record
/// that cannot be read is a "replay not possible" note, not an error).
inline void add_replay_and_figure(Engine& engine, const Trace& t,
                                  const std::function<std::vector<Motion>()>& read_motions, const ReportSetup& s,
                                  ReportContext& ctx) {
  // The user motions of the trace (for the replay and for the site record's own curve).
  std::vector<Motion> motions;
  std::string motion_error;
  try {
    if (read_motions) motions = read_motions();
  } catch (const std::exception& e) {
    motion_error = e.what();
  }
  const bool several = !t.request.more_motions.empty();
  // Replay first: what the page says on top depends on it.
  if (!s.no_verify) {
    try {
      if (!motion_error.empty()) throw Error(motion_error);
      ctx.verify = verify_trace(engine, t, motions);
    } catch (const std::exception& e) {
      ctx.verify_error = fmt::format("replay not possible: {}", e.what());
      if (t.request.user_motion && !s.motion_given)
        ctx.verify_error += several ? " (give every record of the set with --motion)" : " (give the record with --motion)";
    }
  } else {
    ctx.verify_error = "the report was made with --no-verify";
  }
  const bool self_consistent = trace_self_check(t).empty();
  // The figure: the trace's edition and level with the check point (computed with the data
  // installed now; the replay section says whether that data is the trace's).
  if (!s.no_figure) {
    try {
      NomogramOptions o;
      o.editions = {t.request.edition};
      o.index = t.index == "PV" ? IndexKind::PV : IndexKind::SI;
      o.level = t.request.level;
      // The check's own class unless others are asked for: the curve the point belongs to, drawn
      // in about a sixth of the time of all six classes.
      o.ground_classes = s.classes.empty() && !t.request.ground_class.empty() && !t.request.user_motion
                             ? std::vector<std::string>{t.request.ground_class}
                             : s.classes;
      o.threads = s.threads;
      const bool ja = ctx.lang == Language::ja;
      o.lang = ja ? "ja" : "";
      // A site record's report draws the record's own curve, never the classes' curves as if they
      // were the user's (those only when asked for with --ground).
      const bool site = t.request.user_motion;
      if (site) o.class_curves = !s.classes.empty();
      // The check point is a verdict drawn: only for a verdict the replay reproduced (issue 23, N3).
      const bool replayed = ctx.verify && ctx.verify->reproduced;
      if ((t.status == "pass" || t.status == "fail") && self_consistent && !replayed) {
        ctx.figure_notes.push_back(fmt::format("No check point: the recorded verdict was not reproduced by a replay "
                                               "({}).",
                                               ctx.verify ? "the replay differs" : ctx.verify_error));
      } else if ((t.status == "pass" || t.status == "fail") && self_consistent) {
        o.mark_teq = t.request.teq_s;
        o.mark_value = t.response;
        o.mark_label = ja ? (site ? std::string("この照査（サイト観測記録）")
                                  : fmt::format("この照査（{} {}）", t.request.ground_class, t.request.level))
                          : site ? (several ? "this check (site records)" : "this check (site record)")
                                 : fmt::format("this check ({} {})", t.request.ground_class, t.request.level);
      } else {
        ctx.figure_notes.push_back(fmt::format("No check point: the verdict is {} ({}).", t.status,
                                               self_consistent ? t.message : trace_self_check(t)));
      }
      Nomogram n = build_nomogram(engine, o);
      if (site) {
        n.level = t.request.level;  // empty when the user stated none
        // Only the trace's own records (matched by their samples hash) make its curve.
        std::vector<Motion> own;
        std::vector<std::string> labels;
        std::vector<std::string> want{t.request.motion_samples_sha256};
        for (const auto& m : t.request.more_motions) want.push_back(m.samples_sha256);
        for (const auto& m : motions)
          if (std::find(want.begin(), want.end(), motion_samples_sha256(m)) != want.end()) own.push_back(m);
        if (!own.empty() && own.size() == want.size()) {
          for (const auto& m : t.motions) labels.push_back(m.label);
          if (labels.size() != own.size()) {
            labels.clear();
            for (const auto& m : own) labels.push_back(m.provenance().source);
          }
          // In the trace's order, so the labels match.
          std::vector<Motion> ordered;
          for (const auto& h : want)
            for (const auto& m : own)
              if (motion_samples_sha256(m) == h) {
                ordered.push_back(m);
                break;
              }
          std::optional<Combination> rule;
          if (t.combination == "mean") rule = Combination::mean;
          if (t.combination == "max") rule = Combination::max;
          add_site_curves(n, engine, o, ordered, labels, rule);
        } else {
          ctx.figure_notes.push_back(several ? "No site-record curve: give every record of the set with --motion "
                                               "to draw their response over T_eq."
                                             : "No site-record curve: give the record with --motion to draw its "
                                               "response over T_eq.");
        }
      }
      ctx.figure_svg = nomogram_svg(n);
      if (ja)
        ctx.figure_notes.push_back(site ? "曲線は報告書作成時にインストールされた版・プラグインと与えられた観測記録で計算した；"
                                          "点はトレースに記録された応答である。"
                                        : "曲線は報告書作成時にインストールされた版・プラグイン・設計地震動で計算した；"
                                          "点はトレースに記録された応答である。");
      else ctx.figure_notes.push_back(
          site ? "The curves are computed with the editions and plugins installed when the report was made and "
                 "the site record(s) given; the point is the trace's recorded response."
               : "The curves are computed with the editions, plugins and design motions installed when the "
                 "report was made; the point is the trace's recorded response.");
    } catch (const std::exception& e) {
      ctx.figure_notes.push_back(fmt::format("No figure: {}", e.what()));
    }
  }
}

/// The same with at most one user motion (the form `runsafe serve` uses).
inline void add_replay_and_figure(Engine& engine, const Trace& t,
                                  const std::function<std::optional<Motion>()>& motion, const ReportSetup& s,
                                  ReportContext& ctx) {
  add_replay_and_figure(
      engine, t,
      std::function<std::vector<Motion>()>([&motion]() {
        std::vector<Motion> v;
        if (motion)
          if (auto m = motion()) v.push_back(std::move(*m));
        return v;
      }),
      s, ctx);
}

}  // namespace runsafe::cli
