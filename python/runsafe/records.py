"""Ground-motion records: :class:`Record`, :func:`read_record` and the shipped data's folder."""
from __future__ import annotations

import os
from typing import Optional, Union

import numpy as np

from . import _runsafe
from ._checks import PathLike, _real, _samples_array
from ._runsafe import Error


class Record:
    """A ground-motion record: samples in m/s² (numpy), time step, provenance (``metadata``).

    Made by :func:`read_record` (a file, read by the kernel's strict readers) or from samples:
    ``Record(samples, dt, units="gal")``. The kernel object is kept, so a record read here and
    passed to :func:`check` is exactly the motion the CLI's ``--motion FILE`` reads.

    Parameters
    ----------
    samples : array_like of float
        Ground acceleration, one value per time step, in ``units``.
    dt : float
        Time step [s], > 0.
    units : {'gal', 'cm/s2', 'm/s2', 'g'}
        Unit of ``samples``; required: there is no default, a unit slip must not pass.
    source : str, optional
        Name of the record in the trace (default ``'python samples'``).

    Raises
    ------
    runsafe.Error
        A missing ``dt`` or ``units``, an unknown unit, samples that are not real numbers, a
        time step that is not > 0.

    Examples
    --------
    >>> rec = runsafe.Record([0.0, 12.0, -20.0, 5.0], 0.01, units="gal")
    >>> rec
    Record('python samples', 4 samples, dt=0.01 s, PGA=20.0 gal)
    >>> rec.samples                       # always m/s²
    array([ 0.  ,  0.12, -0.2 ,  0.05])
    >>> round(rec.pga, 3), rec.units
    (0.2, 'm/s2')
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
        """The samples converted to another unit.

        Parameters
        ----------
        units : {'gal', 'cm/s2', 'm/s2', 'g'}
            The unit wanted.

        Returns
        -------
        numpy.ndarray
            The samples in ``units`` (a copy).

        Raises
        ------
        runsafe.Error
            An unknown unit.

        Examples
        --------
        >>> runsafe.Record([0.0, 12.0, -20.0], 0.01, units="gal").samples_in("gal")
        array([  0.,  12., -20.])
        """
        return self._m.samples_in(units)

    @property
    def dt(self) -> float:
        """Time step [s]."""
        return self._m.dt

    @property
    def t0(self) -> float:
        """Time of the first sample [s] (0 unless the file states another)."""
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

    The kernel's strict readers, as ``runsafe check --motion FILE`` (docs/records.md).

    Parameters
    ----------
    path : str or os.PathLike
        The record file.
    units : {'gal', 'cm/s2', 'm/s2', 'g'}, optional
        Unit of the file's values; needed when the file does not state it (the kernel says so).
    dt : float, optional
        Time step [s]; needed when the file states neither a time step nor a time column.
    format : str, optional
        One of :func:`record_formats`, or ``'auto'`` (default: found from the file).
    component : str, optional
        The component of a multi-component file (e.g. ``'NS'``).
    column, time_column : int or str, optional
        The acceleration and time columns of a plain-text or spreadsheet file, by their
        header-row name or their number counted from 1 (as ``--column`` / ``--time-column``).
    decimal : {'comma'}, optional
        Declares a decimal comma (``--decimal comma``). Header rows and the separator (comma,
        semicolon, tab, blanks) are found in the file, as by the CLI.

    Returns
    -------
    Record
        The samples in m/s², their time step and the file's provenance (``metadata``).

    Raises
    ------
    runsafe.InputError
        Bad input located in the file (its message names file and line), with the CLI's words.
    runsafe.Error
        Other bad input (a missing unit, an unknown format, a bad ``column``).

    Examples
    --------
    >>> import os
    >>> path = os.path.join(runsafe.data_root(), "data", "records", "kobe1995_jma_kobe_ns", "kob.ns")
    >>> rec = runsafe.read_record(path, units="gal")
    >>> len(rec), rec.dt, round(rec.pga * 100, 1)      # PGA in gal
    (2551, 0.02, 818.0)
    >>> rec.metadata["format"], rec.metadata["unit"]
    ('plain', 'gal')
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
    """The folder of the shipped data this package reads (``runsafe paths`` of the CLI).

    It holds the editions (``provisions/``), ground classes, vehicles, motion sets and records
    (``data/records/``): the source tree for a build-tree package, ``<package>/share/runsafe``
    for an installed one.

    Returns
    -------
    str
        The folder's absolute path.

    Examples
    --------
    >>> import os
    >>> root = runsafe.data_root()
    >>> sorted(d for d in ("provisions", "ground_classes", "motion_sets") if os.path.isdir(os.path.join(root, d)))
    ['ground_classes', 'motion_sets', 'provisions']
    """
    return _runsafe.data_root()


def record_formats() -> list:
    """Names of the record formats the kernel reads (the values of ``read_record(format=...)``).

    Returns
    -------
    list of str

    Examples
    --------
    >>> runsafe.record_formats()
    ['peer-at2', 'knet', 'jma-csv', 'cosmos-v2', 'eqsig-txt', 'plain']
    """
    return list(_runsafe.record_formats())


def _as_motion(samples, dt, units, what="samples"):
    if isinstance(samples, Record):
        if dt is not None or units is not None:
            raise Error(f"{what}: a Record carries its own dt and units; do not pass dt= or units=")
        return samples._m
    if dt is None or units is None:
        raise Error(f"{what}: give dt= (s) and units= ('gal', 'g' or 'm/s2') with a sample array, "
                    "or pass a Record")
    return _runsafe.Motion(_samples_array(samples, what), _real(dt, "dt"), units, "python samples")
