# Sinusoidal-wave SI limit of the 1999 standard reconstructed with the MULTIBODY car (runsafe
# vehicle-curve): at each T_eq the limit amplitude of a crest sinusoid of period T_eq from the
# model (25 mm wheel lift / 70 mm lateral), then the SI of that sinusoid, as the old method did.
# NOT the printed curve. Regenerate with:
#   runsafe vehicle-curve --duration 20 --ramp 2 --rel-tol 0.01 --edition-out provisions/rtri-1999-si-sinusoid-multibody.yaml --like provisions/rtri-1999-si-sinusoid.yaml --teq-min 0.1 --teq-max 2.5 --teq-step 0.05 --out docs/derived/rtri-1999-si-sinusoid-multibody-curve
schema: runsafe-edition/1
id: rtri-1999-si-sinusoid-multibody
title: "Sinusoidal-wave SI limit reconstructed with the multibody vehicle: limit sinusoid from the model, not the printed curve"
document: "Design Standards for Railway Structures and Commentary (Seismic Design)"
publisher: "Railway Technical Research Institute (RTRI)"
year: 1999
status: reconstructed
scope:
  levels: [L1]
  source: "Luo 2008 §4: the nomogram's response-SI curves are computed with the L1 design motions of each ground class; JSCE Proc. Earthquake Eng. vol. 28 p. 131: railway structures are checked for running safety during L1 earthquakes (L1地震時); no source found extends the check to L2"
basis:
  kind: standard
  vehicle: "multibody 1.1.0"
  vehicle_file: {path: "vehicles/manchester-coach.yaml", sha256: a5dc2cd14e14e6b191056bb7a0a68e1e92499e4dff78a4e72f06377b1d80db67}
  criterion: "25 mm wheel lift or 70 mm lateral wheel/rail displacement, whichever a crest sinusoid reaches at the lower amplitude"
plugin: {name: si-envelope, min_version: "1.0.0"}
index: SI
si_definition: {spectrum: PSV, damping: 0.05, t1_s: 0.1, t2_s: 2.5, step_s: 0.01,
                normalisation: per_range, rule: trapezoid}
structure: {damping: 0.05}
response: {input_filter: none, unit: cm/s}
combination: max
teq_range_s: [0.1, 2.5]
clauses:
  response: "Seismic Design (1999), clause not known: response SI of the structure crest (Luo 2008 §2.2)"
  limit: "Seismic Design (1999), clause not known: sinusoidal-wave SI limit (reconstructed, Luo 2008 §2.1 Eq. 2.4); here with the multibody car's limit sinusoid instead of Eq. 2.4"
  verdict: "Seismic Design (1999), clause not known: running safety holds if SI <= SI_L"
limit:
  teq_s: [0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95, 1, 1.05, 1.1, 1.15, 1.2, 1.25, 1.3, 1.35, 1.4, 1.45, 1.5, 1.55, 1.6, 1.65, 1.7, 1.75, 1.8, 1.85, 1.9, 1.95, 2, 2.05, 2.1, 2.15, 2.2, 2.25, 2.3, 2.35, 2.4, 2.45, 2.5]
  values: [18.7915, 45.2161, 138.737, 116.203, 79.9753, 64.6966, 78.642, 104.325, 157.397, 219.343, 294.481, 369.02, 451.202, 546.449, 547.085, 498.41, 442.606, 398.278, 363.499, 330.175, 302.553, 265.579, 251.48, 221.998, 200.516, 184.222, 169.915, 159.547, 150.463, 143.545, 132.84, 123.488, 116.133, 107.441, 99.8516, 92.5666, 84.9951, 78.3709, 72.0456, 68.4012, 68.6747, 71.9614, 76.9808, 82.3282, 86.6719, 90.1181, 91.4919, 90.7994, 87.4455]
  unit: cm/s
  interpolation: linear
  source: "reconstructed by runsafe vehicle-curve (engine 0.1.0): SI_L(T_eq) = SI of the steady sinusoid A(1/T_eq) sin(2 pi t/T_eq), A the multibody car's limit amplitude of a 20 s crest sinusoid (raised-cosine ramp 2 s) at frequency 1/T_eq; not the printed 1999 curve"
