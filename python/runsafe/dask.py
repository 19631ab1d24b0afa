"""runsafe on Dask distributed: derivations and batches as independent work units.

    from distributed import Client, LocalCluster
    import runsafe.dask
    client = Client(LocalCluster(n_workers=2, threads_per_worker=1))   # or Client("tcp://host:8786")
    res = runsafe.dask.derive("motion_sets/paper11.yaml", "rigid-rocking", client, out="si.yaml")
    res.write()                                # the files `runsafe derive --out si.yaml` writes
    b = runsafe.dask.batch("structures.csv", client)
    open("verdicts.csv", "w").write(b.csv)     # == runsafe batch structures.csv --out-csv ...

A derive unit is one motion × a block of T_eq (``teq_block``), a batch unit a block of rows
(``block_rows``). Every unit runs the same kernel code as the CLI and the merge is deterministic,
so the result equals the single-machine CLI run bit for bit, whatever the cluster (docs/scaling.md).
Workers need ``runsafe`` importable and the input files (motion set, records, CSV, data
directories) at the same paths as the client.
"""
from __future__ import annotations

import functools
import json
import os
import threading
from typing import Optional

from . import _runsafe
from ._checks import PathLike
from .assessment import Engine
from .jobs import BatchResult, DeriveJob, DeriveResult, _engine_args, batch_row_count, derive_spec

__all__ = ["derive", "batch", "derive_unit", "batch_block"]

_jobs_lock = threading.Lock()


@functools.lru_cache(maxsize=8)
def _job(spec_json: str) -> "_runsafe.DeriveJob":
    # One prepared job per worker process and spec: the motion set is read and checked once,
    # not once per unit (DeriveJob's const members are thread-safe).
    return _runsafe.DeriveJob(json.loads(spec_json))


def derive_unit(spec_json: str, unit, identity: str) -> str:
    """Task: one derive work unit on a worker; the part (JSON). Refuses to run if the worker's
    job (its files, its runsafe version) differs from the client's."""
    with _jobs_lock:
        job = _job(spec_json)
    if job.identity != identity:
        raise _runsafe.Error(f"derive unit {tuple(unit)}: this worker's job differs from the client's "
                             f"({job.identity[:16]} vs {identity[:16]}): other input files or another "
                             "runsafe version on this host")
    m, a, b = unit
    return job.run_unit(int(m), int(a), int(b))


@functools.lru_cache(maxsize=4)
def _engine(engine_json: str) -> Engine:
    # One engine per worker process and engine options: later blocks reuse its loaded data and
    # response cache (the verdicts are the same bits either way; the engine serialises its calls).
    e = json.loads(engine_json)
    return Engine(provisions_dir=e["provisions_dir"], ground_dir=e["ground_dir"], plugin_dirs=e["plugin_dirs"],
                  plugins=e["plugins"])


def batch_block(csv: str, begin: int, end: int, allow_outside: bool, engine: dict) -> dict:
    """Task: one batch row block [begin, end) on a worker."""
    with _jobs_lock:
        eng = _engine(json.dumps(engine, sort_keys=True))
    return eng.batch_block(csv, begin, end, allow_motion_outside=allow_outside)


def _gather(client, futures, progress: bool):
    if progress:
        from distributed import progress as dask_progress
        dask_progress(futures)  # a text bar on a console, a widget in a notebook
    return client.gather(futures)


def derive(motion_set: PathLike, vehicle: str = "rigid-rocking", client=None, *, teq_block: int = 7,
           progress: bool = False, **options) -> DeriveResult:
    """``runsafe derive`` over a Dask cluster: one task per (motion × ``teq_block`` T_eq) unit.

    ``options`` are those of :func:`runsafe.derive_spec` (out, index, teq_min/max/step, records,
    template, vehicle_config, ...). ``threads`` (per unit) defaults to 1: Dask's worker threads
    are the parallelism. Returns the files `runsafe derive` writes, as texts (``.write()``).
    """
    if client is None:
        from distributed import get_client
        client = get_client()
    options.setdefault("threads", 1)
    spec = derive_spec(motion_set, vehicle, **options)
    job = DeriveJob(spec)  # on the client: validates the request and fixes the identity
    spec_json = json.dumps(spec, sort_keys=True)
    units = job.units(teq_block)
    futures = [client.submit(derive_unit, spec_json, u, job.identity, pure=False,
                             key=f"runsafe-derive-{job.identity[:12]}-{u[0]}-{u[1]}-{u[2]}") for u in units]
    parts = _gather(client, futures, progress)
    return job.merge(parts)


def batch(csv: PathLike, client=None, *, block_rows: int = 500, progress: bool = False,
          allow_motion_outside: bool = False, **engine) -> BatchResult:
    """``runsafe batch CSV`` over a Dask cluster: one task per block of ``block_rows`` rows.

    Engine options as :class:`runsafe.Engine` (provisions_dir, ground_dir, plugin_dirs, plugins).
    ``.csv`` / ``.jsonl`` of the result equal the CLI's ``--out-csv`` / ``--out-jsonl`` files.
    """
    if client is None:
        from distributed import get_client
        client = get_client()
    if block_rows < 1:
        raise _runsafe.Error(f"block_rows: expected a number >= 1, got {block_rows}")
    path = os.fspath(csv)
    n = batch_row_count(path)
    eng = _engine_args(**engine)
    blocks = [(b, min(n, b + block_rows)) for b in range(0, n, block_rows)] or [(0, 0)]
    futures = [client.submit(batch_block, path, a, b, allow_motion_outside, eng, pure=False) for a, b in blocks]
    results = _gather(client, futures, progress)
    return BatchResult(results[0]["header"], results)
