#pragma once
/// \file trace.hpp  The audit trace of one assessment and its JSON form (schema "runsafe-trace/1",
/// docs/trace-schema.md). Same input → byte-identical JSON: keys in a fixed order, doubles printed
/// with round-trip precision, no timestamps, file names without directories (files are identified
/// by their SHA-256).
#include <cstddef>
#include <string>
#include <vector>

namespace runsafe {

/// Version of the trace JSON schema.
inline constexpr const char* kTraceSchema = "runsafe-trace/1";

/// A named value with its unit.
struct TraceQuantity {
  std::string name;
  double value = 0.0;
  std::string unit;
  bool operator==(const TraceQuantity&) const = default;
};

/// One ordered step of the assessment.
struct TraceStep {
  std::string id;           ///< "request", "validity", "limit", "response", "combination", "verdict"
  std::string clause;       ///< edition-scoped clause reference ("<edition id>: <clause>")
  std::string description;
  std::vector<TraceQuantity> inputs;
  std::vector<TraceQuantity> outputs;
  std::vector<std::string> warnings;
  bool operator==(const TraceStep&) const = default;
};

/// One further user motion of a site set (the first one is in TraceRequest's motion_* fields).
struct TraceUserMotion {
  std::string source;          ///< provenance source (file name)
  std::string file_sha256;     ///< SHA-256 of its source file (if any)
  std::string samples_sha256;  ///< SHA-256 of the samples (IEEE-754 LE bytes) and dt
  double dt = 0.0;
  std::size_t samples = 0;
  bool operator==(const TraceUserMotion&) const = default;
};

/// What was asked (enough to replay).
struct TraceRequest {
  std::string edition;        ///< resolved edition id
  std::string ground_class;   ///< empty with a user motion
  std::string level;          ///< "L1", "L2-II"; empty with a user motion
  double teq_s = 0.0;
  bool user_motion = false;   ///< true: a user Motion replaced the class motions
  std::string motion_source;  ///< user motion: provenance source (file name)
  std::string motion_file_sha256;     ///< user motion: SHA-256 of its source file (if any)
  std::string motion_samples_sha256;  ///< user motion: SHA-256 of the samples (IEEE-754 LE bytes)
  double motion_dt = 0.0;
  std::size_t motion_samples = 0;
  /// User motion set: the second and further motions (JSON "more_motions", written only when
  /// there are any, so a one-motion trace is unchanged).
  std::vector<TraceUserMotion> more_motions;
  /// User motions: the combination rule asked for when it is not the edition's (JSON
  /// "combination", written only then); empty: the edition's rule.
  std::string combination;
  /// The caller asked for a strict verdict (AssessmentRequest::strict; JSON "strict", written
  /// only when true, so other traces and their request hashes are unchanged).
  bool strict = false;
  bool operator==(const TraceRequest&) const = default;
};

/// A data file used by the assessment.
struct TraceDataFile {
  /// "edition", "vehicle" (the edition's basis.vehicle_file), "defaults", "ground-class",
  /// "design-motion", "user-motion"
  std::string role;
  std::string name;    ///< file name (no directory)
  std::string sha256;
  bool operator==(const TraceDataFile&) const = default;
};

/// The plugin that evaluated the limit.
struct TracePlugin {
  std::string name, version, kind, index;
  unsigned abi_version = 0;
  std::string abi_tag;
  bool builtin = false;
  std::string file;    ///< module file name, or "builtin:<id>"
  std::string sha256;  ///< module file SHA-256; empty for built-in
  bool operator==(const TracePlugin&) const = default;
};

/// One design motion's own response.
struct TraceMotion {
  std::string label;
  std::string file;    ///< file name (no directory)
  std::string sha256;
  double response = 0.0;
  std::string unit;
  // What the motion was, so a reader can see a unit slip at a glance (absent in traces written
  // before they were added: samples == 0 then).
  double pga_gal = 0.0;        ///< peak absolute acceleration [gal]
  double dt_s = 0.0;           ///< time step [s]
  double duration_s = 0.0;     ///< (samples - 1) * dt [s]
  std::size_t samples = 0;     ///< number of samples
  std::string input_unit;      ///< unit the values were read in ("gal", "g", "m/s2")
  std::string unit_origin;     ///< "header", "option" or empty (computed / generated motions)
  bool operator==(const TraceMotion&) const = default;
};

/// The complete trace.
struct Trace {
  std::string schema = kTraceSchema;
  std::string engine_version;
  TraceRequest request;
  std::string request_sha256;   ///< SHA-256 of the canonical JSON of `request`
  std::string edition_title;
  /// The vehicle model behind the edition's limit, its `basis.vehicle` ("multibody 1.1.0
  /// (shinkansen-200-type)"); empty when the edition names none. JSON "edition.vehicle", written
  /// only when set, so traces of editions without one are unchanged.
  std::string edition_vehicle;
  std::string edition_sha256;   ///< SHA-256 of the edition file
  std::string combination;      ///< "mean" | "max"
  std::string si_definition;    ///< SiDefinition::describe() of the edition (for SI editions)
  TracePlugin plugin;
  std::vector<TraceDataFile> data_files;
  std::vector<TraceStep> steps;
  std::vector<TraceMotion> motions;
  std::vector<std::string> assumptions;  ///< "id: text (alternatives: a | b)"
  // Data status (docs/authoring-editions.md, "Data status").
  std::string edition_status;             ///< the edition's `status` ("derived", "printed", ...)
  std::vector<std::string> edition_levels;  ///< seismic levels the edition applies to
  std::string ground_status;              ///< status of the ground class level used (empty: none)
  /// True when a decided verdict rests on data that is neither printed nor digitised.
  bool indicative = false;
  std::vector<std::string> indicative_reasons;  ///< why, in words ("limit derived by runsafe, ...")
  // Verdict summary (repeated from the Verdict so the JSON is self-contained).
  std::string status;           ///< "pass" | "fail" | "not_applicable" | "error"
  std::string index;            ///< "SI" | "PV"
  double response = 0.0, limit = 0.0, utilisation = 0.0, margin = 0.0;
  std::string unit;
  std::string message;
  /// The plausibility warnings the verdict rests on (the response step's: unit, duration, time
  /// step): JSON "verdict.warnings", written only when there are any.
  std::vector<std::string> warnings;
  bool operator==(const Trace&) const = default;
};

/// Canonical JSON of a request (the input of request_sha256).
std::string request_json(const TraceRequest& request);
/// The trace as deterministic JSON (2-space indent, trailing newline).
std::string to_json(const Trace& trace);
/// Parses a trace back (throws Error naming the missing or malformed field).
Trace trace_from_json(const std::string& json_text);

}  // namespace runsafe
