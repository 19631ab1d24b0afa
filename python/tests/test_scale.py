"""Batch row blocks and derive work units through the Python package, against the CLI (bit for bit)."""
import pytest

import runsafe

BATCH = "tests/data/batch/structures.csv"
TWO = "tests/data/derive/two.yaml"
GRID = dict(teq_min=0.5, teq_max=1.0, teq_step=0.25)


def test_batch_equals_cli(cli, src, tmp):
    csv, jsonl = tmp / "v.csv", tmp / "v.jsonl"
    p = cli("batch", src / BATCH, "--out-csv", csv, "--out-jsonl", jsonl, "-q", ok=(0, 1, 2, 3))
    b = runsafe.batch(src / BATCH)
    assert b.csv == csv.read_text()
    assert b.jsonl == jsonl.read_text()
    assert b.exit_code == p.returncode
    assert b.rows == runsafe.batch_row_count(src / BATCH) == len(b.records())
    assert b.counts["invalid"] > 0 and b.counts["error"] > 0
    # one row block = the CLI's --rows block
    cli("batch", src / BATCH, "--rows", "3:8", "--out-csv", csv, "--out-jsonl", jsonl, "-q", ok=(0, 1, 2, 3))
    blk = runsafe.batch(src / BATCH, rows=(3, 8))
    assert blk.csv == csv.read_text() and blk.jsonl == jsonl.read_text() and blk.rows == 5


def test_blocks_on_one_engine_equal_the_whole_batch(cli, src, tmp):
    csv = tmp / "v.csv"
    cli("batch", src / BATCH, "--out-csv", csv, "-q", ok=(0, 1, 2, 3))
    e = runsafe.Engine()
    n = runsafe.batch_row_count(src / BATCH)
    blocks = [e.batch_block(src / BATCH, a, a + 3) for a in range(0, n, 3)]  # the cache carries over
    assert runsafe.BatchResult(blocks[0]["header"], blocks).csv == csv.read_text()


def test_derive_units_equal_cli(cli, src, tmp):
    cli("derive", "--motions", src / TWO, "--builtin-plugins", "--teq-min", "0.5", "--teq-max", "1.0",
        "--teq-step", "0.25", "--quiet", "--out", tmp / "ed.yaml")
    res = runsafe.derive(src / TWO, "rigid-rocking", teq_block=2, plugins="builtin", out=tmp / "ed.yaml", **GRID)
    assert list(res.files) == [str(tmp / n) for n in ("ed.csv", "ed-report.svg", "ed-report.md", "ed.yaml")]
    for name, text in res.files.items():
        with open(name, encoding="utf-8", newline="") as f:
            assert text == f.read(), name
    assert "status: derived" in res.edition
    job = runsafe.DeriveJob(runsafe.derive_spec(src / TWO, plugins="builtin", out=tmp / "ed.yaml", **GRID))
    assert job.labels == ["kobe-ns", "hachinohe-ns"] and job.teq_count == 3
    assert job.command_line.startswith("runsafe derive --motions ")
    parts = [job.run_unit(u) for u in job.units(1)]
    assert job.merge(parts[::-1]).files == res.files          # any order
    with pytest.raises(runsafe.Error, match="in no part"):
        job.merge(parts[1:])
    with pytest.raises(runsafe.Error, match="unknown option"):
        runsafe.derive_spec(src / TWO, teq_mni=0.5)
