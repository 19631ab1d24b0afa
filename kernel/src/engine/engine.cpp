// The assessment engine: binds editions to provision plugins, computes the crest response of each
// design motion under the edition's definition, combines, compares and records the trace.
#include "runsafe/engine.hpp"

#include "runsafe/display.hpp"

#include <algorithm>
#include <cstring>
#include <fmt/format.h>

#include "fail_closed.hpp"
#include "runsafe/data_status.hpp"
#include "runsafe/error.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/output_file.hpp"
#include "runsafe/response.hpp"
#include "runsafe/response_cache.hpp"
#include "runsafe/version.hpp"

namespace runsafe {

const char* to_string(VerdictStatus s) noexcept {
  switch (s) {
    case VerdictStatus::pass: return "pass";
    case VerdictStatus::fail: return "fail";
    case VerdictStatus::not_applicable: return "not_applicable";
    case VerdictStatus::error: return "error";
  }
  return "error";
}

int exit_code(VerdictStatus s) noexcept {
  switch (s) {
    case VerdictStatus::pass: return 0;
    case VerdictStatus::fail: return 1;
    case VerdictStatus::not_applicable: return 2;
    case VerdictStatus::error: return 3;
  }
  return 3;
}

namespace {

std::string join(std::initializer_list<std::string_view> parts) {
  std::string s;
  for (auto p : parts) s.append(p);
  return s;
}

// Shortest round-trip form of a double.
std::string fmt_num(double v) { return fmt::format("{}", v); }

std::string base_name(const std::string& path) {
  return path.empty() ? path : std::filesystem::path(path).filename().string();
}

std::string bits_key(double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return std::to_string(u);
}

Combination parse_combination(const std::string& s) {
  if (s == "max") return Combination::max;
  if (s == "mean") return Combination::mean;
  throw Error(join({"combination: expected max or mean, got \"", s, "\""}));
}

// The user motions of a request by name: "kob.ns", or "a.csv, b.csv" for a set.
std::string user_motion_names(const TraceRequest& tr) {
  std::string s = tr.motion_source;
  for (const auto& m : tr.more_motions) s += ", " + m.source;
  return s;
}

ProvisionSiDefinition to_plugin(const SiDefinition& d) {
  ProvisionSiDefinition p;
  p.spectrum = spectrum_kind_name(d.spectrum);
  p.damping = d.damping;
  p.t1_s = d.t1;
  p.t2_s = d.t2;
  p.step_s = d.step;
  p.normalisation = d.normalisation == SiNormalisation::none ? "none" : "per_range";
  p.rule = d.rule;
  return p;
}

std::vector<TraceQuantity> to_trace(const std::vector<ProvisionQuantity>& qs) {
  std::vector<TraceQuantity> out;
  for (const auto& q : qs) out.push_back({q.name, q.value, q.unit});
  return out;
}

}  // namespace

std::string motion_samples_sha256(const Motion& m) {
  const auto s = m.samples();
  std::string bytes(s.size() * sizeof(double) + sizeof(double), '\0');
  std::memcpy(bytes.data(), s.data(), s.size() * sizeof(double));
  const double dt = m.dt();
  std::memcpy(bytes.data() + s.size() * sizeof(double), &dt, sizeof dt);
  return sha256_hex(bytes);
}

struct Engine::Bound {
  const Edition* edition = nullptr;
  const Plugin* plugin = nullptr;
  std::unique_ptr<Provision> provision;
};

struct Engine::ClassMotions {
  const GroundClass* cls = nullptr;
  const GroundLevel* level = nullptr;
  std::vector<Motion> motions;
  // Per motion, what every assessment's trace states about it (a scan of the samples each,
  // done once here rather than twice per assessment: a batch of 1,000 T_eq makes 6,000 scans).
  std::vector<double> pga_gal;
  std::vector<std::string> pga_warning;
};

struct Engine::Cache {
  std::map<std::string, ClassMotions> motions;            // class|level
  std::map<std::string, std::vector<double>> responses;   // class|level|definition|teq
  // A user motion's mean period (plausibility.hpp) by its samples SHA-256: one FFT per record, not
  // one per assessment (a batch of many T_eq on one record). Bounded: cleared at 256 entries.
  std::map<std::string, RecordTimeScale> mean_periods;  // a user motion's time scales, by samples hash
  ResponseEvaluatorCache evaluators;                      // definition|dt
  // The persistent cache of design-motion responses (runsafe/response_cache.hpp), per
  // class|level|definition; written when the cache is dropped (clear_cache, the engine's end)
  // if it gained kMinStoredPoints points or more: a batch or a server's session, not the one
  // point of a single check (whose write would cost about as much as the response it saves).
  static constexpr std::size_t kMinStoredPoints = 8;
  std::map<std::string, std::unique_ptr<ResponseCurveCache>> stored;
  Cache() = default;
  Cache(const Cache&) = delete;
  Cache& operator=(const Cache&) = delete;
  ~Cache() {
    for (auto& [k, c] : stored) c->save(kMinStoredPoints);  // never throws: a failed write is a note
  }
  // The persistent cache of these motions under `def`, or null when it is off.
  ResponseCurveCache* stored_for(const std::string& class_key, const ClassMotions& cm,
                                 const ResponseDefinition& def) {
    if (!response_cache_enabled() || cm.motions.empty()) return nullptr;
    auto& slot = stored[join({class_key, "|", def.canonical()})];
    if (!slot) slot = std::make_unique<ResponseCurveCache>(cm.motions, def);
    return slot->enabled() ? slot.get() : nullptr;
  }
};

namespace {
// Bounded memory for any number of distinct requests (a batch of a million T_eq values): past
// the cap the response cache starts afresh (~0.5 kB an entry), which costs only recomputation.
constexpr std::size_t kMaxCachedResponses = 1u << 16;
}  // namespace

void ResponseWork::compute() noexcept {
  try {
    values.clear();
    values.reserve(motions.size());
    for (std::size_t i = 0; i < motions.size(); ++i) values.push_back((*evaluators[i])(*motions[i], teq_s));
    ok = true;
  } catch (...) {
    ok = false;
  }
}

void Engine::cache_response(const std::string& key, std::vector<double> values) {
  if (cache_->responses.size() >= kMaxCachedResponses) cache_->responses.clear();
  cache_->responses[key] = std::move(values);
}

const Engine::ClassMotions& Engine::class_motions(const std::string& ground_class,
                                                  const std::string& level, const std::string& key) {
  if (!ground_) throw Error(join({"no ground classes available: ", ground_error_}));
  auto it = cache_->motions.find(key);
  if (it == cache_->motions.end()) {
    ClassMotions cm;
    cm.cls = &ground_->at(ground_class);
    cm.level = &cm.cls->level(level);
    cm.motions = cm.level->load_motions();
    for (std::size_t i = 0; i < cm.motions.size(); ++i) {
      cm.pga_gal.push_back(cm.motions[i].pga() * 100.0);
      cm.pga_warning.push_back(pga_plausibility_warning(cm.motions[i], cm.level->motions.at(i).label));
    }
    it = cache_->motions.emplace(key, std::move(cm)).first;
  }
  return it->second;
}

std::optional<ResponseWork> Engine::prepare_responses(const AssessmentRequest& req) {
  if (req.motion || !options_.cache_responses) return std::nullopt;
  try {
    // The same resolution as request_step/validity_step/response_step (the key must be theirs).
    const std::string edition = req.edition.empty() ? editions_.default_edition() : req.edition;
    const std::string level = canonical_level_id(req.level.empty() ? editions_.default_level() : req.level);
    if (edition.empty()) return std::nullopt;
    const Edition& e = editions_.at(edition);
    if (!(req.teq_s >= e.teq_min && req.teq_s <= e.teq_max)) return std::nullopt;
    if (std::find(e.levels.begin(), e.levels.end(), level) == e.levels.end()) return std::nullopt;
    (void)provision(e.id);  // an edition that cannot be bound gives an error verdict, no work
    const std::string ground_class = ground_ ? ground_->canonical_id(req.ground_class) : req.ground_class;
    const std::string class_key = join({ground_class, "|", level});
    const ResponseDefinition& def = e.response;
    ResponseWork w;
    w.key = join({class_key, "|", def.canonical(), "|", bits_key(req.teq_s)});
    if (cache_->responses.count(w.key)) return std::nullopt;
    const ClassMotions& cm = class_motions(ground_class, level, class_key);
    if (cm.motions.empty()) return std::nullopt;
    w.stored = cache_->stored_for(class_key, cm, def);
    if (w.stored) {
      if (const double* v = w.stored->find(req.teq_s)) {  // computed by an earlier run: no work
        cache_response(w.key, std::vector<double>(v, v + cm.motions.size()));
        return std::nullopt;
      }
    }
    w.teq_s = req.teq_s;
    for (const Motion& m : cm.motions) {
      w.motions.push_back(&m);
      w.evaluators.push_back(&cache_->evaluators.get(def, m.dt()));
    }
    return w;
  } catch (const std::exception&) {
    return std::nullopt;  // assess() reports it
  }
}

void Engine::store_responses(ResponseWork&& w) {
  if (!w.ok || w.values.size() != w.motions.size()) return;
  if (w.stored) w.stored->add(w.teq_s, w.values);
  cache_response(w.key, std::move(w.values));
}

// What the steps of one assessment share. Each step reads what the earlier ones left here and
// adds its own results (a new step adds its fields here and one entry to kSteps).
struct Engine::Assessment {
  Assessment(const AssessmentRequest& r, Trace& t) : request(r), trace(t) {}
  const AssessmentRequest& request;
  Trace& trace;
  Verdict verdict;
  bool decided = false;  // a step decided the verdict; the later steps do not run
  const Edition* edition = nullptr;
  const Plugin* plugin = nullptr;
  const Provision* provision = nullptr;
  std::string unit;                            // the response definition's display unit
  LimitEvaluation limit;                       // limit step
  std::vector<const Motion*> motions;          // response step: the motions assessed
  std::vector<std::string> labels;
  std::vector<std::pair<std::string, std::string>> files;  // per motion: file name, SHA-256
  std::string class_key;                       // "class|level" (empty for a user motion)
  const ClassMotions* class_motions = nullptr;  // the class's motions (null for a user motion)
  Combination rule = Combination::max;         // how the motions are combined (request step)
  std::vector<std::string> motion_warnings;    // e.g. a user motion short for the index's band
  std::vector<double> values;                  // response step: per motion, in `unit`
  TraceStep response;                          // response step (its outputs feed the combination)
  double combined = 0.0;                       // combination step

