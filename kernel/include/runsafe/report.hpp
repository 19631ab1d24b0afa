#pragma once
/// \file report.hpp  Audit reports of a trace (self-contained HTML, Markdown) and replay: recompute
/// a trace's verdict with the data and plugins installed now and list every difference.
///
///   Trace t = trace_from_json(text);
///   VerifyResult r = verify_trace(engine, t);      // r.reproduced, r.differences
///   std::string html = report_html(t, {.figure_svg = nomogram_svg(n), .verify = r});
#include <optional>
#include <string>
#include <vector>

#include "runsafe/motion.hpp"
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
  /// "kind field: recorded → now" on one line.
  std::string describe() const;
};

/// Every difference between `recorded` and `now`: numbers are compared bit for bit (a value that
/// differs in its last bit is a difference), hashes and texts exactly, lists element by element.
/// Also checks that recorded.request_sha256 is the hash of recorded.request.
std::vector<TraceDifference> compare_traces(const Trace& recorded, const Trace& now);

/// Result of a replay.
struct VerifyResult {
  bool reproduced = false;                  ///< true only when `differences` is empty
  std::vector<TraceDifference> differences;
  Trace replay;                             ///< the trace computed now
};

/// Recomputes `recorded` with `engine` (request_from_trace → assess → compare_traces). A trace
/// with a user motion needs that motion (its samples hash must match). Throws Error when the
/// trace cannot be replayed at all (user motion missing or different).
VerifyResult verify_trace(Engine& engine, const Trace& recorded, std::optional<Motion> motion = {});

/// What a report shows besides the trace.
struct ReportContext {
  std::string figure_svg;                 ///< a nomogram SVG (inlined in HTML); empty: no figure
  std::string figure_file;                ///< Markdown: file name the figure is linked as
  std::vector<std::string> figure_notes;  ///< why the figure is missing or what it shows
  std::optional<VerifyResult> verify;     ///< replay result, shown as a section
};

/// A self-contained HTML page (inline CSS and SVG, no scripts, no external references): verdict,
/// request, figure, the steps with clauses, inputs, intermediate values, limit, margin, the
/// motions, data files and plugin with their SHA-256, the assumptions and the replay result.
/// Deterministic (no timestamps).
std::string report_html(const Trace& trace, const ReportContext& context = {});
/// The same content as GitHub-flavoured Markdown (the figure linked as context.figure_file).
std::string report_markdown(const Trace& trace, const ReportContext& context = {});

}  // namespace runsafe
