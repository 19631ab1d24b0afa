"""Batches and derivations, split into work units (runsafe.dask runs the units on a cluster)."""
from __future__ import annotations

import json
import os
from typing import Optional, Sequence

from . import _runsafe
from ._checks import PathLike, _dir_list
from ._runsafe import Error



class BatchResult:
    """The outputs of a batch: ``csv`` and ``jsonl`` are the exact texts ``runsafe batch
    --out-csv/--out-jsonl`` writes; ``counts`` per status; ``exit_code`` as the CLI's."""

    def __init__(self, header: str, blocks: list):
        self.csv = header + "".join(b["csv"].decode() for b in blocks)
        self.jsonl = "".join(b["jsonl"].decode() for b in blocks)
        self.counts = {k: sum(b["counts"][k] for b in blocks)
                       for k in ("pass", "fail", "not_applicable", "error", "invalid")}
        self.rows = sum(self.counts.values())
        self.exit_code = _runsafe.batch_exit_code(*(self.counts[k] for k in
                                                    ("pass", "fail", "not_applicable", "error", "invalid")))

    def records(self) -> list:
        """The JSON lines as dicts."""
        return [json.loads(line) for line in self.jsonl.splitlines() if line]

    def __repr__(self) -> str:
        c = self.counts
        return (f"BatchResult({self.rows} rows: {c['pass']} pass, {c['fail']} fail, "
                f"{c['not_applicable']} not applicable, {c['error']} error, {c['invalid']} invalid)")


def _engine_args(provisions_dir=None, ground_dir=None, plugin_dirs=(), plugins="auto"):
    return dict(plugin_dirs=_dir_list(plugin_dirs, "plugin_dirs"), plugins=plugins,
                provisions_dir=os.fspath(provisions_dir) if provisions_dir else "",
                ground_dir=os.fspath(ground_dir) if ground_dir else "")


def batch_row_count(csv: PathLike) -> int:
    """Rows of a batch file, valid and invalid (the unit of ``rows=`` and of row blocks)."""
    return _runsafe.batch_row_count(os.fspath(csv))


def batch_block(csv: PathLike, begin: int, end: int, *, allow_motion_outside: bool = False,
                **engine) -> dict:
    """One row block [begin, end) of a batch (a work unit): its CSV lines, JSON lines and counts,
    exactly the lines of the whole run (``runsafe batch --rows begin:end``)."""
    return _runsafe.batch_rows(os.fspath(csv), int(begin), int(end), bool(allow_motion_outside),
                               **_engine_args(**engine))


def batch(csv: PathLike, *, rows: Optional[tuple] = None, allow_motion_outside: bool = False,
          **engine) -> BatchResult:
    """``runsafe batch CSV`` in this process (``rows=(A, B)``: only that block).
    Engine options as :class:`Engine` (provisions_dir, ground_dir, plugin_dirs, plugins)."""
    begin, end = rows if rows is not None else (0, batch_row_count(csv))
    b = batch_block(csv, begin, end, allow_motion_outside=allow_motion_outside, **engine)
    return BatchResult(b["header"] if begin == 0 else "", [b])


_DERIVE_KEYS = ("records", "allow_motion_outside", "template", "index", "id", "title", "out", "csv", "report", "teq_min",
                "teq_max", "teq_step", "si_from_filtered", "threads", "plugin_dirs", "plugins",
                "ground_dir", "vehicle_config")


def derive_spec(motion_set: PathLike, vehicle: str = "rigid-rocking", **options) -> dict:
    """The options of ``runsafe derive`` as a dict (the spec a work unit is computed from).

    Keys: records, allow_motion_outside (records outside the set's data directory), template,
    index ('si'/'pv'), id, title, out (the edition file name; default
    '<motion set id>-derived.yaml'), csv, report, teq_min, teq_max, teq_step, si_from_filtered,
    threads, plugin_dirs, plugins ('auto', 'builtin', 'modules'), ground_dir, vehicle_config (a
    dict or JSON text). Paths are kept as given: a worker on another host must see them too.
    """
    spec = {"motions": os.fspath(motion_set), "vehicle": vehicle}
    for k, v in options.items():
        if k not in _DERIVE_KEYS:
            raise Error(f"derive: unknown option '{k}' (known: {', '.join(_DERIVE_KEYS)})")
        if v is None:
            continue
        if k == "vehicle_config" and not isinstance(v, str):
            v = json.dumps(v)
        elif k in ("records", "template", "out", "csv", "report", "ground_dir"):
            v = os.fspath(v)
        elif k == "plugin_dirs":
            v = [os.fspath(p) for p in v]
        spec[k] = v
    spec.setdefault("out", "derived.yaml")
    return spec


class DeriveResult:
    """The files ``runsafe derive`` writes, as texts: ``files`` maps each path (as the CLI names it
    from ``out``) to its text, in the CLI's write order (CSV, SVG, report, edition)."""

    def __init__(self, files: dict, summary: str = "", parts: Optional[list] = None):
        self.files = {k: v.decode() for k, v in files.items()}
        self.summary = summary
        self.parts = parts or []

    def _pick(self, i):
        return list(self.files.values())[i]

    csv = property(lambda self: self._pick(0), doc="per (motion, T_eq) table")
    svg = property(lambda self: self._pick(1), doc="Fig. 7-style plot")
    report = property(lambda self: self._pick(2), doc="stability report (Markdown)")
    edition = property(lambda self: self._pick(3), doc="the derived edition (YAML)")

    def write(self, directory: Optional[PathLike] = None) -> list:
        """Writes the files (under ``directory`` when given, else at their paths); returns the paths."""
        out = []
        for name, text in self.files.items():
            p = os.path.join(os.fspath(directory), os.path.basename(name)) if directory else name
            with open(p, "w", encoding="utf-8", newline="") as f:
                f.write(text)
            out.append(p)
        return out


class DeriveJob:
    """A derivation split into work units (one motion × a block of T_eq): ``units(teq_block)``,
    ``run_unit(unit)`` → a part (JSON text) computable anywhere, ``merge(parts)`` → DeriveResult
    equal to the unsplit ``runsafe derive`` bit for bit."""

    def __init__(self, spec: dict):
        self.spec = dict(spec)
        self._j = _runsafe.DeriveJob(self.spec)

    motions = property(lambda self: self._j.motions)
    teq_count = property(lambda self: self._j.teq_count)
    labels = property(lambda self: list(self._j.labels))
    skipped = property(lambda self: list(self._j.skipped))
    identity = property(lambda self: self._j.identity, doc="SHA-256 of what the points depend on")
    command_line = property(lambda self: self._j.command_line)

    def units(self, teq_block: int = 7) -> list:
        """Every work unit as (motion, teq_begin, teq_end), motion-major."""
        return [tuple(u) for u in self._j.units(int(teq_block))]

    def run_unit(self, unit) -> str:
        """Computes one work unit; the part as JSON (schema runsafe-derive-part/1)."""
        m, a, b = unit
        return self._j.run_unit(int(m), int(a), int(b))

    def merge(self, parts: Sequence[str]) -> DeriveResult:
        """The outputs from parts in any order (refused: parts of another job, gaps, overlaps)."""
        parts = list(parts)
        return DeriveResult(self._j.merge(parts), parts=parts)


def derive(motion_set: PathLike, vehicle: str = "rigid-rocking", *, teq_block: int = 7, **options) -> DeriveResult:
    """``runsafe derive`` in this process, through the work units (see :class:`DeriveJob`)."""
    job = DeriveJob(derive_spec(motion_set, vehicle, **options))
    return job.merge([job.run_unit(u) for u in job.units(teq_block)])
