// The engine's response caches: the design motions of a class and level (loaded once), the crest
// responses per class, level, definition and T_eq, the persistent cache, and the work a batch
// computes ahead (prepare_responses / ResponseWork / store_responses).
#include "runsafe/engine.hpp"

#include <algorithm>

#include "engine_internal.hpp"
#include "runsafe/error.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/response_cache.hpp"

namespace runsafe {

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

}  // namespace runsafe
