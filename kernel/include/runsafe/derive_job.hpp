#pragma once
/// \file derive_job.hpp  A derivation as a job of independent work units (docs/scaling.md).
///
/// A DeriveJob is everything `runsafe derive` sets up from its options: the vehicle model (from a
/// plugin), the prepared motion set, the edition template, the T_eq grid. Its points are split
/// into work units — one motion × a block of consecutive T_eq — that can be computed anywhere
/// (another process, another host: `runsafe derive --part i/N`, runsafe.dask.derive) and merged
/// in any order into the Derivation the single-machine run gives, bit for bit:
///
///   DeriveJob job(spec);
///   std::vector<DerivePart> parts;
///   for (const auto& u : job.units(7)) parts.push_back(job.run_units({u}));  // anywhere
///   const auto files = job.outputs(job.merge(parts));  // == job.outputs(job.run())
///
/// A part records the job's identity (a SHA-256 of everything its points depend on), so parts of
/// another motion set, vehicle, configuration, grid or engine version are refused at the merge.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "runsafe/derive.hpp"
#include "runsafe/engine.hpp"

namespace runsafe {

/// The options of one derivation (those of `runsafe derive`, docs/cli.md).
struct DeriveJobSpec {
  std::filesystem::path motions;            ///< motion-set manifest
  std::string vehicle;                      ///< vehicle-model plugin name (required)
  std::string vehicle_config = "{}";        ///< parameter overrides (JSON object)
  /// The car a vehicle file of `vehicle_config` names (empty: none): written as basis.vehicle's
  /// "(id)" and a header line, so that the edition says which car its limit came from.
  std::string car_id, car_file, car_title;
  /// The edition's basis.vehicle_file (edition_vehicle_file() of `out` and car_file); empty: none.
  EditionVehicleFile car_in_edition;
  std::filesystem::path records;            ///< empty: record paths relative to the manifest
  bool records_anywhere = false;            ///< records may lie outside the set's data root (--allow-motion-outside)
  std::filesystem::path edition_template;   ///< empty: the motion set's edition_template
  std::string index = "si";                 ///< "si" or "pv": the edition written
  std::string id, title;                    ///< edition id (empty: stem of `out`) and title
  std::string out;                          ///< edition file; csv/report default beside it
  std::string csv, report;                  ///< empty: <out>.csv, <out>-report.md (SVG beside it)
  std::string sensitivity;                  ///< a sensitivity study for the report (empty: none)
  double teq_min = 0.1, teq_max = 2.5, teq_step = 0.05;
  bool si_from_filtered = false;
  std::string pv_velocity = "absolute";     ///< PV of the absolute crest velocity or the structure's relative one
  double search_max_jump = 0.0;             ///< LimitSearchOptions::max_jump (0: fixed scan)
  double search_rel_tol = 0.0;              ///< LimitSearchOptions::rel_tol (0: its default)
  std::string curve = "envelope";           ///< the edition's limit: envelope or design
  std::string search_probes;                ///< "1.05,1.2": LimitSearchOptions::probe_above (empty: default)
  unsigned threads = 2;                     ///< threads of one run (results do not depend on it)
  EngineOptions engine;                     ///< plugin_dirs, plugin_sources, ground_dir are used
  /// Called after each point of run() / run_units() (serialised).
  std::function<void(std::size_t done, std::size_t total)> progress;
};

/// The `runsafe derive ...` command recorded in the edition (provenance.command): the options
/// that change the result, never the split (--part, --merge) nor the thread count.
std::string derive_command_line(const DeriveJobSpec& spec);

/// A vehicle model as the derivation sees it (VehicleRatioFn): the governing ratio of one
/// simulate() run of the rail acceleration at step dt, allowed to stop at `stop_at_ratio`.
/// Exceptions of the model pass through (wrap the call in call_plugin to name the plugin).
VehicleRatioFn vehicle_ratio_fn(std::shared_ptr<const VehicleModel> model);
/// The name of the criterion that governs one simulate() run stopped at ratio 1 (the run that
/// names a point's governing criterion, VehicleGoverningFn).
VehicleGoverningFn vehicle_governing_fn(std::shared_ptr<const VehicleModel> model);
/// Its batched form (VehicleBatchFn: each run's ratio and governing criterion, each at its own
/// step) through simulate_batch(); a model that returns another number of results than runs is
/// a std::runtime_error.
VehicleBatchFn vehicle_batch_fn(std::shared_ptr<const VehicleModel> model);

/// One work unit: motion `motion` at T_eq indices [teq_begin, teq_end).
struct DeriveUnit {
  std::size_t motion = 0, teq_begin = 0, teq_end = 0;
  bool operator==(const DeriveUnit&) const = default;
};

/// The computed points of some work units of one job.
struct DerivePart {
  std::string job;                  ///< DeriveJob::identity() of the job that computed it
  std::size_t motions = 0, teq_count = 0;
  std::vector<DeriveUnit> units;
  std::vector<DerivePoint> points;  ///< the units' points, unit by unit, T_eq ascending
  DeriveTiming timing;              ///< CPU split and wall time of this part
};

/// A part as JSON (schema runsafe-derive-part/1); doubles round-trip exactly.
std::string derive_part_json(const DerivePart& part);
/// Reads a part back; `name` stands for the file in messages. Throws InputError.
DerivePart derive_part_from_json(const std::string& text, const std::string& name = "part");

/// A derivation job (see the file comment). Not copyable; const members are thread-safe.
class DeriveJob {
 public:
  /// Loads the vehicle plugin, the motion set and the edition template and prepares the motions;
  /// throws Error (unknown vehicle, bad manifest, hash mismatch, no edition template, bad grid).
  explicit DeriveJob(DeriveJobSpec spec);
  ~DeriveJob();
  DeriveJob(const DeriveJob&) = delete;
  DeriveJob& operator=(const DeriveJob&) = delete;

