# A reduced motion set for the scale-out tests (tests/unit/test_scale.cpp, python/tests/test_dask.py):
# two shipped records of paper11.yaml, so a derivation over a short T_eq grid takes seconds.
schema: runsafe-motion-set/1
id: two
title: "Two shipped records (scale-out tests)"
description: "Kobe JMA NS and Hachinohe NS, as in motion_sets/paper11.yaml"
normalise_pga_gal: 100
edition_template: ../../../motion_sets/rtri-2006.template.yaml
motions:
  - label: kobe-ns
    kind: record
    file: ../../../data/records/kobe1995_jma_kobe_ns/kob.ns
    format: plain
    units: gal
    sha256: 23301e9ec6111d21a61017b97bbdccf942237a2e85895651e3ab749db13d2b3e
    stands_in_for: "test"
    why: "a short, strong near-source record"
  - label: hachinohe-ns
    kind: record
    file: ../../../data/records/tokachioki1968_hachinohe_ns/HACHNS.dat
    format: plain
    units: gal
    component: NS
    sha256: 68af422dae52e668471313025dfbbbcebe782b8147afcf9770b0af531314a860
    stands_in_for: "test"
    why: "a long subduction-zone record"
