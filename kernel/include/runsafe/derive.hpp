#pragma once
/// \file derive.hpp  Derivation of SI_L and PV_L limit curves from a motion set (Luo 2008 Fig. 6).
///
/// For each motion (normalised to a PGA, 100 gal in the paper) and each T_eq of a grid:
///   1. crest absolute acceleration of the SDOF structure (T_eq, h) — crest_response();
///   2. vehicle input = that acceleration high-passed at 0.1 Hz (highpass_butterworth, as the paper);
///   3. limit magnification k: the smallest factor at which the vehicle's governing criterion ratio
///      reaches 1, by a geometric scan (bracket) and bisection; non-monotonic ratios are detected
///      and reported, never hidden;
///   4. SI_L = k·SI(crest) and PV_L = k·PV(crest) (SI and PV are linear in the input), SI and PV
///      through ResponseEvaluator under DeriveOptions::response() (the engine's computation).
/// The limit curve is the lower envelope over the motions at each T_eq; mean, coefficient of
/// variation and the governing motion are reported too. The vehicle enters as a callback, so the
/// kernel does not depend on any vehicle plugin. Results do not depend on the thread count.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "runsafe/motion.hpp"
#include "runsafe/response.hpp"
#include "runsafe/si.hpp"
#include "runsafe/signal.hpp"

