"""Response spectra and spectral intensity (SI) of a record: numpy in, numpy out."""
from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Optional, Sequence, Union

import numpy as np

from . import _runsafe
from ._checks import PathLike, _damping
from .records import _as_motion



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
