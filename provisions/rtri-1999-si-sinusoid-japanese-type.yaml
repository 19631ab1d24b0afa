# Sinusoidal-wave SI limit of the 1999 standard reconstructed with the MULTIBODY car (runsafe
# vehicle-curve): at each T_eq the limit amplitude of a crest sinusoid of period T_eq from the
# model (25 mm wheel lift / 70 mm lateral), then the SI of that sinusoid, as the old method did.
# The car: vehicles/shinkansen-200-type.yaml ("Japanese-type (Shinkansen 200-series-like) car, cross-section: calibrated to published behaviour, not a manufacturer's data").
# NOT the printed curve. Regenerate with:
#   runsafe vehicle-curve --vehicle-config '{"vehicle_file": "vehicles/shinkansen-200-type.yaml"}' --duration 20 --ramp 2 --rel-tol 0.01 --edition-out provisions/rtri-1999-si-sinusoid-japanese-type.yaml --like provisions/rtri-1999-si-sinusoid.yaml --title "Sinusoidal-wave SI limit reconstructed with the multibody vehicle, Japanese-type car (vehicles/shinkansen-200-type.yaml: calibrated to published behaviour, not a manufacturer's data; it misses the published derailment target of about >= 0.7 Hz and >= 10 cm, reaching 25 mm lift at 2.8-9.3 cm between 0.77 and 1.5 Hz): limit sinusoid from the model, not the printed curve" --teq-min 0.1 --teq-max 2.5 --teq-step 0.05 --out docs/derived/rtri-1999-si-sinusoid-japanese-type-curve
schema: runsafe-edition/1
id: rtri-1999-si-sinusoid-japanese-type
title: "Sinusoidal-wave SI limit reconstructed with the multibody vehicle, Japanese-type car (vehicles/shinkansen-200-type.yaml: calibrated to published behaviour, not a manufacturer's data; it misses the published derailment target of about >= 0.7 Hz and >= 10 cm, reaching 25 mm lift at 2.8-9.3 cm between 0.77 and 1.5 Hz): limit sinusoid from the model, not the printed curve"
document: "Design Standards for Railway Structures and Commentary (Seismic Design)"
publisher: "Railway Technical Research Institute (RTRI)"
year: 1999
status: reconstructed
scope:
  levels: [L1]
  source: "Luo 2008 §4: the nomogram's response-SI curves are computed with the L1 design motions of each ground class; JSCE Proc. Earthquake Eng. vol. 28 p. 131: railway structures are checked for running safety during L1 earthquakes (L1地震時); no source found extends the check to L2"
basis:
  kind: standard
  vehicle: "multibody 1.1.0 (shinkansen-200-type)"
  vehicle_file: {path: "vehicles/shinkansen-200-type.yaml", sha256: 517ae9b3a26decd389a08b9b7393ca7a987c623ba11c7e6fd79ff035ba8dcd65}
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
  limit: "Seismic Design (1999), clause not known: sinusoidal-wave SI limit (reconstructed, Luo 2008 §2.1 Eq. 2.4); here with the multibody car's (shinkansen-200-type) limit sinusoid instead of Eq. 2.4"
  verdict: "Seismic Design (1999), clause not known: running safety holds if SI <= SI_L"
limit:
  teq_s: [0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95, 1, 1.05, 1.1, 1.15, 1.2, 1.25, 1.3, 1.35, 1.4, 1.45, 1.5, 1.55, 1.6, 1.65, 1.7, 1.75, 1.8, 1.85, 1.9, 1.95, 2, 2.05, 2.1, 2.15, 2.2, 2.25, 2.3, 2.35, 2.4, 2.45, 2.5]
  values: [25.073, 61.6518, 233.151, 236.125, 119.249, 60.8312, 49.5421, 57.603, 66.9115, 74.052, 79.5353, 96.3889, 103.297, 91.0667, 79.0162, 69.6423, 56.5948, 49.2686, 41.3825, 32.6302, 27.1577, 27.3189, 36.0669, 46.0354, 55.2699, 64.7868, 72.237, 79.2806, 88.5072, 97.9092, 106.64, 114.384, 124.796, 137.63, 146.561, 156.687, 168.16, 178.813, 188.353, 202.943, 220.734, 215.647, 200.483, 218.785, 233.42, 230.49, 220.58, 207.965, 193.945]
  unit: cm/s
  interpolation: linear
  source: "reconstructed by runsafe vehicle-curve (engine 0.1.0): SI_L(T_eq) = SI of the steady sinusoid A(1/T_eq) sin(2 pi t/T_eq), A the multibody car's (shinkansen-200-type) limit amplitude of a 20 s crest sinusoid (raised-cosine ramp 2 s) at frequency 1/T_eq; not the printed 1999 curve"