  const ResponseDefinition& definition() const { return edition->response; }
  const char* symbol() const { return edition->response.symbol(); }
  // "<edition id>: <clause>" for a trace step.
  std::string clause(const std::string& step) const { return join({edition->id, ": ", edition->clause(step)}); }
  void decide(VerdictStatus status, std::string message) {
    verdict.status = status;
    verdict.message = std::move(message);
    decided = true;
  }
};

Engine::Engine(EngineOptions options) : options_(std::move(options)), cache_(std::make_unique<Cache>()) {
  if (options_.plugin_sources != PluginSources::builtin_only) {
    for (const auto& d : options_.plugin_dirs) {
      std::error_code ec;
      if (!std::filesystem::is_directory(d, ec)) plugins_.load_directory(d);  // not_found report
    }
    // Listed now, loaded when needed (load_plugins_until): dlopen and SHA-256 of modules the
    // request does not use (the vehicle plugins, for a check) are cold start-up's largest cost.
    for (const auto& d : PluginRegistry::search_path(options_.plugin_dirs))
      for (auto& f : PluginRegistry::module_files(d)) {
        note_input_file(f);  // a module of the run's plugin path is an input, loaded or not
        plugin_files_.push_back(std::move(f));
      }
  }
  if (options_.plugin_sources != PluginSources::dynamic_only) {
    if (options_.plugin_sources == PluginSources::builtin_only && registered_builtin_plugins().empty())
      throw Error(
          "PluginSources::builtin_only, but no built-in plugin is registered: link "
          "runsafe::builtin_plugins and call runsafe::initialize_builtin_plugins() once "
          "(runsafe/builtin_plugins.hpp)");
    builtins_pending_ = true;
  }
  // Opened lazily: a request reads and hashes only the edition and the class it uses.
  editions_ = EditionCatalog::open(options_.provisions_dir.empty() ? EditionCatalog::default_directory()
                                                                  : options_.provisions_dir);
  try {
    ground_ = std::make_unique<GroundCatalog>(GroundCatalog::open(
        options_.ground_dir.empty() ? GroundCatalog::default_directory() : options_.ground_dir));
  } catch (const std::exception& e) {
    ground_error_ = e.what();
  }
}

Engine::~Engine() = default;

const Plugin* Engine::load_plugins_until(const std::string* name, std::string_view kind) const {
  if (name)
    if (const Plugin* p = plugins_.find(*name, kind)) return p;
  // Loading a module costs a dlopen and a SHA-256 of it (docs/performance.md: ~0.6 ms of a cold check), so
  // the module named after the plugin (runsafe_<kind>_<name, '-' as '_'>.so, as the project
  // builds them) is tried first within its directory; the directories before it keep their
  // precedence (their modules are loaded first). A loaded module's entry is left empty.
  if (name && !kind.empty()) {
    std::string stem = join({"runsafe_", kind, "_", *name});
    std::replace(stem.begin(), stem.end(), '-', '_');
    for (std::size_t i = plugin_next_; i < plugin_files_.size(); ++i) {
      if (plugin_files_[i].empty() || plugin_files_[i].stem() != stem) continue;
      const std::filesystem::path dir = plugin_files_[i].parent_path();
      for (; plugin_next_ < i && plugin_files_[plugin_next_].parent_path() != dir; ++plugin_next_) {
        if (plugin_files_[plugin_next_].empty()) continue;
        plugins_.load_file(plugin_files_[plugin_next_]);
        plugin_files_[plugin_next_].clear();
        if (const Plugin* p = plugins_.find(*name, kind)) return p;
      }
      plugins_.load_file(plugin_files_[i]);
      plugin_files_[i].clear();
      if (const Plugin* p = plugins_.find(*name, kind)) return p;
      break;
    }
  }
  for (; plugin_next_ < plugin_files_.size(); ++plugin_next_) {
    if (plugin_files_[plugin_next_].empty()) continue;
    plugins_.load_file(plugin_files_[plugin_next_]);
    plugin_files_[plugin_next_].clear();
    if (name)
      if (const Plugin* p = plugins_.find(*name, kind)) {
        ++plugin_next_;
        return p;
      }
  }
  if (builtins_pending_) {
    builtins_pending_ = false;
    plugins_.add_builtins();
  }
  return name ? plugins_.find(*name, kind) : nullptr;
}

const PluginRegistry& Engine::plugins() const {
  load_plugins_until(nullptr, {});
  return plugins_;
}

void Engine::clear_cache() { cache_ = std::make_unique<Cache>(); }

const Provision& Engine::provision(const std::string& edition_id) {
  auto it = bound_.find(edition_id);
  if (it != bound_.end()) return *it->second->provision;
  const Edition& e = editions_.at(edition_id);
  const ResponseDefinition& def = e.response;
  const Plugin* p = load_plugins_until(&e.plugin_name, "provision");
  if (!p)
    throw Error(join({"edition '", e.id, "' needs the provision plugin '", e.plugin_name,
                      "', which is not loaded (see `runsafe plugins`)"}));
  if (compare_versions(p->info().version, e.plugin_min_version) < 0)
    throw Error(join({"edition '", e.id, "' needs plugin '", e.plugin_name, "' >= ",
                      e.plugin_min_version, ", loaded version is ", p->info().version}));
  if (p->info().index != def.symbol())
    throw InputError(e.file.string(), 0,
                     join({"index: ", def.symbol(), " does not match plugin '", e.plugin_name,
                           "' which compares ", p->info().index}));
  auto b = std::make_unique<Bound>();
  b->edition = &e;
  b->plugin = p;
  b->provision = p->create_provision();
  ProvisionConfig cfg;
  cfg.edition_id = e.id;
  cfg.index = def.symbol();
  cfg.unit = def.unit();
  cfg.si = to_plugin(def.si);
  cfg.structure_damping = def.structure_damping;
  cfg.input_highpass_hz = def.input_filter.enabled() ? def.input_filter.highpass_hz : 0.0;
  cfg.input_highpass_order = def.input_filter.enabled() ? def.input_filter.order : 0;
  cfg.pv_baseline = baseline_name(def.pv_baseline);
  cfg.limit_json = e.limit_json;
  try {
    b->provision->configure(cfg);
  } catch (const std::exception& x) {
    throw InputError(e.file.string(), e.limit_line, x.what());
  }
  // The validity range must lie inside what the limit data covers: inside teq_range_s the
  // engine promises a limit, and the limit is never extrapolated.
  const auto [lo, hi] = call_plugin(join({"plugin '", e.plugin_name, "': teq_range"}),
                                    [&] { return b->provision->teq_range(); });
  if (!(e.teq_min >= lo && e.teq_max <= hi))
    throw InputError(e.file.string(), e.teq_range_line,
                     fmt::format("teq_range_s: [{}, {}] s exceeds the T_eq range [{}, {}] s that plugin "
                                 "'{}' covers with this edition's limit data; the limit is never "
                                 "extrapolated (narrow teq_range_s or extend the limit data)",
                                 e.teq_min, e.teq_max, lo, hi, e.plugin_name));
  const Provision& ref = *b->provision;
  bound_.emplace(edition_id, std::move(b));
  return ref;
}

Verdict Engine::assess(const AssessmentRequest& request) {
  Trace trace;
  trace.engine_version = kEngineVersion;
  Verdict v;
  try {
    v = assess_impl(request, trace);
  } catch (const std::exception& e) {
    v = Verdict{};
    v.status = VerdictStatus::error;
    v.message = options_.absolute_paths ? std::string(e.what()) : relative_paths(e.what());
  }
  // The plausibility warnings are those of the response step (the motions'); strict makes a
  // decided verdict that rests on any of them an error (docs/security.md, "Plausibility").
  for (const auto& s : trace.steps)
    if (s.id == "response") v.warnings = s.warnings;
  if (request.strict && !v.warnings.empty() &&
      (v.status == VerdictStatus::pass || v.status == VerdictStatus::fail)) {
    v.message = fmt::format("strict: the {} ({}) rests on {} plausibility warning{}, so it is an error: {}",
                            to_string(v.status), v.message, v.warnings.size(), v.warnings.size() == 1 ? "" : "s",
                            v.warnings.front());
    v.status = VerdictStatus::error;
  }
  trace.warnings = v.warnings;
  trace.status = to_string(v.status);
  trace.index = to_string(v.index);
  trace.response = v.response;
  trace.limit = v.limit;
  trace.unit = v.unit;
  trace.utilisation = v.utilisation;
  trace.margin = v.margin;
  trace.message = v.message;
  record_data_status(v, trace);
  trace.request_sha256 = sha256_hex(request_json(trace.request));
  v.trace = std::move(trace);
  return v;
}

// The data status of what the verdict rests on: the edition's limit and, for the class's design
// motions, the ground-class level's spectra. Anything but printed/digitised makes a decided
// verdict indicative; the reasons are words an engineer can read on the verdict line.
void Engine::record_data_status(Verdict& v, Trace& trace) const {
  // Only the request's own edition and class are looked up (the catalogs are lazy); one that
  // cannot be read was reported by the verdict already.
  const Edition* e = nullptr;
  try {
    e = editions_.find(trace.request.edition);
  } catch (const std::exception&) {
  }
  if (!e) return;
  trace.edition_status = to_string(e->status);
  trace.edition_levels = e->levels;
  std::vector<std::string> reasons;
  if (!design_grade(e->status)) reasons.push_back(limit_status_reason(e->status));
  if (!trace.request.user_motion && ground_) {
    const GroundClass* g = nullptr;
    try {
      g = ground_->find(trace.request.ground_class);
    } catch (const std::exception&) {
    }
    if (g)
      for (const auto& l : g->levels)
        if (l.id == trace.request.level) {
          trace.ground_status = to_string(l.status);
          if (!design_grade(l.status))
            reasons.push_back(spectrum_status_reason(l.status, g->id, l.id));
        }
  }
  if (v.status == VerdictStatus::pass || v.status == VerdictStatus::fail) {
    v.indicative = !reasons.empty();
    v.indicative_reasons = reasons;
    trace.indicative = v.indicative;
    trace.indicative_reasons = std::move(reasons);
  }
}

Verdict Engine::assess_impl(const AssessmentRequest& req, Trace& trace) {
  // The trace steps, in order.
  using StepFn = TraceStep (Engine::*)(Assessment&);
  static constexpr StepFn kSteps[] = {&Engine::request_step,  &Engine::validity_step,
                                      &Engine::limit_step,    &Engine::response_step,
                                      &Engine::combination_step, &Engine::verdict_step};
  Assessment a(req, trace);
  for (StepFn step : kSteps) {
    trace.steps.push_back((this->*step)(a));
    if (a.decided) break;
  }
  return a.verdict;
}

// Request: resolves the defaults first so the trace records what was actually assessed, finds
// the edition and binds it to its plugin.
TraceStep Engine::request_step(Assessment& a) {
  const AssessmentRequest& req = a.request;
  Trace& trace = a.trace;
  TraceRequest& tr = trace.request;
  tr.edition = req.edition.empty() ? editions_.default_edition() : req.edition;
  tr.teq_s = req.teq_s;
  tr.strict = req.strict;
  tr.user_motion = req.motion.has_value();
  if (tr.user_motion) {
    const Motion& m = *req.motion;
    tr.motion_source = base_name(m.provenance().source);
    tr.motion_file_sha256 = m.provenance().sha256;
    tr.motion_samples_sha256 = motion_samples_sha256(m);
    tr.motion_dt = m.dt();
    tr.motion_samples = m.size();
    for (const Motion& x : req.more_motions)
      tr.more_motions.push_back({base_name(x.provenance().source), x.provenance().sha256, motion_samples_sha256(x),
                                 x.dt(), x.size()});
    // What the caller said of the site is kept: the level decides the edition's scope, the
    // ground class is recorded for the reader (the motion replaces the class's design motions).
    tr.ground_class = (ground_ ? ground_->canonical_id(req.ground_class) : req.ground_class);
    tr.level = req.level.empty() ? std::string() : canonical_level_id(req.level);
  } else {
    // "g3" is G3 (ids match without regard to case); the trace records the data's spelling.
    tr.ground_class = (ground_ ? ground_->canonical_id(req.ground_class) : req.ground_class);
    tr.level = canonical_level_id(req.level.empty() ? editions_.default_level() : req.level);
  }
  if (tr.edition.empty())
    throw Error("no edition given and no default edition (provisions/defaults.yaml)");
  if (!tr.user_motion && !req.more_motions.empty())
    throw Error("further user motions were given without a first one (AssessmentRequest::motion)");
  if (!tr.user_motion && req.combination)
    throw Error(join({"a combination rule (", to_string(*req.combination),
                      ") is only chosen for a set of user motions; the design motions of a ground class are "
                      "combined by the edition's rule"}));

  const Edition& e = editions_.at(tr.edition);
  a.edition = &e;
  const ResponseDefinition& def = a.definition();
  a.verdict.index = def.index;
  trace.edition_title = e.title;
  trace.edition_vehicle = e.basis_vehicle;
  trace.edition_sha256 = e.file_sha256;
  // A set of user motions may be combined by another rule than the edition's; the request records
  // it only then, so a trace with the edition's rule reads as before.
  a.rule = req.combination.value_or(e.combination);
  if (tr.user_motion && a.rule != e.combination) tr.combination = to_string(a.rule);
  trace.combination = to_string(a.rule);
  trace.si_definition = def.trace_si_definition();
  trace.data_files.push_back({"edition", base_name(e.file.string()), e.file_sha256});
  // The vehicle file the limit was derived from, by the hash the edition records (not read here).
  if (!e.basis_vehicle_file.empty())
    trace.data_files.push_back({"vehicle", base_name(e.basis_vehicle_file), e.basis_vehicle_file_sha256});
  // defaults.yaml only chose the edition; the trace records the resolved id, so a replay with
  // the explicit id is the same assessment (defaults.yaml is not a data file of the result).
  for (const auto& x : e.assumptions) {
    std::string alt;
    for (const auto& y : x.alternatives) alt += (alt.empty() ? "" : " | ") + y;
    trace.assumptions.push_back(join({x.id, ": ", x.text, " (alternatives: ", alt, ")"}));
  }
  a.unit = def.unit();
  a.verdict.unit = a.unit;

  a.provision = &provision(e.id);
  a.plugin = bound_.at(e.id)->plugin;
  const Plugin& plugin = *a.plugin;
  trace.plugin = {plugin.info().name, plugin.info().version, plugin.info().kind, plugin.info().index,
                  plugin.abi_version(), plugin.abi_tag(), plugin.builtin(),
                  plugin.builtin() ? plugin.source() : base_name(plugin.source()), plugin.file_sha256()};

  return {"request", a.clause("request"),
          tr.user_motion ? join({"Edition ", e.id,
                                 tr.more_motions.empty() ? "; user ground motion " : "; user ground motions ",
                                 user_motion_names(tr),
                                 tr.level.empty() ? "" : join({" at level ", tr.level}),
                                 tr.ground_class.empty()
                                     ? ""
                                     : join({"; site ground class ", tr.ground_class,
                                             tr.more_motions.empty()
                                                 ? " (recorded; the user motion replaces its design motions)"
                                                 : " (recorded; the user motions replace its design motions)"})})
                         : join({"Edition ", e.id, "; ground class ", tr.ground_class, ", level ", tr.level}),
          {{"T_eq", tr.teq_s, "s"}, {"structure_damping", def.structure_damping, "1"}},
          {},
          {}};
}

// Validity range of the edition (never extrapolated) and its scope of seismic levels.
TraceStep Engine::validity_step(Assessment& a) {
  const Edition& e = *a.edition;
  const TraceRequest& tr = a.trace.request;
  const double teq = tr.teq_s;
  const bool in_range = teq >= e.teq_min && teq <= e.teq_max;
  std::string levels;
  for (const auto& l : e.levels) levels += (levels.empty() ? "" : ", ") + l;
  // A user motion's level is known only when the caller states it; then it is checked like a
  // design motion's.
  const bool level_unknown = tr.user_motion && tr.level.empty();
  // A level the ground class does not define at all (a typo: "L1x", "l1") is an input error, not
  // "outside the edition's scope" (issue 23, N14); a level the class defines but the data does
  // not ship, or one outside the edition's scope, keeps its own answer below.
  if (!tr.user_motion && ground_ && std::find(e.levels.begin(), e.levels.end(), tr.level) == e.levels.end())
    if (const GroundClass* g = ground_->find(tr.ground_class)) {
      const auto ids = g->level_ids();
      const bool shipped = std::find(ids.begin(), ids.end(), tr.level) != ids.end();
      auto listed = [&](const std::vector<NotShipped>& v) {
        return std::any_of(v.begin(), v.end(), [&](const NotShipped& n) { return n.id == tr.level; });
      };
      // The seismic levels of the standard (L1, L2-I, L2-II) are real levels even where a class
      // lacks them: those keep the edition's scope answer (not applicable).
      const bool standard = tr.level == "L1" || tr.level == "L2-I" || tr.level == "L2-II";
      if (!shipped && !standard && !listed(g->levels_not_shipped) && !listed(ground_->levels_not_shipped()))
        (void)g->level(tr.level);  // throws "unknown level 'L1x' of ground class G3 (available: ...)"
    }
  const bool in_scope = level_unknown || std::find(e.levels.begin(), e.levels.end(), tr.level) != e.levels.end();
  std::vector<std::string> warnings;
  if (level_unknown)
    warnings.push_back(join({"the seismic level of a user motion is not known to runsafe (none was given); the "
                             "edition applies to ",
                             levels, " motions only (give the motion's level to check it)"}));
  if (!in_scope)
    a.decide(VerdictStatus::not_applicable, join({"level ", tr.level, " is outside the scope of ", e.id,
                                                  ", which applies to ", levels,
                                                  " only (the source of that scope is the edition's scope.source)"}));
  else if (!in_range)
    a.decide(VerdictStatus::not_applicable,
             join({"T_eq = ", fmt_num(teq), " s is outside the validity range of ", e.id, " [",
                   fmt_num(e.teq_min), ", ", fmt_num(e.teq_max), "] s; the limit is never extrapolated"}));
  return {"validity", a.clause("validity"),
          join({"T_eq must lie in the edition's validity range; the edition applies to seismic level(s) ", levels}),
          {{"T_eq", teq, "s"}, {"teq_min", e.teq_min, "s"}, {"teq_max", e.teq_max, "s"}},
          {{"applicable", in_range && in_scope ? 1.0 : 0.0, "1"}},
          warnings};
}

// Limit (plugin code: exceptions become Error at this boundary).
TraceStep Engine::limit_step(Assessment& a) {
  const double teq = a.trace.request.teq_s;
  const std::string& name = a.plugin->info().name;
  a.limit = call_plugin(join({"plugin '", name, "': limit"}), [&] { return a.provision->limit(teq); });
  const LimitEvaluation& lim = a.limit;
  TraceStep ls{"limit", a.clause("limit"), lim.description, to_trace(lim.inputs), {}, lim.warnings};
  for (const auto& q : to_trace(lim.intermediates)) ls.outputs.push_back(q);
  if (!lim.applicable) {
    ls.outputs.push_back({"applicable", 0.0, "1"});
    a.decide(VerdictStatus::not_applicable, lim.reason);
    return ls;
  }
  if (lim.unit != a.unit)
    throw Error(join({"plugin '", name, "' returned a limit in '", lim.unit,
                      "' but the edition's index is in '", a.unit, "'"}));
  engine_detail::check_limit(lim, name, teq, a.symbol());
  ls.outputs.push_back({join({a.symbol(), "_L"}), lim.value, a.unit});
  return ls;
}

// Motions: the class's design motions (hash-verified, cached) or the user motion.
void Engine::load_motions(Assessment& a) {
  const TraceRequest& tr = a.trace.request;
  if (tr.user_motion) {
    // The motions of the set in the order given; each is checked like a single one, and the
    // warnings of a set name the motion they are about.
    std::vector<const Motion*> ms{&*a.request.motion};
    std::vector<TraceUserMotion> us{{tr.motion_source, tr.motion_file_sha256, tr.motion_samples_sha256,
                                     tr.motion_dt, tr.motion_samples}};
    for (std::size_t i = 0; i < a.request.more_motions.size(); ++i) {
      ms.push_back(&a.request.more_motions[i]);
      us.push_back(tr.more_motions.at(i));
    }
    const bool set = ms.size() > 1;
    for (std::size_t i = 0; i < ms.size(); ++i) {
      std::string label = us[i].source.empty() ? "user motion" : us[i].source;
      // Two records of the same file name (from two folders) must stay apart in the trace.
      if (std::count(a.labels.begin(), a.labels.end(), label) ||
          std::count_if(us.begin(), us.begin() + static_cast<std::ptrdiff_t>(i),
                        [&](const TraceUserMotion& u) { return u.source == us[i].source; }))
        label += join({" #", std::to_string(i + 1)});
      auto& tms = cache_->mean_periods;
      auto tm = tms.find(us[i].samples_sha256);
      if (tm == tms.end()) {
        if (tms.size() >= 256) tms.clear();
        tm = tms.emplace(us[i].samples_sha256, record_time_scale(*ms[i])).first;
      }
      for (auto& w : engine_detail::check_user_motion(*ms[i], label, tr.teq_s, a.definition().band_end_s(), tm->second))
        a.motion_warnings.push_back(set ? join({label, ": ", w}) : w);
      a.motions.push_back(ms[i]);
      a.labels.push_back(label);
      a.files.emplace_back(us[i].source, us[i].samples_sha256);
      a.trace.data_files.push_back({"user-motion", us[i].source, us[i].file_sha256});
    }
    return;
  }
  a.class_key = join({tr.ground_class, "|", tr.level});
  const ClassMotions& cm = class_motions(tr.ground_class, tr.level, a.class_key);
  a.class_motions = &cm;
  a.trace.data_files.push_back({"ground-class", base_name(cm.cls->file.string()), cm.cls->file_sha256});
  for (std::size_t i = 0; i < cm.motions.size(); ++i) {
    const auto& ref = cm.level->motions.at(i);
    a.trace.data_files.push_back({"design-motion", base_name(ref.file.string()), ref.sha256});
    a.motions.push_back(&cm.motions[i]);
    a.labels.push_back(ref.label);
    a.files.emplace_back(base_name(ref.file.string()), ref.sha256);
  }
  if (a.motions.empty())
    throw Error(join({"ground class ", tr.ground_class, " level ", tr.level, " has no design motions"}));
}

// Response per motion under the edition's response definition (cached per class, level,
// definition and T_eq; a user motion is never cached).
TraceStep Engine::response_step(Assessment& a) {
  load_motions(a);
  const TraceRequest& tr = a.trace.request;
  const ResponseDefinition& def = a.definition();
  const std::string resp_key = join({a.class_key, "|", def.canonical(), "|", bits_key(tr.teq_s)});
  const bool cacheable = !tr.user_motion && options_.cache_responses;
  auto cached = cache_->responses.find(resp_key);
  ResponseCurveCache* stored =
      cacheable && a.class_motions ? cache_->stored_for(a.class_key, *a.class_motions, def) : nullptr;
  const double* from_store = stored ? stored->find(tr.teq_s) : nullptr;
  if (cacheable && cached != cache_->responses.end()) {
    a.values = cached->second;
  } else if (from_store) {  // the persistent cache: the bits an earlier run computed here
    a.values.assign(from_store, from_store + a.motions.size());
    cache_response(resp_key, a.values);
  } else {
    for (const Motion* m : a.motions) a.values.push_back(cache_->evaluators.get(def, m->dt())(*m, tr.teq_s));
    if (cacheable) cache_response(resp_key, a.values);
    if (stored) stored->add(tr.teq_s, a.values);
  }
  engine_detail::check_responses(a.values, a.labels, a.symbol(), a.unit);
  TraceStep rs{"response", a.clause("response"), def.trace_description(),
               {{"T_eq", tr.teq_s, "s"}, {"structure_damping", def.structure_damping, "1"}},
               {},
               a.motion_warnings};
  if (def.input_filter.enabled()) {  // only non-default definitions add inputs (old traces unchanged)
    rs.inputs.push_back({"input_highpass_hz", def.input_filter.highpass_hz, "Hz"});
    rs.inputs.push_back({"input_highpass_order", static_cast<double>(def.input_filter.order), "1"});
  }
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    const Motion& m = *a.motions[i];
    rs.outputs.push_back({join({a.symbol(), "[", a.labels[i], "]"}), a.values[i], a.unit});
    TraceMotion tm;
    tm.label = a.labels[i];
    tm.file = a.files[i].first;
    tm.sha256 = a.files[i].second;
    tm.response = a.values[i];
    tm.unit = a.unit;
    tm.pga_gal = a.class_motions ? a.class_motions->pga_gal[i] : m.pga() * 100.0;
    tm.dt_s = m.dt();
    tm.duration_s = m.duration();
    tm.samples = m.size();
    tm.input_unit = m.provenance().unit.empty() ? "m/s2" : m.provenance().unit;
    tm.unit_origin = m.provenance().unit_origin;
    a.trace.motions.push_back(std::move(tm));
    // A PGA far outside a design check's range is most often a unit slip: say so where the
    // verdict is read (output, trace, report), without changing the verdict.
    if (const std::string w = a.class_motions ? a.class_motions->pga_warning[i] : pga_plausibility_warning(m, a.labels[i]);
        !w.empty())
      rs.warnings.push_back(w);
  }
  a.response = rs;
  return rs;
}

