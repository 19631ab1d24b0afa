# TEST FIXTURE — NOT A LIMIT. Arbitrary round values to exercise the pv-table plugin in tests.
schema: runsafe-edition/1
id: fixture-pv-table
title: "TEST FIXTURE: tabulated PV_L (arbitrary numbers)"
document: "none (test fixture)"
publisher: "runsafe tests"
year: 2006
status: fixture
scope:
  levels: [L1]
  source: "test fixture"
plugin: {name: pv-table, min_version: "1.0.0"}
index: PV
si_definition: {spectrum: PSV, damping: 0.05, t1_s: 0.1, t2_s: 2.5, step_s: 0.01,
                normalisation: per_range, rule: trapezoid}
structure: {damping: 0.05}
combination: mean
teq_range_s: [0.2, 2.0]
clauses: {response: "fixture clause R", limit: "fixture clause L", verdict: "fixture clause V"}
limit:
  teq_s: [0.2, 2.0]
  values: [10.0, 30.0]
  unit: cm/s
  interpolation: log-log
  source: "TEST FIXTURE: arbitrary values, not derived"
assumptions: []
