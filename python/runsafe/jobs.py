"""Batches and derivations, split into work units (runsafe.dask runs the units on a cluster)."""
from __future__ import annotations

import json
import os
from typing import Optional, Sequence

from . import _runsafe
from ._checks import PathLike, _dir_list
from ._runsafe import Error


class BatchResult:
    """The outputs of a batch, made by :func:`batch`.

    Attributes
    ----------
    csv, jsonl : str
        The exact texts ``runsafe batch --out-csv`` / ``--out-jsonl`` writes.
    counts : dict
        Rows per status: pass, fail, not_applicable, error, invalid.
    rows : int
        All rows, valid and invalid.
    exit_code : int
        The CLI's exit code for these counts.

    Examples
    --------
    >>> import os, tempfile
    >>> path = os.path.join(tempfile.mkdtemp(), "structures.csv")
    >>> with open(path, "w") as f:
    ...     _ = f.write("id,T_eq,ground_class,level\\nP1,0.8,G3,L1\\nP2,0.45,G2,L1\\nP3,5.0,G3,L1\\n")
    >>> b = runsafe.batch(path)
    >>> b
    BatchResult(3 rows: 2 pass, 0 fail, 1 not applicable, 0 error, 0 invalid)
    >>> b.csv.splitlines()[0].split(",")[:3]
    ['line', 'id', 'status']
    """

    def __init__(self, header: str, blocks: list):
        self.csv = header + "".join(b["csv"].decode() for b in blocks)
        self.jsonl = "".join(b["jsonl"].decode() for b in blocks)
        self.counts = {k: sum(b["counts"][k] for b in blocks)
                       for k in ("pass", "fail", "not_applicable", "error", "invalid")}
        self.rows = sum(self.counts.values())
        self.exit_code = _runsafe.batch_exit_code(*(self.counts[k] for k in
                                                    ("pass", "fail", "not_applicable", "error", "invalid")))

    def records(self) -> list:
        """The JSON lines as dicts, one per row.

        Returns
        -------
        list of dict
            Each with line, id, status, request, index, response, limit, unit, utilisation,
            margin, message, indicative, warnings, trace, columns.

        Examples
        --------
        >>> import os, tempfile
        >>> path = os.path.join(tempfile.mkdtemp(), "structures.csv")
        >>> with open(path, "w") as f:
        ...     _ = f.write("id,T_eq,ground_class,level\\nP1,0.8,G3,L1\\nP2,0.45,G2,L1\\nP3,5.0,G3,L1\\n")
        >>> [(r["id"], r["status"]) for r in runsafe.batch(path).records()]
        [('P1', 'pass'), ('P2', 'pass'), ('P3', 'not_applicable')]
        """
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
    """Rows of a batch file, valid and invalid (the unit of ``rows=`` and of row blocks).

    Parameters
    ----------
    csv : str or os.PathLike
        The batch file (docs/cli.md, ``runsafe batch``).

    Returns
    -------
    int

    Raises
    ------
    runsafe.Error
        The file cannot be read, or has no header row.

    Examples
    --------
    >>> import os, tempfile
    >>> path = os.path.join(tempfile.mkdtemp(), "structures.csv")
    >>> with open(path, "w") as f:
    ...     _ = f.write("id,T_eq,ground_class,level\\nP1,0.8,G3,L1\\nP2,0.45,G2,L1\\nP3,5.0,G3,L1\\n")
    >>> runsafe.batch_row_count(path)
    3
    """
    return _runsafe.batch_row_count(os.fspath(csv))


