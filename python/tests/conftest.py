"""Shared fixtures of the runsafe Python tests: the CLI (the reference), the source tree, a scratch dir."""
import os
import pathlib
import subprocess

import pytest


def _env(name):
    v = os.environ.get(name)
    if not v:
        pytest.fail(f"{name} is not set: run these tests through ctest (tests/python/CMakeLists.txt)")
    return v


@pytest.fixture(scope="session")
def cli():
    """Runs the runsafe CLI: cli(args..., check=True) → CompletedProcess (text)."""
    exe = _env("RUNSAFE_CLI")

    def run(*args, ok=(0,)):
        p = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
        assert p.returncode in ok, f"runsafe {' '.join(map(str, args))}: exit {p.returncode}\n{p.stderr}"
        return p

    return run


@pytest.fixture(scope="session")
def src():
    return pathlib.Path(_env("RUNSAFE_SOURCE_DIR"))


@pytest.fixture
def tmp(tmp_path):
    return tmp_path


# CTest runs one file per entry: a file with a skipped test (e.g. python3-distributed missing for
# test_dask) must show as a CTest skip (exit 77, SKIP_RETURN_CODE), not as a pass.
def pytest_sessionfinish(session, exitstatus):
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    skipped = reporter.stats.get("skipped", []) if reporter else []
    if exitstatus == 0 and skipped:
        session.exitstatus = 77
