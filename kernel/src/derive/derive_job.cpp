// A derivation as a job of independent work units: the setup of `runsafe derive` (vehicle plugin,
// motion set, template), the split into (motion × T_eq block) units, parts as JSON, and the merge.
#include "runsafe/derive_job.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string_view>
#include <nlohmann/json.hpp>

#include "runsafe/error.hpp"
#include "runsafe/strict_json.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/plugin.hpp"
#include "runsafe/spectrum.hpp"
#include "runsafe/vehicle_api.hpp"
#include "runsafe/version.hpp"

namespace runsafe {

std::string derive_command_line(const DeriveJobSpec& s) {
  std::string c = "runsafe derive";
  for (const auto& o : {std::pair<std::string, std::string>{"--motions", s.motions.string()},
                        {"--vehicle", s.vehicle},
                        {"--vehicle-config", s.vehicle_config},
                        {"--index", s.index},
                        {"--out", s.out}})
    c += " " + o.first + " " +
         (o.second.find_first_of(" {\"") == std::string::npos ? o.second : "'" + o.second + "'");
  auto quote = [](const std::string& v) {
    return v.find_first_of(" {\"'") == std::string::npos ? v : "\"" + v + "\"";
  };
  if (!s.records.empty()) c += " --records " + quote(s.records.string());
  if (s.records_anywhere) c += " --allow-motion-outside";
  if (!s.edition_template.empty()) c += " --template " + quote(s.edition_template.string());
  if (!s.id.empty()) c += " --id " + s.id;
  if (!s.title.empty()) c += " --title " + quote(s.title);
  if (!s.csv.empty()) c += " --csv " + s.csv;
  if (!s.report.empty()) c += " --report " + s.report;
  if (!s.sensitivity.empty()) c += " --sensitivity " + quote(s.sensitivity);
  if (!s.engine.ground_dir.empty()) c += " --ground-dir " + s.engine.ground_dir.string();
  for (const auto& d : s.engine.plugin_dirs) c += " --plugin-dir " + d.string();
  c += fmt::format(" --teq-min {:g} --teq-max {:g} --teq-step {:g}", s.teq_min, s.teq_max, s.teq_step);
  if (s.si_from_filtered) c += " --si-from-filtered";
  if (s.pv_velocity != "absolute") c += " --pv-velocity " + s.pv_velocity;
  if (s.search_max_jump > 0.0) c += fmt::format(" --search-max-jump {:g}", s.search_max_jump);
  if (s.search_rel_tol > 0.0) c += fmt::format(" --search-rel-tol {:g}", s.search_rel_tol);
  if (s.curve != "envelope") c += " --curve " + s.curve;
  if (!s.search_probes.empty()) c += " --search-probes " + s.search_probes;
  return c;
}

VehicleRatioFn vehicle_ratio_fn(std::shared_ptr<const VehicleModel> model) {
  return [model = std::move(model)](std::span<const double> acc, double dt, double stop) {
    RailMotion r;
    r.acceleration.assign(acc.begin(), acc.end());
    r.dt = dt;
    VehicleRunOptions ro;
    ro.stop_at_ratio = stop;
    return model->simulate(r, ro).max_ratio;
  };
}

VehicleGoverningFn vehicle_governing_fn(std::shared_ptr<const VehicleModel> model) {
  return [model = std::move(model)](std::span<const double> acc, double dt) {
    RailMotion r;
    r.acceleration.assign(acc.begin(), acc.end());
    r.dt = dt;
    VehicleRunOptions ro;
    ro.stop_at_ratio = 1.0;
    return model->simulate(r, ro).governing;
  };
}

VehicleBatchFn vehicle_batch_fn(std::shared_ptr<const VehicleModel> model) {
  return [model = std::move(model)](std::span<const VehicleBatchRun> runs, std::span<VehicleBatchResult> results) {
    std::vector<RailMotion> rails(runs.size());
    std::vector<VehicleRunOptions> ros(runs.size());
    for (std::size_t i = 0; i < runs.size(); ++i) {
      rails[i].acceleration.assign(runs[i].acceleration.begin(), runs[i].acceleration.end());
      rails[i].dt = runs[i].dt;
      ros[i].stop_at_ratio = runs[i].stop_at_ratio;
    }
    const std::vector<VehicleResult> res = model->simulate_batch(rails, ros);
    if (res.size() != runs.size())
      throw std::runtime_error(fmt::format("simulate_batch gave {} results for {} runs", res.size(), runs.size()));
    for (std::size_t i = 0; i < res.size(); ++i) results[i] = {res[i].max_ratio, res[i].governing};
  };
}

// ---------------------------------------------------------------------------------------------
// Parts as JSON

namespace {
using nlohmann::json;

json unit_json(const DeriveUnit& u) { return json::array({u.motion, u.teq_begin, u.teq_end}); }

// nlohmann prints doubles as the shortest text that reads back to the same bits; a non-finite
// value would print as null, so it is refused here rather than lost.
double finite(double v, const char* what) {
  if (!std::isfinite(v)) throw Error(fmt::format("derive part: {} is not finite", what));
  return v;
}
}  // namespace

std::string derive_part_json(const DerivePart& p) {
  json j;
  j["schema"] = "runsafe-derive-part/1";
  j["job"] = p.job;
  j["motions"] = p.motions;
  j["teq_count"] = p.teq_count;
  j["units"] = json::array();
  for (const auto& u : p.units) j["units"].push_back(unit_json(u));
  j["points"] = json::array();
  for (const auto& q : p.points)
    j["points"].push_back({{"motion", q.motion},
                           {"teq", finite(q.teq, "teq")},
                           {"k", finite(q.k, "k")},
                           {"si_crest", finite(q.si_crest, "si_crest")},
                           {"pv_crest", finite(q.pv_crest, "pv_crest")},
                           {"si_limit", finite(q.si_limit, "si_limit")},
                           {"pv_limit", finite(q.pv_limit, "pv_limit")},
                           {"crest_peak", finite(q.crest_peak, "crest_peak")},
                           {"status", q.status},
                           {"note", q.note},
                           {"vehicle_runs", q.vehicle_runs}});
  for (std::size_t i = 0; i < p.points.size(); ++i)
    if (!p.points[i].governing.empty()) j["points"][i]["governing"] = p.points[i].governing;
  j["timing"] = {{"structure_s", p.timing.structure_s},
                 {"si_s", p.timing.si_s},
                 {"vehicle_s", p.timing.vehicle_s},
                 {"wall_s", p.timing.wall_s}};
  return j.dump(1) + "\n";
}

DerivePart derive_part_from_json(const std::string& text, const std::string& name) {
  json j;
  try {
    j = parse_json_strict(text, name);  // duplicate keys refused, depth bounded (issue 23)
  } catch (const InputError& e) {
    std::string what = e.what();  // "name[:line]: detail": keep the detail
    const std::string prefix = e.line() ? fmt::format("{}:{}: ", name, e.line()) : fmt::format("{}: ", name);
    if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
    throw InputError(name, e.line(), fmt::format("not a derive part (JSON): {}", what));
  }
  // Typed reads: a part comes from another host, so every field is checked before conversion
  // (a negative or fractional count must not wrap or truncate silently).
  auto field = [&](const json& o, const char* key) -> const json& {
    if (!o.is_object() || !o.contains(key)) throw InputError(name, 0, fmt::format("derive part: '{}' is missing", key));
    return o.at(key);
  };
  auto count = [&](const json& v, const char* key) {
    if (!v.is_number_unsigned()) throw InputError(name, 0, fmt::format("derive part: '{}' must be a count >= 0", key));
    return v.get<std::size_t>();
  };
  auto number = [&](const json& o, const char* key) {
    const json& v = field(o, key);
    if (!v.is_number()) throw InputError(name, 0, fmt::format("derive part: '{}' must be a number", key));
    return v.get<double>();
  };
  auto text_of = [&](const json& o, const char* key) {
    const json& v = field(o, key);
    if (!v.is_string()) throw InputError(name, 0, fmt::format("derive part: '{}' must be a string", key));
    return v.get<std::string>();
  };
  if (!j.is_object() || !j.contains("schema") || j.at("schema") != "runsafe-derive-part/1")
    throw InputError(name, 0, "not a derive part: expected \"schema\": \"runsafe-derive-part/1\"");
  DerivePart p;
  p.job = text_of(j, "job");
  p.motions = count(field(j, "motions"), "motions");
  p.teq_count = count(field(j, "teq_count"), "teq_count");
  const json& units = field(j, "units");
  if (!units.is_array()) throw InputError(name, 0, "derive part: 'units' must be a list");
  for (const auto& u : units) {
    if (!u.is_array() || u.size() != 3) throw InputError(name, 0, "derive part: a unit must be [motion, teq_begin, teq_end]");
    p.units.push_back({count(u[0], "units"), count(u[1], "units"), count(u[2], "units")});
  }
  const json& points = field(j, "points");
  if (!points.is_array()) throw InputError(name, 0, "derive part: 'points' must be a list");
  for (const auto& q : points) {
    DerivePoint d;
    d.motion = count(field(q, "motion"), "motion");
    d.teq = number(q, "teq");
    d.k = number(q, "k");
    d.si_crest = number(q, "si_crest");
    d.pv_crest = number(q, "pv_crest");
    d.si_limit = number(q, "si_limit");
    d.pv_limit = number(q, "pv_limit");
    d.crest_peak = number(q, "crest_peak");
    d.status = text_of(q, "status");
    d.note = text_of(q, "note");
    d.vehicle_runs = count(field(q, "vehicle_runs"), "vehicle_runs");
    if (q.is_object() && q.contains("governing")) d.governing = text_of(q, "governing");
    p.points.push_back(std::move(d));
  }
  const json& t = field(j, "timing");
  p.timing = {number(t, "structure_s"), number(t, "si_s"), number(t, "vehicle_s"), number(t, "wall_s")};
  return p;
}

// ---------------------------------------------------------------------------------------------
// The job

struct DeriveJob::Impl {
  DeriveJobSpec spec;
  PluginRegistry registry;  // owns the vehicle plugin's code: outlives the model
  const Plugin* plugin = nullptr;
  std::shared_ptr<const VehicleModel> model;
  MotionSet set;
  EditionTemplate tmpl;
  PreparedSet prepared;
  std::vector<Motion> motions;
  std::vector<std::string> labels;
  DeriveOptions options;
  VehicleRatioFn ratio;
  DeriveOutputInfo info;
  std::string identity;
};

DeriveJob::DeriveJob(DeriveJobSpec spec) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.spec = std::move(spec);
  const DeriveJobSpec& a = m.spec;
  if (a.index != "si" && a.index != "pv")
    throw Error(fmt::format("--index must be 'si' or 'pv', got '{}'", a.index));
  const bool pv = a.index == "pv";
  if (a.vehicle.empty()) throw Error("--vehicle: no vehicle model named (e.g. --vehicle NAME; runsafe plugins lists them)");
  if (!a.sensitivity.empty()) {  // read and checked before anything is computed
    const auto out = std::filesystem::path(a.out);
    const std::string report =
        !a.report.empty() ? a.report : ((out.parent_path() / out.stem()).string() + "-report.md");
    m.info.sensitivity = load_sensitivity_study(a.sensitivity, report);
    // the study's baseline must be this derivation's motion set and car (the options before --index)
    const auto car = [](const std::string& c) { return c.substr(0, c.find(" --index ")); };
    const std::string& base = m.info.sensitivity.baseline_command;
    if (base.empty() || car(base) != car(derive_command_line(a)))
      throw Error(fmt::format(
          "--sensitivity {}: the study's baseline run is not of this derivation's motion set and car: it was "
          "`{}`, this derivation is `{}` (the options before --index must be equal)",
          a.sensitivity, base.empty() ? "not stated" : car(base), car(derive_command_line(a))));
  }

