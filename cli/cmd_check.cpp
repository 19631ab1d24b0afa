// runsafe check: one structure (T_eq, ground class, level) against one edition; traced verdict.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>

#include "commands.hpp"
#include "engine_options.hpp"
#include "runsafe/records.hpp"
#include "runsafe/summary.hpp"
#include "runsafe/units.hpp"

namespace runsafe::cli {
namespace {

struct CheckArgs {
  EngineArgs engine;
  std::string edition, ground, level, json, motion, motion_units, motion_format = "auto", teq, lang = "en";
  double motion_dt = 0.0;
  int precision = 4;
  bool quiet = false;
};

void print_verdict(const Verdict& v, const DisplayOptions& d) {
  const Trace& t = v.trace;
  fmt::print("edition   {} — {}\n", t.request.edition, t.edition_title);
  if (!t.edition_status.empty())
    fmt::print("data      limit: {}{}\n", t.edition_status,
               t.ground_status.empty() ? "" : fmt::format("; {} {} spectra: {}", t.request.ground_class,
                                                          t.request.level, t.ground_status));
  if (t.request.user_motion)
    fmt::print("structure T_eq = {} s, user motion {}{}{}\n", fmt::format("{}", t.request.teq_s),
               t.request.motion_source, t.request.level.empty() ? "" : ", level " + t.request.level,
               t.request.ground_class.empty() ? "" : ", site ground class " + t.request.ground_class);
  else
    fmt::print("structure T_eq = {} s, ground class {}, level {}\n", fmt::format("{}", t.request.teq_s),
               t.request.ground_class, t.request.level);
  if (!t.plugin.name.empty())
    fmt::print("plugin    {} {} ({}, ABI {})\n", t.plugin.name, t.plugin.version,
               t.plugin.builtin ? "built-in" : t.plugin.file, t.plugin.abi_version);
  // Clause references once per edition: when none is known, say so once instead of per step.
  const bool no_clauses = std::all_of(t.steps.begin(), t.steps.end(),
                                      [](const TraceStep& s) { return clause_unknown(s.clause); });
  if (no_clauses && !t.steps.empty()) fmt::print("clauses   not known (the edition gives no clause numbers)\n");
  for (std::size_t i = 0; i < t.steps.size(); ++i) {
    const auto& s = t.steps[i];
    fmt::print("  {}. {}{}\n", i + 1, s.id, no_clauses ? std::string() : fmt::format(" — {}", s.clause));
    for (const auto& q : s.outputs) fmt::print("      {:<28} {}\n", q.name, display_quantity(q, d));
    for (const auto& w : s.warnings) fmt::print("      warning: {}\n", w);
  }
  // Every motion the verdict used, with what it was: a unit slip shows as an odd PGA here.
  for (const auto& m : t.motions)
    if (const std::string desc = motion_description(m, d); !desc.empty())
      fmt::print("motion    {}{}: {}\n", m.label, m.file.empty() || m.file == m.label ? "" : " (" + m.file + ")", desc);
  if (v.status == VerdictStatus::pass || v.status == VerdictStatus::fail) {
    const char* sym = t.index.c_str();
    fmt::print("response  {} = {} {} ({} of {})\n", sym, display_number(v.response, d.precision), v.unit,
               t.combination, plural(t.motions.size(), "motion"));
    fmt::print("limit     {}_L = {} {}\n", sym, display_number(v.limit, d.precision), v.unit);
    fmt::print("utilisation {}, margin {} {}\n", display_number(v.utilisation, d.precision),
               display_number(v.margin, d.precision), v.unit);
  }
  fmt::print("verdict   {}\n", verdict_headline(t, d.lang));
  if (!t.message.empty()) fmt::print("          {}\n", verdict_comparison(t, d));
  fmt::print("trace     {}, {}, request sha256 {}\n", plural(t.steps.size(), "step"),
             plural(t.data_files.size(), "data file"), t.request_sha256.substr(0, 16));
}

// The verdict summary in Japanese, in the standard's own terms (the step list stays English).
void print_verdict_ja(const Verdict& v, const DisplayOptions& d) {
  const Trace& t = v.trace;
  fmt::print("走行安全性の照査  {} — {}\n", t.request.edition, t.edition_title);
  if (t.request.user_motion)
    fmt::print("等価固有周期      T_eq = {} s、サイト観測記録 {}\n", fmt::format("{}", t.request.teq_s),
               t.request.motion_source);
  else
    fmt::print("等価固有周期      T_eq = {} s、地盤種別 {}、地震動レベル {}\n", fmt::format("{}", t.request.teq_s),
               t.request.ground_class, t.request.level);
  if (v.status == VerdictStatus::pass || v.status == VerdictStatus::fail) {
    const bool si = t.index == "SI";
    fmt::print("{}            {} {}（{}波の{}）\n", si ? "応答SI" : "応答PV", display_number(v.response, d.precision),
               v.unit, t.motions.size(), t.combination == "max" ? "最大" : "平均");
    fmt::print("{}            {} {}\n", si ? "限界SI" : "限界PV", display_number(v.limit, d.precision), v.unit);
    fmt::print("照査値            {}（応答／限界）、余裕 {} {}\n", display_number(v.utilisation, d.precision),
               display_number(v.margin, d.precision), v.unit);
  }
  fmt::print("照査結果          {}\n", verdict_headline(t, Language::ja));
  if (!t.message.empty()) fmt::print("                  {}\n", verdict_comparison(t, d));
  fmt::print("トレース          {} 手順、{} データファイル、request sha256 {}\n", t.steps.size(), t.data_files.size(),
             t.request_sha256.substr(0, 16));
}

int run(const CheckArgs& a) {
  const double teq = parse_period_option("--teq", a.teq);
  Engine engine(a.engine.options());
  AssessmentRequest r;
  r.edition = a.edition;
  r.ground_class = a.ground;
  r.level = a.level;
  r.teq_s = teq;
  if (!a.motion.empty()) {
    RecordOptions o;
    o.format = a.motion_format;
    if (!a.motion_units.empty()) o.unit = parse_accel_unit(a.motion_units);
    if (a.motion_dt > 0.0) o.dt = a.motion_dt;
    r.motion = read_record(a.motion, o);
  } else if (a.ground.empty()) {
    throw Error("check: give --ground CLASS (e.g. G3) or --motion FILE");
  }
  const Verdict v = engine.assess(r);
  if (!a.json.empty()) write_text_file(a.json, to_json(v.trace));
  const DisplayOptions d{a.precision, parse_language(a.lang)};
  if (!a.quiet && a.json != "-") {
    if (d.lang == Language::ja) print_verdict_ja(v, d);
    else print_verdict(v, d);
  }
  if (v.status == VerdictStatus::error && a.json != "-")
    std::cerr << error_line(v.message);
  return exit_code(v.status);
}

const Registrar reg("check", 20, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CheckArgs>();
  auto* c = app.add_subcommand(
      "check", "Assess one structure against an edition: verdict and trace (exit 0 pass, 1 fail, "
               "2 not applicable, 3 error)");
  c->add_option("--edition", args->edition, "Edition id (default: provisions/defaults.yaml)");
  c->add_option("--ground", args->ground, "Ground class (G0 ... G5)");
  c->add_option("--level", args->level, "Seismic level: L1 (default), L2-II");
  c->add_option("--teq", args->teq, "Equivalent natural period T_eq [s]")->required();
  c->add_option("--json", args->json, "Write the trace JSON to FILE ('-' = stdout)");
  c->add_option("--motion", args->motion, "A ground-motion record instead of the class's design motions");
  c->add_option("--motion-format", args->motion_format, "Record format of --motion (default auto)");
  c->add_option("--motion-units", args->motion_units, "Units of a plain-text --motion (gal, g, m/s2)");
  c->add_option("--motion-dt", args->motion_dt, "Time step of a one-column plain-text --motion [s]");
  c->add_option("--precision", args->precision, "Significant digits of displayed numbers (default 4; the "
                                               "JSON trace keeps full precision)")
      ->check(CLI::Range(1, 17));
  c->add_option("--lang", args->lang, "Language of the verdict summary: en (default) or ja")
      ->check(CLI::IsMember({"en", "ja"}));
  c->add_flag("-q,--quiet", args->quiet, "No summary on stdout");
  args->engine.add(c);
  c->callback([args, &exit_code] { exit_code = run(*args); });
});

}  // namespace
}  // namespace runsafe::cli
