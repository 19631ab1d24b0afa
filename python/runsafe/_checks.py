"""What the package's modules share: the path type and the checks of arguments before they reach
the kernel (a cast must not silently change a value: a bool is not a number, 5 is not 5 %)."""
from __future__ import annotations

import os
from typing import Union

import numpy as np

from ._runsafe import Error

PathLike = Union[str, "os.PathLike[str]"]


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



def _shown_value(v) -> str:
    """A value for an error message: an array or a list is described, never echoed whole (one
    period is expected; a sweep is one check per T_eq), and a long text is cut."""
    size = getattr(v, "size", None) if isinstance(v, np.ndarray) else (len(v) if isinstance(v, (list, tuple)) else None)
    if size is not None and size != 1:
        return (f"{type(v).__name__} of {size} values (teq takes one period: check each T_eq in turn, "
                "e.g. [check(teq=t, ...) for t in teqs])")
    r = repr(v)
    return r if len(r) <= 60 else r[:57] + "..."
