// The assessment engine: binds editions to provision plugins, computes the crest response of each
// design motion under the edition's definition, combines, compares and records the trace.
#include "runsafe/engine.hpp"

#include <algorithm>
#include <cstring>
#include <fmt/format.h>
#include <numeric>

#include "fail_closed.hpp"
#include "runsafe/crest.hpp"
#include "runsafe/data_status.hpp"
#include "runsafe/error.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/si.hpp"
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

struct Engine::Cache {
  struct Motions {
    const GroundClass* cls = nullptr;
    const GroundLevel* level = nullptr;
    std::vector<Motion> motions;
  };
  std::map<std::string, Motions> motions;                 // class|level
  std::map<std::string, std::vector<double>> responses;   // class|level|def|teq
  std::map<std::string, std::unique_ptr<SiEvaluator>> evaluators;  // def|dt
};

Engine::Engine(EngineOptions options) : options_(std::move(options)), cache_(std::make_unique<Cache>()) {
  if (options_.plugin_sources != PluginSources::builtin_only) {
    for (const auto& d : options_.plugin_dirs) {
      std::error_code ec;
      if (!std::filesystem::is_directory(d, ec)) plugins_.load_directory(d);  // not_found report
    }
    for (const auto& d : PluginRegistry::search_path(options_.plugin_dirs)) plugins_.load_directory(d);
  }
  if (options_.plugin_sources != PluginSources::dynamic_only) plugins_.add_builtins();
  editions_ = EditionCatalog::load(options_.provisions_dir.empty() ? EditionCatalog::default_directory()
                                                                  : options_.provisions_dir);
  try {
    ground_ = std::make_unique<GroundCatalog>(GroundCatalog::load(
        options_.ground_dir.empty() ? GroundCatalog::default_directory() : options_.ground_dir));
  } catch (const std::exception& e) {
    ground_error_ = e.what();
  }
}

Engine::~Engine() = default;

void Engine::clear_cache() { cache_ = std::make_unique<Cache>(); }

