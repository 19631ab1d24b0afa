#pragma once
/// \file multibody.hpp  Planar (cross-section) multibody car: car body, bogie frame and wheelset,
/// each with lateral, vertical and roll motion, coupled by the primary and secondary suspension,
/// standing on two rails through unilateral tread contact on a conical tread, a straight flange
/// face at the flange angle (90°: a vertical wall) beyond the flange clearance and saturated linear
/// creep. The equations are written for large rotations (no small-angle geometry); see
/// docs/vehicle-models.md §5.
///
/// Front and rear bogies (and the two wheelsets of a bogie) are assumed to move alike, so each
/// "bogie" and "wheelset" body here lumps all of them (masses, inertias, springs and contacts
/// multiplied by their count). That is exact for a symmetric car on a track motion uniform along
/// the car; it leaves out pitch, yaw and any difference between the bogies.
#include <array>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "runsafe/vehicle_api.hpp"

namespace runsafe {

/// Number of generalised coordinates: (y, z, φ) of car body, bogie, wheelset.
inline constexpr int kMbDof = 9;
using MbVector = std::array<double, kMbDof>;

/// Indices of the bodies in the coordinate vector (coordinate 3·body + {0: y, 1: z, 2: φ}).
enum MbBody : int { kCarBody = 0, kBogie = 1, kWheelset = 2 };

/// Model parameters (SI units). Every value has a provenance entry in the vehicle data file
/// (vehicles/*.yaml); see multibody_parameter_names() for the keys.
struct MultibodyParameters {
  double car_body_mass = 0, car_body_roll_inertia = 0, car_body_cg_height = 0;
  double bogie_mass = 0, bogie_roll_inertia = 0, bogie_cg_height = 0;
  double wheelset_mass = 0, wheelset_roll_inertia = 0, wheel_radius = 0;
  double bogies = 2, wheelsets_per_bogie = 2;
  double contact_half_span = 0;  ///< b: half the lateral distance of the contact points [m]
  // primary suspension, per axlebox (one per wheelset side)
  double primary_vertical_stiffness = 0, primary_vertical_damping = 0;
  double primary_lateral_stiffness = 0, primary_lateral_damping = 0;
  double primary_semi_span = 0, primary_top_height = 0, primary_bottom_height = 0,
         primary_lateral_height = 0;
  // secondary suspension, per side per bogie
  double secondary_vertical_stiffness = 0, secondary_vertical_damping = 0;
  double secondary_lateral_stiffness = 0, secondary_lateral_damping = 0;
  double secondary_semi_span = 0, secondary_top_height = 0, secondary_bottom_height = 0,
         secondary_lateral_height = 0;
  double bump_stop_clearance = 0, bump_stop_stiffness = 0;  ///< per bogie
  /// Anti-roll bar between car body and bogie, per bogie [N m/rad] (optional in a vehicle file:
  /// 0 when absent, a car without one).
  double anti_roll_stiffness = 0;
  // wheel/rail contact, per wheel
  double contact_stiffness = 0, contact_damping_ratio = 0;
  double tread_conicity = 0, tread_outer_width = 0;
  double flange_clearance = 0, flange_height = 0, flange_stiffness = 0;
  double flange_angle = 90;  ///< angle of the flange face to the horizontal [deg] (90: a wall)
  /// Angle of attack of the flanging wheel [rad]: its lateral creepage ψ, resolved along the
  /// flange face (ψ cos δ), drives the flange friction up the face as Nadal's criterion assumes.
  double flange_attack_angle = 0;
  double creep_coefficient = 0;  ///< Kalker f22 at the static wheel load [N]
  double friction_coefficient = 0, running_speed = 0;
  // criteria and numerics
  double lift_limit = 0.025, lateral_limit = 0.070;
  /// Optional criteria (0: not a criterion; the values are still reported): derailment quotient
  /// Q/P of a wheel and wheel unloading ΔP/P = (P0 − P)/P0.
  double derailment_quotient_limit = 0, unloading_limit = 0;
  double gravity = 9.80665;
  double max_step = 5e-4;  ///< largest RK4 step [s]
};

/// Keys a vehicle file may leave out (their default 0 applies and no provenance entry is made).
bool multibody_parameter_optional(const std::string& key);
/// The keys of MultibodyParameters as used in vehicle files and config overrides, with units.
const std::vector<std::pair<std::string, std::string>>& multibody_parameter_names();

/// A vehicle data file: the parameters and their provenance.
struct VehicleFile {
  std::string id, title, file;
  MultibodyParameters values;
  std::vector<VehicleParameter> provenance;  ///< one per parameter, in file order
};

/// Reads a vehicle file (schema runsafe-vehicle/1); throws std::invalid_argument naming the file,
/// line and field on any error (unknown key, missing parameter, bad value).
VehicleFile load_vehicle_file(const std::filesystem::path& path);
/// The same from YAML text (`name` is used in messages).
VehicleFile parse_vehicle_file(const std::string& text, const std::string& name);

/// Constants of the force evaluation precomputed from the parameters (internal to the model).
struct MbGeometry {
  double kap = 1.0, nbz = 1.0;                 ///< √(1+λ²) and the tread normal's z in the wheel frame
  double nbx[2] = {0, 0}, gap0[2] = {0, 0};    ///< per side [0: left, 1: right]: normal's x, gap offset
  double sec_v_a = 0, sec_v_b = 0, sec_l_a = 0, sec_l_b = 0;  ///< secondary: heights above the CGs
  double pri_v_a = 0, pri_v_b = 0, pri_l_a = 0, pri_l_b = 0;  ///< primary: heights above the CGs
  double fsin = 1.0, fcos = 0.0;  ///< flange angle: sin δ, cos δ (exactly 1, 0 for 90°)
  double gapf0 = 0.0;             ///< flange gap offset (b − c_f) sin δ + r0 cos δ
  double flen = 0.0;              ///< flange face length from root to tip: flange_height / sin δ
  double fslip = 0.0;             ///< attack-angle slip velocity along the face: V ψ cos δ [m/s]
};

/// Contact state of one wheel (side s = +1 right, −1 left).
struct MbWheel {
  double lift = 0;        ///< vertical gap between tread and rail crown [m] (> 0: lifted)
  double lateral = 0;     ///< lateral wheel/rail displacement: tape point − rail crown [m]
  double normal = 0;      ///< tread normal force, all lumped wheels of the side [N]
  double flange = 0;      ///< flange force, lumped [N]
  double tangential = 0;  ///< creep force along the tread, lumped [N]
  bool tread_contact = false;
  /// Forces of this wheel on its rail, per wheel (the lumped force divided by the number of
  /// wheels of a side): lateral Q (> 0 outward, towards the field side) and vertical P (> 0
  /// down), from the tread and flange normal and creep forces [N].
  double Q = 0, P = 0;
};

/// Per-run options beyond the interface's.
struct MultibodyRunOptions {
  bool keep_histories = false;
  double stop_at_ratio = 0.0;
  /// Which ratio stop_at_ratio watches: -1 the largest of the criteria with a limit, 0 wheel lift,
  /// 1 lateral, 2 derailment quotient Q/P, 3 wheel unloading ΔP/P.
  int stop_criterion = -1;
  const std::vector<double>* vertical_acceleration = nullptr;  ///< rail vertical [m/s²], optional
  const MbVector* initial_q = nullptr;                         ///< default: static equilibrium
  const MbVector* initial_v = nullptr;                         ///< default: rest
  bool record_energy = false;  ///< fill MultibodyRun::energy (verification)
};

/// Everything one run produces.
struct MultibodyRun {
  VehicleResult result;
  double peak_lift[2] = {0, 0};     ///< per wheel side [0: left, 1: right] [m]
  double peak_lateral[2] = {0, 0};  ///< max |lateral| per side [m]
  double peak_roll = 0;             ///< max |car-body roll| [rad]
  // wheel/rail forces per wheel side [0: left, 1: right], per wheel (see MbWheel::Q, P)
  double peak_Q[2] = {0, 0};            ///< max lateral force Q [N]
  double min_P[2] = {0, 0};             ///< min vertical force P [N] (0: the wheel lifted)
  double peak_quotient[2] = {0, 0};     ///< max Q/P while P > 0 (instantaneous, no time window)
  double peak_unloading[2] = {0, 0};    ///< max ΔP/P = (P0 − P)/P0 (1: the wheel lifted)
  double static_wheel_load = 0;         ///< P0 [N]
  double time_peak_lift = 0;
  std::size_t contact_losses = 0, landings = 0;
  bool derailed = false;  ///< a wheel left the tread/flange region (run stopped)
  // histories at the input samples (keep_histories)
  std::vector<double> lift_left, lift_right, lateral_left, lateral_right, car_roll, bogie_roll,
      wheelset_roll, car_lateral, energy, Q_left, Q_right, P_left, P_right;
  MbVector q_at_peak_lift{};  ///< state at the peak lift (for the cross-section sketch)
};

/// One run of a batch (MultibodyModel::run_batch): the rail's lateral acceleration [m/s²] at its
/// step and where to stop (MultibodyRunOptions' fields of the same names). No vertical
/// acceleration, histories, energy or initial state: the runs of a limit search need none.
struct MultibodyBatchRun {
  std::span<const double> acceleration;
  double stop_at_ratio = 0.0;
  int stop_criterion = -1;
  double dt = 0.0;  ///< the input's step [s]; 0: the batch's (runs of different steps share lanes)
};

/// Instruction-set path of the batched integrator: x86-64-v3 (AVX2, 4 lanes), x86-64-v4
/// (AVX-512, 8 lanes), or baseline (x86-64: one run at a time through run(), which measured
/// faster than SSE2 lanes). All give the same bits.
enum class MbLanePath { automatic, baseline, x86_64_v3, x86_64_v4 };
/// "baseline", "x86-64-v3", "x86-64-v4" ("automatic" for automatic).
const char* mb_lane_path_name(MbLanePath p) noexcept;
/// The path `automatic` resolves to: RUNSAFE_KERNEL_PATH when set (scalar → baseline; a path the
/// CPU lacks or an unknown name throws std::invalid_argument), else the widest the CPU has.
MbLanePath mb_resolved_lane_path();
/// Lanes advanced together on path p (1 on the baseline); throws std::invalid_argument when the
/// CPU lacks the path.
int mb_lane_count(MbLanePath p);

/// The planar multibody vehicle. Immutable after construction; run()/simulate() are thread-safe.
class MultibodyModel final : public VehicleModel {
 public:
  /// Validates the parameters and finds the static equilibrium; throws std::invalid_argument.
  explicit MultibodyModel(MultibodyParameters p, std::vector<VehicleParameter> provenance = {},
                          std::string vehicle_id = "");

