"""runsafe: running safety of railway vehicles on structures in earthquakes (Python binding).

Every number comes from the runsafe C++ kernel, through the same calls the command line makes, so
a result here equals the CLI's for the same request bit for bit (``runsafe check --json``).
See docs/python.md.

Every public function and class has a numpy-style docstring whose examples run as tests
(python/tests/test_docstrings.py).

    >>> import os
    >>> import runsafe
    >>> r = runsafe.check(teq=0.8, ground="G3")
    >>> r.verdict, round(r.response, 1), round(r.limit, 1), r.unit
    ('pass', 113.1, 176.7, 'cm/s')
    >>> rec = runsafe.read_record(os.path.join(runsafe.data_root(), "data", "records", "kobe1995_jma_kobe_ns",
    ...                                        "kob.ns"), units="gal")
    >>> s = runsafe.spectrum(rec)            # numpy arrays s.periods, s.psv, ...
    >>> s.psv.shape
    (241,)
"""
from __future__ import annotations

import os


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

# The package's parts, one idea each; every public name is re-exported here (runsafe.X), and
# python/tests/test_api.py fails if one disappears.
from ._checks import PathLike  # noqa: E402
from .records import Record, data_root, read_record, record_formats  # noqa: E402
from .spectra import SiValue, Spectrum, period_grid, si, spectrum  # noqa: E402
from .assessment import Engine, Result, bundle, check, compare, editions, ground_classes  # noqa: E402
from .jobs import (BatchResult, DeriveJob, DeriveResult, batch, batch_block, batch_row_count,  # noqa: E402
                   derive, derive_spec)

__all__ = [
    "Error", "InputError", "Record", "Result", "Spectrum", "SiValue", "Engine",
    "read_record", "record_formats", "data_root", "bundle", "spectrum", "si", "period_grid", "check", "compare", "editions",
    "ground_classes", "batch", "batch_block", "batch_row_count", "BatchResult", "derive",
    "derive_spec", "DeriveJob", "DeriveResult", "__version__",
]

__version__ = _runsafe.__version__
