#pragma once
/// \file plausibility.hpp  Fail-closed checks on what an assessment consumes and produces.
///
/// A verdict may only be `pass` or `fail` when every number it rests on is plausible: a limit
/// or a response that is not finite or not > 0 makes the verdict `error`, never a pass. A
/// record's time step outside a documented plausible range is an input error (a unit slip such
/// as `DT= 0.0002` would otherwise give SI ≈ 0 and a PASS); a record that is short compared
/// with the SI band or the structure's period gives a warning in the output and the trace.
/// The ranges are documented in docs/security.md ("Input limits").
#include <string>
#include <vector>

namespace runsafe {

class Motion;

/// Plausible range of a record's time step [s]: 0.001 s (1 kHz) to 0.05 s (20 Hz). Strong-motion
/// records are sampled at 50–200 Hz (K-NET/KiK-net 100 Hz, PEER 0.005–0.02 s); older digitised
/// records at 50 Hz. Anything outside is taken to be a unit or typing slip.
inline constexpr double kMinRecordDt = 1e-3;
inline constexpr double kMaxRecordDt = 0.05;
/// A record is "short" when it lasts less than this many structure periods T_eq.
inline constexpr double kMinPeriodsInRecord = 5.0;

/// Throws InputError(`source`, 0, …) naming the time step when `dt` is not finite or lies
/// outside [kMinRecordDt, kMaxRecordDt].
void check_record_dt(double dt, const std::string& source);

/// Warnings (empty if none) for a record of `duration_s` seconds assessed at T_eq = `teq_s` under
/// an index whose period band ends at `band_end_s` (2.5 s for the SI; 0 when there is no band).
std::vector<std::string> record_duration_warnings(double duration_s, double teq_s, double band_end_s);

/// Throws Error unless `value` is finite and > 0. `what` names the quantity and its origin
/// ("plugin 'si-envelope': SI_L at T_eq = 0.8 s"); `unit` is appended to the value.
void require_finite_positive(double value, const std::string& what, const std::string& unit);

}  // namespace runsafe
