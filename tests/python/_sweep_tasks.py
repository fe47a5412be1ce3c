"""Test-only sweep tasks for test_experiments_faults.py: module level, so
spawned pool workers, Dask workers and subprocesses import them by name.

``value(x, seed)`` is the closed form every task returns on a good run; the
faults fire only at ``x == BAD`` (and, for the ``*_once`` modes, only until
the marker file exists, so a rerun succeeds)."""
import ctypes
import math
import os
import signal
import time

BAD = 3
#: When set, every executed run appends "x seed" to this file (counts runs).
LOG_ENV = "MOTIONLAB_TEST_SWEEP_LOG"


def value(x, seed):
    """Floats with full mantissas, so a lossy round trip would show."""
    return {"y": math.sin(x + 0.1 * seed) / 3.0, "n": x * 100 + seed}


def _log(x, seed):
    path = os.environ.get(LOG_ENV)
    if path:
        with open(path, "a") as f:
            f.write(f"{x} {seed}\n")


def square(x, seed, delay=0.0):
    _log(x, seed)
    time.sleep(delay)
    return value(x, seed)


def _first_time(marker):
    try:
        fd = os.open(marker, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
    except FileExistsError:
        return False
    os.close(fd)
    return True


def fault(x, seed, mode="none", marker="", delay=0.0):
    """``mode`` at x == BAD: "kill" (SIGKILL the process running it), "segv"
    (read address 0), "hang" (sleep 120 s), "raise"; "kill_once" and
    "segv_once" fire only while ``marker`` does not exist yet."""
    _log(x, seed)
    time.sleep(delay)
    if x == BAD:
        if mode == "kill" or (mode == "kill_once" and _first_time(marker)):
            os.kill(os.getpid(), signal.SIGKILL)
        if mode == "segv" or (mode == "segv_once" and _first_time(marker)):
            ctypes.string_at(0)
        if mode == "hang":
            time.sleep(120)
        if mode == "raise":
            raise RuntimeError("planned failure")
    return value(x, seed)


def odd_values(x, seed):
    """Outputs whose types and bits a checkpoint must keep."""
    import numpy as np

    return {"a": 0.1 + 0.2 * x, "tiny": 5e-324 * (seed + 1), "neg0": -0.0, "nan": math.nan, "inf": -math.inf,
            "big": 2 ** 70 + seed, "i64": np.int64(7), "flag": bool(seed % 2), "none": None, "pair": (x, "b"),
            "text": "tab\there\nnewline \u00e9", "status": "fine"}


def unstorable(x, seed):
    """An output no checkpoint can hold (a function defined in a function)."""
    def inner():
        return x

    return {"f": inner} if x == BAD else value(x, seed)
