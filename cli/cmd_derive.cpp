// runsafe derive: SI_L / PV_L limit curves from a motion set and a vehicle-model plugin (Fig. 6),
// written as an edition file plus the per-motion CSV and a stability report with a Fig. 7 plot.
#include <fmt/format.h>

#include <filesystem>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <fstream>
#include <iterator>
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "engine_options.hpp"
#include "named_car.hpp"
#include "runsafe/derive.hpp"
#include "runsafe/derive_job.hpp"
#include "runsafe/error.hpp"

namespace runsafe::cli {
namespace {

struct DeriveArgs {
  std::string lang = "en";  // --lang: the language of its messages
  std::string motions;
  std::string vehicle = "rigid-rocking";
  std::string vehicle_config = "{}";
  std::string records;           // empty: record paths are relative to the motion-set file
  bool records_anywhere = false;  // --allow-motion-outside
  std::string edition_template;  // empty: the motion set's edition_template
  std::string out;
  std::string index = "si";
  std::string id, title, csv, report;
  std::string sensitivity;  // --sensitivity: a study shown in the report
  double teq_min = 0.1, teq_max = 2.5, teq_step = 0.05;
  unsigned threads = 2;
  bool si_from_filtered = false;
  std::string pv_velocity = "absolute";
  double search_max_jump = 0.0, search_rel_tol = 0.0;
  std::string curve = "envelope", search_probes;
  bool quiet = false;
  EngineArgs engine;
  std::string part;                // "i/N": compute one share of the work units
  std::size_t teq_block = 7;       // T_eq values per work unit
  std::vector<std::string> merge;  // part files to merge
};

DeriveJobSpec job_spec(const DeriveArgs& a) {
  DeriveJobSpec s;
  s.motions = a.motions;
  s.vehicle = a.vehicle;
  s.vehicle_config = a.vehicle_config;
  if (a.vehicle == "multibody") {  // the only model that reads a vehicle file: name its car
    const NamedCar car = named_car(a.vehicle_config);
    s.car_id = car.id;
    s.car_file = car.file;
    s.car_title = car.title;
    // The edition names the file it was derived from, with its hash (basis.vehicle_file): found
    // before anything is computed (a part file is no edition: its merge names it).
    if (a.part.empty()) s.car_in_edition = car_in_edition(car, a.out);
  }
  s.records = a.records;
  s.records_anywhere = a.records_anywhere;
  s.edition_template = a.edition_template;
  s.index = a.index;
  s.id = a.id;
  s.title = a.title;
  s.out = a.out;
  s.csv = a.csv;
  s.report = a.report;
  s.sensitivity = a.sensitivity;
  s.teq_min = a.teq_min;
  s.teq_max = a.teq_max;
  s.teq_step = a.teq_step;
  s.si_from_filtered = a.si_from_filtered;
  s.pv_velocity = a.pv_velocity;
  s.search_max_jump = a.search_max_jump;
  s.search_rel_tol = a.search_rel_tol;
  s.curve = a.curve;
  s.search_probes = a.search_probes;
  s.threads = a.threads;
  s.engine = a.engine.options();
  if (!a.quiet && isatty(fileno(stderr)))
    s.progress = [start = std::chrono::steady_clock::now()](std::size_t done, std::size_t total) {
      // elapsed and a linear ETA from the points done so far (points differ in cost: an estimate)
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double eta = done > 0 ? el * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
      const int w = 40, f = static_cast<int>(w * done / total);
      std::fprintf(stderr, "\r[%s%s] %zu/%zu  %.0f s elapsed, ETA %.0f s ",
                   std::string(static_cast<std::size_t>(f), '#').c_str(),
                   std::string(static_cast<std::size_t>(w - f), ' ').c_str(), done, total, el, eta);
      if (done == total) std::fputc('\n', stderr);
    };
  return s;
}

// "i/N" of --part.
std::pair<std::size_t, std::size_t> parse_part(const std::string& text) {
  const auto slash = text.find('/');
  std::size_t i = 0, n = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  if (slash == std::string::npos || std::from_chars(b, b + slash, i).ptr != b + slash ||
      std::from_chars(b + slash + 1, e, n).ptr != e || n == 0 || i == 0 || i > n)
    throw Error(fmt::format("--part: expected i/N with 1 <= i <= N (e.g. 2/8), got \"{}\"", text));
  return {i, n};
}

// An output's folder must exist before anything is computed (a derivation takes minutes; the
// writer's own refusal would come only at the end, and in terms of its lock file).
void require_output_folder(const std::string& file, const std::string& option) {
  if (file.empty() || file == "-") return;
  const std::filesystem::path dir = std::filesystem::path(file).parent_path();
  std::error_code ec;
  if (!dir.empty() && !std::filesystem::is_directory(dir, ec))
    throw Error(fmt::format("{}: the folder '{}' of '{}' does not exist: create it first (nothing was computed)",
                            option, dir.string(), file));
}

int run(const DeriveArgs& a) {
  if (!a.part.empty() && !a.merge.empty()) throw Error("--part and --merge exclude each other");
  require_output_folder(a.out, "--out");
  require_output_folder(a.csv, "--csv");
  require_output_folder(a.report, "--report");
  if (!a.sensitivity.empty()) note_input_file(a.sensitivity);  // no output of this run may replace it
  const DeriveJob job(job_spec(a));
  for (const auto& s : job.skipped()) std::cerr << "runsafe derive: skipped " << s << "\n";

  if (!a.part.empty()) {  // one share of the work units, written as a part file to --out
    const auto [i, n] = parse_part(a.part);
    const DerivePart part = job.run_units(job.share(i, n, a.teq_block));
    write_text_atomic(a.out, derive_part_json(part));
    if (!a.quiet)
      std::cout << fmt::format("derive part {}/{}: {} work units, {} points ({} vehicle runs, {:.2f} s); wrote {}\n",
                               i, n, part.units.size(), part.points.size(),
                               [&] {
                                 std::size_t r = 0;
                                 for (const auto& p : part.points) r += p.vehicle_runs;
                                 return r;
                               }(),
                               part.timing.wall_s, a.out);
    return 0;
  }

  Derivation d;
  if (!a.merge.empty()) {
    std::vector<DerivePart> parts;
    for (const auto& f : a.merge) {
      note_input_file(f);  // no output of this run may replace it
      std::ifstream in(f, std::ios::binary);
      if (!in) throw Error(fmt::format("--merge: cannot read {}", f));
      parts.push_back(derive_part_from_json(std::string(std::istreambuf_iterator<char>(in), {}), f));
    }
    d = job.merge(parts);
  } else {
    d = job.run();
  }
  const auto files = job.outputs(d);  // throws before anything is written
  for (const auto& [file, text] : files) write_text_atomic(file, text);
  if (!a.quiet)
    std::cout << job.summary(d) << fmt::format("\nwrote {}, {}, {}, {}\n", files[3].first, files[0].first,
                                               files[2].first, files[1].first);
  return 0;
}

const Registrar reg_derive("derive", 40, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<DeriveArgs>();
  auto* c = app.add_subcommand("derive", "Derive an SI_L (or PV_L) limit edition from a motion set and a vehicle model");
  c->add_option("--motions", args->motions, "motion-set manifest (YAML, schema runsafe-motion-set/1)")->required();
  c->add_option("--vehicle", args->vehicle, "vehicle-model plugin")->capture_default_str();
  c->add_option("--vehicle-config", args->vehicle_config, "vehicle parameter overrides as a JSON object")
      ->capture_default_str();
  c->add_option("--records", args->records,
                "directory the manifest's record paths are relative to (default: the motion-set "
                "file's folder)");
  c->add_flag("--allow-motion-outside", args->records_anywhere,
              "Let the motion set name record files outside its data directory (absolute paths, ../, "
              "symbolic links; docs/security.md); by default they are refused");
  c->add_option("--out", args->out, "edition file to write")->required();
  c->add_option(
      "--template", args->edition_template,
      "edition template (document, publisher, year, clauses, plugin per index; default: the "
      "motion set's edition_template)");
  c->add_option("--index", args->index,
                "si or pv: the target of the edition template (its plugin and clauses)")
      ->capture_default_str();
  c->add_option("--id", args->id, "edition id (default: the --out file name without extension)");
  c->add_option("--title", args->title, "edition title");
  c->add_option("--csv", args->csv, "per-motion table (default: <out>.csv)");
  c->add_option("--report", args->report, "stability report, Markdown (default: <out>-report.md; SVG beside it)");
  c->add_option("--sensitivity", args->sensitivity,
                "a sensitivity study of the car (docs/derived/sensitivity-*.md, scripts/sensitivity-study.sh): "
                "its table, SHA-256 and figure go into the report (the study's baseline must be this motion set "
                "and car)");
  c->add_option("--teq-min", args->teq_min, "first T_eq [s]")->capture_default_str();
  c->add_option("--teq-max", args->teq_max, "last T_eq [s]")->capture_default_str();
  c->add_option("--teq-step", args->teq_step, "T_eq step [s]")->capture_default_str();
  c->add_option("--threads", args->threads, "worker threads (results do not depend on it)")->capture_default_str();
  c->add_flag("--si-from-filtered", args->si_from_filtered, "SI and PV from the high-passed crest acceleration");
  c->add_option("--pv-velocity", args->pv_velocity,
                "PV_L of the absolute crest velocity, or of the structure's relative velocity (the two "
                "readings of Luo 2008; docs/derived/stability-study.md)")
      ->check(CLI::IsMember({"absolute", "relative"}))
      ->capture_default_str();
  c->add_option("--search-max-jump", args->search_max_jump,
                "ratio-guided limit scan: next factor 0.98/ratio clamped to [1.02, this] (0: the fixed "
                "x1.1 scan; for a vehicle whose ratio grows smoothly from zero, e.g. multibody)")
      ->capture_default_str();
  c->add_option("--search-rel-tol", args->search_rel_tol,
                "bisection tolerance of the limit magnification (0: the default 1e-4)")
      ->capture_default_str();
  c->add_option("--search-probes", args->search_probes,
                "factors above the limit probed for non-monotonic behaviour, e.g. 1.05,1.2 (default "
                "1.02,1.05,1.1,1.2,1.5)");
  c->add_option("--curve", args->curve,
                "the edition's limit: envelope (the lower envelope per T_eq) or design (a smooth curve "
                "never above it; docs/vehicle-models.md)")
      ->capture_default_str();
  c->add_flag("--quiet", args->quiet, "no progress bar or summary");
  // Scale-out (docs/scaling.md): the work units are one motion x a block of --teq-block T_eq.
  c->add_option("--part", args->part,
                "compute only share i of N of the work units and write them as a part file to --out "
                "(JSON); merge the parts with --merge")
      ->type_name("i/N");
  c->add_option("--teq-block", args->teq_block, "T_eq values per work unit (0: the whole grid)")
      ->capture_default_str();
  c->add_option("--merge", args->merge,
                "part files (from --part) to merge instead of computing: the outputs equal the "
                "unsplit run's bit for bit (same other options)")
      ->expected(1, -1);
  args->engine.add(c);
  c->footer(
      "Examples:\n"
      "  runsafe derive --motions motion_sets/paper11.yaml --vehicle rigid-rocking --out si.yaml\n"
      "  runsafe derive --motions set.yaml --part 2/8 --out part2.json       # on any host\n"
      "  runsafe derive --motions set.yaml --merge part*.json --out si.yaml  # = the unsplit run\n"
      "  runsafe derive --motions set.yaml --vehicle rigid-rocking --index pv --out pv.yaml \\\n"
      "      --vehicle-config '{\"h_g\": 1.7, \"restitution\": 0.9}'");
  add_lang_option(c, args->lang, "Language of the messages: en (default) or ja");
  c->callback([args, &exit_code] {
    set_message_language(parse_language(args->lang));
    exit_code = run(*args);
  });
});

}  // namespace
}  // namespace runsafe::cli