  // The vehicle plugin: modules on the search path first, built-ins fill in.
  const EngineOptions& eo = a.engine;
  if (eo.plugin_sources != PluginSources::builtin_only)
    for (const auto& d : PluginRegistry::search_path(eo.plugin_dirs)) m.registry.load_directory(d);
  if (eo.plugin_sources != PluginSources::dynamic_only) m.registry.add_builtins();
  m.plugin = m.registry.find(a.vehicle, "vehicle");
  if (!m.plugin) {
    std::string known;
    for (const auto& p : m.registry.plugins())
      if (p.info().kind == "vehicle") known += (known.empty() ? "" : ", ") + p.info().name;
    throw Error(fmt::format("--vehicle: no vehicle plugin named '{}' (available: {})", a.vehicle,
                            known.empty() ? "none" : known));
  }
  // Strict before the plugin reads it with nlohmann, which keeps a repeated key's last value.
  if (!a.vehicle_config.empty()) (void)parse_json_strict(a.vehicle_config, "--vehicle-config");
  m.model = call_plugin(fmt::format("vehicle '{}' (--vehicle-config)", a.vehicle),
                        [&] { return m.plugin->create_vehicle(a.vehicle_config); });

  m.set = load_motion_set(a.motions);
  // The standard's identity, the clauses and the provision plugin of each index are data: the
  // edition template named by the motion set (or --template), never literals here.
  const std::filesystem::path template_file = !a.edition_template.empty() ? a.edition_template
                                                                          : m.set.edition_template;
  if (template_file.empty())
    throw Error(
        fmt::format("{}: the motion set names no edition_template and --template is not given; an "
                    "edition needs a template (document, publisher, year, clauses, plugin per "
                    "index; docs/authoring-editions.md \"Derived editions\")",
                    a.motions.string()));
  m.tmpl = load_edition_template(template_file);
  const EditionTarget& target = m.tmpl.target(a.index);
  const auto ground_dir = eo.ground_dir.empty() ? GroundCatalog::default_directory() : eo.ground_dir;
  m.prepared = prepare_motion_set(m.set, a.records, ground_dir, a.records_anywhere);
  if (m.prepared.motions.empty()) throw Error("derive: no motion of the set is available");

