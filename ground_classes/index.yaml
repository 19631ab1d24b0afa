# What the 2012 Seismic Design standard defines but this directory does not ship. runsafe refuses
# these ids with the reason below instead of inventing values (GroundCatalog::at, GroundClass::level);
# `runsafe grounds` lists them. Sources: docs/sources.md §2. Schema: docs/ground-classes.md "Index".
schema: runsafe-ground-index/1
standard: "Design Standards for Railway Structures and Commentary (Seismic Design), RTRI 2012"
not_shipped:
  classes:
    - id: G6
      name: "a ground class of the 2012 standard (definition: docs/sources.md §2)"
      reason: "the 2012 Seismic Design standard defines it, but its spectra were not available to this project and are not invented"
    - id: G7
      name: "a ground class of the 2012 standard (definition: docs/sources.md §2)"
      reason: "the 2012 Seismic Design standard defines it, but its spectra were not available to this project and are not invented"
  levels:
    - id: L2-I
      name: "L2 Spectrum I, interplate"
      reason: "its formulas were not available to this project and are not invented"
