# The 11-motion set of Luo (2008) Table 3.1, rebuilt from the records we have. The paper's own
# records (JMA Kushiro 1993, Urawa 1994, JMA Kobe EW) are not publicly available here
# (../shared/records/README.md "Asked for but not found"), so each entry names the paper motion
# it stands in for and why it is the closest available. Records are read from a records directory
# (runsafe derive --records DIR, default /work/shared/records) and verified by SHA-256 (computed
# with `sha256sum` on the files of ../shared/records). Design motions come from the shipped
# ground classes (ground_classes/); they are `optional: true` so the set still loads before the
# design motions exist — a derivation then reports them as skipped.
# Every motion: mean removed, then scaled to PGA 100 gal (paper §3.1).
schema: runsafe-motion-set/1
id: paper11
title: "Stand-ins for the 11 motions of Luo (2008) Table 3.1"
description: "8 recorded motions (subduction, distant, near-source Kobe, Chi-Chi) + L1-G3, L1-G5, L2-G3 design motions"
normalise_pga_gal: 100
motions:
  - label: hachinohe-ns
    kind: record
    file: tokachioki1968_hachinohe_ns/HACHNS.dat
    format: plain
    units: gal
    component: NS
    sha256: 68af422dae52e668471313025dfbbbcebe782b8147afcf9770b0af531314a860
    stands_in_for: "Kushiro-oki 1993, JMA Kushiro NS"
    why: "1968 Tokachi-oki (M7.9) at Hachinohe: a large subduction-zone event off Hokkaido/Tohoku with a long duration, the character the paper gives Kushiro-oki (deep, long duration); JMA Kushiro 1993 is not available"
  - label: aom008-ew
    kind: record
    file: knet_aomori2018_aom008/AOM0081801241951.EW
    format: auto
    component: EW
    sha256: 6a394fe1664d09dca61b28c548099c1d8c48cb571b9780b338f555597b8b6e10
    stands_in_for: "Kushiro-oki 1993, JMA Kushiro EW"
    why: "2018 Aomori-ken Toho-oki (M6.2, depth 30 km) at K-NET AOM008: an offshore subduction-zone event in the same region whose small magnitude gives the short-period-dominated content the paper notes for Kushiro EW; much weaker and shorter than the original"
  - label: tkyh12-ns
    kind: record
    file: kiknet_tohoku2011_tkyh12/TKYH121103111446.NS2
    format: auto
    component: NS
    sha256: 78e513fc88fb6f540b40443cb0fb96e0b8dd159b2674ddafab50e56e37cdf0de
    stands_in_for: "Hokkaido-Toho-oki 1994, Urawa NS"
    why: "2011 Tohoku (M9.0) recorded far from the source at KiK-net TKYH12 (Tokyo, surface): a large distant earthquake, as Urawa was for Hokkaido-Toho-oki"
  - label: tkyh12-ew
    kind: record
    file: kiknet_tohoku2011_tkyh12/TKYH121103111446.EW2
    format: auto
    component: EW
    sha256: 553080409433c005e1fae5c57696b6e8edfdd4f8aeb87a97c6c2c729f7a97123
    stands_in_for: "Hokkaido-Toho-oki 1994, Urawa EW"
    why: "second horizontal component of the same distant large-event record"
  - label: kobe-jma-ns
    kind: record
    file: kobe1995_jma_kobe_ns/kob.ns
    format: plain
    units: gal
    component: NS
    sha256: 23301e9ec6111d21a61017b97bbdccf942237a2e85895651e3ab749db13d2b3e
    stands_in_for: "Hyogoken-nanbu 1995, Kobe-kaiyokisyoudai (JMA Kobe) NS"
    why: "the same record (JMA Kobe Marine Observatory NS, 818 gal)"
  - label: takatori-ns
    kind: record
    file: kobe1995_jr_takatori_ns/takatori.NS
    format: plain
    units: gal
    component: NS
    sha256: 643bac3f0e5a3a40641d4358ad5059695f51fb54512c39f588083ccd24d3d200
    stands_in_for: "Hyogoken-nanbu 1995, Kobe-kaiyokisyoudai (JMA Kobe) EW"
    why: "JMA Kobe EW is not available; JR Takatori NS is a near-source Kobe record with the large-velocity, ~1 s pulse character the paper describes"
  - label: fukiai-ns
    kind: record
    file: kobe1995_osakagas_fukiai_ns/G_FUKIAI.ns
    format: plain
    units: gal
    component: NS
    sha256: da836e7fb76e789cc3ce8cc72d8662a72c39dfa5c803d651529e19b7150ce3f5
    stands_in_for: "Hyogoken-nanbu 1995 near-source motion (second Kobe stand-in)"
    why: "Osaka Gas Fukiai NS: another near-source Kobe record, so that the near-source class keeps two members besides JMA Kobe NS; raw record (end velocity 19 cm/s), mean removed"
  - label: tcu068-ew
    kind: record
    file: chichi1999_tcu068_ew/Chi-Chi_1999_TCU068-090.csv
    format: plain
    units: g
    component: "090"
    sha256: dc9f932a9e383e2e766cea992d36b887ba80facf113e5c816c48c635b3cc7b93
    stands_in_for: "Taiwan Chi-Chi 1999, TCU068"
    why: "the same station (TCU068, 090 = EW component, PEER/SLAMMER version)"
  - label: L1-G3
    kind: design
    ground_class: G3
    level: L1
    motion: 0
    optional: true
    stands_in_for: "L1-G3 design motion"
    why: "the runsafe L1 design motion of ground class G3 (spectrum-compatible, ground_classes/G3.yaml)"
  - label: L1-G5
    kind: design
    ground_class: G5
    level: L1
    motion: 0
    optional: true
    stands_in_for: "L1-G5 design motion"
    why: "the runsafe L1 design motion of ground class G5 (ground_classes/G5.yaml)"
  - label: L2-G3
    kind: design
    ground_class: G3
    level: L2-II
    motion: 0
    optional: true
    stands_in_for: "L2 Spectrum G3 design motions (the paper lists two, Spectrum I and II)"
    why: "only L2 Spectrum II (near-source) is available (L2 Spectrum I formulas not found, domain-facts §4.1); one motion stands for both"
