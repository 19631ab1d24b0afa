# SI_L derived by `runsafe derive` — a curve computed by this engine with the multibody vehicle
# model and the motion set paper11, NOT the curve printed in the standard (whose numbers were
# not available). A smooth design curve under the envelope (minimum over the motions) at each T_eq.
# The car: vehicles/shinkansen-200-type.yaml ("Japanese-type (Shinkansen 200-series-like) car, cross-section: calibrated to published behaviour, not a manufacturer's data").
# Regenerate with:
#   runsafe derive --motions motion_sets/paper11.yaml --vehicle multibody --vehicle-config '{"vehicle_file": "vehicles/shinkansen-200-type.yaml"}' --index si --out provisions/rtri-2006-si-design-japanese-type.yaml --id rtri-2006-si-design-japanese-type --title "SI_L design curve (smooth, under the envelope; 2006 Displacement Limits method) derived by runsafe: multibody vehicle, Japanese-type car (vehicles/shinkansen-200-type.yaml: calibrated to published behaviour, not a manufacturer's data; it misses the published derailment target of about >= 0.7 Hz and >= 10 cm, reaching 25 mm lift at 2.8-9.3 cm between 0.77 and 1.5 Hz), motion set paper11 - not the printed curve" --csv docs/derived/rtri-2006-si-design-japanese-type.csv --report docs/derived/rtri-2006-si-design-japanese-type-report.md --sensitivity docs/derived/sensitivity-japanese-type.md --teq-min 0.1 --teq-max 2.5 --teq-step 0.05 --search-max-jump 3 --search-rel-tol 0.002 --curve design --search-probes 1.05,1.2
schema: runsafe-edition/1
id: rtri-2006-si-design-japanese-type
title: "SI_L design curve (smooth, under the envelope; 2006 Displacement Limits method) derived by runsafe: multibody vehicle, Japanese-type car (vehicles/shinkansen-200-type.yaml: calibrated to published behaviour, not a manufacturer's data; it misses the published derailment target of about >= 0.7 Hz and >= 10 cm, reaching 25 mm lift at 2.8-9.3 cm between 0.77 and 1.5 Hz), motion set paper11 - not the printed curve"
document: "Design Standards for Railway Structures and Commentary (Displacement Limits)"
publisher: "Railway Technical Research Institute (RTRI)"
year: 2006
status: derived
scope:
  levels: [L1]
  source: "Luo 2008 §4: the nomogram's response-SI curves are computed with the L1 design motions of each ground class; JSCE Proc. Earthquake Eng. vol. 28 p. 131: railway structures are checked for running safety during L1 earthquakes (L1地震時); no source found extends the check to L2"
basis:
  kind: standard
  vehicle: "multibody 1.1.0 (shinkansen-200-type)"
  vehicle_file: {path: "vehicles/shinkansen-200-type.yaml", sha256: 517ae9b3a26decd389a08b9b7393ca7a987c623ba11c7e6fd79ff035ba8dcd65}
  criterion: "the vehicle model's governing criterion (see the assumption vehicle-criterion)"
plugin: {name: si-envelope, min_version: "1.0.0"}
index: SI
si_definition: {spectrum: PSV, damping: 0.05, t1_s: 0.1, t2_s: 2.5, step_s: 0.01,
                normalisation: per_range, rule: trapezoid}
structure: {damping: 0.05}
response: {input_filter: none, unit: cm/s}
combination: max
teq_range_s: [0.1, 2.5]
clauses:
  response: "Displacement Limits (2006), clause not known: response SI of the structure crest"
  limit: "Displacement Limits (2006), clause not known: SI_L (derived by runsafe, not the printed curve)"
  verdict: "Displacement Limits (2006), clause not known: running safety holds if SI <= SI_L"