namespace runsafe {

// ---------------------------------------------------------------------------------------------
// Motion sets (YAML manifest, schema "runsafe-motion-set/1", docs/vehicle-models.md §Motion sets)

/// One entry of a motion set.
struct MotionSetEntry {
  std::string label;            ///< short unique label used in tables and plots
  std::string kind;             ///< "record" or "design"
  // kind = record
  std::string file;             ///< path relative to the motion-set file (or to --records DIR)
  std::string format = "auto";  ///< read_record format
  std::string units;            ///< plain files: acceleration unit ("gal", "g", "m/s2"); empty: reader default
  std::string component;        ///< component ("NS", "EW", "090"); selects it in multi-component files, checked against single-component ones
  std::string sha256;           ///< expected SHA-256 of the file (record: required)
  // kind = design
  std::string ground_class;     ///< "G3"
  std::string level;            ///< "L1", "L2-II"
  std::size_t motion_index = 0; ///< which design motion of the level (0-based)
  // both
  double normalise_pga_gal = 100.0;  ///< target PGA [gal] (the paper: 100 gal)
  std::string baseline = "mean";     ///< correction before use: none | mean | linear
  std::string stands_in_for;         ///< which paper motion (Table 3.1) this replaces
  std::string why;                   ///< why it is the closest available stand-in
  bool optional = false;             ///< skipped (with a reported reason) when unavailable
  std::size_t line = 0;              ///< line in the manifest (for messages)
  std::size_t file_line = 0;         ///< line of `file:` in the manifest (kind = record)
};

/// A motion-set manifest.
struct MotionSet {
  std::string id;
  std::string title;
  std::string description;
  std::vector<MotionSetEntry> entries;
  std::filesystem::path file;
  std::string file_sha256;
  /// `edition_template:` resolved against the manifest's folder; empty when the set names none.
  std::filesystem::path edition_template;
};

/// What a derivation target writes into the edition: the provision plugin that evaluates it and
/// the clause texts (schema runsafe-edition-template/1, `targets.si` / `targets.pv`).
struct EditionTarget {
  std::string plugin;              ///< provision plugin name, e.g. "si-envelope"
  std::string plugin_min_version;  ///< e.g. "1.0.0"
  std::string clause_response, clause_limit, clause_verdict;
};

/// The identity and wording of the editions derived from a motion set: the standard's document,
/// publisher, year, the method and its references, per index the plugin and the clauses. It is
/// data next to the motion set (motion_sets/*.template.yaml), so that the kernel knows no
/// standard (docs/authoring-editions.md "Derived editions").
struct EditionTemplate {
  std::string document, publisher;
  int year = 0;
  std::string method;    ///< cited in limit.source ("Luo 2008 Fig. 6 procedure")
  std::string not_from;  ///< what the curve is not read from ("the printed 2006 standard")
  std::string normalisation_source;  ///< reference of the PGA normalisation
  std::vector<std::string> derived_curve_alternatives;
  std::vector<std::string> vehicle_criterion_alternatives;
  std::string reference_cov;  ///< the reference's CoV statement, quoted in the report
  std::map<std::string, EditionTarget> targets;  ///< "si" / "pv"
  std::filesystem::path file;
  std::string file_sha256;
  /// The target for `index` ("si" or "pv"); throws Error naming the template when it has none.
  const EditionTarget& target(const std::string& index) const;
};

/// Reads an edition template (strict YAML: unknown keys, missing fields and bad values are
/// InputErrors naming the file, line and field).
EditionTemplate load_edition_template(const std::filesystem::path& file);

/// The data root of a motion-set file, the directory its record files and edition template must
/// lie below: the parent of the file's folder when that folder is named `motion_sets` (the
/// layout of the source tree and of <prefix>/share/runsafe, where the records are in the sibling
/// `data/`), else the file's own folder.
std::filesystem::path motion_set_data_root(const std::filesystem::path& set_file);

/// Reads a motion-set manifest. Unknown keys, missing fields and bad values are InputErrors
/// naming the file, line and field. `edition_template:` must lie below the set's data root or
/// the `data/` or `motion_sets/` folder of runsafe's own data directory (resolve_data_root());
/// outside is a located error (give the template with `derive --template` instead).
MotionSet load_motion_set(const std::filesystem::path& file);

/// A motion ready for the derivation: baseline-corrected and normalised.
struct PreparedMotion {
  MotionSetEntry entry;
  Motion motion;          ///< normalised ground acceleration [m/s²]
  std::string sha256;     ///< SHA-256 of the file actually read
  double scale = 1.0;     ///< factor applied for the normalisation
  double raw_pga = 0.0;   ///< PGA before normalisation [m/s²]
};

/// Result of preparing a motion set.
struct PreparedSet {
  std::vector<PreparedMotion> motions;
  std::vector<std::string> skipped;  ///< "label: reason" for optional entries not available
};

/// Reads, verifies (SHA-256) and normalises every entry. Records are looked up relative to
/// `records_dir`, or, when it is empty, relative to the folder of the motion-set file (so a
/// shipped set finds the shipped records wherever the project lies); design motions in the
/// ground-class catalog at `ground_dir`. A missing or
/// mismatching required entry throws Error naming the entry; an optional one is skipped.
///
/// Confinement (issue 10): a record must be a regular file of at most kMaxRecordBytes below
/// `records_dir` (when given) or the set's data root (motion_set_data_root), or below the `data/`
/// or `motion_sets/` folder of runsafe's own data directory (resolve_data_root(): the shipped
/// records, wherever the set lies). An absolute path, a `..` that climbs out or a
/// symbolic link pointing outside is an InputError naming the manifest, the line of `file:` and
/// the entry, even for an optional entry, and the file is not read. `allow_outside` (the CLI's
/// `derive --allow-motion-outside`) lifts the containment, not the regular-file and size checks.
PreparedSet prepare_motion_set(const MotionSet& set, const std::filesystem::path& records_dir,
                               const std::filesystem::path& ground_dir, bool allow_outside = false);

// ---------------------------------------------------------------------------------------------
// Limit magnification search

/// The vehicle as seen by the derivation: the governing criterion ratio (peak/limit, ≥ 1 means
/// the limit is reached) for a rail acceleration [m/s²] at step dt. `stop_at_ratio` > 0 allows
/// the model to stop once that ratio is reached. Must be thread-safe.
using VehicleRatioFn =
    std::function<double(std::span<const double> acceleration, double dt, double stop_at_ratio)>;

/// One run of a vehicle batch: the rail acceleration [m/s²], its step and the ratio at which it
/// may stop.
struct VehicleBatchRun {
  std::span<const double> acceleration;
  double dt = 0.0;  ///< [s]
  double stop_at_ratio = 0.0;
};

/// What a batched run gives: the ratio and the name of the governing criterion.
struct VehicleBatchResult {
  double ratio = 0.0;      ///< equal to the VehicleRatioFn of the same run to the bit
  std::string governing;   ///< equal to the VehicleGoverningFn's name for the run (when there is one)
};

/// The vehicle's batched form: results[i] for runs[i] (of any steps). Each ratio equals the
/// VehicleRatioFn of the same run to the bit, and, when DeriveOptions::governing is set, each
/// name equals what it gives for the same run (acceleration, stop_at_ratio 1): the derivation's
/// numbers must not depend on how its runs are grouped. Must be thread-safe; a vehicle that
/// advances independent runs together in SIMD lanes gives one (the multibody car's
/// MultibodyModel::run_batch).
using VehicleBatchFn =
    std::function<void(std::span<const VehicleBatchRun> runs, std::span<VehicleBatchResult> results)>;

/// How the limit magnification is searched.
struct LimitSearchOptions {
  /// Acceleration below which the vehicle provably does nothing (rigid rocking: g·tan α*); the
  /// scan starts where the input's peak reaches it. 0: unknown, the scan starts at k = 1.
  double quiet_acceleration = 0.0;
  double scan_factor = 1.1;    ///< geometric step of the bracketing scan
  double rel_tol = 1e-4;       ///< bisection stops when (k_hi − k_lo)/k_hi < rel_tol
  double k_max = 1000.0;       ///< no limit below this factor → status "no-limit"
  /// Factors above the limit probed for non-monotonic behaviour (ratio falling back below 1).
  std::vector<double> probe_above = {1.02, 1.05, 1.1, 1.2, 1.5};
  /// Ratio-guided scan (0: off, the fixed geometric scan). When > 1 and the last ratio r below
  /// the limit is > 0, the next factor aims at the linear estimate of the limit, 0.98/r, clamped
  /// to [1.02, max_jump]: for a vehicle whose ratio grows smoothly from zero (multibody) the
  /// bracket is found in a few runs and is narrow. A limit window narrower than one step can then
  /// be missed below the first bracket (stated in the edition).
  double max_jump = 0.0;
};

/// Which criterion governs a vehicle run at a magnification: called once per point at the
/// found k (stopping at ratio 1). Returns the criterion's name; empty when not known.
using VehicleGoverningFn = std::function<std::string(std::span<const double> acceleration, double dt)>;

/// Outcome of one limit search.
struct LimitSearch {
  double k = 0.0;                ///< limit magnification (smallest k found with ratio ≥ 1)
  std::string status = "ok";     ///< "ok", "non-monotonic", "no-limit"
  std::string note;              ///< what was non-monotonic, where
  std::size_t vehicle_runs = 0;  ///< vehicle simulations used
};

/// Whether a search option set differs from the fixed-scan defaults in the guided fields (the
/// outputs mention max_jump only then, so editions derived without it keep their text).
inline bool search_is_guided(const LimitSearchOptions& o) { return o.max_jump > 0.0; }

/// Finds the limit magnification of `input` (already high-passed) for `vehicle`.
LimitSearch find_limit_magnification(std::span<const double> input, double dt,
                                     const VehicleRatioFn& vehicle, const LimitSearchOptions& options);

// ---------------------------------------------------------------------------------------------
// Derivation over a motion set

/// Settings of a derivation (every field is recorded in the edition's provenance).
struct DeriveOptions {
  std::vector<double> teq;                 ///< T_eq grid [s]; empty: 0.1–2.5 step 0.05
  double structure_damping = 0.05;         ///< h of the structure SDOF
  double highpass_hz = 0.1;                ///< vehicle-input high-pass corner (the paper: 0.1 Hz)
  int highpass_order = 4;                  ///< Butterworth order (not stated in the paper)
  SiDefinition si;                         ///< the edition's SI definition
  bool si_from_filtered = false;           ///< SI/PV from the high-passed crest (default: unfiltered)
  Baseline pv_baseline = Baseline::none;   ///< baseline before integrating the crest to velocity
  /// PV_L of the absolute crest velocity (default) or of the structure's relative velocity.
  PvVelocity pv_velocity = PvVelocity::absolute;
  LimitSearchOptions search;
  /// Optional: names the governing criterion at each point's limit (one more vehicle run per
  /// point); DerivePoint::governing stays empty without it.
  VehicleGoverningFn governing;
  unsigned threads = 2;                    ///< worker threads (results do not depend on it)
  /// Optional: the vehicle's batched form. With it, each worker thread keeps `batch_searches`
  /// limit searches in flight (each find_limit_magnification(), unchanged, in its own thread) and
  /// runs their pending vehicle runs together, the governing-criterion runs (`governing`)
  /// among them; the points are the same to the bit.
  VehicleBatchFn vehicle_batch;
  /// Searches in flight per worker thread (with vehicle_batch); 64 measured better than 32 with
  /// the multibody car's 8 lanes (docs/performance.md).
  unsigned batch_searches = 64;
  /// Called after each (motion, T_eq) point, from worker threads (serialised by the kernel).
  std::function<void(std::size_t done, std::size_t total)> progress;
  /// The response definition of `index` these options compute SI_L / PV_L with (the one the
  /// derived edition declares): si, structure_damping, pv_baseline, and the input filter
  /// {highpass_hz, highpass_order} when si_from_filtered.
  ResponseDefinition response(IndexKind index) const;
};

/// One (motion, T_eq) point.
struct DerivePoint {
  std::size_t motion = 0;      ///< index into the prepared motions
  double teq = 0.0;            ///< [s]
  double k = 0.0;              ///< limit magnification
  double si_crest = 0.0;       ///< SI of the crest at k = 1 (SI units: m or m/s)
  double pv_crest = 0.0;       ///< PV of the crest at k = 1 [m/s]
  double si_limit = 0.0;       ///< k·si_crest
  double pv_limit = 0.0;       ///< k·pv_crest
  double crest_peak = 0.0;     ///< peak |vehicle input| at k = 1 [m/s²]
  std::string status;          ///< from LimitSearch
  std::string note;
  std::size_t vehicle_runs = 0;
  std::string governing;       ///< governing criterion at the limit (DeriveOptions::governing)
};

/// Statistics at one T_eq over the motions with a limit.
struct EnvelopeRow {
  double teq = 0.0;
  std::size_t n = 0;                    ///< motions with a limit at this T_eq
  double si_min = 0.0, si_mean = 0.0, si_cov = 0.0;  ///< SI_L (SI units), CoV = s/mean (n−1)
  double pv_min = 0.0, pv_mean = 0.0, pv_cov = 0.0;  ///< PV_L [m/s]
  std::size_t si_governing = 0, pv_governing = 0;    ///< motion index of the minimum
};

/// Cost split of a derivation: thread CPU time summed over the worker threads [s], and wall time.
struct DeriveTiming {
  double structure_s = 0.0;  ///< crest response + high-pass (CPU)
  double si_s = 0.0;         ///< SI and PV of the crest (CPU)
  double vehicle_s = 0.0;    ///< vehicle simulations, limit search (CPU)
  double wall_s = 0.0;       ///< elapsed
};

/// A complete derivation.
struct Derivation {
  std::vector<std::string> labels;    ///< motion labels
  std::vector<double> teq;            ///< grid
  std::vector<DerivePoint> points;    ///< motion-major: points[m·teq.size() + j]
  std::vector<EnvelopeRow> envelope;  ///< per T_eq
  double mean_si_cov = 0.0, mean_pv_cov = 0.0;  ///< averages of the CoVs over T_eq
  std::size_t vehicle_runs = 0;
  std::size_t non_monotonic = 0, no_limit = 0;
  DeriveTiming timing;
  DeriveOptions options;
  /// The point of motion m at T_eq index j.
  const DerivePoint& at(std::size_t m, std::size_t j) const { return points[m * teq.size() + j]; }
};

/// A smooth design curve under a jagged per-T_eq lower envelope (docs/vehicle-models.md §3.4).
struct DesignCurve {
  std::vector<double> values;  ///< at the envelope's T_eq, same unit; never above the envelope
  int passes = 0;              ///< clip-and-smooth passes
  double shift = 0.0;          ///< final downward factor applied (1: none needed)
  double max_shortfall = 0.0;  ///< max over T_eq of 1 − design/envelope
  double mean_shortfall = 0.0; ///< mean over T_eq of 1 − design/envelope
};

/// Iterated clip-and-smooth in log space: starting from the envelope x = log v, `passes` times
/// clip to the envelope (d = min(d, x)) and smooth with the 3-point binomial filter (1/4, 1/2,
/// 1/4; the end points by odd reflection, i.e. kept); then scale down by the largest factor that puts every
/// value at or below the envelope (the conservatism check: design ≤ envelope at every T_eq, so
/// also between them, both being interpolated linearly on the same grid). Throws Error unless
/// the values are positive and finite and there are at least 3.
DesignCurve design_curve(const std::vector<double>& envelope, int passes = 30);

/// The default T_eq grid 0.1, 0.15, …, 2.5 s (49 values).
std::vector<double> default_teq_grid();

/// Runs the derivation on normalised ground motions.
Derivation derive_limits(const std::vector<Motion>& motions, const std::vector<std::string>& labels,
                         const VehicleRatioFn& vehicle, DeriveOptions options);

/// Checks what derive_limits() checks (motions, labels, vehicle, T_eq grid, damping) and fills the
/// defaults in `options` (the T_eq grid, threads ≥ 1); throws Error.
void validate_derive_inputs(const std::vector<Motion>& motions, const std::vector<std::string>& labels,
                            const VehicleRatioFn& vehicle, DeriveOptions& options);

/// The points (motion index, T_eq index) of `which`, in that order, computed on options.threads
/// threads; `options` must have passed validate_derive_inputs(). Each point depends only on its
/// motion, its T_eq and the options, so the points of any work unit equal those of the whole run
/// bit for bit (derive_job.hpp). CPU times are added to `timing` when given.
std::vector<DerivePoint> derive_points(const std::vector<Motion>& motions, const VehicleRatioFn& vehicle,
                                       const DeriveOptions& options,
                                       const std::vector<std::pair<std::size_t, std::size_t>>& which,
                                       DeriveTiming* timing = nullptr);

/// A derivation from all its points, motion-major (points[m·teq.size() + j]): envelope, CoVs and
/// counts, exactly as derive_limits() computes them. Throws Error if a point is missing or out of
/// place.
Derivation assemble_derivation(const std::vector<std::string>& labels, DeriveOptions options,
                               std::vector<DerivePoint> points, DeriveTiming timing = {});

}  // namespace runsafe