  std::string name() const override { return "multibody"; }
  std::string describe() const override;
  std::vector<VehicleParameter> parameters() const override;
  VehicleResult simulate(const RailMotion& rail, const VehicleRunOptions& options) const override;
  /// Lanes of the resolved lane path (mb_lane_count(mb_resolved_lane_path())): 1 on the baseline.
  std::size_t batch_width() const override;
  /// run_batch() over the runs (whatever their dt; a run with keep_histories through simulate());
  /// each result equals simulate() of the same run to the bit.
  std::vector<VehicleResult> simulate_batch(std::span<const RailMotion> rails,
                                            std::span<const VehicleRunOptions> options) const override;
  /// One run with all histories and verification hooks.
  MultibodyRun run(const RailMotion& rail, const MultibodyRunOptions& options) const;

  /// Several independent runs advanced together in SIMD lanes (structure of arrays, one run per
  /// lane, each at its own step: MultibodyBatchRun::dt, or `dt`; a finished lane takes the next
  /// run, the longest first). Each result equals run() of the same input to the bit (the same
  /// operations in the same order per lane; libm sin/cos per lane); results are in the order of
  /// `runs`. A single run goes through run(). Thread-safe like run().
  std::vector<MultibodyRun> run_batch(std::span<const MultibodyBatchRun> runs, double dt,
                                      MbLanePath path = MbLanePath::automatic) const;

