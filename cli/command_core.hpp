#pragma once
// The computations and texts behind `check`, `compare`, `nomogram` and `report`, shared by those
// commands and by `runsafe serve` (serve/), so that a result over HTTP is the CLI's result: the
// same verdict summary, the same list of traces, the same option parsing, the same report context.
#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "runsafe/engine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/nomogram.hpp"
#include "runsafe/report.hpp"
#include "runsafe/summary.hpp"

namespace runsafe::cli {

/// The verdict summary `runsafe check` prints on stdout (English): edition, data status,
/// structure, plugin, the steps with their outputs, response, limit, verdict headline (with the
/// "indicative" wording) and the trace line.
inline std::string verdict_summary_en(const Verdict& v, const DisplayOptions& d) {
  const Trace& t = v.trace;
  std::string o;
  o += fmt::format("edition   {} — {}\n", t.request.edition, t.edition_title);
  if (!t.edition_status.empty())
    o += fmt::format("data      limit: {}{}\n", t.edition_status,
                     t.ground_status.empty() ? "" : fmt::format("; {} {} spectra: {}", t.request.ground_class,
                                                                t.request.level, t.ground_status));
  if (t.request.user_motion)
    o += fmt::format("structure T_eq = {} s, user motion {}{}{}\n", fmt::format("{}", t.request.teq_s),
                     t.request.motion_source, t.request.level.empty() ? "" : ", level " + t.request.level,
                     t.request.ground_class.empty() ? "" : ", site ground class " + t.request.ground_class);
  else
    o += fmt::format("structure T_eq = {} s, ground class {}, level {}\n", fmt::format("{}", t.request.teq_s),
                     t.request.ground_class, t.request.level);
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
  if (!t.message.empty()) o += fmt::format("          {}\n", verdict_comparison(t, d));
  o += fmt::format("trace     {}, {}, request sha256 {}\n", plural(t.steps.size(), "step"),
                   plural(t.data_files.size(), "data file"), t.request_sha256.substr(0, 16));
  return o;
}

/// The same summary in Japanese, in the standard's own terms (`runsafe check --lang ja`).
inline std::string verdict_summary_ja(const Verdict& v, const DisplayOptions& d) {
  const Trace& t = v.trace;
  std::string o;
  o += fmt::format("走行安全性の照査  {} — {}\n", t.request.edition, t.edition_title);
  if (t.request.user_motion)
    o += fmt::format("等価固有周期      T_eq = {} s、サイト観測記録 {}\n", fmt::format("{}", t.request.teq_s),
                     t.request.motion_source);
  else
    o += fmt::format("等価固有周期      T_eq = {} s、地盤種別 {}、地震動レベル {}\n",
                     fmt::format("{}", t.request.teq_s), t.request.ground_class, t.request.level);
  if (v.status == VerdictStatus::pass || v.status == VerdictStatus::fail) {
    const bool si = t.index == "SI";
    o += fmt::format("{}            {} {}（{}波の{}）\n", si ? "応答SI" : "応答PV",
                     display_number(v.response, d.precision), v.unit, t.motions.size(),
                     t.combination == "max" ? "最大" : "平均");
    o += fmt::format("{}            {} {}\n", si ? "限界SI" : "限界PV", display_number(v.limit, d.precision), v.unit);
    o += fmt::format("照査値            {}（応答／限界）、余裕 {} {}\n", display_number(v.utilisation, d.precision),
                     display_number(v.margin, d.precision), v.unit);
  }
  o += fmt::format("照査結果          {}\n", verdict_headline(t, Language::ja));
  if (!t.message.empty()) o += fmt::format("                  {}\n", verdict_comparison(t, d));
  o += fmt::format("トレース          {} 手順、{} データファイル、request sha256 {}\n", t.steps.size(),
                   t.data_files.size(), t.request_sha256.substr(0, 16));
  return o;
}

/// The summary in the language of `d`.
inline std::string verdict_summary(const Verdict& v, const DisplayOptions& d) {
  return d.lang == Language::ja ? verdict_summary_ja(v, d) : verdict_summary_en(v, d);
}

/// `runsafe compare`: the structure through every edition of the catalog, in id order.
inline std::vector<Verdict> compare_editions(Engine& engine, const std::string& ground, const std::string& level,
                                             double teq) {
  std::vector<Verdict> verdicts;
  for (const auto& id : engine.editions().ids()) {
    AssessmentRequest r;
    r.edition = id;
    r.ground_class = ground;
    r.level = level;
    r.teq_s = teq;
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
                                  const std::function<std::optional<Motion>()>& motion, const ReportSetup& s,
                                  ReportContext& ctx) {
  // Replay first: what the page says on top depends on it.
  if (!s.no_verify) {
    try {
      ctx.verify = verify_trace(engine, t, motion ? motion() : std::nullopt);
    } catch (const std::exception& e) {
      ctx.verify_error = fmt::format("replay not possible: {}", e.what());
      if (t.request.user_motion && !s.motion_given) ctx.verify_error += " (give the record with --motion)";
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
      o.ground_classes = s.classes;
      o.threads = s.threads;
      if ((t.status == "pass" || t.status == "fail") && self_consistent) {
        o.mark_teq = t.request.teq_s;
        o.mark_value = t.response;
        o.mark_label = t.request.user_motion ? "this check (site record)"
                                             : fmt::format("this check ({} {})", t.request.ground_class,
                                                           t.request.level);
      } else {
        ctx.figure_notes.push_back(fmt::format("No check point: the verdict is {} ({}).", t.status,
                                               self_consistent ? t.message : trace_self_check(t)));
      }
      const Nomogram n = build_nomogram(engine, o);
      ctx.figure_svg = nomogram_svg(n);
      ctx.figure_notes.push_back(
          "The curves are computed with the editions, plugins and design motions installed when the "
          "report was made; the point is the trace's recorded response.");
    } catch (const std::exception& e) {
      ctx.figure_notes.push_back(fmt::format("No figure: {}", e.what()));
    }
  }
}

}  // namespace runsafe::cli