assumptions:
  - id: method-reconstruction
    text: "SI_L is the SI of the limit sinusoid of period T_eq at the crest (the old method as Luo 2008 describes it), the limit amplitude from the multibody car (shinkansen-200-type) instead of Eq. 2.4; the printed 1999 curve was not available"
    alternatives: ["digitise the 1999 standard's limit line", "the Eq. 2.4 reconstruction (edition rtri-1999-si-sinusoid)"]
  - id: sinusoid-duration
    text: "the vehicle limit is found on a 20 s sinusoid with a 2 s raised-cosine ramp, from rest; the cycle count RTRI used was not found"
    alternatives: ["10 s", "a fixed number of cycles", "steady state"]
  - id: sinusoid-steady-state
    text: "the SI of the limit sinusoid uses the steady-state oscillator amplitudes"
    alternatives: ["the SI of the finite sinusoid the vehicle saw"]
  - id: vehicle-criterion
    text: "the limit amplitude is the lower of the 25 mm lift and the 70 mm lateral limits; a run in which the car overturns or leaves the rail first counts as reaching it (multibody (shinkansen-200-type): planar car body + bogie + wheelset (y, z, roll each; bogies and wheelsets move alike), m = 58000 kg, total CG 1.372 m, b = 0.75 m, contact 3e+08 N/m per wheel, flange clearance 0.006 m, flange angle 70 deg, mu = 0.3, V = 66.7 m/s, criteria lift 0.025 m / lateral 0.07 m, RK4 step <= 0.002 s)"
    alternatives: ["the lift criterion alone", "a wheel-load or derailment-quotient criterion (not modelled)"]
  - id: combination
    text: "several design motions of a ground class combine by their maximum (conservative)"
    alternatives: ["mean of the design motions"]