assumptions:
  - id: method-reconstruction
    text: "SI_L is the SI of the limit sinusoid of period T_eq at the crest (the old method as Luo 2008 describes it), the limit amplitude from the multibody car instead of Eq. 2.4; the printed 1999 curve was not available"
    alternatives: ["digitise the 1999 standard's limit line", "the Eq. 2.4 reconstruction (edition rtri-1999-si-sinusoid)"]
  - id: sinusoid-duration
    text: "the vehicle limit is found on a 20 s sinusoid with a 2 s raised-cosine ramp, from rest; the cycle count RTRI used was not found"
    alternatives: ["10 s", "a fixed number of cycles", "steady state"]
  - id: sinusoid-steady-state
    text: "the SI of the limit sinusoid uses the steady-state oscillator amplitudes"
    alternatives: ["the SI of the finite sinusoid the vehicle saw"]
  - id: vehicle-criterion
    text: "the limit amplitude is the lower of the 25 mm lift and the 70 mm lateral limits; a run in which the car overturns or leaves the rail first counts as reaching it (multibody (manchester-coach): planar car body + bogie + wheelset (y, z, roll each; bogies and wheelsets move alike), m = 44482 kg, total CG 1.44 m, b = 0.75 m, contact 3e+08 N/m per wheel, flange clearance 0.006 m, flange angle 70 deg, mu = 0.3, V = 27.8 m/s, criteria lift 0.025 m / lateral 0.07 m, RK4 step <= 0.002 s)"
    alternatives: ["the lift criterion alone", "a wheel-load or derailment-quotient criterion (not modelled)"]
  - id: combination
    text: "several design motions of a ground class combine by their maximum (conservative)"
    alternatives: ["mean of the design motions"]
