"""runsafe: running safety of railway vehicles on structures in earthquakes (Python binding).

Every number comes from the runsafe C++ kernel, through the same calls the command line makes, so
a result here equals the CLI's for the same request bit for bit (``runsafe check --json``).
See docs/python.md.

    >>> import runsafe
    >>> r = runsafe.check(teq=0.8, ground="G3")
    >>> r.verdict, r.response, r.limit, r.unit
    >>> rec = runsafe.read_record("data/records/kobe1995_jma_kobe_ns/kob.ns", units="gal")
    >>> s = runsafe.spectrum(rec)            # numpy arrays s.periods, s.psv, ...
"""
from __future__ import annotations

import json
import os
import threading
from dataclasses import dataclass, field
from typing import Any, Iterable, Optional, Sequence, Union

import numpy as np


def _load_extension():
    """The compiled part, runsafe._runsafe: beside this file in the build tree; in an installed
    package under lib/ (the package folder is an install prefix, so that the kernel finds the
    package's data relative to the extension: docs/python.md, "Install")."""
    import glob
    import importlib.machinery
    import importlib.util
    import sys

    here = os.path.dirname(os.path.abspath(__file__))
    if any(os.path.exists(os.path.join(here, "_runsafe" + s)) for s in importlib.machinery.EXTENSION_SUFFIXES):
        return importlib.import_module(__name__ + "._runsafe")
    for suffix in importlib.machinery.EXTENSION_SUFFIXES:
        found = sorted(glob.glob(os.path.join(glob.escape(here), "lib", "**", "_runsafe" + suffix), recursive=True))
        if found:
            name = __name__ + "._runsafe"
            spec = importlib.util.spec_from_file_location(name, found[0])
            module = importlib.util.module_from_spec(spec)
            sys.modules[name] = module
            spec.loader.exec_module(module)
            return module
    raise ImportError(f"runsafe: the compiled extension _runsafe is missing from {here} (neither beside "
                      "__init__.py nor under lib/): build it (docs/python.md)")


_runsafe = _load_extension()
from ._runsafe import Error, InputError  # noqa: E402

__all__ = [
    "Error", "InputError", "Record", "Result", "Spectrum", "SiValue", "Engine",
    "read_record", "record_formats", "data_root", "bundle", "spectrum", "si", "period_grid", "check", "editions",
    "ground_classes", "batch", "batch_block", "batch_row_count", "BatchResult", "derive",
    "derive_spec", "DeriveJob", "DeriveResult", "__version__",
]

__version__ = _runsafe.__version__

PathLike = Union[str, "os.PathLike[str]"]


# --------------------------------------------------------------------------------------------
# Records


class Record:
    """A ground-motion record: samples in m/s² (numpy), time step, provenance (``metadata``).

    Made by :func:`read_record` (a file, read by the kernel's strict readers) or from samples:
    ``Record(samples, dt, units="gal")``. The kernel object is kept, so a record read here and
    passed to :func:`check` is exactly the motion the CLI's ``--motion FILE`` reads.
    """

    def __init__(self, samples=None, dt: Optional[float] = None, *, units: Optional[str] = None,
                 source: str = "python samples", _motion=None):
        if _motion is not None:
            self._m = _motion
            return
        if samples is None or dt is None or units is None:
            raise Error("Record(samples, dt, units=...): samples, dt and units are all required "
                        "(units: 'gal', 'g' or 'm/s2'; there is no default, a unit slip must not pass)")
        self._m = _runsafe.Motion(_samples_array(samples), _real(dt, "dt"), units, source)

    @property
    def samples(self) -> np.ndarray:
        """Acceleration samples in m/s² (a copy)."""
        return self._m.samples

    units = "m/s2"
    """Unit of :attr:`samples` (always m/s²; the file's own unit is ``metadata['unit']``)."""

    def samples_in(self, units: str) -> np.ndarray:
        """The samples converted to ``units`` ('gal', 'g', 'm/s2')."""
        return self._m.samples_in(units)

    @property
    def dt(self) -> float:
        """Time step [s]."""
        return self._m.dt

    @property
    def t0(self) -> float:
        return self._m.t0

    @property
    def duration(self) -> float:
        """(n − 1)·dt [s]."""
        return self._m.duration

    @property
    def pga(self) -> float:
        """Peak ground acceleration [m/s²]."""
        return self._m.pga

    @property
    def metadata(self) -> dict:
        """Provenance: source, format, station, component, event, sha256 (of the file), notes,
        unit (the unit the file's values were given in) and unit_origin."""
        return self._m.provenance

    @property
    def samples_sha256(self) -> str:
        """SHA-256 of the samples and dt, as recorded in a trace of a user motion."""
        return self._m.samples_sha256()

    def __len__(self) -> int:
        return self._m.size

    def __repr__(self) -> str:
        md = self.metadata
        return (f"Record({md['source']!r}, {len(self)} samples, dt={self.dt:g} s, "
                f"PGA={self.pga * 100:.1f} gal)")


