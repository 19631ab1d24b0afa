"""The docstrings of the package: every public function, class and method has a numpy-style
docstring (Parameters, Returns, Raises, Examples as it applies), and every example runs, here, as
a doctest against the kernel (usability review 2026-12-24: the docstrings were one line)."""
import doctest
import importlib
import inspect
import os

import pytest

import runsafe

MODULES = ["runsafe", "runsafe.records", "runsafe.spectra", "runsafe.assessment", "runsafe.default_engine",
           "runsafe.jobs"]
KOBE = os.path.join("data", "records", "kobe1995_jma_kobe_ns", "kob.ns")


def _public():
    """(name, object) of every public function, class and method runsafe exports."""
    for name in runsafe.__all__:
        obj = getattr(runsafe, name)
        if name.startswith("__") or not (inspect.isfunction(obj) or inspect.isclass(obj)):
            continue
        if inspect.isclass(obj) and obj.__module__ == "runsafe._runsafe":
            continue  # Error, InputError: the extension's (their docstrings are the kernel's)
        yield name, obj
        if inspect.isclass(obj):
            for m, f in vars(obj).items():
                if not m.startswith("_") and inspect.isfunction(f):
                    yield f"{name}.{m}", f


def test_every_public_callable_has_a_numpy_docstring():
    lacking = []
    for name, obj in _public():
        doc = inspect.getdoc(obj) or ""
        need = ["Examples\n--------"]
        params = [p for p in inspect.signature(obj).parameters if p not in ("self", "_motion")]
        if params and not (inspect.isclass(obj) and "Attributes\n----------" in doc):
            need.append("Parameters\n----------")
        if inspect.isfunction(obj):
            need.append("Returns\n-------")
        missing = [n.split("\n")[0] for n in need if n not in doc]
        if missing:
            lacking.append(f"{name}: {', '.join(missing)}")
    assert not lacking, "docstrings lacking sections:\n" + "\n".join(lacking)


@pytest.mark.parametrize("module", MODULES)
def test_examples_run(module, tmp_path, monkeypatch):
    if not os.path.exists(os.path.join(runsafe.data_root(), KOBE)):
        pytest.skip(f"the examples read the shipped record {KOBE}, which this package's data root lacks")
    monkeypatch.chdir(tmp_path)  # whatever an example writes stays out of the source tree
    mod = importlib.import_module(module)
    tests = [t for t in doctest.DocTestFinder().find(mod, module, globs={"runsafe": runsafe}) if t.examples]
    assert tests, f"{module}: no examples found"
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    for t in tests:
        runner.run(t)
    assert runner.failures == 0, f"{module}: {runner.failures} of {runner.tries} examples failed (output above)"
