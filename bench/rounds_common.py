"""What bench/cold-rounds.py and bench/batch-rounds.py share: a process's CPU time, spawned directly.

cpu_of() spawns `argv` with posix_spawn (no shell), stdout and stderr to /dev/null, waits with
wait4 and returns the child's user + system time in seconds; an exit code other than 0, 1 or 2 (a
verdict of fail or not applicable is still a full run) stops the calling script with `name` in the
message. loadavg() is the 1, 5 and 15 minute load average, for the figures' header.
"""
import os
import sys
import time


def cpu_of(argv, env, name, wall=None):
    """CPU seconds (user + system) of one run of argv; appends its wall seconds to `wall` if given."""
    t0 = time.monotonic()
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        pid = os.posix_spawn(argv[0], argv, env,
                             file_actions=[(os.POSIX_SPAWN_DUP2, devnull, 1),
                                           (os.POSIX_SPAWN_DUP2, devnull, 2)])
    finally:
        os.close(devnull)
    _, status, ru = os.wait4(pid, 0)
    if wall is not None:
        wall.append(time.monotonic() - t0)
    code = os.waitstatus_to_exitcode(status)
    if code not in (0, 1, 2):
        sys.exit(f"{name}: {argv} exited with {code}")
    return ru.ru_utime + ru.ru_stime


def loadavg():
    """The load averages of /proc/loadavg, as one string ("1.13 1.41 1.83")."""
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])