  DeriveOutputInfo& info = m.info;
  for (const auto& p : m.prepared.motions) {
    m.motions.push_back(p.motion);
    m.labels.push_back(p.entry.label);
    info.motions.push_back(
        {p.entry.label,
         p.entry.kind == "record"
             ? p.entry.file + (p.entry.component.empty() ? "" : " component " + p.entry.component)
             : fmt::format("{} {} motion {}", p.entry.ground_class, p.entry.level, p.entry.motion_index),
         p.sha256, p.entry.stands_in_for});
  }

  DeriveOptions& o = m.options;
  o.teq = period_grid(a.teq_min, a.teq_max, a.teq_step);
  o.si.name = "edition";
  o.si.normalisation = SiNormalisation::per_range;
  o.si_from_filtered = a.si_from_filtered;
  try {
    o.pv_velocity = parse_pv_velocity(a.pv_velocity);
  } catch (const Error& x) {
    throw Error(fmt::format("--pv-velocity {}", x.what()));
  }
  if (o.pv_velocity == PvVelocity::relative && o.si_from_filtered)
    throw Error("--pv-velocity relative: the relative velocity is the SDOF's own, it cannot be taken from the "
                "high-passed crest (drop --si-from-filtered)");
  o.threads = a.threads;
  o.progress = a.progress;
  for (const auto& p : m.model->parameters())
    if (p.name == "onset_acceleration") o.search.quiet_acceleration = p.value;
  if (a.search_max_jump != 0.0) o.search.max_jump = a.search_max_jump;
  if (a.search_rel_tol != 0.0) o.search.rel_tol = a.search_rel_tol;
  if (!a.search_probes.empty()) {
    o.search.probe_above.clear();
    std::size_t pos = 0;
    while (pos <= a.search_probes.size()) {
      const std::size_t e = std::min(a.search_probes.find(',', pos), a.search_probes.size());
      const std::string item = a.search_probes.substr(pos, e - pos);
      double f = 0.0;
      const auto r = std::from_chars(item.data(), item.data() + item.size(), f);
      if (item.empty() || r.ec != std::errc() || r.ptr != item.data() + item.size() || !(f > 1.0 && f < 100.0))
        throw Error(fmt::format("--search-probes: expected factors > 1 separated by commas (e.g. 1.05,1.2), got \"{}\"",
                                a.search_probes));
      o.search.probe_above.push_back(f);
      pos = e + 1;
    }
  }
  const std::string vname = a.vehicle;
  const std::shared_ptr<const VehicleModel> model = m.model;
  m.ratio = [one = vehicle_ratio_fn(model), vname](std::span<const double> acc, double dt, double stop) {
    return call_plugin("vehicle '" + vname + "'", [&] { return one(acc, dt, stop); });
  };
  // A vehicle that advances several runs together (VehicleModel::batch_width() > 1, e.g. the
  // multibody car in SIMD lanes) gets the limit searches' runs and the governing-criterion runs
  // batched: the same points to the bit (simulate_batch()'s contract: each result equals
  // simulate()'s, the governing name too), only faster. RUNSAFE_VEHICLE_BATCH=0 runs them one at a
  // time (docs/performance.md compares the two).
  const char* batch_env = std::getenv("RUNSAFE_VEHICLE_BATCH");
  const bool batch_off = batch_env && std::string_view(batch_env) == "0";
  if (!batch_off && call_plugin("vehicle '" + vname + "'", [&] { return model->batch_width(); }) > 1)
    o.vehicle_batch = [batch = vehicle_batch_fn(model), vname](std::span<const VehicleBatchRun> runs,
                                                              std::span<VehicleBatchResult> results) {
      call_plugin("vehicle '" + vname + "'", [&] { batch(runs, results); });
    };
  // A model that gives every interface criterion (none "not modelled") names the governing one
  // at each point's limit (one more run per point); probed on a short quiet input.
  {
    RailMotion probe;
    probe.acceleration.assign(8, 0.0);
    probe.dt = 0.01;
    const VehicleResult r0 =
        call_plugin("vehicle '" + vname + "'", [&] { return model->simulate(probe, VehicleRunOptions{}); });
    if (r0.not_modelled.empty() && r0.criteria.size() > 1)
      o.governing = [gov = vehicle_governing_fn(model), vname](std::span<const double> acc, double dt) {
        return call_plugin("vehicle '" + vname + "'", [&] { return gov(acc, dt); });
      };
  }
  validate_derive_inputs(m.motions, m.labels, m.ratio, o);

