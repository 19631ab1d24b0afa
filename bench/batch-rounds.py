#!/usr/bin/env python3
"""Per-row CPU time of `runsafe batch` after the bank, through the CLI, in interleaved rounds.

    bench/batch-rounds.py [--rounds N] [--threads N] [--keep DIR] [--ignore-jsonl-member NAME] CLI [CLI...]

The input is bench_batch's: 100,000 rows with 1,000 distinct T_eq spread over the default
edition's validity range (row i takes period k = i * 7919 mod 1000), ground class G0, level L1.
Each round runs, for every CLI given, `batch --threads 1 -q --out-csv --out-jsonl` (--threads N
changes it) over the first 1,000 rows (every distinct T_eq once) and over all 100,000 rows, each
process spawned directly (posix_spawn, no shell), its user + system time read from wait4. A row
after the bank is (CPU of 100,000 rows - CPU of 1,000 rows) / 99,000: the engine start, the 1,000
assessments and their traces cancel. The response cache is warm (a private cache directory filled
by one untimed run of each CLI first), as in docs/performance.md. Prints, per CLI, the median,
minimum and maximum of the per-round figure and the medians of the two CPU times and of the
100,000 rows' wall time, with the kernel path and the load; the CSV and JSONL of every CLI must be
byte-identical to the first CLI's (checked after the untimed run), else the script stops;
`--ignore-jsonl-member NAME` compares the JSON lines without that member (one a newer CLI adds,
such as `edition_title`), the CSV still byte for byte. A CLI must sit where it finds its data (a
`cp` copy in the build tree's cli/ directory). The spawning and timing are bench/rounds_common.py's,
shared with bench/cold-rounds.py.
"""
import argparse
import filecmp
import json
import os
import shutil
import statistics
import sys
import tempfile

from rounds_common import cpu_of, loadavg

ROWS, DISTINCT = 100000, 1000
TEQ_MIN, TEQ_MAX = 0.1, 2.5  # the default edition's T_eq range (`runsafe editions show`)
EDITION, CLASS = "rtri-2006-si-design-multibody", "G0"


def write_rows(path, n):
    with open(path, "w") as f:
        f.write("id,T_eq,ground_class,level,edition\n")
        for i in range(n):
            k = (i * 7919) % DISTINCT
            teq = TEQ_MIN + (TEQ_MAX - TEQ_MIN) * k / (DISTINCT - 1)  # as bench_batch.cpp (repr = fmt's "{}")
            f.write(f"S{i},{teq!r},{CLASS},L1,{EDITION}\n")


WALL = []  # wall time of each process, in spawn order


def batch_cpu(argv, env):
    return cpu_of(argv, env, "batch-rounds", WALL)  # 1, 2: some rows fail / are not applicable


def same_jsonl(first, this, ignored):
    """The two JSON-lines files are the same rows once the `ignored` top-level members are dropped."""
    with open(first) as f, open(this) as g:
        a, b = f.read().splitlines(), g.read().splitlines()
    if len(a) != len(b):
        return False
    for x, y in zip(a, b):
        if x != y:
            jx, jy = json.loads(x), json.loads(y)
            for k in ignored:
                jx.pop(k, None)
                jy.pop(k, None)
            if jx != jy:
                return False
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=7)
    ap.add_argument("--threads", default="1", help="batch --threads (default 1)")
    ap.add_argument("--keep", help="keep the inputs and outputs in this directory")
    ap.add_argument("--ignore-jsonl-member", action="append", default=[], metavar="NAME",
                    help="a top-level JSON-lines member the CLIs may differ in (one a newer CLI adds); "
                         "the rest of each line must be equal")
    ap.add_argument("cli", nargs="+")
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="runsafe-batch-rounds.")
    os.makedirs(work, exist_ok=True)
    env = {k: v for k, v in os.environ.items() if k != "RUNSAFE_NO_CACHE"}
    env["RUNSAFE_CACHE_DIR"] = os.path.join(work, "cache")
    big, small = os.path.join(work, "rows100k.csv"), os.path.join(work, "rows1k.csv")
    write_rows(big, ROWS)
    write_rows(small, DISTINCT)
    clis = [os.path.abspath(c) for c in a.cli]

    def cmd(c, i, rows):
        out = os.path.join(work, f"out{i}")
        return [c, "batch", rows, "-q", "--threads", a.threads, "--out-csv", out + ".csv", "--out-jsonl", out + ".jsonl"]

    for i, c in enumerate(clis):  # fills the cache; the outputs must be the same bytes
        batch_cpu(cmd(c, i, big), env)
        for ext in (".csv", ".jsonl"):
            first, this = os.path.join(work, "out0" + ext), os.path.join(work, f"out{i}" + ext)
            same = filecmp.cmp(first, this, shallow=False)
            if not same and ext == ".jsonl" and a.ignore_jsonl_member:
                same = same_jsonl(first, this, a.ignore_jsonl_member)
            if not same:
                sys.exit(f"batch-rounds: {c} writes another {ext} than {clis[0]}")
    per = {c: ([], [], [], []) for c in clis}
    load0 = loadavg()
    for _ in range(a.rounds):
        for i, c in enumerate(clis):
            t1 = batch_cpu(cmd(c, i, small), env)
            t100 = batch_cpu(cmd(c, i, big), env)
            per[c][0].append(1e6 * (t100 - t1) / (ROWS - DISTINCT))
            per[c][1].append(t1)
            per[c][2].append(t100)
            per[c][3].append(WALL[-1])
    load1 = loadavg()
    print(f"{a.rounds} interleaved rounds, kernel path {env.get('RUNSAFE_KERNEL_PATH') or 'automatic'}, "
          f"load {load0} (start) {load1} (end)")
    print(f"batch ROWS -q --threads {a.threads} --out-csv F.csv --out-jsonl F.jsonl (response cache warm)")
    for c in clis:
        us, t1, t100, wall = per[c]
        print(f"{c}: {statistics.median(us):.3f} us a row after the bank (min {min(us):.3f}, max {max(us):.3f}); "
              f"CPU {1e3 * statistics.median(t1):.0f} ms (1,000 rows), {1e3 * statistics.median(t100):.0f} ms "
              f"(100,000 rows; wall {1e3 * statistics.median(wall):.0f} ms)")
    if not a.keep:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
