# %% [markdown]
# # runsafe from Python — a worked example
#
# Run from the top of the source tree after a build (`./scripts/build.sh`):
#
#     PYTHONPATH=build/python python3 docs/examples/python_example.py   # Debian's system python3
#
# Each `# %%` cell also runs on its own in Jupyter or VS Code. Outputs go to $RUNSAFE_EXAMPLE_OUT
# (default: a temporary folder). The test python/tests/test_example.py runs this file, so it stays true.

# %%
import os
import tempfile

import numpy as np

import runsafe

out = os.environ.get("RUNSAFE_EXAMPLE_OUT") or tempfile.mkdtemp(prefix="runsafe-example-")
print("runsafe", runsafe.__version__, "- outputs in", out)

# %% [markdown]
# ## 1. One structure: the default check (`runsafe check --ground G3 --teq 0.8`)

# %%
r = runsafe.check(teq=0.8, ground="G3", level="L1")
print(r)
print(f"{r.index} = {r.response:.1f} {r.unit}, limit {r.limit:.1f} {r.unit}, "
      f"utilisation {r.utilisation:.3f}, governing motion {r.governing_motion}")
print("data status:", r.data_status["limit"], "/", r.data_status["ground"],
      "-> indicative" if r.indicative else "")
with open(os.path.join(out, "trace.json"), "w") as f:
    f.write(r.to_json())          # the same bytes as `runsafe check ... --json trace.json`
print("trace steps:", [s["id"] for s in r.trace["steps"]])

# %% [markdown]
# ## 2. The editions and ground classes the engine knows

# %%
for e in runsafe.editions():
    print(f"{e['id']:28} {e['index']}  {e['status']:10} {'(default)' if e['default'] else ''}")
print("ground classes:", [g["id"] for g in runsafe.ground_classes()])

# %% [markdown]
# ## 3. Utilisation against T_eq for two ground classes

# %%
teqs = np.round(np.arange(0.2, 2.01, 0.2), 2)
for g in ("G3", "G5"):
    u = [runsafe.check(teq=float(t), ground=g).utilisation for t in teqs]
    print(g, " ".join(f"{x:.2f}" for x in u))

# %% [markdown]
# ## 4. A record: read, spectrum, SI, and a check with the record as the site motion

# %%
rec = runsafe.read_record("data/records/kobe1995_jma_kobe_ns/kob.ns", units="gal")
print(rec, rec.metadata["sha256"][:16])
s = runsafe.spectrum(rec)                      # numpy arrays on 0.1-2.5 s
print(f"peak PSV {s.psv.max() * 100:.1f} cm/s at T = {s.periods[s.psv.argmax()]:.2f} s")
# si(): the check's SI (the default edition's definition) of this record; the check applies it to
# the crest response. Housner's and the Japanese SI value by name.
print("SI (editions)", runsafe.si(rec), "\nHousner SI", runsafe.si(rec, definition="housner").value,
      "\nJapanese SI", runsafe.si(rec, definition="jp-si").value)
site = runsafe.check(teq=0.8, motion=rec)
print("site record:", site)
# numpy in: any array with dt and units (here a scaled copy)
half = runsafe.Record(rec.samples_in("gal") * 0.5, rec.dt, units="gal", source="kob.ns x 0.5")
print("half the record:", runsafe.check(teq=0.8, motion=half).response, "vs", site.response)

# %% [markdown]
# ## 5. Errors are exceptions with the kernel's message

# %%
try:
    runsafe.check(teq=0.8, ground="G9")
except runsafe.Error as e:
    print("runsafe.Error:", e)

# %% [markdown]
# ## 6. A batch of structures (`runsafe batch docs/examples/structures.csv`)

# %%
b = runsafe.batch("docs/examples/structures.csv")
print(b)
with open(os.path.join(out, "verdicts.csv"), "w") as f:
    f.write(b.csv)                             # == runsafe batch ... --out-csv verdicts.csv
for row in b.records()[:3]:
    print(row["id"], row["status"])

# %% [markdown]
# ## 7. Scale out: a derivation as work units on Dask (docs/scaling.md)
#
# Here an in-process cluster and a two-motion set on a short T_eq grid; on a real cluster pass
# `Client("tcp://scheduler:8786")` instead.

# %%
from distributed import Client, LocalCluster

with LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None) as cluster, \
        Client(cluster) as client:
    import runsafe.dask
    res = runsafe.dask.derive("tests/data/derive/two.yaml", "rigid-rocking", client, teq_block=2,
                              teq_min=0.5, teq_max=1.0, teq_step=0.25, out=os.path.join(out, "two-si.yaml"))
    print(f"{len(res.parts)} work units merged; wrote", ", ".join(os.path.basename(p) for p in res.write()))
    b2 = runsafe.dask.batch("docs/examples/structures.csv", client, block_rows=3)
    assert b2.csv == b.csv                     # the same bytes as the single-process batch
print([l for l in res.edition.splitlines() if l.startswith("  values:")][0])
