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
    """Elastic response spectrum of a record, made by :func:`spectrum` (SI units).

    Attributes
    ----------
    periods : numpy.ndarray
        Natural periods [s].
    sd : numpy.ndarray
        Relative displacement spectrum SD [m].
    sv, psv : numpy.ndarray
        Relative velocity spectrum SV and pseudo-velocity spectrum PSV = (2π/T)·SD [m/s].
    psa, sa : numpy.ndarray
        Pseudo-acceleration spectrum PSA = (2π/T)²·SD and absolute acceleration spectrum SA [m/s²].
    damping : float
        Damping ratio of the oscillators (0.05 = 5 %).

    Examples
    --------
    >>> import os
    >>> rec = runsafe.read_record(os.path.join(runsafe.data_root(), "data", "records", "kobe1995_jma_kobe_ns",
    ...                                        "kob.ns"), units="gal")
    >>> s = runsafe.spectrum(rec, periods=[0.5, 1.0])
    >>> s.periods, s.damping
    (array([0.5, 1. ]), 0.05)
    >>> bool(abs(s.psv[1] - 2 * 3.141592653589793 / 1.0 * s.sd[1]) < 1e-12)
    True
    """
    periods: np.ndarray
    sd: np.ndarray
    sv: np.ndarray
    psv: np.ndarray
    psa: np.ndarray
    sa: np.ndarray
    damping: float


def period_grid(t1: float, t2: float, step: float) -> np.ndarray:
    """The kernel's uniform period grid t1, t1 + step, …, t2 (t1 + k·step, no accumulated rounding).

    Parameters
    ----------
    t1, t2 : float
        First and last period [s], 0 < t1 < t2.
    step : float
        Spacing [s], > 0.

    Returns
    -------
    numpy.ndarray
        The periods [s].

    Raises
    ------
    runsafe.Error
        Not 0 < t1 < t2, or a step that is not > 0.

    Examples
    --------
    >>> runsafe.period_grid(0.1, 0.5, 0.1)
    array([0.1, 0.2, 0.3, 0.4, 0.5])
    """
    return _runsafe.period_grid(float(t1), float(t2), float(step))


def spectrum(samples, dt: Optional[float] = None, *, units: Optional[str] = None,
             periods: Optional[Sequence[float]] = None, damping: float = 0.05) -> Spectrum:
    """Response spectrum of a record (or of samples with ``dt`` and ``units``) — numpy in, numpy out.

    The kernel's exact SDOF response (``runsafe spectrum --csv``).

    Parameters
    ----------
    samples : Record or array_like of float
        A :class:`Record`, or acceleration samples in ``units``.
    dt : float, optional
        Time step [s] of a sample array (not with a Record).
    units : {'gal', 'cm/s2', 'm/s2', 'g'}, optional
        Unit of a sample array (not with a Record).
    periods : array_like of float, optional
        Natural periods [s]; default 0.1–2.5 s step 0.01 s (the grid of ``runsafe spectrum --csv``).
    damping : float, optional
        Damping ratio in [0, 1) (default 0.05 = 5 %; 5 for 5 % is refused).

    Returns
    -------
    Spectrum
        SD [m], SV and PSV [m/s], PSA and SA [m/s²] at ``periods``.

    Raises
    ------
    runsafe.Error
        A sample array without ``dt`` and ``units``, a damping ratio outside [0, 1), bad samples.

    Examples
    --------
    >>> import os
    >>> rec = runsafe.read_record(os.path.join(runsafe.data_root(), "data", "records", "kobe1995_jma_kobe_ns",
    ...                                        "kob.ns"), units="gal")
    >>> s = runsafe.spectrum(rec)
    >>> len(s.periods), s.periods[0], s.periods[-1]
    (241, 0.1, 2.5)
    >>> T = float(s.periods[s.psv.argmax()])          # period of the largest PSV [s]
    >>> 0.1 <= T <= 2.5
    True
    """
    m = _as_motion(samples, dt, units)
    p = period_grid(0.1, 2.5, 0.01) if periods is None else np.asarray(periods, dtype=float)
    d = _runsafe.spectrum(m, p, _damping(damping))
    return Spectrum(**d)