  const DeriveJobSpec& spec() const noexcept;
  std::size_t motion_count() const noexcept;
  std::size_t teq_count() const noexcept;
  const std::vector<std::string>& labels() const noexcept;
  /// Optional entries of the set that are not available ("label: reason").
  const std::vector<std::string>& skipped() const noexcept;
  /// SHA-256 of everything the points depend on (engine version, motions and their files'
  /// hashes, vehicle and its parameters, T_eq grid, response and search options).
  const std::string& identity() const noexcept;

  /// Every work unit, motion-major, T_eq in blocks of `teq_block` (0: the whole grid).
  std::vector<DeriveUnit> units(std::size_t teq_block) const;
  /// Share `i` (1-based) of `n` contiguous shares of units(teq_block), as even as possible.
  /// Throws Error unless 1 ≤ i ≤ n.
  std::vector<DeriveUnit> share(std::size_t i, std::size_t n, std::size_t teq_block) const;
  /// Computes the points of `units` (spec().threads threads). Throws Error for a unit outside the job.
  DerivePart run_units(const std::vector<DeriveUnit>& units) const;
  /// The whole derivation on this machine (derive_limits, as `runsafe derive` without a split).
  Derivation run() const;
  /// The derivation from parts in any order. Throws Error if a part belongs to another job, a
  /// point is given twice, or a point is missing (naming the motion and T_eq).
  Derivation merge(const std::vector<DerivePart>& parts) const;
  /// The files `runsafe derive` writes for `d`, as (path, text) in the order it writes them: the
  /// CSV, the SVG, the report, and last the edition (spec().out). Throws Error before anything is
  /// returned if the edition cannot be written (a T_eq without a limit).
  std::vector<std::pair<std::string, std::string>> outputs(const Derivation& d) const;
  /// One line: "derived SI_L over N motions x M T_eq (...)" as `runsafe derive` prints it.
  std::string summary(const Derivation& d) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace runsafe
