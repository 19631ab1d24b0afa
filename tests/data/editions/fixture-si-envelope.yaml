# TEST FIXTURE — NOT A LIMIT. The numbers below are arbitrary round values chosen only to exercise
# the si-envelope plugin and the engine in tests; they come from no standard and no derivation.
schema: runsafe-edition/1
id: fixture-si-envelope
title: "TEST FIXTURE: tabulated SI_L envelope (arbitrary numbers)"
document: "none (test fixture)"
publisher: "runsafe tests"
year: 2006
status: fixture
scope:
  levels: [L1]
  source: "test fixture"
plugin: {name: si-envelope, min_version: "1.0.0"}
index: SI
si_definition: {spectrum: PSV, damping: 0.05, t1_s: 0.1, t2_s: 2.5, step_s: 0.01,
                normalisation: per_range, rule: trapezoid}
structure: {damping: 0.05}
combination: max
teq_range_s: [0.2, 2.0]
clauses: {response: "fixture clause R", limit: "fixture clause L", verdict: "fixture clause V"}
limit:
  teq_s: [0.2, 0.5, 1.0, 2.0]
  values: [40.0, 60.0, 80.0, 100.0]
  unit: cm/s
  interpolation: linear
  source: "TEST FIXTURE: arbitrary values, not derived"
assumptions:
  - {id: fixture, text: "test fixture, not a provision", alternatives: ["none"]}
provenance: {written_by: "tests (fixture)"}