  info.edition_id = !a.id.empty() ? a.id : std::filesystem::path(a.out).stem().string();
  info.index = pv ? "PV" : "SI";
  if (a.curve != "envelope" && a.curve != "design")
    throw Error(fmt::format("--curve must be 'envelope' or 'design', got '{}'", a.curve));
  info.curve = a.curve;
  info.plugin_name = target.plugin;
  info.plugin_min_version = target.plugin_min_version;
  info.edition_template = m.tmpl;
  {
    // one sentence for the corrections actually applied (per entry of the set)
    std::vector<std::string> kinds;
    for (const auto& p : m.prepared.motions) {
      const std::string k = fmt::format("{} removed, scaled to PGA {:g} gal",
                                        p.entry.baseline == "none"   ? "nothing"
                                        : p.entry.baseline == "mean" ? "its mean"
                                                                     : "its linear trend",
                                        p.entry.normalise_pga_gal);
      if (std::find(kinds.begin(), kinds.end(), k) == kinds.end()) kinds.push_back(k);
    }
    info.normalisation = kinds.size() == 1 ? "every motion: " + kinds.front() : "per motion (see the set): ";
    if (kinds.size() > 1)
      for (std::size_t i = 0; i < kinds.size(); ++i) info.normalisation += (i ? "; " : "") + kinds[i];
  }
  info.title = !a.title.empty() ? a.title
                                : fmt::format("{} envelope derived by runsafe ({} vehicle, motion set {})",
                                              pv ? "PV_L" : "SI_L", a.vehicle, m.set.id);
  info.vehicle_name = a.vehicle;
  info.vehicle_version = m.plugin->info().version;
  info.vehicle_description = m.model->describe();
  info.car_id = a.car_id;
  info.car_file = a.car_file;
  info.car_title = a.car_title;
  info.vehicle_file_path = a.car_in_edition.path;
  info.vehicle_file_sha256 = a.car_in_edition.sha256;
  for (const auto& p : m.model->parameters())
    info.vehicle_parameters.push_back({p.name, fmt::format("{:.6g} {} ({}: {})", p.value, p.unit, p.status, p.source)});
  info.motion_set_id = m.set.id;
  info.motion_set_file = m.set.file.filename().string();
  info.motion_set_sha256 = m.set.file_sha256;
  info.skipped = m.prepared.skipped;
  info.command_line = derive_command_line(a);
  info.engine_version = kEngineVersion;

