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

/// Time-step slips inside the dt range (`DT= .0010` for `.0100`) show in the record's time scale:
/// its mean period Tm = Σ C(f)²/f / Σ C(f)² over the Fourier amplitudes C of 0.1 Hz to the
/// Nyquist frequency (the Rathje et al. 1998 definition, its 20 Hz upper bound dropped so that
/// content a slip moves up still counts). Measured on the 35 real records of data/records and
/// the shared records (docs/security.md, "Plausibility of a record"): Tm lies in 0.216–2.27 s
/// (K-NET AOM008 EW … Chi-Chi TCU068); the same records read at a 10× too small dt (and a dt
/// still in range) give 0.022–0.114 s. Below kMinMeanPeriodErrorS the record is refused (a
/// slip on the unsafe side: the response falls tenfold); below kMinMeanPeriodWarnS, or above
/// kMaxMeanPeriodWarnS (a slip the other way, which raises the response), it gets a warning.
/// kMinMeanPeriodWarnS is 0.18 s: the vertical component of JMA Uki (Kumamoto 2016) has Tm
/// 0.191 s at its true dt, the shortest of the 34 components measured by scripts/dt-slip-study.py.
inline constexpr double kMinMeanPeriodErrorS = 0.15;
inline constexpr double kMinMeanPeriodWarnS = 0.18;
inline constexpr double kMaxMeanPeriodWarnS = 4.0;
/// A 2x-5x slip is caught more often by the product of Tm and the significant duration D5-95
/// (5 %-95 % of the Arias intensity): both are times, so a k-fold slip divides the product by
/// k^2. On the 34 real components of scripts/dt-slip-study.py it lies in 1.87-54.6 s^2
/// (Kumamoto Uki UD ... Anchorage BMR); below kMinTimeScaleProductWarnS2 a record gets a warning
/// (none of them does; with the Tm rules, 16 of their 34 2x slips and every 5x and 10x slip
/// are caught; docs/security.md has the table).
inline constexpr double kMinTimeScaleProductWarnS2 = 1.5;

/// The mean period Tm [s] of a motion as defined above; 0 when the motion has no energy above
/// 0.1 Hz (a zero record: the response check refuses it).
double record_mean_period(const Motion& motion);

/// The significant duration D5-95 [s] of a motion: the time between 5 % and 95 % of its Arias
/// intensity (0 for a zero record).
double record_significant_duration(const Motion& motion);

/// A motion's time scales at its stated time step (what record_time_scale_warnings judges).
struct RecordTimeScale {
  double mean_period_s = 0.0;           ///< record_mean_period
  double significant_duration_s = 0.0;  ///< record_significant_duration
};
RecordTimeScale record_time_scale(const Motion& motion);

/// Checks the time scale of a user motion (`label` names it): throws InputError(label, 0, …)
/// when Tm < kMinMeanPeriodErrorS; returns the warnings for the warning bands (empty if none):
/// Tm below kMinMeanPeriodWarnS or above kMaxMeanPeriodWarnS, else Tm x D5-95 below
/// kMinTimeScaleProductWarnS2.
std::vector<std::string> record_time_scale_warnings(const Motion& motion, const std::string& label);
/// The same for time scales already computed (record_time_scale) at time step `dt`.
std::vector<std::string> record_time_scale_warnings(const RecordTimeScale& ts, double dt, const std::string& label);
/// The same for a mean period `tm` [s] alone (no duration: the product rule is not applied).
std::vector<std::string> record_time_scale_warnings(double tm, double dt, const std::string& label);

/// Warnings (empty if none) for a record of `duration_s` seconds assessed at T_eq = `teq_s` under
/// an index whose period band ends at `band_end_s` (2.5 s for the SI; 0 when there is no band).
std::vector<std::string> record_duration_warnings(double duration_s, double teq_s, double band_end_s);

/// Throws Error unless `value` is finite and > 0. `what` names the quantity and its origin
/// ("plugin 'si-envelope': SI_L at T_eq = 0.8 s"); `unit` is appended to the value.
void require_finite_positive(double value, const std::string& what, const std::string& unit);

}  // namespace runsafe