@dataclass(frozen=True)
class SiValue:
    """A spectral intensity with the definition that produced it, made by :func:`si`.

    Attributes
    ----------
    value : float
        The SI in ``unit``, as the CLI prints it.
    unit : str
        ``'cm/s'`` (a normalised SI, as the editions use) or ``'cm'`` (Housner's).
    value_si : float
        The same in m/s or m.
    name : str
        The definition's name (``'edition'``, ``'housner'``, ``'jp-si'`` or the given one).
    definition : str
        One line stating the definition (spectrum, damping, band, step, factor).

    Examples
    --------
    >>> import os
    >>> rec = runsafe.read_record(os.path.join(runsafe.data_root(), "data", "records", "kobe1995_jma_kobe_ns",
    ...                                        "kob.ns"), units="gal")
    >>> v = runsafe.si(rec, definition="housner")
    >>> round(v.value, 1), v.unit, round(v.value_si, 4)
    (363.2, 'cm', 3.6317)
    """
    value: float        #: in ``unit`` (cm or cm/s), as the CLI prints it
    unit: str
    value_si: float     #: in m or m/s
    name: str
    definition: str     #: one-line text of the definition


def si(samples, dt: Optional[float] = None, *, units: Optional[str] = None,
       definition: Union[str, dict] = "edition", edition: Optional[str] = None,
       provisions_dir: Optional[PathLike] = None) -> SiValue:
    """Spectral intensity SI of a record (``runsafe spectrum``'s first SI by default).

    The check applies the edition's SI to the crest response of the structure; this gives it of
    the record itself.

    Parameters
    ----------
    samples : Record or array_like of float
        A :class:`Record`, or acceleration samples in ``units``.
    dt : float, optional
        Time step [s] of a sample array (not with a Record).
    units : {'gal', 'cm/s2', 'm/s2', 'g'}, optional
        Unit of a sample array (not with a Record).
    definition : str or dict, optional
        ``'edition'`` (default): the SI the check uses, read from ``edition``'s
        ``si_definition``; ``'housner'``: ∫PSV(T; h=0.05) dT over 0.1–2.5 s, c = 1, in cm;
        ``'jp-si'``: SV with h = 0.20, c = 1/2.4; or a dict with keys spectrum, damping, t1,
        t2, step, normalisation ('none' or 'range'), name. Until 2026-12-25 the default was
        ``'housner'``.
    edition : str, optional
        The edition whose SI ``'edition'`` means (default: the default edition).
    provisions_dir : str or os.PathLike, optional
        Folder of the editions (default: the shipped ones, as the CLI).

    Returns
    -------
    SiValue
        The SI in the definition's unit (cm/s or cm), in SI units, and the definition's text.

    Raises
    ------
    runsafe.Error
        An unknown definition or edition, a bad dict, bad samples.

    Examples
    --------
    >>> import os
    >>> rec = runsafe.read_record(os.path.join(runsafe.data_root(), "data", "records", "kobe1995_jma_kobe_ns",
    ...                                        "kob.ns"), units="gal")
    >>> v = runsafe.si(rec)                  # the default edition's SI
    >>> round(v.value, 1), v.unit
    (151.3, 'cm/s')
    >>> v.definition
    'SI = 1/2.4 · ∫_0.1^2.5 PSV(T; h=0.05) dT, trapezoid, ΔT=0.01 s [cm/s]'
    """
    m = _as_motion(samples, dt, units)
    if isinstance(definition, dict):
        d = _runsafe.si(m, "custom", definition)
    else:
        d = _runsafe.si(m, str(definition), {}, edition or "",
                        os.fspath(provisions_dir) if provisions_dir else "")
    return SiValue(**d)