  const MultibodyParameters& input() const noexcept { return p_; }
  /// Mass matrix diagonal (lumped bodies).
  const MbVector& mass() const noexcept { return m_; }
  /// Nominal CG heights (unloaded contact: zero penetration).
  MbVector nominal() const;
  /// Static equilibrium (Newton on the generalised forces).
  const MbVector& static_q() const noexcept { return q0_; }
  /// Generalised forces on the bodies (suspension, contact, gravity with g + az, inertia of the
  /// rail frame −m·ü) at state (q, v). Accelerations are Q / mass().
  MbVector forces(const MbVector& q, const MbVector& v, double rail_acc,
                  double rail_az = 0.0) const;
  /// Potential energy of springs, contacts (elastic part) and gravity [J] (for the energy test).
  double potential_energy(const MbVector& q) const;
  /// State of the wheel on side s (+1 right, −1 left).
  MbWheel wheel(const MbVector& q, const MbVector& v, int s) const;
  /// Integration step used for input step dt.
  double step_for(double dt) const;
  /// Total CG height above the rail at static equilibrium and the total mass.
  double total_cg_height() const;
  double total_mass() const noexcept { return m_[0] + m_[3] + m_[6]; }
  /// Vertical load of one wheel at rest, P0 = total weight / (2 × wheels per side) [N].
  double static_wheel_load() const;