def batch_block(csv: PathLike, begin: int, end: int, *, allow_motion_outside: bool = False,
                **engine) -> dict:
    """One row block [begin, end) of a batch (a work unit), on an engine of its own.

    Its lines are exactly those of the whole run (``runsafe batch --rows begin:end``), so the
    blocks of a split batch concatenate to the unsplit output.

    Parameters
    ----------
    csv : str or os.PathLike
        The batch file.
    begin, end : int
        The block's rows, counted from 0 (valid and invalid rows alike).
    allow_motion_outside : bool, optional
        Allow record files outside the CSV's folder (``--allow-motion-outside``).
    **engine
        ``provisions_dir``, ``ground_dir``, ``plugin_dirs``, ``plugins``: as :class:`Engine`.

    Returns
    -------
    dict
        header (str), csv and jsonl (bytes of the block's lines), counts per status.

    Raises
    ------
    runsafe.Error
        An unreadable file, a bad row range, a bad engine option.

    Examples
    --------
    >>> import os, tempfile
    >>> path = os.path.join(tempfile.mkdtemp(), "structures.csv")
    >>> with open(path, "w") as f:
    ...     _ = f.write("id,T_eq,ground_class,level\\nP1,0.8,G3,L1\\nP2,0.45,G2,L1\\nP3,5.0,G3,L1\\n")
    >>> b = runsafe.batch_block(path, 1, 3)
    >>> b["counts"]["pass"], b["counts"]["not_applicable"]
    (1, 1)
    """
    return _runsafe.batch_rows(os.fspath(csv), int(begin), int(end), bool(allow_motion_outside),
                               **_engine_args(**engine))


def batch(csv: PathLike, *, rows: Optional[tuple] = None, allow_motion_outside: bool = False,
          **engine) -> BatchResult:
    """``runsafe batch CSV`` in this process: one verdict per row of the file.

    Parameters
    ----------
    csv : str or os.PathLike
        The batch file: columns id, T_eq [s], ground_class, level, edition (docs/cli.md).
    rows : tuple of int, optional
        ``(begin, end)``: only that block of rows (``--rows begin:end``).
    allow_motion_outside : bool, optional
        Allow record files outside the CSV's folder (``--allow-motion-outside``).
    **engine
        ``provisions_dir``, ``ground_dir``, ``plugin_dirs``, ``plugins``: as :class:`Engine`.

    Returns
    -------
    BatchResult
        The CSV and JSON-lines texts, the counts and the CLI's exit code.

    Raises
    ------
    runsafe.Error
        The file cannot be read. A bad row is not raised: it is counted as invalid.

    Examples
    --------
    >>> import os, tempfile
    >>> path = os.path.join(tempfile.mkdtemp(), "structures.csv")
    >>> with open(path, "w") as f:
    ...     _ = f.write("id,T_eq,ground_class,level\\nP1,0.8,G3,L1\\nP2,0.45,G2,L1\\nP3,5.0,G3,L1\\n")
    >>> b = runsafe.batch(path)
    >>> b.counts["pass"], b.exit_code     # 2: a row is not applicable (T_eq = 5 s)
    (2, 2)
    """
    begin, end = rows if rows is not None else (0, batch_row_count(csv))
    b = batch_block(csv, begin, end, allow_motion_outside=allow_motion_outside, **engine)
    return BatchResult(b["header"] if begin == 0 else "", [b])


_DERIVE_KEYS = ("records", "allow_motion_outside", "template", "index", "id", "title", "out", "csv", "report", "teq_min",
                "teq_max", "teq_step", "si_from_filtered", "threads", "plugin_dirs", "plugins",
                "ground_dir", "vehicle_config")


