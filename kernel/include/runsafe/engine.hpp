#pragma once
/// \file engine.hpp  The assessment engine: plugins + editions + ground classes → traced verdicts.
///
///   Engine engine;                                   // default search paths, built-ins as fallback
///   Verdict v = engine.assess({.edition = "", .ground_class = "G3", .level = "L1", .teq_s = 0.8});
///   if (v.status == VerdictStatus::fail) ...;  to_json(v.trace) is the audit record.
///
/// The engine never branches on an edition id: everything an edition does is its data and its
/// plugin. Not thread-safe for concurrent assess() calls on one Engine (use one per thread).
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runsafe/edition.hpp"
#include "runsafe/motion.hpp"
#include "runsafe/plugin.hpp"
#include "runsafe/trace.hpp"

namespace runsafe {

class GroundCatalog;
class ResponseEvaluator;
class ResponseCurveCache;

/// The response computation of one design-motion request, prepared on the engine's thread
/// (Engine::prepare_responses) so that compute() can run on any thread, many at once; the
/// result goes back with Engine::store_responses, and assess() then takes it from the cache.
/// The values are those assess() would compute itself, bit for bit (the same evaluators).
struct ResponseWork {
  std::string key;  ///< the engine's response-cache key
  double teq_s = 0.0;
  std::vector<const ResponseEvaluator*> evaluators;  ///< per motion (owned by the engine)
  std::vector<const Motion*> motions;                ///< per motion (owned by the engine)
  std::vector<double> values;                        ///< filled by compute()
  bool ok = false;                                   ///< compute() succeeded
  ResponseCurveCache* stored = nullptr;              ///< the persistent cache (engine-owned) or null
  /// Computes every motion's response; never throws (an error leaves ok false, and assess()
  /// computes and reports it itself). Const engine data only: safe on any thread.
  void compute() noexcept;
};

/// Where the engine finds its plugins and data.
struct EngineOptions {
  std::vector<std::filesystem::path> plugin_dirs;  ///< searched first (explicit option)
  PluginSources plugin_sources = PluginSources::dynamic_then_builtin;
  std::filesystem::path provisions_dir;  ///< empty: EditionCatalog::default_directory()
  std::filesystem::path ground_dir;      ///< empty: GroundCatalog::default_directory()
  bool cache_responses = true;           ///< cache per (class, level, T_eq, response definition)
  /// The message of an error verdict (and its trace) names files as found (absolute paths); by
  /// default relative to the current directory or as "<data>/…" (runsafe/display.hpp), so that a
  /// trace or an HTTP answer does not carry the installation's layout.
  bool absolute_paths = false;
};

/// One assessment request.
struct AssessmentRequest {
  std::string edition;       ///< empty: the default edition (provisions/defaults.yaml)
  std::string ground_class;  ///< "G3" (ignored with a user motion)
  std::string level;         ///< empty: the default level ("L1")
  double teq_s = 0.0;        ///< equivalent natural period T_eq [s]
  std::optional<Motion> motion;  ///< a user ground motion instead of the class's design motions
  /// Further user motions of a site set (only with `motion`): every motion of the set is assessed
  /// and their responses are combined by `combination`, the rule the engine uses for a ground
  /// class's design motions.
  std::vector<Motion> more_motions;
  /// How a set of user motions is combined; empty: the edition's rule. Only with a user motion
  /// (the design motions of a ground class are always combined by the edition's rule).
  std::optional<Combination> combination;
  /// Strict: a pass or fail that rests on a plausibility warning (Verdict::warnings) is an error
  /// verdict instead (recorded in the trace's request, so a replay is strict too).
  bool strict = false;
};

/// Verdict status.
enum class VerdictStatus { pass, fail, not_applicable, error };
/// "pass" / "fail" / "not_applicable" / "error".
const char* to_string(VerdictStatus s) noexcept;
/// CLI exit code: 0 pass, 1 fail, 2 not applicable, 3 error.
int exit_code(VerdictStatus s) noexcept;

/// The answer.
struct Verdict {
  VerdictStatus status = VerdictStatus::error;
  IndexKind index = IndexKind::SI;
  double response = 0.0;     ///< combined response index, in `unit`
  double limit = 0.0;        ///< the edition's limit at T_eq, in `unit`
  std::string unit;          ///< "cm/s" (or "cm" for an un-normalised SI)
  double utilisation = 0.0;  ///< response / limit
  double margin = 0.0;       ///< limit − response, in `unit`
  std::string message;       ///< one line: why (not applicable / error reason, or the comparison)
  /// A pass or fail on data that is not printed or digitised (derived limit, unverified spectra):
  /// the verdict is indicative only, for the reasons listed (also in the trace).
  bool indicative = false;
  std::vector<std::string> indicative_reasons;
  /// Plausibility warnings of the motions the verdict rests on (unit/PGA, time step and time
  /// scale, duration): what a reader must see with the verdict (also Trace::warnings). With
  /// AssessmentRequest::strict, any of them makes the verdict an error.
  std::vector<std::string> warnings;
  Trace trace;
};

/// Loads plugins, editions and ground classes once; assesses many requests.
class Engine {
 public:
  /// Throws Error if the edition directory is unusable (a missing ground directory is allowed:
  /// class-based requests then fail with an error verdict).
  explicit Engine(EngineOptions options = {});
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  /// Assesses one request. Never throws for bad requests or plugin failures: those give an
  /// error verdict with the reason (runsafe::Error / plugin exceptions are caught here).
  Verdict assess(const AssessmentRequest& request);

