// runsafe report: a trace as a self-contained HTML page or as Markdown, with the nomogram and the
// check point, every step, value and hash, and the replay result.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "engine_options.hpp"
#include "runsafe/nomogram.hpp"
#include "runsafe/records.hpp"
#include "runsafe/report.hpp"
#include "runsafe/units.hpp"

namespace runsafe::cli {

Trace read_trace_file(const std::string& file);  // cmd_verify.cpp

namespace {

struct ReportArgs {
  EngineArgs engine;
  std::string trace, html, md, motion, motion_units, motion_format = "auto";
  std::vector<std::string> classes;
  double motion_dt = 0.0;
  unsigned threads = 0;
  bool no_figure = false, no_verify = false, quiet = false;
};

int run(const ReportArgs& a) {
  if (a.html.empty() && a.md.empty()) throw Error("report: give --html FILE and/or --md FILE");
  const Trace t = read_trace_file(a.trace);
  Engine engine(a.engine.options());
  ReportContext ctx;

  // The figure: the trace's edition and level with the check point (computed with the data
  // installed now; the replay section says whether that data is the trace's).
  if (!a.no_figure) {
    try {
      NomogramOptions o;
      o.editions = {t.request.edition};
      o.index = t.index == "PV" ? IndexKind::PV : IndexKind::SI;
      o.level = t.request.level;
      o.ground_classes = a.classes;
      o.threads = a.threads;
      if (t.status == "pass" || t.status == "fail") {
        o.mark_teq = t.request.teq_s;
        o.mark_value = t.response;
        o.mark_label = t.request.user_motion ? "this check (user motion)"
                                             : fmt::format("this check ({} {})", t.request.ground_class,
                                                           t.request.level);
      } else {
        ctx.figure_notes.push_back(fmt::format("No check point: the verdict is {} ({}).", t.status, t.message));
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
  if (!a.no_verify) {
    try {
      std::optional<Motion> motion;
      if (!a.motion.empty()) {
        RecordOptions ro;
        ro.format = a.motion_format;
        if (!a.motion_units.empty()) ro.unit = parse_accel_unit(a.motion_units);
        if (a.motion_dt > 0.0) ro.dt = a.motion_dt;
        motion = read_record(a.motion, ro);
      }
      ctx.verify = verify_trace(engine, t, std::move(motion));
    } catch (const std::exception& e) {
      ctx.figure_notes.push_back(fmt::format("Replay not possible: {}", e.what()));
    }
  }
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
  if (!a.quiet) {
    std::cerr << fmt::format("report: verdict {}{}\n", t.status,
                             ctx.verify ? (ctx.verify->reproduced ? ", replay reproduced"
                                                                  : fmt::format(", replay NOT reproduced ({} differences)",
                                                                                ctx.verify->differences.size()))
                                        : "");
    for (const auto& n : ctx.figure_notes)
      if (n.rfind("No ", 0) == 0 || n.rfind("Replay", 0) == 0) std::cerr << "  note: " << n << "\n";
  }
  return 0;
}

const Registrar reg("report", 70, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ReportArgs>();
  auto* c = app.add_subcommand(
      "report", "Audit report of a trace: self-contained HTML and/or Markdown with the nomogram, the "
                "steps, values and hashes, and the replay result (exit 0 written, 3 error)");
  c->add_option("trace", args->trace, "Trace JSON written by `runsafe check --json`")->required();
  c->add_option("--html", args->html, "Write the HTML report to FILE ('-' = stdout)");
  c->add_option("--md", args->md, "Write the Markdown report to FILE (the figure goes to FILE's stem "
                                  "+ .nomogram.svg)");
  c->add_option("--ground", args->classes, "Ground classes drawn in the figure (default: all)")->delimiter(',');
  c->add_option("--motion", args->motion, "The user ground motion of the trace (for the replay section)");
  c->add_option("--motion-format", args->motion_format, "Record format of --motion (default auto)");
  c->add_option("--motion-units", args->motion_units, "Units of a plain-text --motion (gal, g, m/s2)");
  c->add_option("--motion-dt", args->motion_dt, "Time step of a one-column plain-text --motion [s]");
  c->add_option("--threads", args->threads, "Worker threads for the figure (default: all cores)");
  c->add_flag("--no-figure", args->no_figure, "Leave the nomogram out (faster)");
  c->add_flag("--no-verify", args->no_verify, "Leave the replay section out");
  c->add_flag("-q,--quiet", args->quiet, "No summary on stderr");
  args->engine.add(c);
  c->callback([args, &exit_code] { exit_code = run(*args); });
});

}  // namespace
}  // namespace runsafe::cli
