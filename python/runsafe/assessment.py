"""Assessments: :class:`Engine` and the :class:`Result` with its audit trace (:func:`check` and the
other calls on the default engine: default_engine.py, re-exported here)."""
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


def _period(teq) -> float:
    """T_eq as a float, or the CLI's error for --teq (True is not 1 s)."""
    if isinstance(teq, (bool, np.bool_)):
        raise Error(f"teq: expected a period in s > 0, got {_shown_value(teq)}")
    try:
        teq_f = float(teq)
    except (TypeError, ValueError):
        raise Error(f"teq: expected a period in s > 0, got {_shown_value(teq)}") from None
    if not (teq_f > 0.0 and np.isfinite(teq_f)):
        raise Error(f"teq: expected a period in s > 0, got {_shown_value(teq)}")
    return teq_f


class Result:
    """The verdict of one assessment, with its audit trace.

    ``verdict`` is 'pass', 'fail' or 'not_applicable' (an error verdict is raised as
    :class:`runsafe.Error`, whose ``result`` attribute holds this object). ``to_json()`` is the
    exact text ``runsafe check --json`` writes for the same request. Made by :func:`check` and
    :meth:`Engine.assess`, not by hand.

    Attributes
    ----------
    verdict : str
        ``'pass'`` (response <= limit), ``'fail'`` or ``'not_applicable'``.
    index : str
        The response index the edition compares: ``'SI'`` or ``'PV'``.
    response, limit : float
        The combined response and the edition's limit at T_eq, in ``unit`` (``'cm/s'``).
    utilisation : float
        response / limit (> 1 fails).
    margin : float
        limit − response, in ``unit``.
    indicative : bool
        True when the verdict rests on data that is not printed or digitised (``data_status``
        says which); every verdict on the shipped data is indicative.
    trace : dict
        The audit trace (schema runsafe-trace/1).

    Examples
    --------
    >>> r = runsafe.check(teq=0.8, ground="G3", level="L1")
    >>> r.verdict, r.index, r.unit
    ('pass', 'SI', 'cm/s')
    >>> round(r.response, 1), round(r.limit, 1), round(r.utilisation, 3)
    (113.1, 176.7, 0.64)
    >>> r.indicative, r.data_status["limit"]
    (True, 'derived')
    >>> r.governing_motion, r.exit_code
    ('G3-L1-3', 0)
    >>> r.trace["schema"]
    'runsafe-trace/1'
    """

    def __init__(self, d: dict):
        self._d = d
        self._trace = None
        self._engine = None  # the Engine that computed it (for bundle())

    verdict = property(lambda self: self._d["status"], doc="'pass', 'fail', 'not_applicable' or 'error'")
    status = verdict
    passed = property(lambda self: self._d["status"] == "pass", doc="True for a pass verdict")
    index = property(lambda self: self._d["index"], doc="'SI' or 'PV'")
    response = property(lambda self: self._d["response"], doc="combined response index, in unit")
    limit = property(lambda self: self._d["limit"], doc="the edition's limit at T_eq, in unit")
    unit = property(lambda self: self._d["unit"], doc="unit of response, limit and margin ('cm/s')")
    utilisation = property(lambda self: self._d["utilisation"], doc="response / limit")
    margin = property(lambda self: self._d["margin"], doc="limit − response, in unit")
    message = property(lambda self: self._d["message"], doc="the verdict in words, as the CLI prints it")
    indicative = property(lambda self: self._d["indicative"],
                          doc="True when the verdict rests on data that is not printed or digitised")
    indicative_reasons = property(lambda self: list(self._d["indicative_reasons"]),
                                  doc="why the verdict is indicative, in words (empty when it is not)")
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
        """The trace JSON, byte for byte what ``runsafe check --json FILE`` writes.

        Returns
        -------
        str
            The trace as JSON text (schema runsafe-trace/1, docs/trace-schema.md).

        Examples
        --------
        >>> import json
        >>> text = runsafe.check(teq=0.8, ground="G3").to_json()
        >>> json.loads(text)["request"]["ground_class"]
        'G3'
        """
        return self._d["trace_json"]

    def bundle(self, **kwargs) -> bytes:
        """The audit bundle of this result, made on the engine that computed it.

        Parameters
        ----------
        **kwargs
            As :meth:`Engine.bundle` (``motion``, ``motion_units``, ``motion_dt``,
            ``motion_format``, ``sign_key``).

        Returns
        -------
        bytes
            The ``.rsb`` file's bytes (docs/bundle.md).

        Raises
        ------
        runsafe.Error
            The trace does not reproduce on the engine, or a record file is missing.

        Examples
        --------
        >>> data = runsafe.check(teq=0.8, ground="G3").bundle()
        >>> data[:4]
        b'RUNS'
        """
        return (self._engine or _engine()).bundle(self, **kwargs)

    edition = property(lambda self: self._d["edition"], doc="the edition id the request resolved to")
    combination = property(lambda self: self._d["combination"], doc="'max' or 'mean' over the motions")
    vehicle = property(lambda self: self._d["vehicle"] or None,
                       doc="the vehicle model behind the edition's limit (its basis.vehicle, e.g. "
                           "'multibody 1.1.0 (shinkansen-200-type)'); None when the edition names none; "
                           "the car's calibration label is in edition_title")
    edition_title = property(lambda self: self._d["edition_title"],
                             doc="the edition's title, as `runsafe check` prints it beside the verdict: what "
                                 "the limit rests on ('derived by runsafe', 'not the printed curve', and for "
                                 "the Japanese-type car 'calibrated to published behaviour, not a "
                                 "manufacturer's data')")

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

    Calls on one Engine are serialised (the kernel engine is not re-entrant): use one engine per
    thread for parallel assessments, or ``runsafe.dask``.

    Parameters
    ----------
    provisions_dir : str or os.PathLike, optional
        Folder of the editions; default as the CLI: ``$RUNSAFE_PROVISIONS_DIR``, else the shipped
        ``provisions/``.
    ground_dir : str or os.PathLike, optional
        Folder of the ground classes; default ``$RUNSAFE_GROUND_DIR``, else the shipped one.
    plugin_dirs : list of str or os.PathLike, optional
        Folders of plugin modules, searched first (a list: a single string is refused).
    plugins : {'auto', 'builtin', 'modules'}, optional
        ``'auto'`` (default, as the CLI: modules on the search path, built-ins fill in),
        ``'builtin'`` (no dlopen, ``--builtin-plugins``) or ``'modules'``
        (``--no-builtin-plugins``).

    Raises
    ------
    runsafe.Error
        An unreadable folder, an unknown ``plugins`` value, a single string as ``plugin_dirs``.

    Examples
    --------
    >>> e = runsafe.Engine(plugins="builtin")
    >>> r = e.assess(0.8, ground="G3")
    >>> r.verdict, round(r.response, 1)
    ('pass', 113.1)
    >>> e.default_edition
    'rtri-2006-si-design-multibody'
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
        """Assesses one structure (``runsafe check``): its T_eq with a ground class or a user motion.

        Parameters
        ----------
        teq : float
            Equivalent natural period of the structure T_eq [s], > 0 (one period: check each
            T_eq of a sweep in turn).
        ground : str, optional
            Ground class of the site (``'G0'`` … ``'G5'``, case-insensitive); its design motions
            are assessed unless ``motion`` is given (then it is only recorded).
        level : str, optional
            Seismic level (``'L1'``, ``'L2-I'``, ``'L2-II'``); default: the defaults' level.
        edition : str, optional
            Edition id (see :meth:`editions`); default: the default edition.
        motion : Record or str or os.PathLike, optional
            A user motion instead of the class's design motions: a :class:`Record` or a record
            file (read as ``check --motion FILE``).
        motion_units : {'gal', 'cm/s2', 'm/s2', 'g'}, optional
            Unit of a record file that does not state it (``--motion-units``).
        motion_dt : float, optional
            Time step [s] of a record file that does not state it (``--motion-dt``).
        motion_format : str, optional
            Format of the record file (``--motion-format``; default ``'auto'``).
        strict : bool, optional
            As ``check --strict``: a verdict that rests on a plausibility warning
            (``Result.warnings``) is an error verdict.

        Returns
        -------
        Result
            The verdict (pass, fail or not applicable), its values and the trace.

        Raises
        ------
        runsafe.Error
            An error verdict (a bad request, unusable data), with the message the CLI prints
            after ``runsafe: error:``; its ``result`` attribute holds the :class:`Result`.

        Examples
        --------
        >>> e = runsafe.Engine()
        >>> e.assess(0.8, ground="G3")
        Result(pass, SI = 113.1 cm/s, limit 176.7 cm/s, indicative)
        >>> e.assess(5.0, ground="G3").verdict         # outside the edition's T_eq range
        'not_applicable'
        >>> try:
        ...     e.assess(0.8, ground="G9")
        ... except runsafe.Error as err:
        ...     print(err.result.verdict, "|", str(err)[:28])
        error | unknown ground class 'G9' in
        """
        teq_f = _period(teq)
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
        """The editions this engine can assess (``runsafe editions``).

        Returns
        -------
        list of dict
            One dict per edition, with id, title, status, levels, index, plugin, unit,
            teq_range_s [s], file, default (True for the default edition), vehicle.

        Examples
        --------
        >>> eds = runsafe.Engine().editions()
        >>> [e["id"] for e in eds if e["default"]]
        ['rtri-2006-si-design-multibody']
        >>> {e["index"] for e in eds} == {"SI", "PV"}
        True
        """
        return list(self._e.editions())

    def compare(self, teq: float, ground: str, level: Optional[str] = None, *, lang: str = "en") -> list:
        """One structure through every edition, in id order (``runsafe compare --all``).

        Parameters
        ----------
        teq : float
            Equivalent natural period of the structure T_eq [s], > 0.
        ground : str
            Ground class of the site (``'G0'`` … ``'G5'``).
        level : str, optional
            Seismic level (``'L1'``, ``'L2-II'``); default ``'L1'``.
        lang : {'en', 'ja'}, optional
            Language of the rows' words (verdict, headline, edition title, indicative reasons,
            message), as ``runsafe compare --lang ja`` and ``/api/compare``'s ``lang``; the traces
            stay English in both.

        Returns
        -------
        list of dict
            A row per edition, as ``/api/compare?view=summary`` answers it: edition, status,
            verdict, headline, edition_title, indicative, indicative_reasons, comparison (pass,
            fail), message (not applicable, error), and trace (the edition's audit trace, as
            ``runsafe compare --all --json`` writes it).

        Raises
        ------
        runsafe.Error
            A bad T_eq, no ground class or an unknown language (an edition that errs is a row
            with status ``'error'``).

        Examples
        --------
        >>> e = runsafe.Engine()
        >>> rows = e.compare(0.8, ground="G3")
        >>> rows[0]["edition"], rows[0]["verdict"]
        ('rtri-1999-si-sinusoid', 'PASS')
        >>> e.compare(0.8, ground="G3", lang="ja")[0]["verdict"]
        '合格'
        >>> rows[0]["trace"]["schema"]
        'runsafe-trace/1'
        """
        teq_f = _period(teq)
        if lang not in ("en", "ja"):
            raise Error(f"lang: expected 'en' or 'ja', got {_shown_value(lang)}")
        with self._lock:
            d = json.loads(self._e.compare(ground or "", level or "", teq_f, lang))
        for row, trace in zip(d["rows"], d["traces"]):
            row["trace"] = trace
        return d["rows"]

    def ground_classes(self) -> list:
        """The ground classes this engine reads.

        Returns
        -------
        list of dict
            One dict per class, with id, name, status, standard, levels (each: id, status,
            description, motions) and file.

        Examples
        --------
        >>> [g["id"] for g in runsafe.Engine().ground_classes()]
        ['G0', 'G1', 'G2', 'G3', 'G4', 'G5']
        """
        return list(self._e.ground_classes())

    @property
    def default_edition(self) -> str:
        """The id of the edition used when a request names none (provisions/defaults.yaml)."""
        return self._e.default_edition()

    def bundle(self, result: Union["Result", str], *, motion: Union[None, PathLike, Sequence[PathLike]] = None,
               motion_units: Optional[str] = None, motion_dt: Optional[float] = None, motion_format: str = "auto",
               sign_key: Optional[PathLike] = None) -> bytes:
        """The audit bundle (``runsafe bundle``, docs/bundle.md) of a result or a trace.

        The bundle holds the trace, the data files it names, the plugin identity, the report and a
        SHA-256 manifest, signed when ``sign_key`` is given. The trace must reproduce on this engine.

        Parameters
        ----------
        result : Result or str
            A :class:`Result`, or a trace's JSON text.
        motion : str or os.PathLike or list of them, optional
            The record files of a trace of user motions (one path or a list).
        motion_units, motion_dt, motion_format : optional
            How to read those files, as :meth:`assess` (unit, time step [s], format).
        sign_key : str or os.PathLike, optional
            An Ed25519 private key file (PEM) to sign the manifest with.

        Returns
        -------
        bytes
            The ``.rsb`` file's bytes.

        Raises
        ------
        runsafe.Error
            The trace does not reproduce on this engine, a record file is missing or differs, the
            key cannot be read.

        Examples
        --------
        >>> e = runsafe.Engine()
        >>> data = e.bundle(e.assess(0.8, ground="G3"))
        >>> data[:4], len(data) > 1000
        (b'RUNS', True)
        """
        text = result.to_json() if isinstance(result, Result) else str(result)
        files = [] if motion is None else [motion] if isinstance(motion, (str, os.PathLike)) else list(motion)
        with self._lock:
            return self._e.bundle(text, [os.fspath(f) for f in files], motion_format, motion_units,
                                  None if motion_dt is None else float(motion_dt),
                                  os.fspath(sign_key) if sign_key else "")

    def batch_block(self, csv: PathLike, begin: int, end: int, *, allow_motion_outside: bool = False) -> dict:
        """One batch row block [begin, end) on this engine; its response cache carries over to
        later blocks. See :func:`runsafe.batch_block`.

        Parameters
        ----------
        csv : str or os.PathLike
            The batch file (docs/cli.md, ``runsafe batch``).
        begin, end : int
            The block's rows, counted from 0 (valid and invalid rows alike).
        allow_motion_outside : bool, optional
            Allow record files outside the CSV's folder (``--allow-motion-outside``).

        Returns
        -------
        dict
            header, csv and jsonl (bytes of the lines), counts per status.

        Raises
        ------
        runsafe.Error
            An unreadable file, a bad row range.

        Examples
        --------
        >>> import os, tempfile
        >>> d = tempfile.mkdtemp()
        >>> path = os.path.join(d, "two.csv")
        >>> with open(path, "w") as f:
        ...     _ = f.write("id,T_eq,ground_class,level\\nP1,0.8,G3,L1\\nP2,0.45,G2,L1\\n")
        >>> b = runsafe.Engine().batch_block(path, 0, 2)
        >>> b["counts"]["pass"], b["csv"].decode().count("\\n")
        (2, 2)
        """
        with self._lock:
            return self._e.batch_rows(os.fspath(csv), int(begin), int(end), bool(allow_motion_outside))


# The calls on the default engine live in default_engine.py; runsafe.assessment.check etc. stay.
from .default_engine import bundle, check, compare, editions, ground_classes  # noqa: E402,F401