const Provision& Engine::provision(const std::string& edition_id) {
  auto it = bound_.find(edition_id);
  if (it != bound_.end()) return *it->second->provision;
  const Edition& e = editions_.at(edition_id);
  const Plugin* p = plugins_.find(e.plugin_name, "provision");
  if (!p)
    throw Error(join({"edition '", e.id, "' needs the provision plugin '", e.plugin_name,
                      "', which is not loaded (see `runsafe plugins`)"}));
  if (compare_versions(p->info().version, e.plugin_min_version) < 0)
    throw Error(join({"edition '", e.id, "' needs plugin '", e.plugin_name, "' >= ",
                      e.plugin_min_version, ", loaded version is ", p->info().version}));
  if (p->info().index != to_string(e.index))
    throw InputError(e.file.string(), 0,
                     join({"index: ", to_string(e.index), " does not match plugin '", e.plugin_name,
                           "' which compares ", p->info().index}));
  auto b = std::make_unique<Bound>();
  b->edition = &e;
  b->plugin = p;
  b->provision = p->create_provision();
  ProvisionConfig cfg;
  cfg.edition_id = e.id;
  cfg.index = to_string(e.index);
  cfg.si = to_plugin(e.si);
  cfg.structure_damping = e.structure_damping;
  cfg.limit_json = e.limit_json;
  try {
    b->provision->configure(cfg);
  } catch (const std::exception& x) {
    throw InputError(e.file.string(), e.limit_line, x.what());
  }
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
    v.message = e.what();
  }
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
  const auto& eds = editions_.editions();
  const auto e = std::find_if(eds.begin(), eds.end(), [&](const Edition& x) { return x.id == trace.request.edition; });
  if (e == eds.end()) return;
  trace.edition_status = to_string(e->status);
  trace.edition_levels = e->levels;
  std::vector<std::string> reasons;
  if (!design_grade(e->status)) reasons.push_back(limit_status_reason(e->status));
  if (!trace.request.user_motion && ground_) {
    const auto& cls = ground_->classes();
    const auto g = std::find_if(cls.begin(), cls.end(), [&](const GroundClass& c) { return c.id == trace.request.ground_class; });
    if (g != cls.end())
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
  Verdict v;
  // Request: resolve the defaults first so the trace records what was actually assessed.
  TraceRequest& tr = trace.request;
  tr.edition = req.edition.empty() ? editions_.default_edition() : req.edition;
  tr.teq_s = req.teq_s;
  tr.user_motion = req.motion.has_value();
  if (tr.user_motion) {
    const Motion& m = *req.motion;
    tr.motion_source = base_name(m.provenance().source);
    tr.motion_file_sha256 = m.provenance().sha256;
    tr.motion_samples_sha256 = motion_samples_sha256(m);
    tr.motion_dt = m.dt();
    tr.motion_samples = m.size();
  } else {
    tr.ground_class = req.ground_class;
    tr.level = canonical_level_id(req.level.empty() ? editions_.default_level() : req.level);
  }
  if (tr.edition.empty())
    throw Error("no edition given and no default edition (provisions/defaults.yaml)");

  const Edition& e = editions_.at(tr.edition);
  v.index = e.index;
  trace.edition_title = e.title;
  trace.edition_sha256 = e.file_sha256;
  trace.combination = to_string(e.combination);
  if (e.index == IndexKind::SI) trace.si_definition = e.si.describe();
  trace.data_files.push_back({"edition", base_name(e.file.string()), e.file_sha256});
  // defaults.yaml only chose the edition; the trace records the resolved id, so a replay with
  // the explicit id is the same assessment (defaults.yaml is not a data file of the result).
  for (const auto& a : e.assumptions) {
    std::string alt;
    for (const auto& x : a.alternatives) alt += (alt.empty() ? "" : " | ") + x;
    trace.assumptions.push_back(join({a.id, ": ", a.text, " (alternatives: ", alt, ")"}));
  }
  const std::string unit = e.index == IndexKind::SI ? e.si.display_unit() : "cm/s";
  v.unit = unit;
  auto clause = [&](const std::string& c) { return join({e.id, ": ", c}); };

  const Provision& prov = provision(e.id);
  const Plugin& plugin = *bound_.at(e.id)->plugin;
  trace.plugin = {plugin.info().name, plugin.info().version, plugin.info().kind, plugin.info().index,
                  plugin.abi_version(), plugin.abi_tag(), plugin.builtin(),
                  plugin.builtin() ? plugin.source() : base_name(plugin.source()), plugin.file_sha256()};

  TraceStep rq{"request", clause(e.clause_verdict),
               tr.user_motion ? join({"Edition ", e.id, "; user ground motion ", tr.motion_source})
                              : join({"Edition ", e.id, "; ground class ", tr.ground_class, ", level ",
                                      tr.level}),
               {{"T_eq", tr.teq_s, "s"}, {"structure_damping", e.structure_damping, "1"}},
               {},
               {}};
  trace.steps.push_back(rq);

  // Validity range of the edition (never extrapolated) and its scope of seismic levels.
  const bool in_range = tr.teq_s >= e.teq_min && tr.teq_s <= e.teq_max;
  std::string levels;
  for (const auto& l : e.levels) levels += (levels.empty() ? "" : ", ") + l;
  const bool in_scope =
      tr.user_motion || std::find(e.levels.begin(), e.levels.end(), tr.level) != e.levels.end();
  std::vector<std::string> validity_warnings;
  if (tr.user_motion)
    validity_warnings.push_back(join({"the seismic level of a user motion is not known to runsafe; the edition "
                                      "applies to ", levels, " motions only (", e.levels_source, ")"}));
  trace.steps.push_back({"validity", clause(e.clause_limit),
                         join({"T_eq must lie in the edition's validity range; the edition applies to seismic "
                               "level(s) ", levels}),
                         {{"T_eq", tr.teq_s, "s"}, {"teq_min", e.teq_min, "s"}, {"teq_max", e.teq_max, "s"}},
                         {{"applicable", in_range && in_scope ? 1.0 : 0.0, "1"}},
                         validity_warnings});
  if (!in_scope) {
    v.status = VerdictStatus::not_applicable;
    v.message = join({"level ", tr.level, " is outside the scope of ", e.id, ", which applies to ", levels,
                      " only (", e.levels_source, ")"});
    return v;
  }
  if (!in_range) {
    v.status = VerdictStatus::not_applicable;
    v.message = join({"T_eq = ", fmt_num(tr.teq_s), " s is outside the validity range of ",
                      e.id, " [", fmt_num(e.teq_min), ", ", fmt_num(e.teq_max),
                      "] s; the limit is never extrapolated"});
    return v;
  }

  // Limit (plugin code: exceptions become Error at this boundary).
  const LimitEvaluation lim = call_plugin(join({"plugin '", plugin.info().name, "': limit"}),
                                          [&] { return prov.limit(tr.teq_s); });
  TraceStep ls{"limit", clause(e.clause_limit), lim.description, to_trace(lim.inputs), {}, lim.warnings};
  for (const auto& q : to_trace(lim.intermediates)) ls.outputs.push_back(q);
  if (!lim.applicable) {
    ls.outputs.push_back({"applicable", 0.0, "1"});
    trace.steps.push_back(ls);
    v.status = VerdictStatus::not_applicable;
    v.message = lim.reason;
    return v;
  }
  if (lim.unit != unit)
    throw Error(join({"plugin '", plugin.info().name, "' returned a limit in '", lim.unit,
                      "' but the edition's index is in '", unit, "'"}));
  engine_detail::check_limit(lim, plugin.info().name, tr.teq_s, e.index == IndexKind::SI ? "SI" : "PV");
  ls.outputs.push_back({e.index == IndexKind::SI ? "SI_L" : "PV_L", lim.value, unit});
  trace.steps.push_back(ls);

  // Motions: the class's design motions (hash-verified, cached) or the user motion.
  std::vector<const Motion*> motions;
  std::vector<std::string> labels;
  std::vector<std::pair<std::string, std::string>> files;  // per motion: file name, SHA-256
  std::string class_key;
  std::vector<std::string> motion_warnings;
  if (tr.user_motion) {
    motion_warnings = engine_detail::check_user_motion(
        *req.motion, tr.motion_source.empty() ? "user motion" : tr.motion_source, tr.teq_s,
        e.index == IndexKind::SI ? e.si.t2 : 0.0);
    motions.push_back(&*req.motion);
    labels.push_back(tr.motion_source.empty() ? "user motion" : tr.motion_source);
    files.emplace_back(tr.motion_source, tr.motion_samples_sha256);
    trace.data_files.push_back({"user-motion", tr.motion_source, tr.motion_file_sha256});
  } else {
    if (!ground_) throw Error(join({"no ground classes available: ", ground_error_}));
    class_key = join({tr.ground_class, "|", tr.level});
    auto it = cache_->motions.find(class_key);
    if (it == cache_->motions.end()) {
      Cache::Motions cm;
      cm.cls = &ground_->at(tr.ground_class);
      cm.level = &cm.cls->level(tr.level);
      cm.motions = cm.level->load_motions();
      it = cache_->motions.emplace(class_key, std::move(cm)).first;
    }
    const auto& cm = it->second;
    trace.data_files.push_back({"ground-class", base_name(cm.cls->file.string()), cm.cls->file_sha256});
    for (std::size_t i = 0; i < cm.motions.size(); ++i) {
      const auto& ref = cm.level->motions.at(i);
      trace.data_files.push_back({"design-motion", base_name(ref.file.string()), ref.sha256});
      motions.push_back(&cm.motions[i]);
      labels.push_back(ref.label);
      files.emplace_back(base_name(ref.file.string()), ref.sha256);
    }
    if (motions.empty()) throw Error(join({"ground class ", tr.ground_class, " level ", tr.level,
                                           " has no design motions"}));
  }

  // Response per motion under the edition's definition.
  const std::string def_key =
      e.index == IndexKind::SI ? join({"SI|", e.si.describe(), "|h=", bits_key(e.structure_damping)})
                               : join({"PV|none|h=", bits_key(e.structure_damping)});
  const std::string resp_key = join({class_key, "|", def_key, "|", bits_key(tr.teq_s)});
  std::vector<double> values;
  auto cached = cache_->responses.find(resp_key);
  if (!tr.user_motion && options_.cache_responses && cached != cache_->responses.end()) {
    values = cached->second;
  } else {
    const StructureModel structure{tr.teq_s, e.structure_damping};
    for (const Motion* m : motions) {
      const CrestResponse cr = crest_response(*m, structure);
      if (e.index == IndexKind::SI) {
        const std::string ek = join({e.si.describe(), "|", bits_key(m->dt())});
        auto ev = cache_->evaluators.find(ek);
        if (ev == cache_->evaluators.end())
          ev = cache_->evaluators.emplace(ek, std::make_unique<SiEvaluator>(e.si, m->dt())).first;
        values.push_back((*ev->second)(cr.absolute_acceleration.samples()).display_value());
      } else {
        values.push_back(peak_velocity(cr.absolute_acceleration, Baseline::none).value_mps * 100.0);
      }
    }
    if (!tr.user_motion && options_.cache_responses) cache_->responses[resp_key] = values;
  }
  const std::string sym = e.index == IndexKind::SI ? "SI" : "PV";
  engine_detail::check_responses(values, labels, sym, unit);
  TraceStep rs{"response", clause(e.clause_response),
               e.index == IndexKind::SI
                   ? join({"SI of the crest absolute acceleration (SDOF T_eq, h = structure damping) "
                           "under ", e.si.describe()})
                   : std::string("PV: peak absolute crest velocity (trapezoid integral of the crest "
                                 "absolute acceleration, no baseline correction)"),
               {{"T_eq", tr.teq_s, "s"}, {"structure_damping", e.structure_damping, "1"}},
               {},
               motion_warnings};
  for (std::size_t i = 0; i < values.size(); ++i) {
    rs.outputs.push_back({join({sym, "[", labels[i], "]"}), values[i], unit});
    trace.motions.push_back({labels[i], files[i].first, files[i].second, values[i], unit});
  }
  trace.steps.push_back(rs);

  double combined = 0.0;
  if (e.combination == Combination::max)
    combined = *std::max_element(values.begin(), values.end());
  else
    combined = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  trace.steps.push_back({"combination", clause(e.clause_response),
                         join({"The ", std::to_string(values.size()), " motion responses combined by ",
                               to_string(e.combination)}),
                         rs.outputs,
                         {{sym, combined, unit}},
                         {}});

  v.response = combined;
  v.limit = lim.value;
  v.utilisation = combined / lim.value;
  v.margin = lim.value - combined;
  v.status = combined <= lim.value ? VerdictStatus::pass : VerdictStatus::fail;
  v.message = join({sym, " = ", fmt_num(combined), " ", unit,
                    v.status == VerdictStatus::pass ? " <= " : " > ", sym, "_L = ",
                    fmt_num(lim.value), " ", unit});
  trace.steps.push_back({"verdict", clause(e.clause_verdict),
                         join({"pass if ", sym, " <= ", sym, "_L"}),
                         {{sym, combined, unit}, {join({sym, "_L"}), lim.value, unit}},
                         {{"utilisation", v.utilisation, "1"},
                          {"margin", v.margin, unit},
                          {"pass", v.status == VerdictStatus::pass ? 1.0 : 0.0, "1"}},
                         {}});
  return v;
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
  } else {
    r.ground_class = t.request.ground_class;
    r.level = t.request.level;
  }
  return r;
}

}  // namespace runsafe
