// The assessment engine: binds editions to provision plugins, computes the crest response of each
// design motion under the edition's definition, combines, compares and records the trace.
// Its other parts: the response caches (engine_responses.cpp), the steps of one assessment
// (assessment_steps.cpp) and the replay of a trace (request_from_trace.cpp).
#include "runsafe/engine.hpp"

#include <algorithm>
#include <cstring>
#include <fmt/format.h>

#include "engine_internal.hpp"
#include "fail_closed.hpp"
#include "runsafe/data_status.hpp"
#include "runsafe/display.hpp"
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

}  // namespace

Engine::Engine(EngineOptions options) : options_(std::move(options)), cache_(std::make_unique<Cache>()) {
  if (options_.plugin_sources != PluginSources::builtin_only) {
    for (const auto& d : options_.plugin_dirs) {
      std::error_code ec;
      if (!std::filesystem::is_directory(d, ec)) plugins_.load_directory(d);  // not_found report
    }
    // Listed now, loaded when needed (load_plugins_until): dlopen and SHA-256 of modules the
    // request does not use (the vehicle plugins, for a check) are cold start-up's largest cost.
    for (const auto& d : PluginRegistry::search_path(options_.plugin_dirs)) {
      note_data_directory(d, "plugins", ".so", false);  // no output may become a module there (N4)
      for (auto& f : PluginRegistry::module_files(d)) {
        note_input_file(f);  // a module of the run's plugin path is an input, loaded or not
        plugin_files_.push_back(std::move(f));
      }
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

}  // namespace runsafe
