#pragma once
/// \file vehicle_api.hpp  The vehicle-model plugin interface: rail motion in, derailment criteria out.
///
/// A vehicle plugin (kind "vehicle", see plugin_abi.hpp) exports, besides the common aliases,
///   `create_vehicle` : `std::unique_ptr<runsafe::VehicleModel> (const std::string& config_json,
///                                                               const std::string& vehicles_dir)`
/// where `config_json` is a JSON object of parameter overrides ("{}" for the defaults) and
/// `vehicles_dir` the host's vehicle-data directory (runsafe/paths.hpp; a plugin looks nowhere else). Unknown
/// parameter names and out-of-range values throw std::invalid_argument naming the parameter.
/// Only std:: types cross the boundary (both sides must agree on kPluginAbiTag).
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "runsafe/plugin_abi.hpp"

#ifndef RUNSAFE_PLUGIN_VISIBLE
/// Keeps type info (RTTI, exceptions, vtables) visible under -fvisibility=hidden.
#define RUNSAFE_PLUGIN_VISIBLE __attribute__((visibility("default")))
#endif

namespace runsafe {

/// Factory alias name of vehicle plugins.
inline constexpr const char* kAliasCreateVehicle = "create_vehicle";

/// Lateral motion of the rail at the structure crest, uniformly sampled.
/// Acceleration is always required; velocity and displacement only where a model says it needs
/// them (VehicleModel::needs_velocity / needs_displacement), otherwise they may be empty.
struct RailMotion {
  std::vector<double> acceleration;  ///< absolute lateral acceleration [m/s²]
  std::vector<double> velocity;      ///< absolute lateral velocity [m/s] (optional)
  std::vector<double> displacement;  ///< absolute lateral displacement [m] (optional)
  double dt = 0.0;                   ///< time step [s]
};

/// One derailment criterion of a simulation: its peak and the ratio of the peak to its limit.
struct VehicleCriterion {
  std::string name;            ///< "wheel_lift", "rocking_angle", "lateral_wheel_rail_displacement"
  std::string unit;            ///< unit of peak and limit ("m", "rad")
  double peak = 0.0;           ///< max |value| over the run
  double limit = 0.0;          ///< limit value (same unit)
  double ratio = 0.0;          ///< peak / limit (≥ 1: limit reached)
  double time_of_peak = 0.0;   ///< [s] from the first sample
  std::vector<double> history; ///< value at each input sample (only with keep_histories)
};

/// How to run a simulation.
struct VehicleRunOptions {
  bool keep_histories = false;  ///< fill VehicleCriterion::history
  /// Stop as soon as the governing ratio reaches this value (bisection only needs "reached or
  /// not"); peaks are then lower bounds. Default: never stop early (overturning always stops).
  double stop_at_ratio = 0.0;
};

/// Result of one simulation.
struct VehicleResult {
  std::vector<VehicleCriterion> criteria;  ///< every criterion the model evaluates
  std::vector<std::string> not_modelled;   ///< criteria of the interface this model cannot give
  double max_ratio = 0.0;                  ///< largest ratio over `criteria`
  std::string governing;                   ///< name of the criterion with max_ratio
  bool overturned = false;                 ///< the model's overturning condition was reached
  double overturn_time = -1.0;             ///< [s], −1 if not overturned
  bool stopped_early = false;              ///< ended by VehicleRunOptions::stop_at_ratio
  std::size_t onsets = 0;                  ///< model-specific event counts (rigid rocking: uplifts)
  std::size_t impacts = 0;                 ///< rigid rocking: pivot switches (landings at φ = 0)
  std::size_t steps = 0;                   ///< integration steps taken (cost measure)
};

/// A model parameter with where its value comes from.
struct VehicleParameter {
  std::string name;        ///< key accepted by create_vehicle's config JSON
  std::string unit;        ///< "m", "-", "rad/s", ...
  double value = 0.0;
  std::string status;      ///< "sourced", "assumption", "derived" or "numerical"
  std::string source;      ///< citation, derivation, or why it is an assumption
  std::vector<std::string> alternatives;  ///< other plausible values (for assumptions)
};

/// A vehicle model. Implementations are immutable after construction, so simulate() may be
/// called concurrently from several threads.
class RUNSAFE_PLUGIN_VISIBLE VehicleModel {
 public:
  virtual ~VehicleModel() = default;
  /// Plugin name ("rigid-rocking").
  virtual std::string name() const = 0;
  /// One-line description including the key parameters.
  virtual std::string describe() const = 0;
  /// Every parameter with its value and provenance (for edition provenance and reports).
  virtual std::vector<VehicleParameter> parameters() const = 0;
  /// Whether simulate() reads RailMotion::velocity / displacement.
  virtual bool needs_velocity() const { return false; }
  virtual bool needs_displacement() const { return false; }
  /// Simulates the vehicle on `rail`; throws std::invalid_argument on malformed input.
  virtual VehicleResult simulate(const RailMotion& rail, const VehicleRunOptions& options) const = 0;
};

/// Signature of the `create_vehicle` factory alias.
using CreateVehicleFn = std::unique_ptr<VehicleModel>(const std::string& config_json,
                                                      const std::string& vehicles_dir);

}  // namespace runsafe