// Combination of the motions' responses by the edition's rule.
TraceStep Engine::combination_step(Assessment& a) {
  const Combination rule = a.rule;
  a.combined = combine(a.values, rule);
  return {"combination", a.clause("combination"),
          join({"The ", std::to_string(a.values.size()), " motion responses combined by ", to_string(rule)}),
          a.response.outputs,
          {{a.symbol(), a.combined, a.unit}},
          {}};
}

// Verdict: pass if the combined response does not exceed the limit.
TraceStep Engine::verdict_step(Assessment& a) {
  const std::string sym = a.symbol();
  const double limit = a.limit.value, combined = a.combined;
  Verdict& v = a.verdict;
  v.response = combined;
  v.limit = limit;
  v.utilisation = combined / limit;
  v.margin = limit - combined;
  v.status = combined <= limit ? VerdictStatus::pass : VerdictStatus::fail;
  v.message = join({sym, " = ", fmt_num(combined), " ", a.unit, v.status == VerdictStatus::pass ? " <= " : " > ",
                    sym, "_L = ", fmt_num(limit), " ", a.unit});
  a.decided = true;
  return {"verdict", a.clause("verdict"), join({"pass if ", sym, " <= ", sym, "_L"}),
          {{sym, combined, a.unit}, {join({sym, "_L"}), limit, a.unit}},
          {{"utilisation", v.utilisation, "1"},
           {"margin", v.margin, a.unit},
           {"pass", v.status == VerdictStatus::pass ? 1.0 : 0.0, "1"}},
          {}};
}