def read_record(path: PathLike, *, units: Optional[str] = None, dt: Optional[float] = None,
                format: str = "auto", component: str = "", column: Union[int, str, None] = None,
                time_column: Union[int, str, None] = None, decimal: Optional[str] = None) -> Record:
    """Reads one component of a record file (PEER AT2, K-NET, JMA csv, COSMOS V2, eqsig, plain).

    ``units`` and ``dt`` are needed for plain files that state neither (the kernel says so).
    Plain-text and spreadsheet files take the CLI's record options (docs/records.md):
    ``column`` / ``time_column`` choose the acceleration and time columns by their header-row
    name or their number counted from 1 (as ``--column`` / ``--time-column``); ``decimal="comma"``
    declares a decimal comma (``--decimal comma``). Header rows and the separator (comma,
    semicolon, tab, blanks) are found in the file, as by the CLI.
    Raises :class:`runsafe.Error` (or its subclass InputError, with file and line) on bad input,
    with the CLI's messages.
    """
    def spec(v, what):
        if v is None:
            return ""
        if isinstance(v, bool) or not isinstance(v, (int, str)):
            raise Error(f"{what}: expected a header-row name or a column number from 1, got {v!r}")
        return str(v)
    return Record(_motion=_runsafe.read_record(os.fspath(path), format, units, dt, spec(column, "column"),
                                               component, spec(time_column, "time_column"),
                                               "" if decimal is None else decimal))


def data_root() -> str:
    """The folder of the shipped data (editions, ground classes, vehicles, motion sets, records)
    this package reads: the source tree for a build-tree package, <package>/share/runsafe for an
    installed one (``runsafe paths`` of the CLI)."""
    return _runsafe.data_root()


def record_formats() -> list:
    """Names of the record formats the kernel reads."""
    return list(_runsafe.record_formats())


def _samples_array(samples, what="samples"):
    """The samples as float64, refusing what a cast would silently change (complex, bool, text)."""
    a = np.asarray(samples)
    if np.iscomplexobj(a):
        raise Error(f"{what}: complex values are not accelerations (the imaginary part would be dropped); "
                    "pass the real part explicitly")
    if a.dtype == np.bool_ or not (np.issubdtype(a.dtype, np.number)):
        raise Error(f"{what}: expected numbers, got an array of {a.dtype}")
    return np.asarray(a, dtype=float)


def _real(value, what):
    """A real number for the kernel to judge (a bool is not one here: True would read as 1)."""
    if isinstance(value, (bool, np.bool_)) or np.iscomplexobj(value):
        raise Error(f"{what}: expected a number, got {value!r}")
    try:
        return float(value)
    except (TypeError, ValueError):
        raise Error(f"{what}: expected a number, got {value!r}") from None


def _damping(value, what="damping"):
    """A damping ratio in [0, 1): 5 for 5 % is a slip, refused."""
    if isinstance(value, (bool, np.bool_)):
        raise Error(f"{what}: expected a damping ratio in [0, 1) (0.05 = 5 %), got {value!r}")
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise Error(f"{what}: expected a damping ratio in [0, 1) (0.05 = 5 %), got {value!r}") from None
    if not (0.0 <= v < 1.0):
        raise Error(f"{what}: expected a damping ratio in [0, 1) (0.05 = 5 %), got {value!r}")
    return v


def _dir_list(dirs, what):
    """A list of directories; a single string would otherwise be read as a list of characters."""
    if isinstance(dirs, (str, bytes, os.PathLike)):
        raise Error(f"{what}: expected a list of directories, got the single {type(dirs).__name__} {dirs!r} "
                    f"(write [{dirs!r}])")
    return [os.fspath(p) for p in dirs]


def _as_motion(samples, dt, units, what="samples"):
    if isinstance(samples, Record):
        if dt is not None or units is not None:
            raise Error(f"{what}: a Record carries its own dt and units; do not pass dt= or units=")
        return samples._m
    if dt is None or units is None:
        raise Error(f"{what}: give dt= (s) and units= ('gal', 'g' or 'm/s2') with a sample array, "
                    "or pass a Record")
    return _runsafe.Motion(_samples_array(samples, what), _real(dt, "dt"), units, "python samples")


