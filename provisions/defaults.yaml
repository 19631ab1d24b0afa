# Which edition `runsafe check` uses when --edition is not given. Data decides, not code: the
# 2006 envelope edition (its SI_L table derived by `runsafe derive`) when it exists, else the
# reconstruction of the 1999 sinusoidal-wave limit (rtri-1999-si-sinusoid).
schema: runsafe-defaults/1
default_edition: rtri-2006-si-envelope
default_level: L1
notes: "rtri-2006-si-envelope is a curve derived by runsafe (rigid-rocking vehicle), not the printed curve"
