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


def _as_motion(samples, dt, units, what="samples"):
    if isinstance(samples, Record):
        if dt is not None or units is not None:
            raise Error(f"{what}: a Record carries its own dt and units; do not pass dt= or units=")
        return samples._m
    if dt is None or units is None:
        raise Error(f"{what}: give dt= (s) and units= ('gal', 'g' or 'm/s2') with a sample array, "
                    "or pass a Record")
    return _runsafe.Motion(_samples_array(samples, what), _real(dt, "dt"), units, "python samples")