limit:
  teq_s: [0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95, 1, 1.05, 1.1, 1.15, 1.2, 1.25, 1.3, 1.35, 1.4, 1.45, 1.5, 1.55, 1.6, 1.65, 1.7, 1.75, 1.8, 1.85, 1.9, 1.95, 2, 2.05, 2.1, 2.15, 2.2, 2.25, 2.3, 2.35, 2.4, 2.45, 2.5]
  values: [71.3175, 69.8815, 68.474, 67.705, 68.1588, 69.1987, 70.1573, 70.9516, 71.47, 71.5826, 71.1633, 70.1174, 68.4055, 66.0561, 63.1617, 59.861, 56.3141, 52.6785, 49.0919, 46.2165, 45.0002, 45.3238, 46.7888, 49.8939, 54.6564, 60.1773, 65.8665, 71.5307, 76.9996, 82.1573, 86.962, 91.4505, 95.7331, 99.9829, 104.815, 110.77, 117.282, 123.578, 129.307, 134.116, 137.693, 139.809, 140.362, 139.395, 137.096, 133.772, 129.802, 125.85, 122.443]
  unit: cm/s
  interpolation: linear
  source: "derived by runsafe derive (engine 0.1.0) with the multibody vehicle model (car shinkansen-200-type, vehicles/shinkansen-200-type.yaml) and motion set 'paper11': lower envelope over 11 motions of SI_L = k x SI(crest), k the limit magnification of the vehicle simulation (Luo 2008 Fig. 6 procedure); the values are the smooth design curve under that envelope (30 clip-and-smooth passes in log space, then x0.9880 so that no value lies above the envelope); NOT read from the printed 2006 standard"
assumptions:
  - id: derived-curve
    text: "SI_L is derived by this engine with the multibody vehicle model (car shinkansen-200-type, vehicles/shinkansen-200-type.yaml) and the motion set 'paper11', not read from the printed 2006 standard"
    alternatives: ["digitise the printed Displacement-Limits curve", "derive with the 58-DOF vehicle model of Luo 2008"]
  - id: design-curve
    text: "the limit is a smooth design curve under the lower envelope (minimum over the motions at each T_eq): 30 passes of clip-to-envelope and 3-point binomial smoothing of log SI_L, then scaled by 0.9880; never above the envelope (largest shortfall 15.2 %, mean 6.6 %); the envelope itself is in provenance.envelope_values"
    alternatives: ["the lower envelope itself", "a fitted curve shifted down", "mean minus one standard deviation"]
  - id: vehicle-criterion
    text: "the limit magnification is where the vehicle's governing criterion ratio first reaches 1 (multibody (shinkansen-200-type): planar car body + bogie + wheelset (y, z, roll each; bogies and wheelsets move alike), m = 58000 kg, total CG 1.372 m, b = 0.75 m, contact 3e+08 N/m per wheel, flange clearance 0.006 m, flange angle 70 deg, mu = 0.3, V = 66.7 m/s, criteria lift 0.025 m / lateral 0.07 m, RK4 step <= 0.002 s); ratio-guided scan from the quiet acceleration 0 m/s2 (next factor 0.98/ratio, clamped to [1.02, 3]; x1.1 when the ratio is 0), bisection rel. tol 0.002, probes above 1.05, 1.2"
    alternatives: ["lateral wheel/rail displacement 70 mm with a multi-body model (Luo 2008 Fig. 5)"]
  - id: vehicle-input
    text: "vehicle input: crest absolute acceleration high-passed at 0.1 Hz (zero-phase Butterworth order 4); SI computed from the unfiltered crest acceleration"
    alternatives: ["causal filter", "index from the high-passed crest"]
  - id: normalisation
    text: "every motion: its mean removed, scaled to PGA 100 gal (Luo 2008 §3.1)"
    alternatives: ["no baseline correction", "linear detrending"]
  - id: si-normalisation
    text: "SI as SI = 1/2.4 · ∫_0.1^2.5 PSV(T; h=0.05) dT, trapezoid, ΔT=0.01 s [cm/s] (per_range: divided by T2-T1 so that SI is in cm/s)"
    alternatives: ["no normalisation (SI in cm)", "relative-velocity spectrum SV"]
