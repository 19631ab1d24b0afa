"""Assessments: :class:`Engine`, :func:`check` and the :class:`Result` with its audit trace."""
from __future__ import annotations

import json
import os
import threading
from typing import Iterable, Optional, Sequence, Union

import numpy as np

from . import _runsafe
from ._checks import PathLike, _dir_list, _shown_value
from ._runsafe import Error
from .records import Record, read_record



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
