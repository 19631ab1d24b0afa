# PV_L derived by `runsafe derive` — a curve computed by this engine with the multibody vehicle
# model and the motion set paper11, NOT the curve printed in the standard (whose numbers were
# not available). Lower envelope over the motions at each T_eq. Regenerate with:
#   runsafe derive --motions motion_sets/paper11.yaml --vehicle multibody --vehicle-config '{}' --index pv --out provisions/rtri-2006-pv-relative-multibody.yaml --id rtri-2006-pv-relative-multibody --title "PV_L alternative index (relative velocity of the structure) derived by runsafe: multibody vehicle (Manchester coach), motion set paper11 - not from the printed standard" --csv docs/derived/rtri-2006-pv-relative-multibody.csv --report docs/derived/rtri-2006-pv-relative-multibody-report.md --sensitivity docs/derived/sensitivity-multibody.md --teq-min 0.1 --teq-max 2.5 --teq-step 0.05 --pv-velocity relative --search-max-jump 3 --search-rel-tol 0.002 --search-probes 1.05,1.2
schema: runsafe-edition/1
id: rtri-2006-pv-relative-multibody
title: "PV_L alternative index (relative velocity of the structure) derived by runsafe: multibody vehicle (Manchester coach), motion set paper11 - not from the printed standard"
document: "Design Standards for Railway Structures and Commentary (Displacement Limits)"
publisher: "Railway Technical Research Institute (RTRI)"
year: 2006
status: derived
scope:
  levels: [L1]
  source: "Luo 2008 §4: the nomogram's response-SI curves are computed with the L1 design motions of each ground class; JSCE Proc. Earthquake Eng. vol. 28 p. 131: railway structures are checked for running safety during L1 earthquakes (L1地震時); no source found extends the check to L2"
basis:
  kind: index-study
  vehicle: "multibody 1.1.0"
  vehicle_file: {path: "vehicles/manchester-coach.yaml", sha256: a5dc2cd14e14e6b191056bb7a0a68e1e92499e4dff78a4e72f06377b1d80db67}
  criterion: "the vehicle model's governing criterion (see the assumption vehicle-criterion)"
plugin: {name: pv-table, min_version: "1.0.0"}
index: PV
si_definition: {spectrum: PSV, damping: 0.05, t1_s: 0.1, t2_s: 2.5, step_s: 0.01,
                normalisation: per_range, rule: trapezoid}
structure: {damping: 0.05}
response: {input_filter: none, pv_baseline: none, pv_velocity: relative, unit: cm/s}
combination: max
teq_range_s: [0.1, 2.5]
clauses:
  response: "Displacement Limits (2006), clause not known: response PV of the structure crest"
  limit: "Displacement Limits (2006), clause not known: PV_L (derived by runsafe, not the printed curve)"
  verdict: "Displacement Limits (2006), clause not known: running safety holds if PV <= PV_L"
limit:
  teq_s: [0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95, 1, 1.05, 1.1, 1.15, 1.2, 1.25, 1.3, 1.35, 1.4, 1.45, 1.5, 1.55, 1.6, 1.65, 1.7, 1.75, 1.8, 1.85, 1.9, 1.95, 2, 2.05, 2.1, 2.15, 2.2, 2.25, 2.3, 2.35, 2.4, 2.45, 2.5]
  values: [3.63558, 7.17536, 15.0977, 18.5366, 25.7491, 35.3969, 39.4082, 40.8237, 41.7094, 49.7633, 52.3877, 58.0428, 60.2339, 64.099, 75.4642, 72.2501, 68.5281, 68.4589, 73.6759, 74.4052, 86.1556, 84.398, 84.3067, 88.8099, 86.7093, 81.5663, 70.9845, 60.9389, 54.7432, 50.0317, 45.6421, 46.5402, 45.9855, 39.2312, 37.0653, 37.0241, 37.3426, 37.5887, 36.8338, 37.3916, 41.4325, 40.3206, 42.6254, 45.8151, 49.5266, 53.2935, 54.1788, 58.106, 62.0658]
  unit: cm/s
  interpolation: linear
  source: "derived by runsafe derive (engine 0.1.0) with the multibody vehicle model and motion set 'paper11': lower envelope over 11 motions of PV_L = k x PV(crest), k the limit magnification of the vehicle simulation (Luo 2008 Fig. 6 procedure); NOT read from the printed 2006 standard"
assumptions:
  - id: derived-curve
    text: "PV_L is derived by this engine with the multibody vehicle model and the motion set 'paper11', not read from the printed 2006 standard"
    alternatives: ["digitise the printed Displacement-Limits curve", "derive with the 58-DOF vehicle model of Luo 2008"]
  - id: envelope
    text: "the limit is the lower envelope (minimum) over the motions at each T_eq"
    alternatives: ["mean over the motions", "mean minus one standard deviation"]
  - id: vehicle-criterion
    text: "the limit magnification is where the vehicle's governing criterion ratio first reaches 1 (multibody (manchester-coach): planar car body + bogie + wheelset (y, z, roll each; bogies and wheelsets move alike), m = 44482 kg, total CG 1.44 m, b = 0.75 m, contact 3e+08 N/m per wheel, flange clearance 0.006 m, flange angle 70 deg, mu = 0.3, V = 27.8 m/s, criteria lift 0.025 m / lateral 0.07 m, RK4 step <= 0.002 s); ratio-guided scan from the quiet acceleration 0 m/s2 (next factor 0.98/ratio, clamped to [1.02, 3]; x1.1 when the ratio is 0), bisection rel. tol 0.002, probes above 1.05, 1.2"
    alternatives: ["lateral wheel/rail displacement 70 mm with a multi-body model (Luo 2008 Fig. 5)"]
  - id: vehicle-input
    text: "vehicle input: crest absolute acceleration high-passed at 0.1 Hz (zero-phase Butterworth order 4); PV computed from the unfiltered crest acceleration"
    alternatives: ["causal filter", "index from the high-passed crest"]
  - id: normalisation
    text: "every motion: its mean removed, scaled to PGA 100 gal (Luo 2008 §3.1)"
    alternatives: ["no baseline correction", "linear detrending"]
  - id: pv-definition
    text: "PV = peak relative velocity of the structure (crest SDOF velocity relative to the ground), reading Luo 2008 §3.3 \"structure velocity response waves calculated by inputting the normalized seismic motions\" as the SDOF's relative velocity response"
    alternatives: ["peak absolute crest velocity (Luo 2008 §2.2: \"the intensity (peak velocity) acting on the vehicle\")"]
