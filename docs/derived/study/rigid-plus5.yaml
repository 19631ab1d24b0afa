# SI_L derived by `runsafe derive` — a curve computed by this engine with the rigid-rocking vehicle
# model and the motion set paper11-plus5, NOT the curve printed in the standard (whose numbers were
# not available). Lower envelope over the motions at each T_eq. Regenerate with:
#   runsafe derive --motions motion_sets/paper11-plus5.yaml --vehicle rigid-rocking --vehicle-config '{}' --index si --out docs/derived/study/rigid-plus5.yaml --id study-rigid-plus5 --title "STUDY ONLY (not an edition): rigid-rocking, motion set paper11-plus5" --csv docs/derived/study/rigid-plus5.csv --report docs/derived/study/rigid-plus5-report.md --teq-min 0.1 --teq-max 2.5 --teq-step 0.05
schema: runsafe-edition/1
id: study-rigid-plus5
title: "STUDY ONLY (not an edition): rigid-rocking, motion set paper11-plus5"
document: "Design Standards for Railway Structures and Commentary (Displacement Limits)"
publisher: "Railway Technical Research Institute (RTRI)"
year: 2006
status: derived
scope:
  levels: [L1]
  source: "Luo 2008 §4: the nomogram's response-SI curves are computed with the L1 design motions of each ground class; JSCE Proc. Earthquake Eng. vol. 28 p. 131: railway structures are checked for running safety during L1 earthquakes (L1地震時); no source found extends the check to L2"
basis:
  kind: standard
  vehicle: "rigid-rocking 1.0.0"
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
  values: [42.6356, 35.0171, 34.9286, 28.1555, 37.1707, 27.5955, 31.9476, 35.6447, 38.5984, 47.1051, 56.3915, 62.442, 70.3006, 75.4395, 77.6994, 97.1859, 107.88, 114.424, 117.75, 123.366, 131.189, 141.157, 151.087, 160.954, 160.152, 165.885, 188.685, 204.405, 207.122, 206.143, 206.397, 209.134, 208.919, 209.13, 220.005, 218.44, 223.502, 231.136, 236.212, 239.743, 246.816, 253.805, 258.589, 252.192, 244.053, 237.557, 232.111, 228.616, 223.37]
  unit: cm/s
  interpolation: linear
  source: "derived by runsafe derive (engine 0.1.0) with the rigid-rocking vehicle model and motion set 'paper11-plus5': lower envelope over 16 motions of SI_L = k x SI(crest), k the limit magnification of the vehicle simulation (Luo 2008 Fig. 6 procedure); NOT read from the printed 2006 standard"
