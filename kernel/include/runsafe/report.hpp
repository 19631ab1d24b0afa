#pragma once
/// \file report.hpp  Audit reports of a trace (self-contained HTML, Markdown) and replay: recompute
/// a trace's verdict with the data and plugins installed now and list every difference.
///
///   Trace t = trace_from_json(text);
///   VerifyResult r = verify_trace(engine, t);      // r.reproduced, r.differences
///   std::string html = report_html(t, {.figure_svg = nomogram_svg(n), .verify = r});
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "runsafe/motion.hpp"
#include "runsafe/summary.hpp"
#include "runsafe/trace.hpp"

namespace runsafe {

class Engine;

/// One difference between a recorded trace and its replay.
struct TraceDifference {
  /// What kind of thing differs: "verdict", "value", "data-file", "edition", "plugin", "engine",
  /// "request", "step", "motion", "assumption", "trace" (the recorded trace is inconsistent).
  std::string kind;
  std::string field;     ///< where, e.g. "steps[2] limit: outputs SI_L", "data_files ground-class G3.yaml"
  std::string recorded;  ///< the recorded value as text (round-trip precision for numbers)
  std::string now;       ///< the replayed value as text ("(absent)" when missing)
  bool numeric = false;  ///< a number: recorded_value / now_value hold it
  double recorded_value = 0.0, now_value = 0.0;
  /// "field: recorded 87.0742 → now 97.0742 (+11.48 %)" on one line; with `detail`, also the
  /// absolute difference and the distance in units in the last place (bit-level detail).
  std::string describe(bool detail = false) const;
};

/// Why a trace and its replay differ, in words, for an auditor's first line, e.g.
/// "edition file rtri-2006-si-envelope.yaml changed: SI_L at T_eq 0.8 s is 97.0742, the trace
/// recorded 87.0742" or "the trace itself was edited: its request hash does not match its request".
/// Empty when `differences` is empty.
std::string root_cause(const Trace& recorded, const Trace& replay, const std::vector<TraceDifference>& differences);

/// Checks a trace against itself without replaying it: the request hash against the request, and
/// the verdict summary (status, response, limit, utilisation, margin) against the trace's own
/// steps. Returns what contradicts, in words ("the trace itself was edited: ..."), or empty.
std::string trace_self_check(const Trace& trace);

/// Every difference between `recorded` and `now`: numbers are compared bit for bit (a value that
/// differs in its last bit is a difference), hashes and texts exactly, lists element by element.
/// Also checks that recorded.request_sha256 is the hash of recorded.request.
std::vector<TraceDifference> compare_traces(const Trace& recorded, const Trace& now);

/// Result of a replay.
struct VerifyResult {
  bool reproduced = false;                  ///< true only when `differences` is empty
  std::vector<TraceDifference> differences;
  std::string root_cause;                   ///< root_cause() of the differences (empty if none)
  Trace replay;                             ///< the trace computed now
};

/// Recomputes `recorded` with `engine` (request_from_trace → assess → compare_traces). A trace
/// with a user motion needs that motion (its samples hash must match). Throws Error when the
/// trace cannot be replayed at all (user motion missing or different).
VerifyResult verify_trace(Engine& engine, const Trace& recorded, std::optional<Motion> motion = {});
/// The same for a trace of a set of user motions: `motions` holds every motion of the set, in any
/// order (request_from_trace matches them by samples SHA-256).
VerifyResult verify_trace(Engine& engine, const Trace& recorded, std::vector<Motion> motions);

/// The title block of a report (every field optional; an empty one prints as "not given").
struct TitleBlock {
  std::string project, structure_id, structure_name, engineer, checker, date, revision;
};

/// The title block from a YAML file (keys project, structure_id, structure_name, engineer,
/// checker, date, revision), read by the strict loader of the data files; a field already set in
/// `given` (a command-line option) wins. Throws InputError naming the file, line and key.
TitleBlock read_title_block(const std::filesystem::path& file, TitleBlock given = {});

/// What a report shows besides the trace.
struct ReportContext {
  TitleBlock title;                       ///< project, structure, engineer, checker, date, revision
  int precision = 4;                      ///< significant digits shown (the JSON keeps full precision)
  Language lang = Language::en;           ///< words of the report (en default, ja)
  std::filesystem::path editions_dir;     ///< whose translations/ja.yaml titles the edition (empty: default)
  std::string figure_svg;                 ///< a nomogram SVG (inlined in HTML); empty: no figure
  std::string figure_file;                ///< Markdown: file name the figure is linked as
  std::vector<std::string> figure_notes;  ///< why the figure is missing or what it shows
  std::optional<VerifyResult> verify;     ///< replay result, shown as a section
  std::string verify_error;               ///< why there is no replay (when `verify` is empty)
};

/// A self-contained HTML page (inline CSS and SVG, no scripts, no external references), printable
/// on A4. On top: the title block, then a "NOT REPRODUCED" banner with the root cause when the
/// replay differs or the trace contradicts itself (and then no verdict badge at all), a "NOT
/// VERIFIED" note when there was no replay, and the data-status banner of an indicative verdict;
/// then the verdict,
/// request, figure, the steps with clauses, inputs, intermediate values, limit, margin, the
/// motions, data files and plugin with their SHA-256, the assumptions and the replay result.
/// Deterministic (no timestamps).
std::string report_html(const Trace& trace, const ReportContext& context = {});
/// The same content as GitHub-flavoured Markdown (the figure linked as context.figure_file).
std::string report_markdown(const Trace& trace, const ReportContext& context = {});

}  // namespace runsafe