  // The identity: what the points depend on, with every double as its exact bits (%a).
  json id;
  id["engine"] = kEngineVersion;
  id["vehicle"] = {a.vehicle, m.plugin->info().version, m.model->describe()};
  for (const auto& p : m.model->parameters()) id["vehicle_parameters"].push_back({p.name, fmt::format("{:a}", p.value)});
  for (std::size_t i = 0; i < m.motions.size(); ++i) {
    const auto& p = m.prepared.motions[i];
    id["motions"].push_back({p.entry.label, p.sha256, motion_samples_sha256(p.motion)});
  }
  for (double t : o.teq) id["teq"].push_back(fmt::format("{:a}", t));
  id["response"] = {fmt::format("{:a}", o.structure_damping), fmt::format("{:a}", o.highpass_hz), o.highpass_order,
                    o.si.describe(), o.si_from_filtered, baseline_name(o.pv_baseline)};
  if (o.pv_velocity != PvVelocity::absolute) id["response"].push_back({"pv_velocity", to_string(o.pv_velocity)});
  id["search"] = {fmt::format("{:a}", o.search.quiet_acceleration), fmt::format("{:a}", o.search.scan_factor),
                  fmt::format("{:a}", o.search.rel_tol), fmt::format("{:a}", o.search.k_max)};
  for (double f : o.search.probe_above) id["search"].push_back(fmt::format("{:a}", f));
  if (search_is_guided(o.search)) id["search"].push_back({"max_jump", fmt::format("{:a}", o.search.max_jump)});
  if (o.governing) id["governing"] = true;
  m.identity = sha256_hex(id.dump());
}