namespace runsafe {

// ---------------------------------------------------------------------------------------------
// Outputs: edition file, per-motion CSV, stability report (Markdown + SVG)

/// A motion as described in outputs.
struct DerivedMotionInfo {
  std::string label, source, sha256, stands_in_for;
};

/// A sensitivity study of the car's assumptions (`runsafe derive --sensitivity`, written by
/// scripts/sensitivity-report.py) as the derivation report shows it.
struct DeriveSensitivity {
  std::string file;       ///< the study's Markdown file, as given
  std::string sha256;     ///< of that file
  std::string figure;     ///< its SVG (the file with .svg), as a link relative to the report
  std::string figure_sha256;
  std::string table;      ///< the study's "## Table" section without its heading and figure
  std::vector<std::string> variants;  ///< the table's rows other than the baseline
  std::string grid;       ///< "0.1-2.5 s, step 0.1 s": the T_eq grid of the study's baseline run
  std::string baseline_command;  ///< the baseline run's `runsafe derive ...` (empty: not stated)
};
/// Reads the study `file` for a report written to `report` (the figure's link is relative to
/// it). Throws Error naming the file when it cannot be read, has no "## Table" section with a
/// table of a baseline row and at least one variant, or its figure (`file` with .svg) is missing.
DeriveSensitivity load_sensitivity_study(const std::filesystem::path& file, const std::filesystem::path& report);
/// The report's "Sensitivity to the car's assumptions" section of `study`, for an edition on a
/// T_eq grid of step `edition_teq_step` of index `index` ("SI" or "PV").
std::string sensitivity_report_section(const DeriveSensitivity& study, double edition_teq_step,
                                       const std::string& index);

/// What an output needs besides the numbers (all of it goes into provenance).
struct DeriveOutputInfo {
  std::string edition_id;        ///< e.g. "rtri-2006-si-envelope"
  std::string title;
  std::string index = "SI";      ///< "SI" (plugin si-envelope) or "PV" (plugin pv-table)
  std::string
      plugin_name;  ///< provision plugin that evaluates the edition (from the template's target)
  std::string plugin_min_version = "1.0.0";
  EditionTemplate edition_template;  ///< document, publisher, year, clauses and references
  std::string vehicle_name;      ///< "rigid-rocking"
  std::string vehicle_version;   ///< plugin version
  std::string vehicle_description;
  /// The car of a vehicle file (DeriveJobSpec::car_id, car_file, car_title); empty: none.
  std::string car_id, car_file, car_title;
  /// basis.vehicle_file of the edition (edition_vehicle_file()); empty: no vehicle file.
  std::string vehicle_file_path, vehicle_file_sha256;
  std::vector<std::pair<std::string, std::string>> vehicle_parameters;  ///< name → text
  std::string motion_set_id, motion_set_file, motion_set_sha256;
  std::vector<DerivedMotionInfo> motions;  ///< in derivation order
  std::vector<std::string> skipped;        ///< optional entries not used, with reasons
  std::string normalisation;               ///< how the motions were corrected and scaled (text)
  std::string command_line;
  std::string engine_version;
  /// The edition's limit: "envelope" (the lower envelope) or "design" (design_curve() of it).
  std::string curve = "envelope";
  /// The sensitivity study shown in the report (`--sensitivity`); file empty: none.
  DeriveSensitivity sensitivity;
};

/// An edition's `basis.vehicle_file` (docs/authoring-editions.md): the vehicle file's path
/// relative to the edition's data root and its SHA-256.
struct EditionVehicleFile {
  std::string path, sha256;
};
/// The basis.vehicle_file of an edition written to `edition_out` and derived with the vehicle file
/// `vehicle_file` (both as given, relative to the current directory): the data root is the folder
/// that holds the edition's folder (`provisions/x.yaml` from the project root: the project root;
/// "-" or no file: the current directory). The path is found by its spelling, as the edition will
/// be read (a symbolic link inside the root is not followed). Throws Error when the vehicle file
/// does not lie below that root (the edition could not name it, nor a bundle carry it) or cannot
/// be read.
EditionVehicleFile edition_vehicle_file(const std::filesystem::path& edition_out,
                                        const std::filesystem::path& vehicle_file);
/// The `basis:` line of `f` ("  vehicle_file: {path: \"...\", sha256: ...}\n"); empty when f.path is.
std::string edition_vehicle_file_yaml(const EditionVehicleFile& f);

/// The edition file (schema runsafe-edition/1) for the lower envelope of SI_L (index SI) or
/// PV_L (index PV). Throws Error if some T_eq has no limit from any motion.
std::string derivation_edition_yaml(const Derivation& d, const DeriveOutputInfo& info);
/// One row per (motion, T_eq): k, SI and PV of the crest, SI_L, PV_L, status, vehicle runs.
std::string derivation_csv(const Derivation& d);
/// Fig. 7-style plot: SI_L and PV_L of every motion vs T_eq, envelope, CoV on a second axis.
/// With `design` = "SI" or "PV", that panel also shows the design curve of its envelope.
std::string derivation_svg(const Derivation& d, const std::string& design = "");
/// Markdown stability report (embeds `svg_name` as an image).
std::string derivation_report_markdown(const Derivation& d, const DeriveOutputInfo& info,
                                       const std::string& svg_name);
/// Writes `text` to `file` through a temporary file and a rename (nothing half-written).
void write_text_atomic(const std::filesystem::path& file, const std::string& text);

}  // namespace runsafe
