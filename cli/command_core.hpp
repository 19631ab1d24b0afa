#pragma once
// The computations and texts behind `check`, `compare`, `nomogram` and `report`, shared by those
// commands and by `runsafe serve` (serve/), so that a result over HTTP is the CLI's result: the
// same verdict summary, the same list of traces, the same option parsing, the same report context.
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <functional>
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

/// The verdict summary `runsafe check` prints on stdout (English): edition, data status,
/// structure, plugin, the steps with their outputs, response, limit, verdict headline (with the
/// "indicative" wording) and the trace line.
inline std::string verdict_summary_en(const Verdict& v, const DisplayOptions& d) {
  const Trace& t = v.trace;
  std::string o;
  // An edition that could not be found has no title: its id alone, not an empty " — ".
  const std::string title = verdict_edition_title(t, {d.precision, Language::en, {}});
  // A request refused before it was read (a control character in an id) has no edition to name.
  if (!t.request.edition.empty())
    o += fmt::format("edition   {}{}\n", t.request.edition, title.empty() ? "" : " — " + title);
  if (!t.edition_status.empty())
    o += fmt::format("data      limit: {}{}\n", t.edition_status,
                     t.ground_status.empty() ? "" : fmt::format("; {} {} spectra: {}", t.request.ground_class,
                                                                t.request.level, t.ground_status));
  // The car the limit comes from, where the verdict is read (issue 21): the edition's basis.vehicle.
  if (!t.edition_vehicle.empty()) o += fmt::format("vehicle   {} — the vehicle model behind the limit\n", t.edition_vehicle);
  if (t.request.user_motion)
    o += fmt::format("structure T_eq = {} s, user motion{} {}{}{}\n", fmt::format("{}", t.request.teq_s),
                     t.request.more_motions.empty() ? "" : "s",
                     [&] {
                       std::string names = t.request.motion_source;
                       for (const auto& m : t.request.more_motions) names += ", " + m.source;
                       return names;
                     }(),
                     t.request.level.empty() ? "" : ", level " + t.request.level,
                     t.request.ground_class.empty() ? "" : ", site ground class " + t.request.ground_class);
  else
    o += fmt::format("structure T_eq = {} s{}{}\n", fmt::format("{}", t.request.teq_s),
                     t.request.ground_class.empty() ? "" : ", ground class " + t.request.ground_class,
                     t.request.level.empty() ? "" : ", level " + t.request.level);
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
    for (const auto& w : s.warnings) o += fmt::format("      warning: {}\n", w);
  }
  // Every motion the verdict used, with what it was: a unit slip shows as an odd PGA here.
  for (const auto& m : t.motions)
    if (const std::string desc = motion_description(m, d); !desc.empty())
      o += fmt::format("motion    {}{}: {}\n", m.label, m.file.empty() || m.file == m.label ? "" : " (" + m.file + ")",
                       desc);
  if (v.status == VerdictStatus::pass || v.status == VerdictStatus::fail) {
    const char* sym = t.index.c_str();
    o += fmt::format("response  {} = {} {} ({} of {})\n", sym, display_number(v.response, d.precision), v.unit,
                     t.combination, plural(t.motions.size(), "motion"));
    o += fmt::format("limit     {}_L = {} {}\n", sym, display_number(v.limit, d.precision), v.unit);
    o += fmt::format("utilisation {}, margin {} {}\n", display_number(v.utilisation, d.precision),
                     display_number(v.margin, d.precision), v.unit);
  }
  o += fmt::format("verdict   {}\n", verdict_headline(t, d.lang));
  // An error is said once, on stderr (cmd_check): stdout only points there.
  if (t.status == "error") o += "          the error is on stderr\n";
  else if (!t.message.empty()) o += fmt::format("          {}\n", verdict_comparison(t, d));
  // The plausibility warnings belong to the verdict: repeated beside it (issue 23).
  for (const auto& w : t.warnings) o += fmt::format("warning   {}\n", w);
  if (!t.warnings.empty() && (t.status == "pass" || t.status == "fail"))
    o += fmt::format("          {}\n", message_text("verdict.rests_on_warnings",
                                                  {{"verdict", verdict_word(t.status, Language::en)},
                                                   {"warnings", plural(t.warnings.size(), "plausibility warning")},
                                                   {"count", std::to_string(t.warnings.size())}}));
  o += fmt::format("trace     {}, {}, request sha256 {}\n", plural(t.steps.size(), "step"),
                   plural(t.data_files.size(), "data file"), t.request_sha256.substr(0, 16));
  return o;
}

/// Japanese name of a data status (the closed list of docs/authoring-editions.md).
inline std::string data_status_ja(const std::string& s) {
  if (s == "printed") return "設計標準の原典値";
  if (s == "digitised") return "基準の図からデジタイズ";
  if (s == "transcribed-unverified") return "第三者による転記（未照合）";
  if (s == "reconstructed") return "runsafe による再構成";
  if (s == "derived") return "runsafe による導出";
  if (s == "fixture") return "試験用データ";
  return s;
}

