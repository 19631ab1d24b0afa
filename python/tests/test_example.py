"""docs/examples/python_example.py runs as written (so the documented example stays true)."""
import os
import subprocess
import sys


def test_python_example_runs(src, tmp):
    env = dict(os.environ, RUNSAFE_EXAMPLE_OUT=str(tmp))
    p = subprocess.run([sys.executable, str(src / "docs/examples/python_example.py")], cwd=src, env=env,
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "runsafe.Error:" in p.stdout and "G9" in p.stdout
    assert (tmp / "trace.json").exists() and (tmp / "verdicts.csv").exists() and (tmp / "two-si.yaml").exists()
    assert "work units merged" in p.stdout