DeriveJob::~DeriveJob() = default;

const DeriveJobSpec& DeriveJob::spec() const noexcept { return impl_->spec; }
std::size_t DeriveJob::motion_count() const noexcept { return impl_->motions.size(); }
std::size_t DeriveJob::teq_count() const noexcept { return impl_->options.teq.size(); }
const std::vector<std::string>& DeriveJob::labels() const noexcept { return impl_->labels; }
const std::vector<std::string>& DeriveJob::skipped() const noexcept { return impl_->prepared.skipped; }
const std::string& DeriveJob::identity() const noexcept { return impl_->identity; }

std::vector<DeriveUnit> DeriveJob::units(std::size_t teq_block) const {
  const std::size_t nt = teq_count();
  const std::size_t b = teq_block == 0 ? nt : teq_block;
  std::vector<DeriveUnit> out;
  for (std::size_t mi = 0; mi < motion_count(); ++mi)
    for (std::size_t j = 0; j < nt; j += b) out.push_back({mi, j, std::min(nt, j + b)});
  return out;
}

std::vector<DeriveUnit> DeriveJob::share(std::size_t i, std::size_t n, std::size_t teq_block) const {
  if (n == 0 || i == 0 || i > n) throw Error(fmt::format("--part: expected i/N with 1 <= i <= N, got {}/{}", i, n));
  const auto all = units(teq_block);
  // share i covers units [floor((i-1)·U/N), floor(i·U/N)): contiguous, sizes differ by at most one
  const std::size_t u = all.size(), lo = (i - 1) * u / n, hi = i * u / n;
  return {all.begin() + static_cast<std::ptrdiff_t>(lo), all.begin() + static_cast<std::ptrdiff_t>(hi)};
}

DerivePart DeriveJob::run_units(const std::vector<DeriveUnit>& units) const {
  const Impl& m = *impl_;
  std::vector<std::pair<std::size_t, std::size_t>> which;
  for (const auto& u : units) {
    if (u.motion >= motion_count() || u.teq_begin >= u.teq_end || u.teq_end > teq_count())
      throw Error(fmt::format("derive: work unit (motion {}, T_eq {}..{}) is outside the job ({} motions x {} T_eq)",
                              u.motion, u.teq_begin, u.teq_end, motion_count(), teq_count()));
    for (std::size_t j = u.teq_begin; j < u.teq_end; ++j) which.emplace_back(u.motion, j);
  }
  DerivePart p;
  p.job = m.identity;
  p.motions = motion_count();
  p.teq_count = teq_count();
  p.units = units;
  const auto t0 = std::chrono::steady_clock::now();
  p.points = derive_points(m.motions, m.ratio, m.options, which, &p.timing);
  p.timing.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return p;
}