/// A verdict message or a warning of the trace in Japanese, by the message catalogue
/// (runsafe/messages.hpp); a text it does not know stays English, marked "(英語)".
inline std::string message_ja(const Trace& t, const std::string& text) {
  return translate_message(text, Language::ja, {{"index", t.index.empty() ? std::string("SI") : t.index}});
}

/// The same summary in Japanese, in the standard's own terms (`runsafe check --lang ja`).
inline std::string verdict_summary_ja(const Verdict& v, const DisplayOptions& d) {
  const Trace& t = v.trace;
  const bool si = t.index != "PV";
  std::string o;
  const std::string title = verdict_edition_title(t, {d.precision, Language::ja, d.editions_dir});
  if (!t.request.edition.empty())
    o += fmt::format("走行安全性の照査  {}{}\n", t.request.edition, title.empty() ? "" : " — " + title);
  if (!t.edition_status.empty())
    o += fmt::format("データの状態      {}: {}{}\n", si ? "限界SI" : "限界PV", data_status_ja(t.edition_status),
                     t.ground_status.empty()
                         ? ""
                         : fmt::format("、地盤種別 {} {} の設計スペクトル: {}", t.request.ground_class, t.request.level,
                                       data_status_ja(t.ground_status)));
  if (!t.edition_vehicle.empty()) o += fmt::format("車両モデル        {}（限界値の根拠）\n", t.edition_vehicle);
  if (t.request.user_motion) {
    std::string names = t.request.motion_source;
    for (const auto& m : t.request.more_motions) names += "、" + m.source;
    o += fmt::format("等価固有周期      T_eq = {} s、サイト観測記録 {}{}{}\n", fmt::format("{}", t.request.teq_s), names,
                     t.request.level.empty() ? "" : "、地震動レベル " + t.request.level,
                     t.request.ground_class.empty() ? "" : "、サイトの地盤種別 " + t.request.ground_class);
  } else {
    o += fmt::format("等価固有周期      T_eq = {} s{}{}\n", fmt::format("{}", t.request.teq_s),
                     t.request.ground_class.empty() ? "" : "、地盤種別 " + t.request.ground_class,
                     t.request.level.empty() ? "" : "、地震動レベル " + t.request.level);
  }
  for (const auto& s : t.steps)
    for (const auto& w : s.warnings) o += fmt::format("  注意: {}\n", message_ja(t, w));
  for (const auto& m : t.motions)
    if (const std::string desc = motion_description(m, d); !desc.empty())
      o += fmt::format("{}  {}: {}\n", t.request.user_motion ? "観測記録" : "設計地震動", m.label, desc);
  if (v.status == VerdictStatus::pass || v.status == VerdictStatus::fail) {
    o += fmt::format("{}            {} {}（{}波の{}）\n", si ? "応答SI" : "応答PV",
                     display_number(v.response, d.precision), v.unit, t.motions.size(),
                     t.combination == "max" ? "最大" : "平均");
    o += fmt::format("{}            {} {}\n", si ? "限界SI" : "限界PV", display_number(v.limit, d.precision), v.unit);
    o += fmt::format("照査値            {}（応答／限界）、余裕 {} {}\n", display_number(v.utilisation, d.precision),
                     display_number(v.margin, d.precision), v.unit);
  }
  o += fmt::format("照査結果          {}\n", verdict_headline(t, Language::ja));
  for (const auto& w : t.warnings) o += fmt::format("注意（判定）      {}\n", message_ja(t, w));
  if (!t.warnings.empty() && (t.status == "pass" || t.status == "fail"))
    o += fmt::format("                  {}\n",
                     message_text("verdict.rests_on_warnings",
                                  {{"verdict", verdict_word(t.status, Language::ja)},
                                   {"warnings", plural(t.warnings.size(), "plausibility warning")},
                                   {"count", std::to_string(t.warnings.size())}},
                                  Language::ja));
  if (t.status == "error")  // said once, on stderr (cmd_check)
    o += "                  エラーの内容は標準エラー出力\n";
  else if (!t.message.empty())
    o += fmt::format("                  {}\n", t.status == "pass" || t.status == "fail" ? verdict_comparison(t, d)
                                                                                     : message_ja(t, t.message));
  o += fmt::format("トレース          {} 手順、{} データファイル、request sha256 {}\n", t.steps.size(),
                   t.data_files.size(), t.request_sha256.substr(0, 16));
  return o;
}

/// The summary in the language of `d`.
inline std::string verdict_summary(const Verdict& v, const DisplayOptions& d) {
  return d.lang == Language::ja ? verdict_summary_ja(v, d) : verdict_summary_en(v, d);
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
