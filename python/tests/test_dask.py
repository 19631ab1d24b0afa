"""runsafe.dask on a LocalCluster (2 worker processes): derive and batch equal the CLI bit for bit."""
import time

import pytest

distributed = pytest.importorskip("distributed", reason="python3-distributed is not installed")

import runsafe
import runsafe.dask

TWO = "tests/data/derive/two.yaml"
BATCH = "tests/data/batch/structures.csv"


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  worker_dashboard_address=None) as cluster, \
            distributed.Client(cluster, timeout="60s") as c:
        yield c


def test_dask_derive_equals_cli(client, cli, src, tmp):
    cli("derive", "--motions", src / TWO, "--builtin-plugins", "--teq-min", "0.5", "--teq-max", "1.5",
        "--teq-step", "0.25", "--quiet", "--out", tmp / "ed.yaml")
    t0 = time.monotonic()
    res = runsafe.dask.derive(src / TWO, "rigid-rocking", client, teq_block=2, progress=True,
                              plugins="builtin", out=tmp / "ed.yaml", teq_min=0.5, teq_max=1.5, teq_step=0.25)
    assert time.monotonic() - t0 < 60
    assert len(res.parts) == 2 * 3                               # 2 motions x ceil(5 / 2) blocks
    assert len(client.scheduler_info()["workers"]) == 2
    for name, text in res.files.items():
        with open(name, encoding="utf-8", newline="") as f:
            assert text == f.read(), name


def test_dask_batch_equals_cli(client, cli, src, tmp):
    csv, jsonl = tmp / "v.csv", tmp / "v.jsonl"
    p = cli("batch", src / BATCH, "--out-csv", csv, "--out-jsonl", jsonl, "-q", ok=(0, 1, 2, 3))
    b = runsafe.dask.batch(src / BATCH, client, block_rows=4)
    assert b.csv == csv.read_text()
    assert b.jsonl == jsonl.read_text()
    assert b.exit_code == p.returncode


def test_dask_unit_errors_reach_the_client(client, src):
    with pytest.raises(runsafe.Error, match="no vehicle plugin named 'nope'"):
        runsafe.dask.derive(src / TWO, "nope", client, plugins="builtin")
