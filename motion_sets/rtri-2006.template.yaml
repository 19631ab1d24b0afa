# Identity and wording of the editions `runsafe derive` writes from motion_sets/paper11.yaml (the
# set names this file in `edition_template:`). Everything that belongs to the standard or to the
# paper is here, as data: the kernel and the CLI write no document, year, clause or plugin name
# of their own. Schema: docs/authoring-editions.md "Derived editions". Sources: docs/sources.md §1.
schema: runsafe-edition-template/1
document: "Design Standards for Railway Structures and Commentary (Displacement Limits)"
publisher: "Railway Technical Research Institute (RTRI)"
year: 2006
method: "Luo 2008 Fig. 6 procedure"
not_from: "the printed 2006 standard"
normalisation_source: "Luo 2008 §3.1"
derived_curve_alternatives:
  - "digitise the printed Displacement-Limits curve"
  - "derive with the 58-DOF vehicle model of Luo 2008"
vehicle_criterion_alternatives:
  - "lateral wheel/rail displacement 70 mm with a multi-body model (Luo 2008 Fig. 5)"
reference_cov: "Luo 2008, with its 58-DOF model: about 0.1 for SI_L and 0.3-0.5 for PV_L"
targets:
  si:
    plugin: si-envelope
    min_version: "1.0.0"
    clauses:
      response: "Displacement Limits (2006), clause not known: response SI of the structure crest"
      limit: "Displacement Limits (2006), clause not known: SI_L (derived by runsafe, not the printed curve)"
      verdict: "Displacement Limits (2006), clause not known: running safety holds if SI <= SI_L"
  pv:
    plugin: pv-table
    min_version: "1.0.0"
    clauses:
      response: "Displacement Limits (2006), clause not known: response PV of the structure crest"
      limit: "Displacement Limits (2006), clause not known: PV_L (derived by runsafe, not the printed curve)"
      verdict: "Displacement Limits (2006), clause not known: running safety holds if PV <= PV_L"