provenance:
  command: "runsafe derive --motions motion_sets/paper11.yaml --vehicle multibody --vehicle-config '{}' --index pv --out provisions/rtri-2006-pv-relative-multibody.yaml --id rtri-2006-pv-relative-multibody --title \"PV_L alternative index (relative velocity of the structure) derived by runsafe: multibody vehicle (Manchester coach), motion set paper11 - not from the printed standard\" --csv docs/derived/rtri-2006-pv-relative-multibody.csv --report docs/derived/rtri-2006-pv-relative-multibody-report.md --sensitivity docs/derived/sensitivity-multibody.md --teq-min 0.1 --teq-max 2.5 --teq-step 0.05 --pv-velocity relative --search-max-jump 3 --search-rel-tol 0.002 --search-probes 1.05,1.2"
  response_definition: "index=PV; structure.damping=0.05; response.input_filter=none; response.pv_baseline=none; response.pv_velocity=relative; unit=cm/s"
  engine_version: "0.1.0"
  edition_template: "rtri-2006.template.yaml (sha256 074e0d3f2f3192aba6ee324d3c0493e35ffe05f90e33f7eab7d26e83c1054581)"
  vehicle: "multibody 1.1.0"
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
  mean_cov_si_l: "0.1692"
  mean_cov_pv_l: "0.6800"
  non_monotonic_points: "1 of 539"
  vehicle_simulations: "7787"
  governing_motion: "0.1:L1-G5, 0.15:L1-G5, 0.2:L1-G5, 0.25:L1-G5, 0.3:L1-G5, 0.35:L1-G5, 0.4:L1-G5, 0.45:takatori-ns, 0.5:L1-G5, 0.55:L1-G5, 0.6:L1-G5, 0.65:L1-G5, 0.7:L1-G3, 0.75:takatori-ns, 0.8:takatori-ns, 0.85:takatori-ns, 0.9:takatori-ns, 0.95:takatori-ns, 1:takatori-ns, 1.05:takatori-ns, 1.1:elcentro-rsn6-270, 1.15:L1-G5, 1.2:L1-G5, 1.25:L1-G5, 1.3:hachinohe-ns, 1.35:hachinohe-ns, 1.4:hachinohe-ns, 1.45:hachinohe-ns, 1.5:hachinohe-ns, 1.55:hachinohe-ns, 1.6:hachinohe-ns, 1.65:takatori-ns, 1.7:hachinohe-ns, 1.75:hachinohe-ns, 1.8:hachinohe-ns, 1.85:hachinohe-ns, 1.9:hachinohe-ns, 1.95:elcentro-rsn6-270, 2:elcentro-rsn6-270, 2.05:hachinohe-ns, 2.1:takatori-ns, 2.15:L1-G5, 2.2:takatori-ns, 2.25:takatori-ns, 2.3:takatori-ns, 2.35:L1-G3, 2.4:L1-G3, 2.45:L1-G3, 2.5:L1-G3"
  governing_criterion: "0.1:wheel_lift, 0.15:wheel_lift, 0.2:wheel_lift, 0.25:wheel_lift, 0.3:wheel_lift, 0.35:wheel_lift, 0.4:wheel_lift, 0.45:wheel_lift, 0.5:wheel_lift, 0.55:wheel_lift, 0.6:wheel_lift, 0.65:wheel_lift, 0.7:wheel_lift, 0.75:wheel_lift, 0.8:wheel_lift, 0.85:wheel_lift, 0.9:wheel_lift, 0.95:wheel_lift, 1:wheel_lift, 1.05:wheel_lift, 1.1:wheel_lift, 1.15:wheel_lift, 1.2:wheel_lift, 1.25:wheel_lift, 1.3:wheel_lift, 1.35:wheel_lift, 1.4:wheel_lift, 1.45:wheel_lift, 1.5:wheel_lift, 1.55:wheel_lift, 1.6:wheel_lift, 1.65:wheel_lift, 1.7:wheel_lift, 1.75:wheel_lift, 1.8:wheel_lift, 1.85:wheel_lift, 1.9:wheel_lift, 1.95:wheel_lift, 2:wheel_lift, 2.05:wheel_lift, 2.1:wheel_lift, 2.15:wheel_lift, 2.2:wheel_lift, 2.25:wheel_lift, 2.3:wheel_lift, 2.35:wheel_lift, 2.4:wheel_lift, 2.45:wheel_lift, 2.5:wheel_lift"