def derive_spec(motion_set: PathLike, vehicle: str = "rigid-rocking", **options) -> dict:
    """The options of ``runsafe derive`` as a dict (the spec a work unit is computed from).

    Paths are kept as given: a worker on another host must see them too.

    Parameters
    ----------
    motion_set : str or os.PathLike
        The motion set (``--motions``), e.g. ``motion_sets/paper11.yaml``.
    vehicle : str, optional
        The vehicle model plugin (default ``'rigid-rocking'``).
    **options
        records, allow_motion_outside (records outside the set's data directory), template,
        index (``'si'`` or ``'pv'``), id, title, out (the edition file name; default
        ``'derived.yaml'``), csv, report, teq_min, teq_max, teq_step [s], si_from_filtered,
        threads, plugin_dirs, plugins (``'auto'``, ``'builtin'``, ``'modules'``), ground_dir,
        vehicle_config (a dict or JSON text). None leaves an option out.

    Returns
    -------
    dict
        The spec, for :class:`DeriveJob`.

    Raises
    ------
    runsafe.Error
        An unknown option.

    Examples
    --------
    >>> spec = runsafe.derive_spec("motion_sets/paper11.yaml", teq_min=0.5, teq_max=1.0, teq_step=0.5)
    >>> spec["vehicle"], spec["teq_step"], spec["out"]
    ('rigid-rocking', 0.5, 'derived.yaml')
    >>> try:
    ...     runsafe.derive_spec("m.yaml", teq_mni=0.5)
    ... except runsafe.Error as err:
    ...     print(str(err)[:36])
    derive: unknown option 'teq_mni' (kn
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
    """The files ``runsafe derive`` writes, as texts; made by :func:`derive` and :meth:`DeriveJob.merge`.

    Attributes
    ----------
    files : dict
        Each path (as the CLI names it from ``out``) to its text, in the CLI's write order.
    csv, svg, report, edition : str
        The per (motion, T_eq) table, the Fig. 7-style plot, the stability report (Markdown) and
        the derived edition (YAML).

    Examples
    --------
    >>> import os
    >>> paper11 = os.path.join(runsafe.data_root(), "motion_sets", "paper11.yaml")
    >>> res = runsafe.derive(paper11, teq_min=0.5, teq_max=1.0, teq_step=0.5, plugins="builtin")
    >>> list(res.files)
    ['derived.csv', 'derived-report.svg', 'derived-report.md', 'derived.yaml']
    >>> "status: derived" in res.edition
    True
    """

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
        """Writes the files.

        Parameters
        ----------
        directory : str or os.PathLike, optional
            Where to write them (their base names); default: at their paths.

        Returns
        -------
        list of str
            The paths written.

        Raises
        ------
        OSError
            A file cannot be written.

        Examples
        --------
        >>> import os, tempfile
        >>> res = runsafe.derive(os.path.join(runsafe.data_root(), "motion_sets", "paper11.yaml"),
        ...                      teq_min=0.5, teq_max=1.0, teq_step=0.5, plugins="builtin")
        >>> [os.path.basename(p) for p in res.write(tempfile.mkdtemp())][-1]
        'derived.yaml'
        """
        out = []
        for name, text in self.files.items():
            p = os.path.join(os.fspath(directory), os.path.basename(name)) if directory else name
            with open(p, "w", encoding="utf-8", newline="") as f:
                f.write(text)
            out.append(p)
        return out


class DeriveJob:
    """A derivation split into work units (one motion × a block of T_eq).

    ``units(teq_block)`` lists them, ``run_unit(unit)`` computes one anywhere (a part, JSON text),
    ``merge(parts)`` gives the :class:`DeriveResult`, equal to the unsplit ``runsafe derive`` bit
    for bit.

    Parameters
    ----------
    spec : dict
        From :func:`derive_spec`.

    Raises
    ------
    runsafe.Error
        A bad spec: an unreadable motion set, a record whose SHA-256 differs, an unknown vehicle.

    Examples
    --------
    >>> import os
    >>> paper11 = os.path.join(runsafe.data_root(), "motion_sets", "paper11.yaml")
    >>> job = runsafe.DeriveJob(runsafe.derive_spec(paper11, teq_min=0.5, teq_max=1.0, teq_step=0.5,
    ...                                              plugins="builtin"))
    >>> job.motions, job.teq_count, job.labels[0]
    (11, 2, 'hachinohe-ns')
    >>> parts = [job.run_unit(u) for u in job.units(teq_block=1)]
    >>> len(parts), "status: derived" in job.merge(reversed(parts)).edition
    (22, True)
    """

    def __init__(self, spec: dict):
        self.spec = dict(spec)
        self._j = _runsafe.DeriveJob(self.spec)

    motions = property(lambda self: self._j.motions, doc="number of motions derived from")
    teq_count = property(lambda self: self._j.teq_count, doc="number of T_eq values of the grid")
    labels = property(lambda self: list(self._j.labels), doc="the motions' labels, in unit order")
    skipped = property(lambda self: list(self._j.skipped),
                       doc="the optional entries of the set that are not available ('label: reason')")
    identity = property(lambda self: self._j.identity, doc="SHA-256 of what the points depend on")
    command_line = property(lambda self: self._j.command_line, doc="the equivalent `runsafe derive` command")

    def units(self, teq_block: int = 7) -> list:
        """Every work unit as (motion, teq_begin, teq_end), motion-major.

        Parameters
        ----------
        teq_block : int, optional
            T_eq values per unit (default 7).

        Returns
        -------
        list of tuple of int
            (motion index, first T_eq index, end T_eq index).

        Examples
        --------
        >>> import os
        >>> job = runsafe.DeriveJob(runsafe.derive_spec(os.path.join(runsafe.data_root(), "motion_sets",
        ...     "paper11.yaml"), teq_min=0.5, teq_max=1.0, teq_step=0.5, plugins="builtin"))
        >>> job.units(teq_block=7)[:2]
        [(0, 0, 2), (1, 0, 2)]
        """
        return [tuple(u) for u in self._j.units(int(teq_block))]

    def run_unit(self, unit) -> str:
        """Computes one work unit.

        Parameters
        ----------
        unit : tuple of int
            One of :meth:`units`.

        Returns
        -------
        str
            The part as JSON (schema runsafe-derive-part/1).

        Raises
        ------
        runsafe.Error
            A unit outside the job.

        Examples
        --------
        >>> import json, os
        >>> job = runsafe.DeriveJob(runsafe.derive_spec(os.path.join(runsafe.data_root(), "motion_sets",
        ...     "paper11.yaml"), teq_min=0.5, teq_max=1.0, teq_step=0.5, plugins="builtin"))
        >>> json.loads(job.run_unit(job.units()[0]))["schema"]
        'runsafe-derive-part/1'
        """
        m, a, b = unit
        return self._j.run_unit(int(m), int(a), int(b))

    def merge(self, parts: Sequence[str]) -> DeriveResult:
        """The outputs from the parts, in any order.

        Parameters
        ----------
        parts : sequence of str
            The parts :meth:`run_unit` returned.

        Returns
        -------
        DeriveResult

        Raises
        ------
        runsafe.Error
            Parts of another job, gaps, overlaps.

        Examples
        --------
        >>> import os
        >>> job = runsafe.DeriveJob(runsafe.derive_spec(os.path.join(runsafe.data_root(), "motion_sets",
        ...     "paper11.yaml"), teq_min=0.5, teq_max=1.0, teq_step=0.5, plugins="builtin"))
        >>> try:
        ...     job.merge([job.run_unit(job.units()[0])])
        ... except runsafe.Error:
        ...     print("refused: parts missing")
        refused: parts missing
        """
        parts = list(parts)
        return DeriveResult(self._j.merge(parts), parts=parts)


def derive(motion_set: PathLike, vehicle: str = "rigid-rocking", *, teq_block: int = 7, **options) -> DeriveResult:
    """``runsafe derive`` in this process, through the work units (see :class:`DeriveJob`).

    Derives a limit curve (an edition) by simulating the vehicle on the motion set's records.

    Parameters
    ----------
    motion_set : str or os.PathLike
        The motion set, e.g. ``motion_sets/paper11.yaml``.
    vehicle : str, optional
        The vehicle model plugin (default ``'rigid-rocking'``).
    teq_block : int, optional
        T_eq values per work unit (default 7).
    **options
        As :func:`derive_spec` (teq_min, teq_max, teq_step [s], index, out, plugins, ...).

    Returns
    -------
    DeriveResult
        The texts of the files ``runsafe derive`` writes.

    Raises
    ------
    runsafe.Error
        A bad option, motion set or vehicle.

    Examples
    --------
    >>> import os
    >>> paper11 = os.path.join(runsafe.data_root(), "motion_sets", "paper11.yaml")
    >>> res = runsafe.derive(paper11, teq_min=0.5, teq_max=1.0, teq_step=0.5, plugins="builtin")
    >>> res.csv.splitlines()[0].split(",")[0]
    'motion'
    """
    job = DeriveJob(derive_spec(motion_set, vehicle, **options))
    return job.merge([job.run_unit(u) for u in job.units(teq_block)])