AssessmentRequest request_from_trace(const Trace& t, std::optional<Motion> motion) {
  AssessmentRequest r;
  r.edition = t.request.edition;
  r.teq_s = t.request.teq_s;
  if (t.request.user_motion) {
    if (!motion)
      throw Error(join({"the trace used a user motion (", t.request.motion_source,
                        "); pass that motion to replay it"}));
    if (motion_samples_sha256(*motion) != t.request.motion_samples_sha256)
      throw Error("the given motion's samples differ from the trace's (samples SHA-256 mismatch)");
    r.motion = std::move(motion);
  }
  if (!t.request.more_motions.empty())
    throw Error(join({"the trace used a set of ", std::to_string(t.request.more_motions.size() + 1),
                      " user motions (", user_motion_names(t.request), "); pass every one to replay it"}));
  r.ground_class = t.request.ground_class;
  r.level = t.request.level;
  if (!t.request.combination.empty()) r.combination = parse_combination(t.request.combination);
  r.strict = t.request.strict;
  return r;
}

AssessmentRequest request_from_trace(const Trace& t, std::vector<Motion> motions) {
  if (!t.request.user_motion) {
    if (!motions.empty())
      throw Error("a motion is only given for traces of a user motion; this trace used the design motions of "
                  "its ground class");
    return request_from_trace(t, std::optional<Motion>{});
  }
  std::vector<TraceUserMotion> want{{t.request.motion_source, t.request.motion_file_sha256,
                                     t.request.motion_samples_sha256, t.request.motion_dt, t.request.motion_samples}};
  want.insert(want.end(), t.request.more_motions.begin(), t.request.more_motions.end());
  if (motions.empty())
    throw Error(join({"the trace used ", want.size() == 1 ? "a user motion (" : "a set of user motions (",
                      user_motion_names(t.request), "); pass ", want.size() == 1 ? "that motion" : "every one",
                      " to replay it"}));
  // Match by samples hash, whatever order the motions were given in.
  std::vector<std::string> hashes;
  for (const auto& m : motions) hashes.push_back(motion_samples_sha256(m));
  std::vector<bool> used(motions.size(), false);
  std::vector<Motion> ordered;
  std::vector<std::string> missing;
  for (const auto& w : want) {
    std::size_t k = 0;
    while (k < motions.size() && (used[k] || hashes[k] != w.samples_sha256)) ++k;
    if (k == motions.size()) {
      missing.push_back(w.source);
      continue;
    }
    used[k] = true;
    ordered.push_back(motions[k]);
  }
  std::vector<std::string> extra;
  for (std::size_t k = 0; k < motions.size(); ++k)
    if (!used[k]) extra.push_back(base_name(motions[k].provenance().source));
  if (!missing.empty() || !extra.empty()) {
    std::string why;
    auto list = [](const std::vector<std::string>& v) {
      std::string o;
      for (const auto& x : v) o += (o.empty() ? "" : ", ") + (x.empty() ? std::string("(unnamed)") : x);
      return o;
    };
    if (want.size() == 1 && motions.size() == 1)
      throw Error("the given motion's samples differ from the trace's (samples SHA-256 mismatch)");
    if (!missing.empty()) why += join({"no given motion has the samples of ", list(missing)});
    if (!extra.empty()) why += join({why.empty() ? "" : "; ", "not motions of the trace (samples SHA-256 differ): ", list(extra)});
    throw Error(join({"the given motions are not the trace's set of ", std::to_string(want.size()), ": ", why}));
  }
  AssessmentRequest r;
  r.edition = t.request.edition;
  r.teq_s = t.request.teq_s;
  r.motion = std::move(ordered.front());
  for (std::size_t i = 1; i < ordered.size(); ++i) r.more_motions.push_back(std::move(ordered[i]));
  r.ground_class = t.request.ground_class;
  r.level = t.request.level;
  if (!t.request.combination.empty()) r.combination = parse_combination(t.request.combination);
  r.strict = t.request.strict;
  return r;
}

}  // namespace runsafe