# --------------------------------------------------------------------------------------------
# Spectra and SI


@dataclass(frozen=True)
class Spectrum:
    """Elastic response spectrum (SI units): periods [s], SD [m], SV, PSV [m/s], PSA, SA [m/s²]."""
    periods: np.ndarray
    sd: np.ndarray
    sv: np.ndarray
    psv: np.ndarray
    psa: np.ndarray
    sa: np.ndarray
    damping: float


def period_grid(t1: float, t2: float, step: float) -> np.ndarray:
    """The kernel's uniform period grid t1, t1+step, …, t2 (t1 + k·step, no accumulated rounding)."""
    return _runsafe.period_grid(float(t1), float(t2), float(step))


def spectrum(samples, dt: Optional[float] = None, *, units: Optional[str] = None,
             periods: Optional[Sequence[float]] = None, damping: float = 0.05) -> Spectrum:
    """Response spectrum of a record (or of samples with ``dt`` and ``units``) — numpy in, numpy out.

    ``periods`` default: 0.1–2.5 s step 0.01 s (the grid of ``runsafe spectrum --csv``).
    """
    m = _as_motion(samples, dt, units)
    p = period_grid(0.1, 2.5, 0.01) if periods is None else np.asarray(periods, dtype=float)
    d = _runsafe.spectrum(m, p, _damping(damping))
    return Spectrum(**d)


@dataclass(frozen=True)
class SiValue:
    """A spectral intensity with the definition that produced it."""
    value: float        #: in ``unit`` (cm or cm/s), as the CLI prints it
    unit: str
    value_si: float     #: in m or m/s
    name: str
    definition: str     #: one-line text of the definition


def si(samples, dt: Optional[float] = None, *, units: Optional[str] = None,
       definition: Union[str, dict] = "edition", edition: Optional[str] = None,
       provisions_dir: Optional[PathLike] = None) -> SiValue:
    """Spectral intensity of a record. ``definition`` 'edition' (the default) is the SI the check
    uses, read from ``edition`` (default: the default edition) of ``provisions_dir`` — the first SI of
    ``runsafe spectrum``; the check applies it to the crest response, this gives it of the record.
    'housner' (PSV, h=0.05, 0.1–2.5 s, c=1, in cm), 'jp-si' (SV, h=0.20, c=1/2.4) or a dict with
    keys spectrum, damping, t1, t2, step, normalisation ('none' or 'range'), name give the other
    variants. Until 2026-12-25 the default was 'housner'."""
    m = _as_motion(samples, dt, units)
    if isinstance(definition, dict):
        d = _runsafe.si(m, "custom", definition)
    else:
        d = _runsafe.si(m, str(definition), {}, edition or "",
                        os.fspath(provisions_dir) if provisions_dir else "")
    return SiValue(**d)


# --------------------------------------------------------------------------------------------
# Assessments


