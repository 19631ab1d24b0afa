#pragma once
/// \file rigid_rocking.hpp  The paper's simplified vehicle model (Luo 2008, Eq. 2.1): a rigid car
/// body that stays on the rails until the lateral rail acceleration exceeds g·tan α*, then rocks
/// about one wheel–rail contact point (O for φ > 0, O′ for φ < 0), switching pivots at φ = 0 with
/// an impact loss. Wheel lift = 2b·sin|φ|; overturning at |φ| ≥ α*. See docs/vehicle-models.md.
#include <string>
#include <vector>

#include "runsafe/vehicle_api.hpp"

namespace runsafe {

/// Inputs of the rigid-rocking model. Defaults: see docs/vehicle-models.md §Parameters (h_g and
/// the car-body box are assumptions, the 1.25 factor and 25 mm limit are the paper's).
struct RigidRockingParameters {
  double hg_m = 1.5;           ///< CG height above rail level [m] (assumption)
  double hg_factor = 1.25;     ///< effective-height factor h_g*/h_g (paper: 1.20–1.25)
  double b_m = 0.75;           ///< half span of the contact points [m] (standard gauge)
  double body_width_m = 3.4;   ///< width of the uniform box giving I_C (assumption)
  double body_height_m = 3.0;  ///< height of that box (assumption)
  bool inertia_about_pivot = true;  ///< I in Eq. 2.1 about O (rigid-body) or about C (paper text)
  double p_rad_s = 0.0;        ///< > 0: use this p = √(MgR*/I) instead of the box
  double restitution = -1.0;   ///< φ̇⁺/φ̇⁻ at a pivot switch; < 0: angular-momentum value
  double lift_limit_m = 0.025; ///< wheel-lift limit [m] (paper §3.3: 25 mm vertical)
  bool linearised = false;     ///< small-angle Eq. 2.2/2.3 instead of Eq. 2.1 (verification)
  double alpha_rad = 0.0;      ///< > 0: use this α* instead of atan(b/h_g*) (verification)
  double max_step_s = 5e-4;    ///< largest integration step [s] (steps align with samples)
  double rest_velocity = 1e-5; ///< |φ̇| [rad/s] below which a landing ends the rocking
  double gravity = 9.80665;    ///< g [m/s²]
};

/// Parses a JSON object of overrides (keys = RigidRockingParameters names without the unit
/// suffix where listed in parameters()); throws std::invalid_argument naming the key.
RigidRockingParameters parse_rigid_rocking_config(const std::string& config_json);

/// The rigid-rocking vehicle model. Immutable; simulate() is thread-safe.
class RigidRockingModel final : public VehicleModel {
 public:
  /// Validates and derives α*, R*, p and the restitution; throws std::invalid_argument.
  explicit RigidRockingModel(RigidRockingParameters params = {});

  std::string name() const override { return "rigid-rocking"; }
  std::string describe() const override;
  std::vector<VehicleParameter> parameters() const override;
  VehicleResult simulate(const RailMotion& rail, const VehicleRunOptions& options) const override;

  const RigidRockingParameters& input() const noexcept { return in_; }
  double alpha() const noexcept { return alpha_; }      ///< α* [rad]
  double radius() const noexcept { return radius_; }    ///< R* [m]
  double p() const noexcept { return p_; }              ///< p [rad/s]
  double restitution() const noexcept { return e_; }    ///< φ̇⁺/φ̇⁻
  /// Rail acceleration at which rocking starts: g·tan α* (g·α* when linearised) [m/s²].
  double onset_acceleration() const noexcept { return onset_; }
  /// Rocking angle at which the wheel lift reaches its limit [rad].
  double lift_limit_angle() const noexcept { return phi_lift_; }

 private:
  RigidRockingParameters in_;
  double hstar_ = 0, alpha_ = 0, radius_ = 0, p_ = 0, e_ = 0, onset_ = 0, phi_lift_ = 0;
  double rg2_c_ = 0, inertia_ = 0;  // radius of gyration² about C and I/M used in Eq. 2.1 [m²]
};

}  // namespace runsafe
