// runsafe nomogram: the limit line of each edition and the response curve of each ground class
// over T_eq (Luo 2008's Fig. 9), as SVG and CSV.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "command_core.hpp"
#include "commands.hpp"
#include "engine_options.hpp"
#include "motion_args.hpp"
#include "progress.hpp"
#include "figure_output.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/nomogram.hpp"

namespace runsafe::cli {
namespace {

struct NomogramArgs {
  EngineArgs engine;
  MotionArgs motions;
  std::vector<std::string> editions, classes;
  std::string level, mark, mark_label, svg, csv, index = "SI", lang = "en";
  double width = 1000;
  double teq_min = 0.05, teq_max = 3.0, teq_step = 0.01;
  unsigned threads = 0;
  bool per_motion = false, quiet = false;
};

int run(const NomogramArgs& a) {
  if (a.lang == "ja") set_message_language(Language::ja);  // its errors (and the plugin guards') in its language
  if (a.svg.empty() && a.csv.empty()) throw Error("nomogram: give --svg FILE and/or --csv FILE");
  NomogramOptions o;
  o.editions = a.editions;
  o.ground_classes = a.classes;
  o.level = a.level;
  o.index = parse_index(a.index);
  o.teq_first = a.teq_min;
  o.teq_last = a.teq_max;
  o.teq_step = a.teq_step;
  o.threads = a.threads;
  o.per_motion_curves = a.per_motion;
  o.mark_label = a.mark_label;
  if (a.lang != "en" && a.lang != "ja") throw Error(fmt::format("--lang: expected en or ja, got '{}'", a.lang));
  o.lang = a.lang == "ja" ? "ja" : "";
  o.figure_width = a.width;
  if (!a.mark.empty()) {
    const auto [t, v] = parse_mark(a.mark);
    o.mark_teq = t;
    o.mark_value = v;
  }
  // Site records: their own curve; the classes' design-motion curves only when asked for.
  const auto rule = a.motions.combination();
  const std::vector<Motion> motions = a.motions.read();
  if (!motions.empty()) o.class_curves = !a.classes.empty();
  Engine engine(a.engine.options());
  const auto t0 = std::chrono::steady_clock::now();
  Progress progress("nomogram: computing the response curves", !a.quiet);
  Nomogram n = build_nomogram(engine, o);
  if (!motions.empty()) {
    if (!o.class_curves) n.level = a.level.empty() ? std::string() : canonical_level_id(a.level);
    std::vector<std::string> labels;
    for (const auto& m : motions) labels.push_back(std::filesystem::path(m.provenance().source).filename().string());
    add_site_curves(n, engine, o, motions, labels, rule);
    if (o.mark_label.empty() && o.mark_teq) n.mark_label = "check point (site record)";
  }
  progress.stop();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!a.svg.empty()) write_figure(a.svg, nomogram_svg(n));  // FILE.png / FILE.pdf: converted
  if (!a.csv.empty()) write_text_file(a.csv, nomogram_csv(n));
  if (!a.quiet) {
    std::size_t points = 0;
    for (const auto& r : n.responses) points += r.teq.size() * r.per_motion.size();
    if (a.lang == "ja") {
      std::cerr << fmt::format("nomogram: 限界線 {} 本、応答曲線 {} 本（天端の応答 {} 回、{:.2f} s）、地震動レベル {}\n",
                               n.limits.size(), n.responses.size(), points, secs,
                               n.level.empty() ? std::string("指定なし") : n.level);
      for (const auto& note : n.notes) std::cerr << "  注: " << translate_message(note, Language::ja) << "\n";
    } else {
      std::cerr << fmt::format("nomogram: {} limit line(s), {} response curve(s) ({} crest responses, "
                               "{:.2f} s), level {}\n",
                               n.limits.size(), n.responses.size(), points, secs,
                               n.level.empty() ? std::string("not given") : n.level);  // a site record's
      for (const auto& note : n.notes) std::cerr << "  note: " << note << "\n";
    }
  }
  return 0;
}

const Registrar reg_nomogram("nomogram", 60, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<NomogramArgs>();
  auto* c = app.add_subcommand(
      "nomogram", "Draw the nomogram: the limit line of the default edition (or of --editions) and the "
                  "response curve of each ground class over T_eq, as SVG and CSV (exit 0 ok, 3 error)");
  c->add_option("--editions", args->editions, "Edition ids, comma-separated (default: the default edition, "
                                              "as the paper's Fig. 9; each other edition its own line style)")
      ->delimiter(',');
  c->add_option("--lang", args->lang, "Words of the figure: en (default) or ja");
  c->add_option("--width", args->width, "Width of the SVG in user units, 360-1600 (default 1000)");
  c->add_option("--level", args->level, "Seismic level of the design motions: L1 (default), L2-II");
  c->add_option("--ground", args->classes, "Ground classes, comma-separated (default: every shipped "
                                           "class)")->delimiter(',');
  c->add_option("--mark", args->mark, "Mark a check point TEQ,VALUE (T_eq in s, value in the axis unit)");
  c->add_option("--mark-label", args->mark_label, "Legend text of the marked point (default \"check point\")");
  c->add_option("--svg", args->svg, "Write the SVG figure to FILE ('-' = stdout; FILE.png or FILE.pdf: converted by "
                                    "rsvg-convert)");
  c->add_option("--csv", args->csv, "Write the same data as CSV to FILE ('-' = stdout)");
  c->add_option("--index", args->index, "Index on the y axis: SI (default) or PV");
  c->add_option("--teq-min", args->teq_min, "First T_eq of the grid [s] (default 0.05)");
  c->add_option("--teq-max", args->teq_max, "Last T_eq of the grid [s] (default 3.0)");
  c->add_option("--teq-step", args->teq_step, "T_eq step [s] (default 0.01)");
  c->add_option("--threads", args->threads, "Worker threads (default: all cores; results do not "
                                            "depend on it)");
  c->add_flag("--per-motion", args->per_motion, "Also draw each design motion's curve (thin, dotted)");
  args->motions.add(c, true, "whose own response curve is drawn (the classes' curves then only with --ground)");
  c->add_flag("-q,--quiet", args->quiet, "No summary on stderr");
  args->engine.add(c);
  c->callback([args, &exit_code] { exit_code = run(*args); });
});

}  // namespace
}  // namespace runsafe::cli