provenance:
  command: "runsafe derive --motions motion_sets/paper11.yaml --vehicle multibody --vehicle-config '{\"vehicle_file\": \"vehicles/shinkansen-200-type.yaml\"}' --index si --out provisions/rtri-2006-si-design-japanese-type.yaml --id rtri-2006-si-design-japanese-type --title \"SI_L design curve (smooth, under the envelope; 2006 Displacement Limits method) derived by runsafe: multibody vehicle, Japanese-type car (vehicles/shinkansen-200-type.yaml: calibrated to published behaviour, not a manufacturer's data; it misses the published derailment target of about >= 0.7 Hz and >= 10 cm, reaching 25 mm lift at 2.8-9.3 cm between 0.77 and 1.5 Hz), motion set paper11 - not the printed curve\" --csv docs/derived/rtri-2006-si-design-japanese-type.csv --report docs/derived/rtri-2006-si-design-japanese-type-report.md --sensitivity docs/derived/sensitivity-japanese-type.md --teq-min 0.1 --teq-max 2.5 --teq-step 0.05 --search-max-jump 3 --search-rel-tol 0.002 --curve design --search-probes 1.05,1.2"
  response_definition: "index=SI; si_definition.spectrum=PSV; si_definition.damping=0.05; si_definition.t1_s=0.1; si_definition.t2_s=2.5; si_definition.step_s=0.01; si_definition.normalisation=per_range; si_definition.rule=trapezoid; structure.damping=0.05; response.input_filter=none; unit=cm/s"
  engine_version: "0.1.0"
  edition_template: "rtri-2006.template.yaml (sha256 074e0d3f2f3192aba6ee324d3c0493e35ffe05f90e33f7eab7d26e83c1054581)"
  vehicle: "multibody 1.1.0"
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
  motion_set: "paper11 (paper11.yaml, sha256 8126f8f38267485a81497f0fcbce021a9566b2fbf578aaf1f1417746d94ddf5a)"
  motion_01: "hachinohe-ns: ../data/records/tokachioki1968_hachinohe_ns/HACHNS.dat component NS sha256 68af422dae52e668471313025dfbbbcebe782b8147afcf9770b0af531314a860 (stands in for Kushiro-oki 1993, JMA Kushiro NS)"
  motion_02: "chinohills-brea-090: ../data/records/chinohills2008_peer_ngawest2/RSN8884_14383980_13873090.AT2 component EW sha256 bc66319682fde37dcb6694a4fd3142cb6dacbd8fec0bf1871e7960174a5c58c8 (stands in for Kushiro-oki 1993, JMA Kushiro EW)"
  motion_03: "yonago-ns: ../data/records/jmacsv_tottori2000_yonago/AA06EA01.csv component NS sha256 6071cef71b51db92fbe2a4a9e593a296109eb8724a10161a12d8aff2aebcb916 (stands in for Hokkaido-Toho-oki 1994, Urawa NS)"
  motion_04: "yonago-ew: ../data/records/jmacsv_tottori2000_yonago/AA06EA01.csv component EW sha256 6071cef71b51db92fbe2a4a9e593a296109eb8724a10161a12d8aff2aebcb916 (stands in for Hokkaido-Toho-oki 1994, Urawa EW)"
  motion_05: "kobe-jma-ns: ../data/records/kobe1995_jma_kobe_ns/kob.ns component NS sha256 23301e9ec6111d21a61017b97bbdccf942237a2e85895651e3ab749db13d2b3e (stands in for Hyogoken-nanbu 1995, Kobe-kaiyokisyoudai (JMA Kobe) NS)"
  motion_06: "takatori-ns: ../data/records/kobe1995_jr_takatori_ns/takatori.NS component NS sha256 643bac3f0e5a3a40641d4358ad5059695f51fb54512c39f588083ccd24d3d200 (stands in for Hyogoken-nanbu 1995, Kobe-kaiyokisyoudai (JMA Kobe) EW)"
  motion_07: "fukiai-ns: ../data/records/kobe1995_osakagas_fukiai_ns/G_FUKIAI.ns component NS sha256 da836e7fb76e789cc3ce8cc72d8662a72c39dfa5c803d651529e19b7150ce3f5 (stands in for Hyogoken-nanbu 1995 near-source motion (second Kobe stand-in))"
  motion_08: "elcentro-rsn6-270: ../data/records/elcentro1940_rsn6_peer/RSN6_IMPVALL.I_I-ELC270-hor2.AT2 component EW sha256 c64bce3216ffc252fc6b0dd425a7d5fc62623d8e897c4a30f194c2af16fb082f (stands in for Taiwan Chi-Chi 1999, TCU068)"
  motion_09: "L1-G3: G3 L1 motion 0 sha256 88dfeee68f8cae17d32dd35d25ae324ea42b55f43106787a2acd15c9077335fd (stands in for L1-G3 design motion)"
  motion_10: "L1-G5: G5 L1 motion 0 sha256 2c0792e6f730b6fea2d8c0ce251ee158d770e1ac73ab81bf7b15ce818c25d6b7 (stands in for L1-G5 design motion)"
  motion_11: "L2-G3: G3 L2-II motion 0 sha256 b37b1b52d39bcc3a80e0c369edc011964dc070cf3c97b009439f5eaf54190f22 (stands in for L2 Spectrum G3 design motions (the paper lists two, Spectrum I and II))"
  teq_grid: "0.1 to 2.5 s, 49 values"
  structure: "linear SDOF, h = 0.05, exact piecewise-linear recurrence"
  search: "ratio-guided scan from the quiet acceleration 0 m/s2 (next factor 0.98/ratio, clamped to [1.02, 3]; x1.1 when the ratio is 0), bisection rel. tol 0.002, probes above 1.05, 1.2"
  mean_cov_si_l: "0.1414"
  mean_cov_pv_l: "0.2408"
  non_monotonic_points: "1 of 539"
  vehicle_simulations: "7450"
  governing_motion: "0.1:yonago-ew, 0.15:yonago-ew, 0.2:yonago-ew, 0.25:yonago-ew, 0.3:yonago-ew, 0.35:takatori-ns, 0.4:takatori-ns, 0.45:fukiai-ns, 0.5:fukiai-ns, 0.55:takatori-ns, 0.6:yonago-ew, 0.65:yonago-ew, 0.7:takatori-ns, 0.75:takatori-ns, 0.8:takatori-ns, 0.85:takatori-ns, 0.9:fukiai-ns, 0.95:fukiai-ns, 1:fukiai-ns, 1.05:fukiai-ns, 1.1:hachinohe-ns, 1.15:fukiai-ns, 1.2:fukiai-ns, 1.25:fukiai-ns, 1.3:fukiai-ns, 1.35:takatori-ns, 1.4:takatori-ns, 1.45:yonago-ns, 1.5:chinohills-brea-090, 1.55:chinohills-brea-090, 1.6:chinohills-brea-090, 1.65:chinohills-brea-090, 1.7:chinohills-brea-090, 1.75:chinohills-brea-090, 1.8:chinohills-brea-090, 1.85:chinohills-brea-090, 1.9:chinohills-brea-090, 1.95:chinohills-brea-090, 2:chinohills-brea-090, 2.05:chinohills-brea-090, 2.1:chinohills-brea-090, 2.15:chinohills-brea-090, 2.2:kobe-jma-ns, 2.25:chinohills-brea-090, 2.3:chinohills-brea-090, 2.35:chinohills-brea-090, 2.4:chinohills-brea-090, 2.45:chinohills-brea-090, 2.5:chinohills-brea-090"
  envelope_values: "72.1815, 72.0057, 71.8143, 67.9074, 80.3358, 80.4699, 71.2927, 72.6197, 78.9723, 82.3202, 78.1986, 78.2096, 75.4975, 75.532, 68.9698, 68.1555, 61.0061, 54.0209, 50.484, 46.2165, 45.089, 45.7973, 46.8243, 50.0846, 58.0482, 68.3683, 74.6243, 82.2482, 86.4212, 87.4707, 94.3388, 98.5508, 100.092, 101.193, 105.626, 115.041, 125.453, 134.243, 140.795, 146.025, 152.223, 159.151, 161.035, 158.674, 150.499, 141.097, 133.327, 127.107, 123.926"
  governing_criterion: "0.1:wheel_lift, 0.15:wheel_lift, 0.2:wheel_lift, 0.25:wheel_lift, 0.3:wheel_lift, 0.35:wheel_lift, 0.4:wheel_lift, 0.45:wheel_lift, 0.5:wheel_lift, 0.55:wheel_lift, 0.6:wheel_lift, 0.65:wheel_lift, 0.7:wheel_lift, 0.75:wheel_lift, 0.8:wheel_lift, 0.85:wheel_lift, 0.9:wheel_lift, 0.95:wheel_lift, 1:wheel_lift, 1.05:wheel_lift, 1.1:wheel_lift, 1.15:wheel_lift, 1.2:wheel_lift, 1.25:wheel_lift, 1.3:wheel_lift, 1.35:wheel_lift, 1.4:wheel_lift, 1.45:wheel_lift, 1.5:wheel_lift, 1.55:wheel_lift, 1.6:wheel_lift, 1.65:wheel_lift, 1.7:wheel_lift, 1.75:wheel_lift, 1.8:wheel_lift, 1.85:wheel_lift, 1.9:wheel_lift, 1.95:wheel_lift, 2:wheel_lift, 2.05:wheel_lift, 2.1:wheel_lift, 2.15:wheel_lift, 2.2:wheel_lift, 2.25:wheel_lift, 2.3:wheel_lift, 2.35:wheel_lift, 2.4:wheel_lift, 2.45:wheel_lift, 2.5:wheel_lift"
