// Replaying a trace: the request it records (request_from_trace), its user motions matched by
// their samples' SHA-256 (motion_samples_sha256).
#include "runsafe/engine.hpp"

#include <cstring>

#include "engine_internal.hpp"
#include "runsafe/error.hpp"
#include "runsafe/hash.hpp"

namespace runsafe {

namespace {

Combination parse_combination(const std::string& s) {
  if (s == "max") return Combination::max;
  if (s == "mean") return Combination::mean;
  throw Error(join({"combination: expected max or mean, got \"", s, "\""}));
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
