#pragma once
// Request parsing and response bodies of the HTTP API (docs/http-api.md): JSON fields to the
// same kernel requests the CLI builds from its options, and the CLI's outputs back.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "command_core.hpp"
#include "runsafe/engine.hpp"
#include "runsafe/nomogram.hpp"
#include "runsafe/records.hpp"
#include "runsafe/report.hpp"
#include "worker_pool.hpp"

namespace runsafe::serve {

/// An error with its HTTP status and class ("usage", "input", "too_large", ...): thrown by the
/// parsers, turned into the JSON error body by error_reply().
struct ApiError {
  int status;
  std::string kind;
  std::string message;
};

/// {"error": {"status", "class", "cli_exit_code" (when the CLI has one), "message"}} plus
/// `extra` members (raw JSON text, e.g. "\"trace\": {...}").
/// `message` names data files without the server's absolute paths (runsafe/display.hpp: below
/// the server's current or data directory relative to it, and the directories of
/// set_message_directories() by their kind): the layout of a server is not shown to its clients.
Reply error_reply(int status, const std::string& kind, const std::string& message, const std::string& extra = {});

/// The server's own data directories, named in error messages as "<editions>", "<ground classes>",
/// "<plugins>" (set once, before the server answers).
void set_message_directories(const Engine& engine, const std::vector<std::filesystem::path>& plugin_dirs);

/// Limits the parsers enforce.
struct ApiLimits {
  std::size_t max_record_bytes = 0, max_record_samples = 0, max_grid_points = 0;
};

/// A parsed /api/check (or /api/report) request; the record is parsed on the worker.
struct CheckInput {
  AssessmentRequest request;                ///< without the motion
  std::optional<std::string> motion_text;   ///< the uploaded record
  std::string motion_name = "upload";
  RecordOptions motion_options;
  Language lang = Language::en;  ///< the summary view's and the report's words
  // /api/report only
  TitleBlock title;
  int precision = 4;
  cli::ReportSetup report;
};

/// Parses the body of /api/check (`report` = false) or /api/report (true); `lang` is the language
/// when the body has no "lang" field (the server's `--lang`). Throws ApiError.
CheckInput parse_check(const std::string& body, const ApiLimits& limits, bool report, Language lang = Language::en);
/// Reads the uploaded record from memory, as `runsafe check --motion` reads the file (the same
/// plausibility check of the time step). Throws runsafe::Error / ApiError (samples limit).
std::optional<Motion> read_uploaded_motion(const CheckInput& in, const ApiLimits& limits);

/// The /api/check answer for a verdict: 200 with the trace JSON (pass, fail), 422 (not
/// applicable) or 400 (error verdict) with the error and the trace. `summary` adds the CLI's
/// verdict text, headline and governing motion around the trace.
Reply check_reply(const Verdict& v, bool summary, Language lang = Language::en,
                  const std::filesystem::path& editions_dir = {});

/// A parsed /api/compare request.
struct CompareInput {
  std::string ground, level;
  double teq = 0.0;
  Language lang = Language::en;  ///< the summary view's words
};
/// Parses the body of /api/compare (`lang`: as parse_check's). Throws ApiError.
CompareInput parse_compare(const std::string& body, Language lang = Language::en);
/// 200 with the CLI's JSON list, or 400 with the first error and the list. `summary`
/// (`?view=summary`): {"rows": [...], "traces": [...]}, a row per edition with the words of
/// `runsafe compare --lang` in `lang` (verdict word, headline, title, reasons, message).
Reply compare_reply(const std::vector<Verdict>& verdicts, bool summary = false, Language lang = Language::en,
                    const std::filesystem::path& editions_dir = {});

/// A parsed /api/nomogram request.
struct NomogramInput {
  NomogramOptions options;   ///< threads and mark not set
  std::optional<std::pair<double, double>> mark;
  std::string mark_label;
  std::string format = "json";  ///< json | svg | csv
  std::string cache_key;        ///< the options that determine the curves (without a record)
  std::optional<std::string> motion_text;  ///< an uploaded site record: its own curve is drawn
  std::string motion_name = "upload";
  RecordOptions motion_options;
};
/// Parses the body of /api/nomogram (`lang`: as parse_check's). Throws ApiError.
NomogramInput parse_nomogram(const std::string& body, const ApiLimits& limits, Language lang = Language::en);
/// The uploaded record of a nomogram request (as read_uploaded_motion() of a check).
std::optional<Motion> read_uploaded_motion(const NomogramInput& in, const ApiLimits& limits);
/// The nomogram of a request with a site record: the limit lines (and the classes' curves when
/// asked for) and the record's own response curve over T_eq (add_site_curves()), so that its
/// value at T_eq is the /api/check response of the record. Never cached.
Nomogram site_record_nomogram(Engine& engine, const NomogramInput& in, const ApiLimits& limits);
/// The nomogram's data as JSON (limits, responses, mark, notes).
std::string nomogram_json(const Nomogram& n);

/// GET /api/editions and /api/grounds bodies.
std::string editions_json(const Engine& engine);
std::string grounds_json(const Engine& engine);

}  // namespace runsafe::serve
