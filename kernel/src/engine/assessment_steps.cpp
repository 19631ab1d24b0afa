// The steps of one assessment, in trace order (kSteps): request, validity, limit, response,
// combination, verdict. Each returns its trace step and may decide the verdict.
#include "runsafe/engine.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "engine_internal.hpp"
#include "fail_closed.hpp"
#include "runsafe/error.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/response.hpp"
#include "runsafe/response_cache.hpp"
#include "runsafe/text.hpp"

namespace runsafe {

namespace {

// Shortest round-trip form of a double.
std::string fmt_num(double v) { return fmt::format("{}", v); }

std::vector<TraceQuantity> to_trace(const std::vector<ProvisionQuantity>& qs) {
  std::vector<TraceQuantity> out;
  for (const auto& q : qs) out.push_back({q.name, q.value, q.unit});
  return out;
}

// An id with a control character is refused before it is looked up or echoed: a NUL cuts the
// message wherever it is read as a C string (Python's runsafe.Error, the HTTP answer), and a
// line break would print a line of the caller's choosing.
void refuse_control_characters(const char* field, const std::string& id) {
  if (std::none_of(id.begin(), id.end(), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return u < 0x20 || u == 0x7f;
      }))
    return;
  throw Error(fmt::format("{} '{}' contains a control character (a NUL, line break or tab is no part of an id)",
                          field, printable_excerpt(id, 64)));
}

}  // namespace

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
  tr.teq_s = req.teq_s;  // what the summary of a refused request can still show
  tr.strict = req.strict;
  refuse_control_characters("edition", req.edition);
  refuse_control_characters("ground class", req.ground_class);
  refuse_control_characters("level", req.level);
  tr.edition = req.edition.empty() ? editions_.default_edition() : req.edition;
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
  // An unknown ground class is the request's error: found here, before a limit is looked up, so
  // the steps shown with the error are not those of a check that could not have been made.
  if (!tr.user_motion) {
    if (!ground_) throw Error(join({"no ground classes available: ", ground_error_}));
    (void)ground_->at(tr.ground_class);
  }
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

}  // namespace runsafe
