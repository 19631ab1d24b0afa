#!/usr/bin/env python3
"""Per-row CPU time of `runsafe batch` after the bank, through the CLI, in interleaved rounds.

    bench/batch-rounds.py [--rounds N] [--threads N] [--keep DIR] CLI [CLI...]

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
byte-identical to the first CLI's (checked after the untimed run), else the script stops. A CLI
must sit where it finds its data (a `cp` copy in the build tree's cli/ directory).
"""
import argparse
import filecmp
import os
import shutil
import statistics
import sys
import tempfile
import time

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


def cpu_of(argv, env):
    t0 = time.monotonic()
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        pid = os.posix_spawn(argv[0], argv, env,
                             file_actions=[(os.POSIX_SPAWN_DUP2, devnull, 1),
                                           (os.POSIX_SPAWN_DUP2, devnull, 2)])
    finally:
        os.close(devnull)
    _, status, ru = os.wait4(pid, 0)
    WALL.append(time.monotonic() - t0)
    code = os.waitstatus_to_exitcode(status)
    if code not in (0, 1, 2):  # 1, 2: some rows fail / are not applicable, still a full run
        sys.exit(f"batch-rounds: {argv} exited with {code}")
    return ru.ru_utime + ru.ru_stime


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=7)
    ap.add_argument("--threads", default="1", help="batch --threads (default 1)")
    ap.add_argument("--keep", help="keep the inputs and outputs in this directory")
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
        cpu_of(cmd(c, i, big), env)
        for ext in (".csv", ".jsonl"):
            first, this = os.path.join(work, "out0" + ext), os.path.join(work, f"out{i}" + ext)
            if not filecmp.cmp(first, this, shallow=False):
                sys.exit(f"batch-rounds: {c} writes another {ext} than {clis[0]}")
    per = {c: ([], [], [], []) for c in clis}
    load0 = open("/proc/loadavg").read().split()[:3]
    for _ in range(a.rounds):
        for i, c in enumerate(clis):
            t1 = cpu_of(cmd(c, i, small), env)
            t100 = cpu_of(cmd(c, i, big), env)
            per[c][0].append(1e6 * (t100 - t1) / (ROWS - DISTINCT))
            per[c][1].append(t1)
            per[c][2].append(t100)
            per[c][3].append(WALL[-1])
    load1 = open("/proc/loadavg").read().split()[:3]
    print(f"{a.rounds} interleaved rounds, kernel path {env.get('RUNSAFE_KERNEL_PATH') or 'automatic'}, "
          f"load {' '.join(load0)} (start) {' '.join(load1)} (end)")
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