assumptions:
  - id: derived-curve
    text: "SI_L is derived by this engine with the rigid-rocking vehicle model and the motion set 'paper11-plus5', not read from the printed 2006 standard"
    alternatives: ["digitise the printed Displacement-Limits curve", "derive with the 58-DOF vehicle model of Luo 2008"]
  - id: envelope
    text: "the limit is the lower envelope (minimum) over the motions at each T_eq"
    alternatives: ["mean over the motions", "mean minus one standard deviation"]
  - id: vehicle-criterion
    text: "the limit magnification is where the vehicle's governing criterion ratio first reaches 1 (rigid-rocking (nonlinear Eq. 2.1): h_g*=1.875 m, b=0.75 m, alpha*=0.3805 rad, R*=2.019 m, p=1.849 rad/s, restitution=0.8057, onset 3.923 m/s2, lift limit 0.025 m); scan factor 1.1, bisection to 0.0001"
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
  command: "runsafe derive --motions motion_sets/paper11-plus5.yaml --vehicle rigid-rocking --vehicle-config '{}' --index si --out docs/derived/study/rigid-plus5.yaml --id study-rigid-plus5 --title \"STUDY ONLY (not an edition): rigid-rocking, motion set paper11-plus5\" --csv docs/derived/study/rigid-plus5.csv --report docs/derived/study/rigid-plus5-report.md --teq-min 0.1 --teq-max 2.5 --teq-step 0.05"
  response_definition: "index=SI; si_definition.spectrum=PSV; si_definition.damping=0.05; si_definition.t1_s=0.1; si_definition.t2_s=2.5; si_definition.step_s=0.01; si_definition.normalisation=per_range; si_definition.rule=trapezoid; structure.damping=0.05; response.input_filter=none; unit=cm/s"
  engine_version: "0.1.0"
  edition_template: "rtri-2006.template.yaml (sha256 074e0d3f2f3192aba6ee324d3c0493e35ffe05f90e33f7eab7d26e83c1054581)"
  vehicle: "rigid-rocking 1.0.0"
  vehicle_description: "rigid-rocking (nonlinear Eq. 2.1): h_g*=1.875 m, b=0.75 m, alpha*=0.3805 rad, R*=2.019 m, p=1.849 rad/s, restitution=0.8057, onset 3.923 m/s2, lift limit 0.025 m"
  vehicle_param_h_g: "1.5 m (assumption: CG height of the car above rail level: no public RTRI value found (docs/sources.md §3); 1.5 m chosen as a round representative value)"
  vehicle_param_hg_factor: "1.25 - (sourced: Luo 2008 §2.1: the suspension raises the effective CG height by 20-25 %)"
  vehicle_param_b: "0.75 m (sourced: half span of the wheel-rail contact points, standard gauge: 0.75 m (docs/sources.md §3, low-confidence public source))"
  vehicle_param_body_width: "3.4 m (assumption: uniform-box stand-in for the car body's roll inertia (I_C = M(w²+H²)/12); the roll inertia and mass of RTRI's vehicles are not public)"
  vehicle_param_body_height: "3 m (assumption: height of that uniform box (centred on the CG))"
  vehicle_param_inertia_about_pivot: "1 bool (assumption: 1: I in Eq. 2.1 about the pivot O (I_C + M R*², rigid-body mechanics); 0: about the CG C as the paper's text says)"
  vehicle_param_h_g_star: "1.875 m (derived: hg_factor · h_g)"
  vehicle_param_alpha_star: "0.380506 rad (derived: atan(b / h_g*))"
  vehicle_param_R_star: "2.01944 m (derived: sqrt(h_g*² + b²))"
  vehicle_param_p: "1.84919 rad/s (derived: sqrt(g R* / (I/M)) with I/M from the box)"
  vehicle_param_restitution: "0.805748 - (derived: 1 - 2 M (R* sin α*)² / I_O (angular momentum about the new pivot conserved, Housner 1963))"
  vehicle_param_lift_limit: "0.025 m (sourced: Luo 2008 §3.3: 25 mm wheel-rail vertical displacement for the SI_L/PV_L study)"
  vehicle_param_onset_acceleration: "3.92266 m/s2 (derived: g tan α* (Eq. 2.1 at φ = 0))"
  vehicle_param_max_step: "0.0005 s (numerical: RK4 step bound (convergence test))"
  vehicle_param_rest_velocity: "1e-05 rad/s (numerical: landing with |φ̇⁺| below this ends the rocking (avoids Zeno chatter))"
  motion_set: "paper11-plus5 (paper11-plus5.yaml, sha256 54fb09b14c08759c5a0dfb7fe142bd784992335c7823916df7adada8403e49da)"
  motion_01: "hachinohe-ns: ../data/records/tokachioki1968_hachinohe_ns/HACHNS.dat component NS sha256 68af422dae52e668471313025dfbbbcebe782b8147afcf9770b0af531314a860 (stands in for Kushiro-oki 1993, JMA Kushiro NS)"
  motion_02: "chinohills-brea-090: ../data/records/chinohills2008_peer_ngawest2/RSN8884_14383980_13873090.AT2 component EW sha256 bc66319682fde37dcb6694a4fd3142cb6dacbd8fec0bf1871e7960174a5c58c8 (stands in for Kushiro-oki 1993, JMA Kushiro EW)"
  motion_03: "yonago-ns: ../data/records/jmacsv_tottori2000_yonago/AA06EA01.csv component NS sha256 6071cef71b51db92fbe2a4a9e593a296109eb8724a10161a12d8aff2aebcb916 (stands in for Hokkaido-Toho-oki 1994, Urawa NS)"
  motion_04: "yonago-ew: ../data/records/jmacsv_tottori2000_yonago/AA06EA01.csv component EW sha256 6071cef71b51db92fbe2a4a9e593a296109eb8724a10161a12d8aff2aebcb916 (stands in for Hokkaido-Toho-oki 1994, Urawa EW)"
  motion_05: "kobe-jma-ns: ../data/records/kobe1995_jma_kobe_ns/kob.ns component NS sha256 23301e9ec6111d21a61017b97bbdccf942237a2e85895651e3ab749db13d2b3e (stands in for Hyogoken-nanbu 1995, Kobe-kaiyokisyoudai (JMA Kobe) NS)"
  motion_06: "takatori-ns: ../data/records/kobe1995_jr_takatori_ns/takatori.NS component NS sha256 643bac3f0e5a3a40641d4358ad5059695f51fb54512c39f588083ccd24d3d200 (stands in for Hyogoken-nanbu 1995, Kobe-kaiyokisyoudai (JMA Kobe) EW)"
  motion_07: "fukiai-ns: ../data/records/kobe1995_osakagas_fukiai_ns/G_FUKIAI.ns component NS sha256 da836e7fb76e789cc3ce8cc72d8662a72c39dfa5c803d651529e19b7150ce3f5 (stands in for Hyogoken-nanbu 1995 near-source motion (second Kobe stand-in))"
  motion_08: "elcentro-rsn6-270: ../data/records/elcentro1940_rsn6_peer/RSN6_IMPVALL.I_I-ELC270-hor2.AT2 component EW sha256 c64bce3216ffc252fc6b0dd425a7d5fc62623d8e897c4a30f194c2af16fb082f (stands in for Taiwan Chi-Chi 1999, TCU068)"
  motion_09: "uki-ns: ../data/records/jmacsv_kumamoto2016_uki/Q4149CF2.csv component NS sha256 20c160ce79602b7b55aa7bef41dcc417431faa6edcb63af1324f7ca301b4eb0d (stands in for (study addition, no paper motion))"
  motion_10: "uki-ew: ../data/records/jmacsv_kumamoto2016_uki/Q4149CF2.csv component EW sha256 20c160ce79602b7b55aa7bef41dcc417431faa6edcb63af1324f7ca301b4eb0d (stands in for (study addition, no paper motion))"
  motion_11: "nishiakashi-ns: ../data/records/kobe1995_jr_nishiakashi_ns/nisiakas.NS component NS sha256 5c1edf660ca2c32804da0eaddecf0b78e0fb1430b3aab8333884ce417e3b9134 (stands in for (study addition, no paper motion))"
  motion_12: "takarazuka-ns: ../data/records/kobe1995_jr_takarazuka_ns/takarazu.NS component NS sha256 6ebe729c3b1927ddc1d8eb8567911a11b3ff41c5065e14ec934f82012360e644 (stands in for (study addition, no paper motion))"
  motion_13: "elcentro-rsn6-180: ../data/records/elcentro1940_rsn6_peer/RSN6_IMPVALL.I_I-ELC180-hor1.AT2 component NS sha256 ab219fe7bc8060fb5dba31669b5c29a782435bef113eda51ab81b8f6ff05824d (stands in for (study addition, no paper motion))"
  motion_14: "L1-G3: G3 L1 motion 0 sha256 88dfeee68f8cae17d32dd35d25ae324ea42b55f43106787a2acd15c9077335fd (stands in for L1-G3 design motion)"
  motion_15: "L1-G5: G5 L1 motion 0 sha256 2c0792e6f730b6fea2d8c0ce251ee158d770e1ac73ab81bf7b15ce818c25d6b7 (stands in for L1-G5 design motion)"
  motion_16: "L2-G3: G3 L2-II motion 0 sha256 b37b1b52d39bcc3a80e0c369edc011964dc070cf3c97b009439f5eaf54190f22 (stands in for L2 Spectrum G3 design motions (the paper lists two, Spectrum I and II))"
  teq_grid: "0.1 to 2.5 s, 49 values"
  structure: "linear SDOF, h = 0.05, exact piecewise-linear recurrence"
  search: "scan x1.1 from the quiet acceleration 3.92266 m/s2, bisection rel. tol 0.0001, probes above 1.02, 1.05, 1.1, 1.2, 1.5"
  mean_cov_si_l: "0.1751"
  mean_cov_pv_l: "0.1964"
  non_monotonic_points: "107 of 784"
  vehicle_simulations: "14724"
  governing_motion: "0.1:chinohills-brea-090, 0.15:chinohills-brea-090, 0.2:nishiakashi-ns, 0.25:chinohills-brea-090, 0.3:chinohills-brea-090, 0.35:chinohills-brea-090, 0.4:chinohills-brea-090, 0.45:nishiakashi-ns, 0.5:nishiakashi-ns, 0.55:chinohills-brea-090, 0.6:chinohills-brea-090, 0.65:yonago-ns, 0.7:nishiakashi-ns, 0.75:yonago-ns, 0.8:yonago-ns, 0.85:kobe-jma-ns, 0.9:kobe-jma-ns, 0.95:kobe-jma-ns, 1:kobe-jma-ns, 1.05:kobe-jma-ns, 1.1:uki-ew, 1.15:uki-ew, 1.2:uki-ew, 1.25:uki-ew, 1.3:uki-ew, 1.35:uki-ew, 1.4:uki-ew, 1.45:fukiai-ns, 1.5:fukiai-ns, 1.55:fukiai-ns, 1.6:fukiai-ns, 1.65:yonago-ns, 1.7:yonago-ns, 1.75:yonago-ns, 1.8:yonago-ew, 1.85:yonago-ns, 1.9:yonago-ns, 1.95:yonago-ns, 2:yonago-ns, 2.05:yonago-ns, 2.1:yonago-ns, 2.15:yonago-ns, 2.2:yonago-ns, 2.25:L2-G3, 2.3:L2-G3, 2.35:L2-G3, 2.4:L2-G3, 2.45:L2-G3, 2.5:yonago-ew"
