#!/usr/bin/env python3
"""Cold-process CPU time of `runsafe check` against `runsafe --version`, in interleaved rounds.

    bench/cold-rounds.py [--rounds N] CLI [CLI...]

Each round runs, for every CLI given, `--version` and then the check, each once, in turn: the
commands share the minutes they run in, so the machine's changes of speed and load fall on all of
them alike. Each process is spawned directly (posix_spawn, no shell) with stdout and stderr to
/dev/null, and its user + system time is read from wait4. Prints, per CLI, the medians and minima
of the two CPU times, their ratio (medians, minima) and the median of the per-round ratios, with
the kernel path and the load. The response cache is off (RUNSAFE_NO_CACHE=1): a cold check.
The spawning and timing are bench/rounds_common.py's, shared with bench/batch-rounds.py.
"""
import argparse
import os
import statistics

from rounds_common import cpu_of, loadavg

CHECK = ["check", "--ground", "G3", "--level", "L1", "--teq", "0.8", "-q"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=60)
    ap.add_argument("cli", nargs="+")
    a = ap.parse_args()
    env = {k: v for k, v in os.environ.items() if not k.startswith("RUNSAFE_CACHE_DIR")}
    env["RUNSAFE_NO_CACHE"] = "1"
    clis = [os.path.abspath(c) for c in a.cli]
    times = {c: ([], []) for c in clis}
    load0 = loadavg()
    for _ in range(a.rounds):
        for c in clis:
            times[c][0].append(cpu_of([c, "--version"], env, "cold-rounds"))
            times[c][1].append(cpu_of([c] + CHECK, env, "cold-rounds"))
    load1 = loadavg()
    print(f"{a.rounds} interleaved rounds, kernel path {env.get('RUNSAFE_KERNEL_PATH') or 'automatic'}, "
          f"load {load0} (start) {load1} (end)")
    print(f"check: {' '.join(CHECK)}")
    for c in clis:
        v, k = times[c]
        mv, mk = statistics.median(v), statistics.median(k)
        per = statistics.median(x / y for x, y in zip(k, v))
        print(f"{c}: --version {1e3 * mv:.2f} ms (min {1e3 * min(v):.2f}), check {1e3 * mk:.2f} ms "
              f"(min {1e3 * min(k):.2f}): ratio {mk / mv:.3f} by medians, {per:.3f} per-round median, "
              f"{min(k) / min(v):.3f} by minima")


if __name__ == "__main__":
    main()