Derivation DeriveJob::run() const {
  const Impl& m = *impl_;
  return derive_limits(m.motions, m.labels, m.ratio, m.options);
}

Derivation DeriveJob::merge(const std::vector<DerivePart>& parts) const {
  const Impl& m = *impl_;
  const std::size_t nt = teq_count(), total = motion_count() * nt;
  std::vector<DerivePoint> points(total);
  std::vector<std::size_t> from(total, 0);  // 1-based part number that gave each point
  DeriveTiming timing;
  for (std::size_t pi = 0; pi < parts.size(); ++pi) {
    const DerivePart& p = parts[pi];
    if (p.job != m.identity)
      throw Error(fmt::format("derive --merge: part {} was computed for another job (motion set, vehicle, "
                              "configuration, T_eq grid or engine version differ): job {} vs {}",
                              pi + 1, p.job.substr(0, 16), m.identity.substr(0, 16)));
    for (const auto& q : p.points) {
      if (q.motion >= motion_count()) throw Error(fmt::format("derive --merge: part {}: motion {} out of range", pi + 1, q.motion));
      const auto j = static_cast<std::size_t>(std::find(m.options.teq.begin(), m.options.teq.end(), q.teq) -
                                              m.options.teq.begin());
      if (j == nt) throw Error(fmt::format("derive --merge: part {}: T_eq {} is not on the grid", pi + 1, q.teq));
      const std::size_t t = q.motion * nt + j;
      if (from[t])
        throw Error(fmt::format("derive --merge: motion '{}' at T_eq = {:g} s is in part {} and part {}",
                                m.labels[q.motion], q.teq, from[t], pi + 1));
      from[t] = pi + 1;
      points[t] = q;
    }
    timing.structure_s += p.timing.structure_s;
    timing.si_s += p.timing.si_s;
    timing.vehicle_s += p.timing.vehicle_s;
    timing.wall_s = std::max(timing.wall_s, p.timing.wall_s);
  }
  std::size_t missing = 0;
  std::string first;
  for (std::size_t t = 0; t < total; ++t)
    if (!from[t] && missing++ == 0) first = fmt::format("motion '{}' at T_eq = {:g} s", m.labels[t / nt], m.options.teq[t % nt]);
  if (missing)
    throw Error(fmt::format("derive --merge: {} of {} points are in no part (first: {}); give every part",
                            missing, total, first));
  return assemble_derivation(m.labels, m.options, std::move(points), timing);
}

std::vector<std::pair<std::string, std::string>> DeriveJob::outputs(const Derivation& d) const {
  const DeriveJobSpec& a = impl_->spec;
  const auto p = std::filesystem::path(a.out);
  const std::string base = (p.parent_path() / p.stem()).string();
  const std::string csv = a.csv.empty() ? base + ".csv" : a.csv;
  const std::string report = a.report.empty() ? base + "-report.md" : a.report;
  const std::string svg = std::filesystem::path(report).replace_extension(".svg").string();
  std::string edition = derivation_edition_yaml(d, impl_->info);  // throws before anything is returned
  return {{csv, derivation_csv(d)},
          {svg, derivation_svg(d, impl_->info.curve == "design" ? impl_->info.index : "")},
          {report, derivation_report_markdown(d, impl_->info, std::filesystem::path(svg).filename().string())},
          {a.out, std::move(edition)}};
}

std::string DeriveJob::summary(const Derivation& d) const {
  const bool pv = impl_->spec.index == "pv";
  return fmt::format(
      "derived {} over {} motions x {} T_eq ({} vehicle runs, {:.1f} s): mean CoV SI_L {:.3f}, PV_L "
      "{:.3f}; {} non-monotonic, {} without limit",
      pv ? "PV_L" : "SI_L", d.labels.size(), d.teq.size(), d.vehicle_runs, d.timing.wall_s, d.mean_si_cov,
      d.mean_pv_cov, d.non_monotonic, d.no_limit);
}

}  // namespace runsafe