provenance:
  command: "runsafe vehicle-curve --duration 20 --ramp 2 --rel-tol 0.01 --edition-out provisions/rtri-1999-si-sinusoid-multibody.yaml --like provisions/rtri-1999-si-sinusoid.yaml --teq-min 0.1 --teq-max 2.5 --teq-step 0.05 --out docs/derived/rtri-1999-si-sinusoid-multibody-curve"
  engine_version: "0.1.0"
  like_edition: "rtri-1999-si-sinusoid (rtri-1999-si-sinusoid.yaml, sha256 d3253c528cc708deff50bbcd279d6bc541e3d2729452810b72723ea401dbe98b)"
  vehicle_description: "multibody (manchester-coach): planar car body + bogie + wheelset (y, z, roll each; bogies and wheelsets move alike), m = 44482 kg, total CG 1.44 m, b = 0.75 m, contact 3e+08 N/m per wheel, flange clearance 0.006 m, flange angle 70 deg, mu = 0.3, V = 27.8 m/s, criteria lift 0.025 m / lateral 0.07 m, RK4 step <= 0.002 s"
  vehicle_param_car_body_mass: "32000 kg (sourced: Iwnicki 1998 via OV and TT (agree))"
  vehicle_param_car_body_roll_inertia: "56800 kg m2 (sourced: Iwnicki 1998 via OV)"
  vehicle_param_car_body_cg_height: "1.8 m (sourced: Iwnicki 1998 via OV only (low confidence); height above rail level)"
  vehicle_param_bogie_mass: "2615 kg (sourced: Iwnicki 1998 via OV and TT; per bogie)"
  vehicle_param_bogie_roll_inertia: "1722 kg m2 (sourced: Iwnicki 1998 via OV; per bogie)"
  vehicle_param_bogie_cg_height: "0.6 m (sourced: Iwnicki 1998 via OV)"
  vehicle_param_wheelset_mass: "1813 kg (sourced: Iwnicki 1998 via OV and TT; per wheelset)"
  vehicle_param_wheelset_roll_inertia: "1120 kg m2 (sourced: Iwnicki 1998 via OV; per wheelset)"
  vehicle_param_wheel_radius: "0.46 m (sourced: OV; also 460 mm in the CONTACT Manchester example)"
  vehicle_param_bogies: "2 - (sourced: bogie pivot spacing 19.0 m (OV, TT): a two-bogie coach)"
  vehicle_param_wheelsets_per_bogie: "2 - (sourced: bogie wheelbase 2.5 m (OV) / 2.56 m (TT): two-axle bogies)"
  vehicle_param_contact_half_span: "0.75 m (sourced: half the 1.5 m profile base (lateral distance of the contact points), OV)"
  vehicle_param_primary_vertical_stiffness: "1.22e+06 N/m (sourced: per axlebox; OV and UM (TT: 1.2e6 per wheel x2 for 2-D))"
  vehicle_param_primary_vertical_damping: "4000 N s/m (sourced: per axlebox; OV, TT, UM)"
  vehicle_param_primary_lateral_stiffness: "3.884e+06 N/m (sourced: per axlebox; OV)"
  vehicle_param_primary_lateral_damping: "2000 N s/m (sourced: per axlebox; OV only (low confidence))"
  vehicle_param_primary_semi_span: "1 m (sourced: OV suspension_base = 2.0 m)"
  vehicle_param_primary_top_height: "1 m (sourced: OV: primary spring top end above rail)"
  vehicle_param_primary_bottom_height: "0.46 m (sourced: OV: primary spring bottom end above rail (axle height))"
  vehicle_param_primary_lateral_height: "0.46 m (sourced: OV applies the lateral primary force at axle height)"
  vehicle_param_secondary_vertical_stiffness: "430000 N/m (sourced: per side per bogie; OV (TT: 430e3 x2 for 2-D))"
  vehicle_param_secondary_vertical_damping: "20000 N s/m (sourced: per side per bogie; OV, TT)"
  vehicle_param_secondary_lateral_stiffness: "160000 N/m (sourced: per side per bogie; OV (longitudinal = lateral))"
  vehicle_param_secondary_lateral_damping: "32000 N s/m (sourced: per side per bogie; OV only (low confidence))"
  vehicle_param_secondary_semi_span: "1 m (sourced: OV ss_suspension_base = 2.0 m)"
  vehicle_param_secondary_top_height: "1.15 m (sourced: OV: secondary spring end on the car body, above rail)"
  vehicle_param_secondary_bottom_height: "0.525 m (sourced: OV: secondary spring end on the bogie, above rail)"
  vehicle_param_secondary_lateral_height: "0.525 m (sourced: OV applies the lateral secondary force at 0.525 m)"
  vehicle_param_bump_stop_clearance: "0.04 m (assumption: lateral car-body/bogie bump stop clearance: not in the Manchester set (not found); an order of magnitude, not a sourced value)"
  vehicle_param_bump_stop_stiffness: "5e+06 N/m (assumption: per bogie, linear beyond the clearance: not in the Manchester set (not found))"
  vehicle_param_contact_stiffness: "3e+08 N/m (assumption: linear normal wheel/rail stiffness per wheel, a tensionless penalty spring as in Dinh et al. (summarised in Nonlinear Dyn. 2016); below a linearised Hertz contact (about 1e9 N/m at 55 kN with Zhai's constant, unverified) to allow a 2 ms step: with 1e9 N/m and a 1 ms step the sinusoidal limit amplitudes at 0.3-4 Hz moved by up to 1.5 % (lift) and 3.2 % (lateral) with the vertical flange wall (docs/vehicle-models.md 5.7))"
  vehicle_param_contact_damping_ratio: "0.1 - (assumption: normal contact damping c = 2 zeta sqrt(k m/2) per wheel (m: wheelset mass); no published value for the coach)"
  vehicle_param_tread_conicity: "0.05 - (assumption: straight conical tread of slope 1:20; the benchmark's S1002/UIC60 profiles are not modelled)"
  vehicle_param_tread_outer_width: "0.065 m (assumption: tread extent outward of the tape circle: the CONTACT Manchester example puts the flange back 70 mm from the tape circle; a 135 mm wheel width (unverified) leaves 65 mm)"
  vehicle_param_flange_clearance: "0.006 m (assumption: lateral play to flange contact inferred from the CONTACT Manchester example (two-point contact starts at 6.0-6.5 mm); nominal (1435-1360-2x32.5)/2 = 5 mm with an unverified flange thickness)"
  vehicle_param_flange_height: "0.028 m (assumption: S1002 flange height (unverified recollection); the flange is a vertical wall in the wheel frame (Miura et al., JSCE 1997, vertical wheel flanges))"
  vehicle_param_flange_angle: "70 deg (assumption: angle of the flange face to the horizontal, a straight face from the flange root down to the tip on which the wheel can climb (Nadal's limit Q/P = (tan 70 - 0.3)/(1 + 0.3 tan 70) = 1.34 at mu 0.3): the S1002 profile's flange angle is about 70 deg (recollection, unverified); APTA PR-M-S-015-06 (2007, rev. 2022) requires at least 72 deg for US passenger wheels to resist low-speed flange climb)"
  vehicle_param_flange_attack_angle: "0.01 rad (assumption: angle of attack of the flanging wheel, not modelled by the planar car (no yaw): its lateral creepage psi, resolved along the flange face (psi cos delta), drives the flange friction up the face, the worst case Nadal's criterion assumes; 10 mrad saturates it (f22 psi cos 70 = 3.4e4 N per wheel against mu N = 3e4 N at a flange load of 1e5 N), so the wheel climbs at Nadal's Q/P)"
  vehicle_param_flange_stiffness: "3e+08 N/m (assumption: lateral flange/rail contact stiffness per wheel, taken equal to the tread contact stiffness)"
  vehicle_param_creep_coefficient: "1e+07 N (assumption: Kalker linear theory lateral coefficient f22 = G c^2 C22 at the static wheel load: G = 82 GPa (CONTACT Manchester example), C22 = 3.67 (Kalker's table at a/b = 1, nu = 0.25, via OpenVSD), c^2 = 3.4e-5 m2 from a circular Hertz contact (E = 207 GPa, nu = 0.27 per OpenVSD, effective radius sqrt(0.46 x 0.30 m) with an unverified 300 mm rail head radius) -> 1.03e7 N, kept constant (the growth of the contact area with the load is neglected; the force saturates at mu N))"
  vehicle_param_friction_coefficient: "0.3 - (sourced: Coulomb saturation of the creep force: mu = 0.3 in the CONTACT Manchester example and the OpenVSD defaults)"
  vehicle_param_running_speed: "27.8 m/s (assumption: running speed V in the creepage (slip velocity / V); 100 km/h, a round value (Luo 2008 does not state one))"
  vehicle_param_lift_limit: "0.025 m (sourced: Luo 2008 §3.3: 25 mm vertical wheel/rail displacement)"
  vehicle_param_lateral_limit: "0.07 m (sourced: Luo 2008 §3.2 and Fig. 4: +-70 mm lateral wheel tread centre/rail displacement)"
  vehicle_param_derailment_quotient_limit: "0 - (assumption: 0: the derailment quotient Q/P of each wheel is reported but is not a criterion, as in the paper (Luo 2008 uses the 25 mm lift and 70 mm lateral criteria); a derivation or edition sets it with --vehicle-config '{\"derailment_quotient_limit\": X}')"
  vehicle_param_unloading_limit: "0 - (assumption: 0: the wheel unloading dP/P = (P0 - P)/P0 of each wheel is reported but is not a criterion (Luo 2008 uses lift and lateral displacement); no sourced limit was found)"
  vehicle_param_gravity: "9.80665 m/s2 (sourced: standard gravity)"
  vehicle_param_max_step: "0.002 s (numerical: largest RK4 step; the criteria change by < 0.5 % from 2 ms to 0.125 ms (test \"the peaks converge with the step\", docs/vehicle-models.md))"
  vehicle_param_total_cg_height: "1.44026 m (derived: mass-weighted CG height of car body, bogies and wheelsets at static equilibrium)"
  vehicle_param_static_wheel_load: "54527.4 N (derived: vertical load per wheel at rest: total weight / (2 x wheels per side))"
  vehicle_param_rigid_onset_acceleration: "5.10669 m/s2 (derived: g b / h_total: lift-off of a rigid car with the same geometry (not a quiet bound for this model, which responds at any amplitude))"
  limit_amplitude_mps2: "60.016, 54.872, 97.29, 53.852, 26.535, 16.222, 15.496, 16.64, 20.8, 24.47, 28.167, 30.658, 32.922, 35.352, 31.644, 25.964, 20.902, 17.15, 14.348, 12.004, 10.175, 8.2957, 7.3231, 6.0475, 5.1264, 4.4336, 3.8606, 3.4316, 3.0716, 2.7884, 2.4615, 2.188, 1.9723, 1.7532, 1.5693, 1.4046, 1.2486, 1.1176, 1.0004, 0.92789, 0.91361, 0.94308, 0.99929, 1.0659, 1.1294, 1.1968, 1.2597, 1.326, 1.3867"
  governing_criterion: "0.1:wheel_lift, 0.15:wheel_lift, 0.2:wheel_lift, 0.25:wheel_lift, 0.3:wheel_lift, 0.35:wheel_lift, 0.4:wheel_lift, 0.45:wheel_lift, 0.5:wheel_lift, 0.55:wheel_lift, 0.6:wheel_lift, 0.65:wheel_lift, 0.7:wheel_lift, 0.75:wheel_lift, 0.8:wheel_lift, 0.85:wheel_lift, 0.9:wheel_lift, 0.95:wheel_lift, 1:wheel_lift, 1.05:wheel_lift, 1.1:wheel_lift, 1.15:wheel_lift, 1.2:wheel_lift, 1.25:wheel_lift, 1.3:wheel_lift, 1.35:wheel_lift, 1.4:wheel_lift, 1.45:wheel_lift, 1.5:wheel_lift, 1.55:wheel_lift, 1.6:wheel_lift, 1.65:wheel_lift, 1.7:wheel_lift, 1.75:wheel_lift, 1.8:wheel_lift, 1.85:wheel_lift, 1.9:wheel_lift, 1.95:wheel_lift, 2:wheel_lift, 2.05:wheel_lift, 2.1:wheel_lift, 2.15:wheel_lift, 2.2:wheel_lift, 2.25:wheel_lift, 2.3:wheel_lift, 2.35:wheel_lift, 2.4:wheel_lift, 2.45:wheel_lift, 2.5:wheel_lift"
  vehicle_simulations: "710"