class Result:
    """The verdict of one assessment, with its audit trace.

    ``verdict`` is 'pass', 'fail' or 'not_applicable' (an error verdict is raised as
    :class:`runsafe.Error`, whose ``result`` attribute holds this object). ``to_json()`` is the
    exact text ``runsafe check --json`` writes for the same request.
    """

    def __init__(self, d: dict):
        self._d = d
        self._trace = None
        self._engine = None  # the Engine that computed it (for bundle())

    verdict = property(lambda self: self._d["status"], doc="'pass', 'fail', 'not_applicable' or 'error'")
    status = verdict
    passed = property(lambda self: self._d["status"] == "pass")
    index = property(lambda self: self._d["index"], doc="'SI' or 'PV'")
    response = property(lambda self: self._d["response"], doc="combined response index, in unit")
    limit = property(lambda self: self._d["limit"], doc="the edition's limit at T_eq, in unit")
    unit = property(lambda self: self._d["unit"])
    utilisation = property(lambda self: self._d["utilisation"], doc="response / limit")
    margin = property(lambda self: self._d["margin"], doc="limit − response, in unit")
    message = property(lambda self: self._d["message"])
    indicative = property(lambda self: self._d["indicative"],
                          doc="True when the verdict rests on data that is not printed or digitised")
    indicative_reasons = property(lambda self: list(self._d["indicative_reasons"]))
    warnings = property(lambda self: list(self._d["warnings"]),
                        doc="the plausibility warnings the verdict rests on (unit, time step, duration of "
                            "the motion); a pass with warnings is only as good as its record "
                            "(``strict=True`` makes it an error)")
    exit_code = property(lambda self: self._d["exit_code"], doc="the CLI's exit code (0 pass, 1 fail, 2 n/a, 3 error)")

    @property
    def trace(self) -> dict:
        """The audit trace (schema runsafe-trace/1) as a dict."""
        if self._trace is None:
            self._trace = json.loads(self._d["trace_json"])
        return self._trace

    def to_json(self) -> str:
        """The trace JSON, byte for byte what ``runsafe check --json FILE`` writes."""
        return self._d["trace_json"]

    def bundle(self, **kwargs) -> bytes:
        """The audit bundle of this result, made on the engine that computed it: see Engine.bundle."""
        return (self._engine or _engine()).bundle(self, **kwargs)

    edition = property(lambda self: self._d["edition"], doc="the edition id the request resolved to")
    combination = property(lambda self: self._d["combination"], doc="'max' or 'mean' over the motions")
    vehicle = property(lambda self: self._d["vehicle"] or None,
                       doc="the vehicle model behind the edition's limit (its basis.vehicle, e.g. "
                           "'multibody 1.1.0 (shinkansen-200-type)'); None when the edition names none")

    @property
    def data_status(self) -> dict:
        """How far the data can be trusted: {'limit': the edition's status ('derived', 'printed',
        ...), 'ground': the ground-class level's status (None with a user motion), 'levels': the
        seismic levels the edition applies to, 'indicative': bool, 'reasons': [...]}."""
        d = self._d
        return {"limit": d["edition_status"] or None, "ground": d["ground_status"] or None,
                "levels": list(d["edition_levels"]), "indicative": d["indicative"],
                "reasons": list(d["indicative_reasons"])}

    @property
    def motions(self) -> list:
        """Each motion's own response: dicts with label, file, sha256, response, unit."""
        return [dict(m) for m in self._d["motions"]]

    @property
    def governing_motion(self) -> Optional[str]:
        """Label of the motion whose response governs (combination 'max': the largest); None for
        a mean, or when no motion was evaluated (not applicable before the response step)."""
        ms = self._d["motions"]
        if not ms or self._d["combination"] != "max":
            return None
        return max(ms, key=lambda m: m["response"])["label"]

    def __repr__(self) -> str:
        if self.verdict in ("pass", "fail"):
            return (f"Result({self.verdict}, {self.index} = {self.response:.4g} {self.unit}, "
                    f"limit {self.limit:.4g} {self.unit}{', indicative' if self.indicative else ''}"
                    f"{', %d warning(s)' % len(self.warnings) if self.warnings else ''})")
        return f"Result({self.verdict}: {self.message})"



def _shown_value(v) -> str:
    """A value for an error message: an array or a list is described, never echoed whole (one
    period is expected; a sweep is one check per T_eq), and a long text is cut."""
    size = getattr(v, "size", None) if isinstance(v, np.ndarray) else (len(v) if isinstance(v, (list, tuple)) else None)
    if size is not None and size != 1:
        return (f"{type(v).__name__} of {size} values (teq takes one period: check each T_eq in turn, "
                "e.g. [check(teq=t, ...) for t in teqs])")
    r = repr(v)
    return r if len(r) <= 60 else r[:57] + "..."


