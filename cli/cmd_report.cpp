// runsafe report: a trace as a self-contained HTML page or as Markdown, with the nomogram and the
// check point, every step, value and hash, and the replay result.
#include <fmt/format.h>

#include <filesystem>

#include <algorithm>
#include <iostream>

#include "command_core.hpp"
#include "commands.hpp"
#include "engine_options.hpp"
#include "motion_args.hpp"
#include "runsafe/nomogram.hpp"
#include "progress.hpp"
#include "runsafe/records.hpp"
#include "runsafe/report.hpp"
#include "runsafe/summary.hpp"
#include "runsafe/units.hpp"

namespace runsafe::cli {

Trace read_trace_file(const std::string& file);  // cmd_verify.cpp

namespace {

struct ReportArgs {
  EngineArgs engine;
  MotionArgs motions;
  std::string trace, html, md, lang = "en", title_file;
  std::vector<std::string> classes;
  TitleBlock title;
  unsigned threads = 0;
  int precision = 4;
  bool no_figure = false, no_verify = false, quiet = false;
};

// Two outputs of one run naming the same file: refused before anything is written (else the
// second replaces the first after it was committed, and the run fails half-written).
std::string same_file_key(const std::string& f) {
  std::error_code ec;
  const auto p = std::filesystem::weakly_canonical(std::filesystem::absolute(f), ec);
  return (ec ? std::filesystem::absolute(f).lexically_normal() : p).string();
}

void require_distinct_outputs(const ReportArgs& a) {
  std::vector<std::pair<std::string, std::string>> outs;  // (option, file)
  if (!a.html.empty() && a.html != "-") outs.emplace_back("--html", a.html);
  if (!a.md.empty() && a.md != "-") {
    outs.emplace_back("--md", a.md);
    if (!a.no_figure)
      outs.emplace_back("the Markdown's figure (--md FILE with .nomogram.svg)",
                        std::filesystem::path(a.md).replace_extension(".nomogram.svg").string());
  }
  for (std::size_t i = 0; i < outs.size(); ++i)
    for (std::size_t j = i + 1; j < outs.size(); ++j)
      if (same_file_key(outs[i].second) == same_file_key(outs[j].second))
        throw Error(fmt::format("report: {} and {} name the same file '{}'; nothing was written",
                                outs[i].first, outs[j].first, outs[j].second));
}

int run(const ReportArgs& a) {
  set_message_language(parse_language(a.lang));  // its errors (and the plugin guards') in its language
  if (a.html.empty() && a.md.empty()) throw Error("report: give --html FILE and/or --md FILE");
  require_distinct_outputs(a);
  const Trace t = read_trace_file(a.trace);
  Engine engine(a.engine.options());
  ReportContext ctx;
  ctx.precision = a.precision;
  ctx.lang = parse_language(a.lang);
  ctx.editions_dir = engine.editions().directory();  // the titles of --provisions DIR
  ctx.title = a.title_file.empty() ? a.title : read_title_block(a.title_file, a.title);

  ReportSetup setup;
  setup.classes = a.classes;
  setup.threads = a.threads;
  setup.no_figure = a.no_figure;
  setup.no_verify = a.no_verify;
  setup.motion_given = a.motions.given();
  {
    Progress progress(setup.no_figure ? "report: replaying the check" : "report: replaying the check and drawing the nomogram",
                      !a.quiet);
    add_replay_and_figure(engine, t, std::function<std::vector<Motion>()>([&a] { return a.motions.read(); }), setup,
                          ctx);
  }
  const bool self_consistent = trace_self_check(t).empty();
  const bool reproduced = ctx.verify && ctx.verify->reproduced && self_consistent;
  if (!a.html.empty()) write_text_file(a.html, report_html(t, ctx));
  if (!a.md.empty()) {
    if (!ctx.figure_svg.empty() && a.md != "-") {
      // Markdown cannot inline the figure: it sits next to the .md file.
      const std::filesystem::path svg = std::filesystem::path(a.md).replace_extension(".nomogram.svg");
      write_text_file(svg.string(), ctx.figure_svg);
      ctx.figure_file = svg.filename().string();
    }
    write_text_file(a.md, report_markdown(t, ctx));
  }
  const bool not_reproduced = !reproduced && (ctx.verify || !self_consistent);
  if (!a.quiet) {
    const bool ja = ctx.lang == Language::ja;
    if (not_reproduced) {
      const std::string cause = ctx.verify && !ctx.verify->root_cause.empty() ? ctx.verify->root_cause
                                                                                : trace_self_check(t);
      std::cerr << (ja ? fmt::format("report: 再現されない：{}。報告書に照査結果は示さない\n",
                                     translate_message(cause, Language::ja))
                       : fmt::format("report: NOT REPRODUCED: {}; the report shows no verdict\n", cause));
    } else if (!reproduced)
      std::cerr << (ja ? fmt::format("report: 未検証（{}）。報告書に照査結果は示さない\n",
                                     translate_message(ctx.verify_error, Language::ja))
                       : fmt::format("report: NOT VERIFIED ({}); the report shows no verdict\n", ctx.verify_error));
    else
      std::cerr << (ja ? fmt::format("report: 照査結果 {}、再計算で再現された\n", verdict_headline(t, Language::ja))
                       : fmt::format("report: verdict {}, replay reproduced\n", verdict_headline(t)));
    for (const auto& n : ctx.figure_notes)
      if (n.rfind("No ", 0) == 0)
        std::cerr << (ja ? "  注: " + translate_message(n, Language::ja) : "  note: " + n) << "\n";
  }
  // A report of a trace that does not reproduce is not a report of a verdict; one whose replay
  // could not run (not waived with --no-verify) is an error, as for `verify` (issue 23, N3).
  if (not_reproduced) return 1;
  return reproduced || a.no_verify ? 0 : 3;
}

const Registrar reg_report("report", 70, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ReportArgs>();
  auto* c = app.add_subcommand(
      "report", "Audit report of a trace: replays it, then writes self-contained HTML and/or Markdown with "
                "the title block, the verdict, the nomogram, the steps, values and hashes (exit 0 written and "
                "reproduced, or written with --no-verify; 1 written but the trace does not reproduce; 3 "
                "written but the replay could not run, or an error; a verdict is shown only when reproduced)");
  c->add_option("trace", args->trace, "Trace JSON written by `runsafe check --json`")->required();
  c->add_option("--html", args->html, "Write the HTML report to FILE ('-' = stdout)");
  c->add_option("--md", args->md, "Write the Markdown report to FILE (the figure goes to FILE's stem "
                                  "+ .nomogram.svg)");
  c->add_option("--ground", args->classes, "Ground classes drawn in the figure (default: the check's own class; for a trace of "
                                           "site records none, only the records' own curve)")->delimiter(',');
  args->motions.add(c, false, "of the trace (for the replay and the site record's own response curve)");
  c->add_option("--threads", args->threads, "Worker threads for the figure (default: all cores)");
  c->add_flag("--no-figure", args->no_figure, "Leave the nomogram out (faster)");
  c->add_flag("--no-verify", args->no_verify, "Leave the replay section out");
  c->add_option("--project", args->title.project, "Title block: project");
  c->add_option("--structure-id", args->title.structure_id, "Title block: structure id (e.g. VD-101)");
  c->add_option("--structure-name", args->title.structure_name, "Title block: structure name");
  c->add_option("--engineer", args->title.engineer, "Title block: engineer");
  c->add_option("--checker", args->title.checker, "Title block: checker");
  c->add_option("--date", args->title.date, "Title block: date (as it should be printed)");
  c->add_option("--revision", args->title.revision, "Title block: revision");
  c->add_option("--title-block", args->title_file, "Title block from a YAML file (keys project, structure_id, "
                                                   "structure_name, engineer, checker, date, revision; options win)");
  c->add_option("--precision", args->precision, "Significant digits of displayed numbers (default 4; the "
                                               "trace keeps full precision)")
      ->check(CLI::Range(1, 17));
  c->add_option("--lang", args->lang, "Language of the report: en (default) or ja")->check(CLI::IsMember({"en", "ja"}));
  c->add_flag("-q,--quiet", args->quiet, "No summary on stderr");
  args->engine.add(c);
  c->callback([args, &exit_code] { exit_code = run(*args); });
});

}  // namespace
}  // namespace runsafe::cli