provenance:
  command: "runsafe vehicle-curve --vehicle-config '{\"vehicle_file\": \"vehicles/shinkansen-200-type.yaml\"}' --duration 20 --ramp 2 --rel-tol 0.01 --edition-out provisions/rtri-1999-si-sinusoid-japanese-type.yaml --like provisions/rtri-1999-si-sinusoid.yaml --title \"Sinusoidal-wave SI limit reconstructed with the multibody vehicle, Japanese-type car (vehicles/shinkansen-200-type.yaml: calibrated to published behaviour, not a manufacturer's data; it misses the published derailment target of about >= 0.7 Hz and >= 10 cm, reaching 25 mm lift at 2.8-9.3 cm between 0.77 and 1.5 Hz): limit sinusoid from the model, not the printed curve\" --teq-min 0.1 --teq-max 2.5 --teq-step 0.05 --out docs/derived/rtri-1999-si-sinusoid-japanese-type-curve"
  engine_version: "0.1.0"
  like_edition: "rtri-1999-si-sinusoid (rtri-1999-si-sinusoid.yaml, sha256 d3253c528cc708deff50bbcd279d6bc541e3d2729452810b72723ea401dbe98b)"
  vehicle_description: "multibody (shinkansen-200-type): planar car body + bogie + wheelset (y, z, roll each; bogies and wheelsets move alike), m = 58000 kg, total CG 1.372 m, b = 0.75 m, contact 3e+08 N/m per wheel, flange clearance 0.006 m, flange angle 70 deg, mu = 0.3, V = 66.7 m/s, criteria lift 0.025 m / lateral 0.07 m, RK4 step <= 0.002 s"
  vehicle_param_car_body_mass: "42000 kg (derived: 58 t per car (Shinkansen 200 series: 697 t per 12-car set, Japanese Wikipedia mirror, medium) minus 2 bogie frames (2 x 3200 kg) and 4 wheelsets (4 x 2400 kg) below)"
  vehicle_param_car_body_roll_inertia: "78000 kg m2 (assumption: uniform box of the car body mass, 3.38 m wide (sourced width) and 3.3 m high (height 4.47 m above rail less a floor at about 1.2 m): m (w^2 + H^2)/12 = 42000 x 1.86)"
  vehicle_param_car_body_cg_height: "1.7 m (assumption: car-body CG above rail: the ICE-type cars of Set B (derived 1.70 m from the table's offsets); not public for a Shinkansen car)"
  vehicle_param_bogie_mass: "3200 kg (assumption: per bogie: ICE power car of Set B (SCHM 2024 Table 2) as a stand-in for DT201)"
  vehicle_param_bogie_roll_inertia: "3200 kg m2 (assumption: per bogie: ICE power car of Set B)"
  vehicle_param_bogie_cg_height: "0.6 m (assumption: ICE cars of Set B (derived 0.60 m))"
  vehicle_param_wheelset_mass: "2400 kg (assumption: per wheelset: ICE cars of Set B)"
  vehicle_param_wheelset_roll_inertia: "1200 kg m2 (assumption: per wheelset: ICE power car of Set B)"
  vehicle_param_wheel_radius: "0.455 m (assumption: 910 mm new wheel diameter (recollection, unverified))"
  vehicle_param_bogies: "2 - (sourced: a two-bogie car (200 series, DT201 bogies))"
  vehicle_param_wheelsets_per_bogie: "2 - (sourced: two-axle bogies (DT201))"
  vehicle_param_contact_half_span: "0.75 m (sourced: standard gauge 1435 mm: half the contact-point span (the same value as the Manchester coach: half the 1.5 m profile base, OV))"
  vehicle_param_primary_vertical_stiffness: "1.04e+06 N/m (assumption: per axlebox: ICE power car of Set B (per side))"
  vehicle_param_primary_vertical_damping: "5000 N s/m (assumption: per axlebox: ICE cars of Set B)"
  vehicle_param_primary_lateral_stiffness: "3e+06 N/m (assumption: per axlebox: ICE power car of Set B)"
  vehicle_param_primary_lateral_damping: "0 N s/m (assumption: ICE cars of Set B give none)"
  vehicle_param_primary_semi_span: "1 m (assumption: 2a = 2.0 m in Set B)"
  vehicle_param_primary_top_height: "1 m (assumption: as the Manchester coach (the Set B offsets fix only the CGs))"
  vehicle_param_primary_bottom_height: "0.455 m (assumption: axle height (the wheel radius))"
  vehicle_param_primary_lateral_height: "0.455 m (assumption: lateral primary force at axle height, as for the coach)"
  vehicle_param_secondary_vertical_stiffness: "400000 N/m (assumption: per side per bogie: air spring, ICE power car of Set B)"
  vehicle_param_secondary_vertical_damping: "6000 N s/m (assumption: per side per bogie: ICE cars of Set B (table value))"
  vehicle_param_secondary_lateral_stiffness: "240000 N/m (assumption: per side per bogie: ICE power car of Set B (table value))"
  vehicle_param_secondary_lateral_damping: "30000 N s/m (assumption: per side per bogie: ICE power car of Set B)"
  vehicle_param_secondary_semi_span: "0.95 m (assumption: 2b = 1.9 m in Set B)"
  vehicle_param_secondary_top_height: "1.05 m (assumption: air-spring top, car-body side: the Set B secondary plane at 0.90 m plus half an air spring of 0.3 m)"
  vehicle_param_secondary_bottom_height: "0.75 m (assumption: air-spring bottom, bogie side)"
  vehicle_param_secondary_lateral_height: "0.9 m (assumption: the Set B secondary plane (1.70 - 0.8 m))"
  vehicle_param_bump_stop_clearance: "0.03 m (assumption: air-spring lateral stop clearance (not public))"
  vehicle_param_bump_stop_stiffness: "5e+06 N/m (assumption: per bogie, linear beyond the clearance (not public))"
  vehicle_param_anti_roll_stiffness: "4e+07 N m/rad (assumption: FITTED (the one calibrated parameter), per bogie: the smallest of 0, 2e6, 5e6, 1e7, 2e7, 4e7 N m/rad at which the lift-limit minimum of the sinusoidal curve (runsafe vehicle-curve --f-min 0.6 --f-max 1.2 --points 13, 0.05 Hz grid) reaches the published rocking minimum near 0.9 Hz (Miura et al. 1997): 0.80, 0.85, 0.85, 0.90 Hz for 5e6 ... 4e7; residual 0.00 Hz at the grid resolution. 4e7 is about ten times a usual anti-roll bar: the fit makes the bar nearly rigid, so the other unsourced values (CG height, lateral suspension) probably carry the real difference (docs/vehicle-models.md 5.9))"
  vehicle_param_contact_stiffness: "3e+08 N/m (assumption: linear normal wheel/rail stiffness per wheel, a tensionless penalty spring as in Dinh et al. (summarised in Nonlinear Dyn. 2016); below a linearised Hertz contact (about 1e9 N/m at 55 kN with Zhai's constant, unverified) to allow a 2 ms step: with 1e9 N/m and a 1 ms step the sinusoidal limit amplitudes at 0.3-4 Hz moved by up to 1.5 % (lift) and 3.2 % (lateral) with the vertical flange wall (docs/vehicle-models.md 5.7))"
  vehicle_param_contact_damping_ratio: "0.1 - (assumption: normal contact damping c = 2 zeta sqrt(k m/2) per wheel (m: wheelset mass); no published value for the coach)"
  vehicle_param_tread_conicity: "0.025 - (assumption: straight conical tread 1:40 (the Shinkansen tread, recollection, unverified))"
  vehicle_param_tread_outer_width: "0.065 m (assumption: tread extent outward of the tape circle: the CONTACT Manchester example puts the flange back 70 mm from the tape circle; a 135 mm wheel width (unverified) leaves 65 mm)"
  vehicle_param_flange_clearance: "0.006 m (assumption: lateral play to flange contact inferred from the CONTACT Manchester example (two-point contact starts at 6.0-6.5 mm); nominal (1435-1360-2x32.5)/2 = 5 mm with an unverified flange thickness)"
  vehicle_param_flange_height: "0.028 m (assumption: S1002 flange height (unverified recollection); the flange is a vertical wall in the wheel frame (Miura et al., JSCE 1997, vertical wheel flanges))"
  vehicle_param_flange_angle: "70 deg (assumption: angle of the flange face to the horizontal, a straight face from the flange root down to the tip on which the wheel can climb (Nadal's limit Q/P = (tan 70 - 0.3)/(1 + 0.3 tan 70) = 1.34 at mu 0.3): the S1002 profile's flange angle is about 70 deg (recollection, unverified); APTA PR-M-S-015-06 (2007, rev. 2022) requires at least 72 deg for US passenger wheels to resist low-speed flange climb)"
  vehicle_param_flange_attack_angle: "0.01 rad (assumption: angle of attack of the flanging wheel, not modelled by the planar car (no yaw): its lateral creepage psi, resolved along the flange face (psi cos delta), drives the flange friction up the face, the worst case Nadal's criterion assumes; 10 mrad saturates it (f22 psi cos 70 = 3.4e4 N per wheel against mu N = 3e4 N at a flange load of 1e5 N), so the wheel climbs at Nadal's Q/P)"
  vehicle_param_flange_stiffness: "3e+08 N/m (assumption: lateral flange/rail contact stiffness per wheel, taken equal to the tread contact stiffness)"
  vehicle_param_creep_coefficient: "1e+07 N (assumption: Kalker linear theory lateral coefficient f22 = G c^2 C22 at the static wheel load: G = 82 GPa (CONTACT Manchester example), C22 = 3.67 (Kalker's table at a/b = 1, nu = 0.25, via OpenVSD), c^2 = 3.4e-5 m2 from a circular Hertz contact (E = 207 GPa, nu = 0.27 per OpenVSD, effective radius sqrt(0.46 x 0.30 m) with an unverified 300 mm rail head radius) -> 1.03e7 N, kept constant (the growth of the contact area with the load is neglected; the force saturates at mu N))"
  vehicle_param_friction_coefficient: "0.3 - (sourced: Coulomb saturation of the creep force: mu = 0.3 in the CONTACT Manchester example and the OpenVSD defaults)"
  vehicle_param_running_speed: "66.7 m/s (assumption: 240 km/h, the 200 series' top service speed (recollection, unverified), in the creepage)"
  vehicle_param_lift_limit: "0.025 m (sourced: Luo 2008 §3.3: 25 mm vertical wheel/rail displacement)"
  vehicle_param_lateral_limit: "0.07 m (sourced: Luo 2008 §3.2 and Fig. 4: +-70 mm lateral wheel tread centre/rail displacement)"
  vehicle_param_derailment_quotient_limit: "0 - (assumption: 0: the derailment quotient Q/P of each wheel is reported but is not a criterion, as in the paper (Luo 2008 uses the 25 mm lift and 70 mm lateral criteria); a derivation or edition sets it with --vehicle-config '{\"derailment_quotient_limit\": X}')"
  vehicle_param_unloading_limit: "0 - (assumption: 0: the wheel unloading dP/P = (P0 - P)/P0 of each wheel is reported but is not a criterion (Luo 2008 uses lift and lateral displacement); no sourced limit was found)"
  vehicle_param_gravity: "9.80665 m/s2 (sourced: standard gravity)"
  vehicle_param_max_step: "0.002 s (numerical: largest RK4 step; the criteria change by < 0.5 % from 2 ms to 0.125 ms (test \"the peaks converge with the step\", docs/vehicle-models.md))"
  vehicle_param_total_cg_height: "1.37231 m (derived: mass-weighted CG height of car body, bogies and wheelsets at static equilibrium)"
  vehicle_param_static_wheel_load: "71098.2 N (derived: vertical load per wheel at rest: total weight / (2 x wheels per side))"
  vehicle_param_rigid_onset_acceleration: "5.35955 m/s2 (derived: g b / h_total: lift-off of a rigid car with the same geometry (not a quiet bound for this model, which responds at any amplitude))"
  limit_amplitude_mps2: "80.078, 74.817, 163.5, 109.43, 39.566, 15.253, 9.762, 9.1877, 8.8423, 8.2614, 7.6077, 8.0081, 7.537, 5.8915, 4.5704, 3.628, 2.6727, 2.1216, 1.6335, 1.1863, 0.91335, 0.85335, 1.0503, 1.2541, 1.413, 1.5592, 1.6413, 1.7052, 1.8068, 1.9019, 1.976, 2.0267, 2.1194, 2.2458, 2.3033, 2.3776, 2.4703, 2.55, 2.6153, 2.753, 2.9365, 2.8261, 2.6025, 2.8326, 3.0418, 3.0609, 3.0372, 3.0372, 3.0756"
  governing_criterion: "0.1:wheel_lift, 0.15:wheel_lift, 0.2:wheel_lift, 0.25:wheel_lift, 0.3:wheel_lift, 0.35:wheel_lift, 0.4:wheel_lift, 0.45:wheel_lift, 0.5:wheel_lift, 0.55:wheel_lift, 0.6:wheel_lift, 0.65:wheel_lift, 0.7:wheel_lift, 0.75:wheel_lift, 0.8:wheel_lift, 0.85:wheel_lift, 0.9:wheel_lift, 0.95:wheel_lift, 1:wheel_lift, 1.05:wheel_lift, 1.1:wheel_lift, 1.15:wheel_lift, 1.2:wheel_lift, 1.25:wheel_lift, 1.3:wheel_lift, 1.35:wheel_lift, 1.4:wheel_lift, 1.45:wheel_lift, 1.5:wheel_lift, 1.55:wheel_lift, 1.6:wheel_lift, 1.65:wheel_lift, 1.7:wheel_lift, 1.75:wheel_lift, 1.8:wheel_lift, 1.85:wheel_lift, 1.9:wheel_lift, 1.95:wheel_lift, 2:wheel_lift, 2.05:wheel_lift, 2.1:wheel_lift, 2.15:wheel_lift, 2.2:wheel_lift, 2.25:wheel_lift, 2.3:wheel_lift, 2.35:wheel_lift, 2.4:wheel_lift, 2.45:wheel_lift, 2.5:wheel_lift"
  vehicle_simulations: "725"