class Engine:
    """Loads plugins, editions and ground classes once; assesses many requests.

    ``provisions_dir`` / ``ground_dir``: empty = the defaults of the CLI ($RUNSAFE_PROVISIONS_DIR,
    $RUNSAFE_GROUND_DIR, else the shipped folders). ``plugin_dirs`` are searched first.
    ``plugins``: 'auto' (modules on the search path, built-ins fill in — the CLI default),
    'builtin' (no dlopen, like ``--builtin-plugins``) or 'modules' (``--no-builtin-plugins``).
    Calls on one Engine are serialised (the kernel engine is not re-entrant).
    """

    def __init__(self, provisions_dir: Optional[PathLike] = None, ground_dir: Optional[PathLike] = None,
                 plugin_dirs: Iterable[PathLike] = (), plugins: str = "auto"):
        self._e = _runsafe.Engine(_dir_list(plugin_dirs, "plugin_dirs"), plugins,
                                  os.fspath(provisions_dir) if provisions_dir else "",
                                  os.fspath(ground_dir) if ground_dir else "")
        self._lock = threading.Lock()

    def assess(self, teq: float, ground: Optional[str] = None, level: Optional[str] = None,
               edition: Optional[str] = None, motion: Union[None, Record, PathLike] = None, *,
               motion_units: Optional[str] = None, motion_dt: Optional[float] = None,
               motion_format: str = "auto", strict: bool = False) -> Result:
        """Assesses one structure: ``teq`` [s] with a ground class (``ground='G3'``, ``level``) or a
        user motion (a :class:`Record` or a record file, read as ``check --motion FILE``).
        Raises :class:`runsafe.Error` for an error verdict (bad request, unusable data). With
        ``strict=True`` (``check --strict``) a verdict that rests on a plausibility warning
        (``Result.warnings``) is an error verdict."""
        if isinstance(teq, (bool, np.bool_)):  # True is not 1 s
            raise Error(f"teq: expected a period in s > 0, got {_shown_value(teq)}")
        try:
            teq_f = float(teq)
        except (TypeError, ValueError):
            raise Error(f"teq: expected a period in s > 0, got {_shown_value(teq)}") from None
        if not (teq_f > 0.0 and np.isfinite(teq_f)):
            raise Error(f"teq: expected a period in s > 0, got {_shown_value(teq)}")
        m = None
        if motion is not None:
            if isinstance(motion, Record):
                m = motion._m
            else:
                m = read_record(motion, units=motion_units, dt=motion_dt, format=motion_format)._m
        with self._lock:
            d = self._e.assess(edition or "", ground or "", level or "", teq_f, m, bool(strict))
        r = Result(d)
        r._engine = self
        if r.verdict == "error":
            e = Error(r.message)
            e.result = r
            raise e
        return r

    def editions(self) -> list:
        """The editions this engine loaded: dicts with id, title, status, levels, index, plugin,
        unit, teq_range_s, file, default."""
        return list(self._e.editions())

    def ground_classes(self) -> list:
        """The ground classes: dicts with id, name, status, standard, levels (id, status,
        description, motions), file."""
        return list(self._e.ground_classes())

    @property
    def default_edition(self) -> str:
        return self._e.default_edition()

    def bundle(self, result: Union["Result", str], *, motion: Union[None, PathLike, Sequence[PathLike]] = None,
               motion_units: Optional[str] = None, motion_dt: Optional[float] = None, motion_format: str = "auto",
               sign_key: Optional[PathLike] = None) -> bytes:
        """The audit bundle (``runsafe bundle``, docs/bundle.md) of a :class:`Result` or a trace JSON
        text, as bytes of a ``.rsb`` file: the trace, the data files it names, the plugin identity,
        the report and a SHA-256 manifest, signed with the Ed25519 key file ``sign_key`` if given.
        The trace must reproduce on this engine. A trace of user records needs the record files
        (``motion``: one path or a list, read with ``motion_units``/``motion_dt``/``motion_format``)."""
        text = result.to_json() if isinstance(result, Result) else str(result)
        files = [] if motion is None else [motion] if isinstance(motion, (str, os.PathLike)) else list(motion)
        with self._lock:
            return self._e.bundle(text, [os.fspath(f) for f in files], motion_format, motion_units,
                                  None if motion_dt is None else float(motion_dt),
                                  os.fspath(sign_key) if sign_key else "")

    def batch_block(self, csv: PathLike, begin: int, end: int, *, allow_motion_outside: bool = False) -> dict:
        """One batch row block on this engine (its response cache carries over to later blocks):
        see :func:`runsafe.batch_block`."""
        with self._lock:
            return self._e.batch_rows(os.fspath(csv), int(begin), int(end), bool(allow_motion_outside))


_default_engine: Optional[Engine] = None
_default_lock = threading.Lock()


def _engine() -> Engine:
    global _default_engine
    with _default_lock:
        if _default_engine is None:
            _default_engine = Engine()
        return _default_engine


def check(teq: float, ground: Optional[str] = None, level: Optional[str] = None,
          edition: Optional[str] = None, motion: Union[None, Record, PathLike] = None, **kwargs) -> Result:
    """``runsafe check`` on the default engine (shipped data, default plugins). See Engine.assess."""
    return _engine().assess(teq, ground=ground, level=level, edition=edition, motion=motion, **kwargs)


def bundle(result: Union["Result", str], **kwargs) -> bytes:
    """The audit bundle of a Result or trace JSON on the default engine (see Engine.bundle)."""
    return _engine().bundle(result, **kwargs)


def editions() -> list:
    """The editions of the default engine (see Engine.editions)."""
    return _engine().editions()


def ground_classes() -> list:
    """The ground classes of the default engine (see Engine.ground_classes)."""
    return _engine().ground_classes()


# --------------------------------------------------------------------------------------------
# Batches and derivations, split into work units (runsafe.dask runs the units on a cluster)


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
