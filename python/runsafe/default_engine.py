"""The module-level calls on the default engine: :func:`check`, :func:`compare`, :func:`bundle`,
:func:`editions` and :func:`ground_classes` (one :class:`~runsafe.assessment.Engine` on the shipped
data and the CLI's plugin search, made on first use). Re-exported by ``runsafe`` and
``runsafe.assessment``."""
from __future__ import annotations

import threading
from typing import Optional, Union

from ._checks import PathLike
from .assessment import Engine, Result
from .records import Record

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
    """``runsafe check`` on the default engine (shipped data, the CLI's plugin search).

    Parameters
    ----------
    teq : float
        Equivalent natural period of the structure T_eq [s], > 0.
    ground : str, optional
        Ground class of the site (``'G0'`` … ``'G5'``).
    level : str, optional
        Seismic level (``'L1'``, ``'L2-I'``, ``'L2-II'``); default: the defaults' level.
    edition : str, optional
        Edition id; default: the default edition.
    motion : Record or str or os.PathLike, optional
        A user motion instead of the class's design motions.
    **kwargs
        ``motion_units``, ``motion_dt``, ``motion_format``, ``strict``: as :meth:`Engine.assess`.

    Returns
    -------
    Result
        The verdict, its values and the trace.

    Raises
    ------
    runsafe.Error
        An error verdict (the message the CLI prints; ``.result`` holds the :class:`Result`).

    Examples
    --------
    >>> r = runsafe.check(teq=0.8, ground="G3")
    >>> r
    Result(pass, SI = 113.1 cm/s, limit 176.7 cm/s, indicative)
    >>> r.edition, r.combination
    ('rtri-2006-si-design-multibody', 'max')
    >>> import os
    >>> kobe = os.path.join(runsafe.data_root(), "data", "records", "kobe1995_jma_kobe_ns", "kob.ns")
    >>> r = runsafe.check(teq=0.8, motion=kobe, motion_units="gal", level="L1")
    >>> r.verdict, r.motions[0]["label"]
    ('fail', 'kob.ns')
    """
    return _engine().assess(teq, ground=ground, level=level, edition=edition, motion=motion, **kwargs)


def compare(teq: float, ground: str, level: Optional[str] = None, *, lang: str = "en") -> list:
    """``runsafe compare --all`` on the default engine (shipped data, the CLI's plugin search).

    Parameters
    ----------
    teq : float
        Equivalent natural period of the structure T_eq [s], > 0.
    ground : str
        Ground class of the site (``'G0'`` … ``'G5'``).
    level : str, optional
        Seismic level; default ``'L1'``.
    lang : {'en', 'ja'}, optional
        Language of the rows' words, as ``runsafe compare --lang``: see :meth:`Engine.compare`.

    Returns
    -------
    list of dict
        A row per edition, in id order, each with its ``trace`` (:meth:`Engine.compare`).

    Examples
    --------
    >>> rows = runsafe.compare(0.8, ground="G3", lang="ja")
    >>> [r["verdict"] for r in rows if r["edition"] == "rtri-2006-si-design-multibody"]
    ['合格']
    """
    return _engine().compare(teq, ground=ground, level=level, lang=lang)


def bundle(result: Union["Result", str], **kwargs) -> bytes:
    """The audit bundle of a result or a trace on the default engine (``runsafe bundle``).

    Parameters
    ----------
    result : Result or str
        A :class:`Result`, or a trace's JSON text.
    **kwargs
        ``motion``, ``motion_units``, ``motion_dt``, ``motion_format``, ``sign_key``: as
        :meth:`Engine.bundle`.

    Returns
    -------
    bytes
        The ``.rsb`` file's bytes (docs/bundle.md).

    Raises
    ------
    runsafe.Error
        The trace does not reproduce, or a record file is missing.

    Examples
    --------
    >>> trace = runsafe.check(teq=0.8, ground="G3").to_json()
    >>> runsafe.bundle(trace)[:4]
    b'RUNS'
    """
    return _engine().bundle(result, **kwargs)


def editions() -> list:
    """The editions of the default engine (``runsafe editions``; see :meth:`Engine.editions`).

    Returns
    -------
    list of dict
        id, title, status, levels, index, plugin, unit, teq_range_s [s], file, default, vehicle.

    Examples
    --------
    >>> ed = [e for e in runsafe.editions() if e["default"]][0]
    >>> ed["id"], ed["index"], ed["unit"], ed["teq_range_s"]
    ('rtri-2006-si-design-multibody', 'SI', 'cm/s', (0.1, 2.5))
    """
    return _engine().editions()


def ground_classes() -> list:
    """The ground classes of the default engine (see :meth:`Engine.ground_classes`).

    Returns
    -------
    list of dict
        id, name, status, standard, levels (id, status, description, motions), file.

    Examples
    --------
    >>> g3 = [g for g in runsafe.ground_classes() if g["id"] == "G3"][0]
    >>> [lv["id"] for lv in g3["levels"]][:1]
    ['L1']
    """
    return _engine().ground_classes()
