#pragma once
/// \file provision_api.hpp  The only header a provision plugin includes (besides plugin_abi.hpp).
///
/// A provision plugin computes the *limit* of one edition: SI_L(T_eq) or PV_L(T_eq). The kernel
/// computes the *response* (SI or PV of the crest, under the edition's response definition,
/// runsafe/response.hpp), combines the design motions and forms the verdict, so every plugin is
/// judged by the same numerics. The limit must be in ProvisionConfig::unit.
/// Only std:: types and the plain structs below cross the boundary; exceptions thrown by plugin
/// code are caught by the kernel at the boundary and turned into runsafe::Error.
///
/// Export (see plugin_abi.hpp): RUNSAFE_DEFINE_PLUGIN(info_fn, create_provision, factory_fn)
/// with factory_fn of type ProvisionFactory and info().kind == "provision".
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "runsafe/plugin_abi.hpp"

/// Keeps type info (RTTI, exceptions, vtables) visible under -fvisibility=hidden.
#define RUNSAFE_PLUGIN_VISIBLE __attribute__((visibility("default")))

namespace runsafe {

/// Factory alias name of provision plugins.
inline constexpr const char* kAliasCreateProvision = "create_provision";

/// The edition's SI definition as plain data (kernel: runsafe::SiDefinition).
struct ProvisionSiDefinition {
  std::string spectrum = "PSV";          ///< "PSV" (ω·SD) or "SV" (relative velocity)
  double damping = 0.05;                 ///< h of the SI oscillators
  double t1_s = 0.1;                     ///< lower period [s]
  double t2_s = 2.5;                     ///< upper period [s]
  double step_s = 0.01;                  ///< period step [s]
  std::string normalisation = "per_range";  ///< "none" (c = 1) or "per_range" (c = 1/(t2−t1))
  std::string rule = "trapezoid";        ///< integration rule
};

/// What the kernel hands a provision when an edition is bound to it: the edition's response
/// definition (kernel: runsafe::ResponseDefinition) and its limit data.
struct ProvisionConfig {
  std::string edition_id;         ///< for messages only: a plugin never branches on it
  std::string index;              ///< "SI" or "PV" (the edition's index)
  std::string unit;               ///< unit of the response and so of the limit ("cm/s", or "cm" for an un-normalised SI)
  ProvisionSiDefinition si;       ///< the edition's SI definition
  double structure_damping = 0.05;
  double input_highpass_hz = 0.0; ///< crest acceleration high-passed before the index (0: unfiltered)
  int input_highpass_order = 0;   ///< its Butterworth order (0 when unfiltered)
  std::string pv_baseline = "none";  ///< baseline before integrating the crest to velocity (PV)
  std::string limit_json;         ///< the edition's `limit:` block as JSON text
};

/// A named value with its unit (units as text: "cm/s", "s", "m", "rad/s", "m/s^2", "1").
struct ProvisionQuantity {
  std::string name;
  double value = 0.0;
  std::string unit;
};

/// The limit at one T_eq, with what was used to obtain it (copied into the trace step).
struct LimitEvaluation {
  bool applicable = true;      ///< false: no limit at this T_eq (outside the data); never extrapolate
  std::string reason;          ///< why not applicable
  double value = 0.0;          ///< the limit, in `unit`
  std::string unit = "cm/s";
  std::string description;     ///< how it was obtained (one or two sentences)
  std::vector<ProvisionQuantity> inputs;         ///< parameters and table values used
  std::vector<ProvisionQuantity> intermediates;  ///< e.g. α*, p, A for the sinusoid method
  std::vector<std::string> warnings;
};

/// A provision. Created by the factory, then configure()d once, then limit() any number of times
/// (const, may be called concurrently after configure).
class RUNSAFE_PLUGIN_VISIBLE Provision {
 public:
  virtual ~Provision() = default;
  /// Validates and stores the edition's data. Throws std::invalid_argument whose message names the
  /// offending field of the limit block (e.g. "limit.values[3]: must be > 0").
  virtual void configure(const ProvisionConfig& config) = 0;
  /// The limit at `teq_s`. Outside the data's range: applicable = false (the kernel reports
  /// not_applicable); never extrapolated.
  virtual LimitEvaluation limit(double teq_s) const = 0;
  /// The T_eq range the configured data covers [s] (first, second). Called once after
  /// configure(): the kernel refuses an edition whose `teq_range_s` exceeds it (a method that
  /// covers every period returns {0, +inf}).
  virtual std::pair<double, double> teq_range() const = 0;
};

/// Signature of the exported create_provision alias.
using ProvisionFactory = std::unique_ptr<Provision>();

}  // namespace runsafe