  /// The edition catalog (opened lazily: see EditionCatalog::open).
  const EditionCatalog& editions() const noexcept { return editions_; }
  /// Every plugin of the search path and the built-ins. Plugins are loaded when first needed: a
  /// request loads the modules in search order up to the first one of its edition's plugin (the
  /// one an eager load would choose), this call loads the rest. Not thread-safe.
  const PluginRegistry& plugins() const;
  /// The ground catalog, or nullptr when none could be loaded (see ground_error()).
  const GroundCatalog* ground() const noexcept { return ground_.get(); }
  /// Why the ground catalog could not be loaded (empty if it was).
  const std::string& ground_error() const noexcept { return ground_error_; }
  /// The edition's bound provision, or throws Error (unknown plugin, version too old, bad data).
  const Provision& provision(const std::string& edition_id);
  /// Drops cached responses and motions.
  void clear_cache();
  /// The response work of a design-motion request whose responses are not cached yet, or
  /// nullopt (a user motion, caching off, already cached, outside the edition's validity range
  /// or level scope, or any error: assess() reports those). Binds the edition and loads the
  /// class's motions as assess() would. Not thread-safe (like assess()).
  std::optional<ResponseWork> prepare_responses(const AssessmentRequest& request);
  /// Puts computed work into the response cache (ignored unless work.ok). Not thread-safe.
  void store_responses(ResponseWork&& work);

 private:
  struct Bound;
  struct Cache;
  struct Assessment;  // the state one assessment's steps share (assessment_steps.cpp)
  Verdict assess_impl(const AssessmentRequest& request, Trace& trace);
  void record_data_status(Verdict& v, Trace& trace) const;
  // One function per trace step, in trace order (kSteps in assessment_steps.cpp). Each returns its step;
  // a step that decides the verdict (not applicable) sets it in the Assessment, and the steps
  // after it do not run. Errors are thrown (assess() turns them into an error verdict).
  TraceStep request_step(Assessment& a);
  TraceStep validity_step(Assessment& a);
  TraceStep limit_step(Assessment& a);
  TraceStep response_step(Assessment& a);
  TraceStep combination_step(Assessment& a);
  TraceStep verdict_step(Assessment& a);
  void load_motions(Assessment& a);
  struct ClassMotions;
  const ClassMotions& class_motions(const std::string& ground_class, const std::string& level,
                                    const std::string& key);
  void cache_response(const std::string& key, std::vector<double> values);
  // Loads plugin modules in order until `name` of `kind` is found (all of them, then the
  // built-ins, when it is not, or with name null), so the same plugin wins as in an eager load.
  const Plugin* load_plugins_until(const std::string* name, std::string_view kind) const;

  EngineOptions options_;
  mutable PluginRegistry plugins_;
  mutable std::vector<std::filesystem::path> plugin_files_;  // modules not loaded yet, in load order
  mutable std::size_t plugin_next_ = 0;
  mutable bool builtins_pending_ = false;
  EditionCatalog editions_;
  std::unique_ptr<GroundCatalog> ground_;
  std::string ground_error_;
  std::map<std::string, std::unique_ptr<Bound>> bound_;
  std::unique_ptr<Cache> cache_;
};

/// The request a trace records (for replay). A user motion is not stored in the trace: pass a
/// `motion` whose samples hash matches the trace's, or a class-based trace is replayed as is.
/// Throws Error if the trace needs a motion and none (or a different one) is given.
AssessmentRequest request_from_trace(const Trace& trace, std::optional<Motion> motion = {});
/// The same for a trace of a set of user motions: `motions` must hold every motion of the set (in
/// any order; each is matched to the trace's by its samples SHA-256), no other. Throws Error
/// naming the motions that are missing or not the trace's.
AssessmentRequest request_from_trace(const Trace& trace, std::vector<Motion> motions);
/// SHA-256 of a motion's samples (IEEE-754 little-endian bytes) and dt, as recorded in traces.
std::string motion_samples_sha256(const Motion& motion);

}  // namespace runsafe