 private:
  /// run_batch()'s checks of its input (those of run()); throws std::invalid_argument.
  void require_batch(std::span<const MultibodyBatchRun> runs, double dt) const;
  /// cos and sin of the three bodies' roll angles of q: {cos φ0, sin φ0, cos φ1, …}.
  using RollTrig = std::array<double, 6>;
  static RollTrig roll_trig(const MbVector& q);
  // forces() and wheel() with the roll angles' cos and sin of q already evaluated: run() shares
  // them between a step's observation and the next step's first stage (the same numbers).
  MbVector forces(const MbVector& q, const RollTrig& cs, const MbVector& v, double rail_acc,
                  double rail_az) const;
  MbWheel wheel(const MbVector& q, const RollTrig& cs, const MbVector& v, int s) const;

  MultibodyParameters p_;
  std::vector<VehicleParameter> prov_;
  std::string id_;
  MbVector m_{};
  MbVector q0_{};
  // lumped element constants
  double k2z_ = 0, c2z_ = 0, k2y_ = 0, c2y_ = 0, k1z_ = 0, c1z_ = 0, k1y_ = 0, c1y_ = 0;
  double kbs_ = 0, kar_ = 0, free2_ = 0, free1_ = 0;  // free lengths of the vertical springs
  double kc_ = 0, cc_ = 0, kf_ = 0, cf_ = 0, f22_ = 0, n0_wheel_ = 0, nwheels_ = 0;
  MbGeometry geo_{};
};

/// The vehicle file the model reads from the host's vehicles directory when a configuration names
/// none (the host names it in the editions it derives: basis.vehicle_file).
inline constexpr const char* kDefaultVehicleFile = "manchester-coach.yaml";

/// Parses config JSON: {"vehicle_file": path | "vehicle_yaml": text, <parameter>: number ...};
/// without a file, <vehicles_dir>/kDefaultVehicleFile is used (the host's vehicles directory,
/// runsafe/paths.hpp; empty: a file must be given).
std::unique_ptr<MultibodyModel> make_multibody_model(const std::string& config_json,
                                                     const std::string& vehicles_dir);

}  // namespace runsafe
