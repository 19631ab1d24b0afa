// runsafe derive: SI_L / PV_L limit curves from a motion set and a vehicle-model plugin (Fig. 6),
// written as an edition file plus the per-motion CSV and a stability report with a Fig. 7 plot.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "engine_options.hpp"
#include "runsafe/derive.hpp"
#include "runsafe/error.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/plugin.hpp"
#include "runsafe/vehicle_api.hpp"
#include "runsafe/version.hpp"

namespace runsafe::cli {
namespace {

struct DeriveArgs {
  std::string motions;
  std::string vehicle = "rigid-rocking";
  std::string vehicle_config = "{}";
  std::string records;           // empty: record paths are relative to the motion-set file
  std::string edition_template;  // empty: the motion set's edition_template
  std::string out;
  std::string index = "si";
  std::string id, title, csv, report;
  double teq_min = 0.1, teq_max = 2.5, teq_step = 0.05;
  unsigned threads = 2;
  bool si_from_filtered = false;
  bool quiet = false;
  EngineArgs engine;
  std::string command_line;
};

std::string stem_path(const std::string& out) {
  const auto p = std::filesystem::path(out);
  return (p.parent_path() / p.stem()).string();
}

int run(const DeriveArgs& a) {
  if (a.index != "si" && a.index != "pv")
    throw Error(fmt::format("--index must be 'si' or 'pv', got '{}'", a.index));
  const bool pv = a.index == "pv";

  // The vehicle plugin: modules on the search path first, built-ins fill in.
  const EngineOptions eo = a.engine.options();
  PluginRegistry registry;
  if (eo.plugin_sources != PluginSources::builtin_only)
    for (const auto& d : PluginRegistry::search_path(eo.plugin_dirs)) registry.load_directory(d);
  if (eo.plugin_sources != PluginSources::dynamic_only) registry.add_builtins();
  const Plugin* plugin = registry.find(a.vehicle, "vehicle");
  if (!plugin) {
    std::string known;
    for (const auto& p : registry.plugins())
      if (p.info().kind == "vehicle") known += (known.empty() ? "" : ", ") + p.info().name;
    throw Error(fmt::format("--vehicle: no vehicle plugin named '{}' (available: {})", a.vehicle,
                            known.empty() ? "none" : known));
  }
  std::shared_ptr<const VehicleModel> model = [&]() -> std::shared_ptr<const VehicleModel> {
    try {
      return plugin->create_vehicle(a.vehicle_config);
    } catch (const Error& e) {
      throw Error(fmt::format("{} (--vehicle-config)", e.what()));
    }
  }();

  const MotionSet set = load_motion_set(a.motions);
  // The standard's identity, the clauses and the provision plugin of each index are data: the
  // edition template named by the motion set (or --template), never literals here.
  const std::filesystem::path template_file = !a.edition_template.empty()
                                                  ? std::filesystem::path(a.edition_template)
                                                  : set.edition_template;
  if (template_file.empty())
    throw Error(
        fmt::format("{}: the motion set names no edition_template and --template is not given; an "
                    "edition needs a template (document, publisher, year, clauses, plugin per "
                    "index; docs/authoring-editions.md \"Derived editions\")",
                    a.motions));
  const EditionTemplate tmpl = load_edition_template(template_file);
  const EditionTarget& target = tmpl.target(a.index);
  const auto ground_dir =
      a.engine.ground_dir.empty() ? GroundCatalog::default_directory() : std::filesystem::path(a.engine.ground_dir);
  const PreparedSet prepared = prepare_motion_set(set, a.records, ground_dir);
  if (prepared.motions.empty()) throw Error("derive: no motion of the set is available");
  for (const auto& s : prepared.skipped) std::cerr << "runsafe derive: skipped " << s << "\n";

  std::vector<Motion> motions;
  std::vector<std::string> labels;
  DeriveOutputInfo info;
  for (const auto& m : prepared.motions) {
    motions.push_back(m.motion);
    labels.push_back(m.entry.label);
    info.motions.push_back(
        {m.entry.label,
         m.entry.kind == "record"
             ? m.entry.file + (m.entry.component.empty() ? "" : " component " + m.entry.component)
             : fmt::format("{} {} motion {}", m.entry.ground_class, m.entry.level,
                           m.entry.motion_index),
         m.sha256, m.entry.stands_in_for});
  }

  DeriveOptions o;
  o.teq = period_grid(a.teq_min, a.teq_max, a.teq_step);
  o.si.name = "edition";
  o.si.normalisation = SiNormalisation::per_range;
  o.si_from_filtered = a.si_from_filtered;
  o.threads = a.threads;
  for (const auto& p : model->parameters())
    if (p.name == "onset_acceleration") o.search.quiet_acceleration = p.value;
  const bool bar = !a.quiet && isatty(fileno(stderr));
  if (bar)
    o.progress = [](std::size_t done, std::size_t total) {
      const int w = 40, f = static_cast<int>(w * done / total);
      std::fprintf(stderr, "\r[%s%s] %zu/%zu", std::string(static_cast<std::size_t>(f), '#').c_str(),
                   std::string(static_cast<std::size_t>(w - f), ' ').c_str(), done, total);
      if (done == total) std::fputc('\n', stderr);
    };
  const std::string vname = a.vehicle;
  const VehicleRatioFn ratio = [model, vname](std::span<const double> acc, double dt, double stop) {
    RailMotion r;
    r.acceleration.assign(acc.begin(), acc.end());
    r.dt = dt;
    VehicleRunOptions ro;
    ro.stop_at_ratio = stop;
    return call_plugin("vehicle '" + vname + "'", [&] { return model->simulate(r, ro).max_ratio; });
  };
  const Derivation d = derive_limits(motions, labels, ratio, o);

  info.edition_id = !a.id.empty() ? a.id : std::filesystem::path(a.out).stem().string();
  info.index = pv ? "PV" : "SI";
  info.plugin_name = target.plugin;
  info.plugin_min_version = target.plugin_min_version;
  info.edition_template = tmpl;
  {
    // one sentence for the corrections actually applied (per entry of the set)
    std::vector<std::string> kinds;
    for (const auto& m : prepared.motions) {
      const std::string k = fmt::format("{} removed, scaled to PGA {:g} gal",
                                        m.entry.baseline == "none"   ? "nothing"
                                        : m.entry.baseline == "mean" ? "its mean"
                                                                     : "its linear trend",
                                        m.entry.normalise_pga_gal);
      if (std::find(kinds.begin(), kinds.end(), k) == kinds.end()) kinds.push_back(k);
    }
    info.normalisation =
        kinds.size() == 1 ? "every motion: " + kinds.front() : "per motion (see the set): ";
    if (kinds.size() > 1)
      for (std::size_t i = 0; i < kinds.size(); ++i)
        info.normalisation += (i ? "; " : "") + kinds[i];
  }
  info.title = !a.title.empty() ? a.title
                                : fmt::format("{} envelope derived by runsafe ({} vehicle, motion set {})",
                                              pv ? "PV_L" : "SI_L", a.vehicle, set.id);
  info.vehicle_name = a.vehicle;
  info.vehicle_version = plugin->info().version;
  info.vehicle_description = model->describe();
  for (const auto& p : model->parameters())
    info.vehicle_parameters.push_back(
        {p.name, fmt::format("{:.6g} {} ({}: {})", p.value, p.unit, p.status, p.source)});
  info.motion_set_id = set.id;
  info.motion_set_file = set.file.filename().string();
  info.motion_set_sha256 = set.file_sha256;
  info.skipped = prepared.skipped;
  info.command_line = a.command_line;
  info.engine_version = kEngineVersion;

  const std::string base = stem_path(a.out);
  const std::string csv = a.csv.empty() ? base + ".csv" : a.csv;
  const std::string report = a.report.empty() ? base + "-report.md" : a.report;
  const std::string svg = std::filesystem::path(report).replace_extension(".svg").string();
  const std::string edition = derivation_edition_yaml(d, info);  // throws before anything is written
  write_text_atomic(csv, derivation_csv(d));
  write_text_atomic(svg, derivation_svg(d));
  write_text_atomic(report, derivation_report_markdown(d, info, std::filesystem::path(svg).filename().string()));
  write_text_atomic(a.out, edition);
  if (!a.quiet)
    std::cout << fmt::format(
        "derived {} over {} motions x {} T_eq ({} vehicle runs, {:.1f} s): mean CoV SI_L {:.3f}, PV_L "
        "{:.3f}; {} non-monotonic, {} without limit\nwrote {}, {}, {}, {}\n",
        pv ? "PV_L" : "SI_L", labels.size(), d.teq.size(), d.vehicle_runs, d.timing.wall_s,
        d.mean_si_cov, d.mean_pv_cov, d.non_monotonic, d.no_limit, a.out, csv, report, svg);
  return 0;
}

const Registrar reg("derive", 40, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<DeriveArgs>();
  auto* c = app.add_subcommand("derive", "Derive an SI_L (or PV_L) limit edition from a motion set and a vehicle model");
  c->add_option("--motions", args->motions, "motion-set manifest (YAML, schema runsafe-motion-set/1)")->required();
  c->add_option("--vehicle", args->vehicle, "vehicle-model plugin")->capture_default_str();
  c->add_option("--vehicle-config", args->vehicle_config, "vehicle parameter overrides as a JSON object")
      ->capture_default_str();
  c->add_option("--records", args->records,
                "directory the manifest's record paths are relative to (default: the motion-set "
                "file's folder)");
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
  c->add_option("--teq-min", args->teq_min, "first T_eq [s]")->capture_default_str();
  c->add_option("--teq-max", args->teq_max, "last T_eq [s]")->capture_default_str();
  c->add_option("--teq-step", args->teq_step, "T_eq step [s]")->capture_default_str();
  c->add_option("--threads", args->threads, "worker threads (results do not depend on it)")->capture_default_str();
  c->add_flag("--si-from-filtered", args->si_from_filtered, "SI and PV from the high-passed crest acceleration");
  c->add_flag("--quiet", args->quiet, "no progress bar or summary");
  args->engine.add(c);
  c->footer(
      "Examples:\n"
      "  runsafe derive --motions motion_sets/paper11.yaml --vehicle rigid-rocking --out si.yaml\n"
      "  runsafe derive --motions set.yaml --vehicle rigid-rocking --index pv --out pv.yaml \\\n"
      "      --vehicle-config '{\"h_g\": 1.7, \"restitution\": 0.9}'");
  c->callback([args, &exit_code] {
    args->command_line = "runsafe derive";
    for (const auto& s : {std::pair<std::string, std::string>{"--motions", args->motions},
                          {"--vehicle", args->vehicle},
                          {"--vehicle-config", args->vehicle_config},
                          {"--index", args->index},
                          {"--out", args->out}})
      args->command_line += " " + s.first + " " + (s.second.find_first_of(" {\"") == std::string::npos
                                                       ? s.second
                                                       : "'" + s.second + "'");
    auto quote = [](const std::string& v) {
      return v.find_first_of(" {\"'") == std::string::npos ? v : "\"" + v + "\"";
    };
    if (!args->records.empty()) args->command_line += " --records " + quote(args->records);
    if (!args->edition_template.empty())
      args->command_line += " --template " + quote(args->edition_template);
    if (!args->id.empty()) args->command_line += " --id " + args->id;
    if (!args->title.empty()) args->command_line += " --title " + quote(args->title);
    if (!args->csv.empty()) args->command_line += " --csv " + args->csv;
    if (!args->report.empty()) args->command_line += " --report " + args->report;
    if (!args->engine.ground_dir.empty()) args->command_line += " --ground-dir " + args->engine.ground_dir;
    for (const auto& d : args->engine.plugin_dirs) args->command_line += " --plugin-dir " + d;
    args->command_line += fmt::format(" --teq-min {:g} --teq-max {:g} --teq-step {:g}", args->teq_min,
                                      args->teq_max, args->teq_step);
    if (args->si_from_filtered) args->command_line += " --si-from-filtered";
    exit_code = run(*args);
  });
});

}  // namespace
}  // namespace runsafe::cli
