#pragma once
// What the engine's source files share (engine.cpp, engine_responses.cpp, assessment_steps.cpp,
// request_from_trace.cpp): small text helpers and the engine's private structures. Private: not
// part of the public headers.
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "runsafe/engine.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/plausibility.hpp"
#include "runsafe/response.hpp"
#include "runsafe/response_cache.hpp"

namespace runsafe {

// Inline, with external linkage: one definition for every file of the engine.
inline std::string join(std::initializer_list<std::string_view> parts) {
  std::string s;
  for (auto p : parts) s.append(p);
  return s;
}

inline std::string base_name(const std::string& path) {
  return path.empty() ? path : std::filesystem::path(path).filename().string();
}

inline std::string bits_key(double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return std::to_string(u);
}

// The user motions of a request by name: "kob.ns", or "a.csv, b.csv" for a set.
inline std::string user_motion_names(const TraceRequest& tr) {
  std::string s = tr.motion_source;
  for (const auto& m : tr.more_motions) s += ", " + m.source;
  return s;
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

}  // namespace runsafe
