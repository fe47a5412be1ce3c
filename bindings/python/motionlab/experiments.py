"""Experiment sweeps: declare a grid of settings, run a task for every point
and seed, get one tidy table back.

A *task* is a module-level function ``task(**params, seed) -> dict`` that
runs one experiment and returns its measured outputs (scalars; a ``status``
entry is kept as the row's status). :func:`grid` declares the settings to
try (the Cartesian product of its axes; grids add up with ``+``), and
:func:`run` calls the task for every grid point and seed and returns a
pandas DataFrame with one row per run: the grid coordinates, ``seed``, the
outputs, ``status`` ("ok" unless the task says otherwise, "error" when it
raised), ``error`` (the message, else "") and ``wall_time`` (s).

The same sweep runs in this process (the default), in a local pool of
worker processes (``n_workers=k``; started with *spawn*, since forking a
process that has used the GL renderer can hang) or on a Dask cluster
(``client="tcp://host:8786"`` or a ``distributed.Client``). Every run is
seeded and the rows come back in grid order, so the table is the same
whichever executor ran it (only ``wall_time`` and other clocks differ).

Long sweeps survive faults (see *Checkpoints and faults* below):
``checkpoint="sweep.jsonl"`` appends every row to a file as it finishes and
a rerun with the same file runs only the rows it lacks; a task that raises,
a worker that dies and (with ``timeout=``) a task that hangs each cost one
row, marked by its ``status`` ("error", "crashed", "timeout"), never the
sweep. :func:`summary` counts the resumed, rerun and failed rows.

The papers' own tasks live in their packages (``motionlab/papers/pNNN/
tasks.py``: the functions its ``__all__`` names); :func:`tasks` finds them
by scanning ``motionlab.papers``, and each is reachable here too as
``pNNN_<name>``. Any module-level function with that signature is a task.

>>> import motionlab as ml, motionlab.experiments as ex
>>> def search(b, seed):   # one short EMCOA run on the 2-D sphere function
...     r = ml.EMCOA([-5.0, -5.0], [5.0, 5.0], b=b, max_iterations=5).run(ml.Sphere(2), seed=seed)
...     return {"cost": r.best_cost, "status": r.status.name}
>>> df = ex.run(search, ex.grid(b=[0.5, 1.0]), seeds=2, progress=False)
>>> df[["b", "seed", "status"]].values.tolist()[:2]
[[0.5, 0, 'completed'], [0.5, 1, 'completed']]
>>> len(df), df.to_csv(index=False).splitlines()[0].split(",")[:3]
(4, ['b', 'seed', 'cost'])

Checkpoints and faults
----------------------
*The file.* A checkpoint is a JSON Lines file: a header line (the format
``CHECKPOINT_FORMAT``, the task's module and name, the grid points and the
seeds), then one record per finished run (its index in the sweep, its grid
key -- the settings and the seed -- and its row: outputs, ``status``,
``error``, ``wall_time``). Each line ends with a tab and the CRC-32 of its
JSON text. Why this and not Parquet or CSV: a Parquet file is readable only
once its footer is written, so streaming rows means rewriting the whole file
per row (temp file and rename: O(n) per row, O(n^2) per sweep) or writing
batches whose unfinished rows a kill loses; CSV appends cheaply but is
untyped (ints, floats, bools and text all come back as text, NaN and "" and
"nan" blur) and a cut line can parse as a shorter valid row. Appending one
self-checking line costs O(1) per row (bench/bench_sweep_checkpoint.py measures it) and makes
"read up to the last complete row" checkable record by record: a record
counts only when its line is complete (ends in a newline) and its checksum
holds. Each record is one ``write()``, so a kill at any moment leaves at
most one unterminated last line; the reader drops it and a resume cuts it
off before appending. A *complete* line that fails its checksum is not
something an interruption produces, so it is refused (an error naming
``checkpoint``), never guessed at. The header is written to a temporary
file and renamed in, so it is whole or absent. Values keep their type and
bits: finite floats are written by ``repr`` (the shortest text that reads
back to the same double), ints of any size, bools, None and text as
themselves, and anything else (NaN and infinities, numpy integers,
tuples ...) tagged, so a resumed table equals an uninterrupted one (those
others are pickled: resume only checkpoints you trust, as with any pickle). Rows go
to the operating system as they finish (a killed process loses none) and
are synced to disk when the sweep ends; a sweep holds an advisory lock on
its file, so a second sweep on the same file is refused.

*Resume.* A rerun with the same ``checkpoint`` reads the file, checks that
the task (module and name), the grid points and the seeds are the ones it
was written for (else a ``ValueError`` naming ``checkpoint``; the executor
may differ), runs only the missing keys and returns the table a single
uninterrupted run would return (the resumed rows carry their stored
clocks). ``rerun_failed=True`` also reruns the rows that failed; the new
record of a key supersedes the old one.

*Faults.* A task that raises is an "error" row, as without a checkpoint.
The process pool (``n_workers``) is a set of spawned workers that each run
one task at a time, so the parent always knows which task a worker holds: a
worker that dies (killed, a segfault or ``abort`` in native code) turns its
task into a "crashed" row naming the signal, a task that runs past
``timeout`` seconds has its worker killed and becomes a "timeout" row, and
in both cases a fresh worker takes the dead one's place and the sweep goes
on. On Dask the scheduler reruns the tasks of a dead worker elsewhere (up to
its ``distributed.scheduler.allowed-failures``); a task that keeps killing
workers ends as ``KilledWorker``, a "crashed" row. A Dask task cannot be
killed, so ``timeout`` there runs the task in a thread of its worker and
gives up waiting at the deadline: the row is "timeout", the thread runs on
until it returns or its worker restarts. In this process nothing can stop a
hung native call or survive a segfault, so ``timeout`` without
``n_workers`` or ``client`` is refused (``n_workers=1`` gives one worker
process); a segfault in-process ends the process, and the checkpoint still
holds every finished row for the rerun. Ctrl-C and SIGTERM stop the sweep:
the workers are stopped, the checkpoint is closed after its last complete
record, one line on stderr says how to resume, and the KeyboardInterrupt
goes on up.
"""
from __future__ import annotations

import base64
import inspect
import itertools
import json
import math
import numbers
import os
import pickle
import sys
import time
import zlib
from typing import Any, Callable, Dict, Iterable, Iterator, List, Mapping, Optional, Sequence, Union

__all__ = ["Grid", "grid", "run", "summary", "read_checkpoint", "default_workers", "tasks"]

#: Columns every result table ends with, after the grid coordinates, the seed and the outputs.
RUN_COLUMNS = ("status", "error", "wall_time")

#: How long ``run(client="tcp://...")`` tries to reach the scheduler.
DASK_CONNECT_TIMEOUT = "20s"


# ---------------------------------------------------------------------- grid
class Grid:
    """An ordered list of parameter settings (dicts), one per grid point.

    Built by :func:`grid`; two grids concatenate with ``+`` (use it when
    some settings only make sense for some algorithms). A point may lack an
    axis of another point: the task is called without that argument and
    the table holds NaN there.

    >>> import motionlab.experiments as ex
    >>> g = ex.grid(algorithm="emcoa", b=[0.5, 1.0]) + ex.grid(algorithm="astar")
    >>> len(g), g.axes, g[2]
    (3, ['algorithm', 'b'], {'algorithm': 'astar'})
    """

    def __init__(self, points: Iterable[Mapping[str, Any]]):
        pts = []
        for i, p in enumerate(points):
            if not isinstance(p, Mapping):
                raise ValueError(f"grid: point {i} must be a dict of parameters, got {type(p).__name__}")
            for k in p:
                _check_axis_name(k)
            pts.append(dict(p))
        if not pts:
            raise ValueError("grid: no points (every axis needs at least one value)")
        self._points = pts

    @property
    def points(self) -> List[Dict[str, Any]]:
        """The settings, in order (copies)."""
        return [dict(p) for p in self._points]

    @property
    def axes(self) -> List[str]:
        """Parameter names in order of first appearance."""
        seen: Dict[str, None] = {}
        for p in self._points:
            for k in p:
                seen.setdefault(k)
        return list(seen)

    def __len__(self) -> int:
        return len(self._points)

    def __iter__(self) -> Iterator[Dict[str, Any]]:
        return iter(self.points)

    def __getitem__(self, i: int) -> Dict[str, Any]:
        return dict(self._points[i])

    def __add__(self, other: "Grid") -> "Grid":
        if not isinstance(other, Grid):
            return NotImplemented
        return Grid(self._points + other._points)

    def __repr__(self) -> str:
        return f"Grid({len(self)} points, axes={self.axes})"


def _check_axis_name(k) -> None:
    if not isinstance(k, str) or not k.isidentifier():
        raise ValueError(f"grid: axis names must be identifiers, got {k!r}")
    if k in ("seed",) + RUN_COLUMNS:
        raise ValueError(f"{k}: reserved column name (seeds are given to run(), not to the grid)")


def _values(name: str, v) -> list:
    # A string (or any scalar) is one value, not a sequence of characters.
    if isinstance(v, (str, bytes)) or not isinstance(v, Iterable):
        return [v]
    vals = list(v)
    if not vals:
        raise ValueError(f"{name}: axis has no values")
    return vals


def grid(axes: Optional[Mapping[str, Any]] = None, /, **kw) -> Grid:
    """The Cartesian product of the axes, the first axis varying slowest.

    Each axis is a list of values; a single value (a string, a number)
    fixes that parameter for every point. Axes may be given as a dict or as
    keyword arguments (or both).

    >>> import motionlab.experiments as ex
    >>> ex.grid(algorithm=["ga", "emcoa"], b=[0.5, 1.0], scenario="u_shape").points[:2]
    [{'algorithm': 'ga', 'b': 0.5, 'scenario': 'u_shape'}, {'algorithm': 'ga', 'b': 1.0, 'scenario': 'u_shape'}]
    """
    spec = dict(axes or {})
    spec.update(kw)
    if not spec:
        raise ValueError("grid: no axes given")
    names = list(spec)
    for n in names:
        _check_axis_name(n)
    lists = [_values(n, spec[n]) for n in names]
    return Grid(dict(zip(names, combo)) for combo in itertools.product(*lists))


def _as_grid(g) -> Grid:
    if isinstance(g, Grid):
        return g
    if isinstance(g, Mapping):
        return grid(g)
    if isinstance(g, (list, tuple)):
        return Grid(g)
    raise ValueError(f"grid: expected a Grid, a dict of axes or a list of dicts, got {type(g).__name__}")


def _seed_list(seeds) -> List[int]:
    if isinstance(seeds, bool):
        raise ValueError(f"seeds: expected a count or a list of integers, got {seeds!r}")
    if isinstance(seeds, numbers.Integral):
        if seeds < 1:
            raise ValueError(f"seeds: need at least one seed (got {seeds})")
        return list(range(int(seeds)))
    if isinstance(seeds, (str, bytes)) or not isinstance(seeds, Iterable):
        raise ValueError(f"seeds: expected a count or a list of integers, got {seeds!r}")
    out = []
    for s in seeds:
        if isinstance(s, bool) or not isinstance(s, numbers.Integral) or s < 0:
            raise ValueError(f"seeds: every seed must be a non-negative integer, got {s!r}")
        out.append(int(s))
    if not out:
        raise ValueError("seeds: no seeds given")
    return out


# ----------------------------------------------------------------- one run
def _plain(v):
    """Output values as plain Python scalars (numpy scalars unboxed, status
    enums by name), so the table's columns do not depend on the executor."""
    if hasattr(v, "item") and getattr(v, "ndim", None) == 0:
        return v.item()
    if not isinstance(v, (str, bytes, numbers.Number)) and hasattr(v, "name") and hasattr(v, "value"):
        return v.name  # a pybind11 or Python enum
    return v


def _run_one(task: Callable, params: Dict[str, Any], seed: int, raise_errors: bool,
             timeout: Optional[float] = None) -> Dict[str, Any]:
    """Runs one (point, seed); module level so worker processes can unpickle it.

    ``timeout`` (Dask only; the pool stops a late task by killing its
    worker) runs the task in a thread and gives up waiting after that long."""
    if timeout is not None:
        return _run_one_thread(task, params, seed, raise_errors, timeout)
    t0 = time.perf_counter()
    try:
        out = task(**params, seed=seed)
        if not isinstance(out, Mapping):
            raise TypeError(f"task returned {type(out).__name__}, expected a dict of outputs")
        clash = [k for k in out if k in params or k in ("seed", "error", "wall_time")]
        if clash:
            raise ValueError(f"task output {clash[0]!r} has the name of an input or a table column")
        res = {str(k): _plain(v) for k, v in out.items()}
        res.setdefault("status", "ok")
        res["error"] = ""
    except Exception as e:  # one failed run must not lose the others
        if raise_errors:
            raise
        res = {"status": "error", "error": f"{type(e).__name__}: {e}"}
    res["wall_time"] = time.perf_counter() - t0
    return res


def _run_one_thread(task, params, seed, raise_errors, timeout):
    import threading

    box: Dict[str, Any] = {}

    def target():
        try:
            box["row"] = _run_one(task, params, seed, raise_errors)
        except BaseException as e:  # handed to the waiting thread (raise_errors)
            box["exc"] = e

    t0 = time.perf_counter()
    th = threading.Thread(target=target, daemon=True, name="motionlab-task")
    th.start()
    th.join(timeout)
    if th.is_alive():  # a thread cannot be stopped: it runs on, its row is the timeout row
        return _fault_row("timeout", _timeout_message(timeout, "its thread is left running on the Dask worker"),
                          time.perf_counter() - t0)
    if "exc" in box:
        raise box["exc"]
    return box["row"]


def _fault_row(status: str, message: str, wall_time: float) -> Dict[str, Any]:
    return {"status": status, "error": message, "wall_time": wall_time}


def _timeout_message(timeout, what) -> str:
    return f"TimeoutError: the task ran past timeout={timeout:g} s ({what})"


def _death_message(exitcode, when="running this task") -> str:
    import signal

    if exitcode is not None and exitcode < 0:
        try:
            how = f"signal {signal.Signals(-exitcode).name}"
        except ValueError:
            how = f"signal {-exitcode}"
    else:
        how = f"exit code {exitcode}"
    return f"WorkerDied: the worker process died {when} ({how})"


# ------------------------------------------------------------- validation
def _check_task(task, g: Grid) -> None:
    if not callable(task):
        raise ValueError(f"task: expected a function task(**params, seed) -> dict, got {type(task).__name__}")
    try:
        sig = inspect.signature(task)
    except (TypeError, ValueError):  # builtins without a signature: trust them
        sig = None
    if sig is not None:
        ps = sig.parameters
        var_kw = any(p.kind is p.VAR_KEYWORD for p in ps.values())
        named = {n for n, p in ps.items() if p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)}
        if "seed" not in named and not var_kw:
            raise ValueError(f"task: {_name(task)} must accept a 'seed' keyword argument")
        if not var_kw:
            for a in g.axes:
                if a not in named:
                    raise ValueError(f"grid: {_name(task)} has no parameter {a!r} (it takes {sorted(named)})")
    check = getattr(task, "check", None)
    if callable(check):
        for p in g:
            check(**p)


def _check_picklable(task, what: str) -> None:
    mod = getattr(task, "__module__", None)
    main = sys.modules.get("__main__")
    if mod == "__main__" and not getattr(main, "__file__", None):
        raise ValueError(f"task: {_name(task)} is defined in an interactive session; worker processes cannot "
                         f"import it ({what}): define it in a module, or run in-process")
    try:
        pickle.dumps(task)
    except Exception as e:
        raise ValueError(f"task: {_name(task)} cannot be pickled for {what} ({type(e).__name__}: {e}); use a "
                         f"module-level function, or run in-process") from None


def _name(task) -> str:
    return getattr(task, "__qualname__", None) or getattr(task, "__name__", None) or repr(task)


def _task_id(task) -> str:
    """The task's identity in a checkpoint: module and qualified name."""
    mod = getattr(task, "__module__", None)
    return f"{mod}.{_name(task)}" if mod else _name(task)


def _check_checkpoint_arg(checkpoint) -> Optional[str]:
    if checkpoint is None:
        return None
    if isinstance(checkpoint, bool) or not isinstance(checkpoint, (str, os.PathLike)):
        raise ValueError(f"checkpoint: expected a file path (str or os.PathLike) or None, got "
                         f"{type(checkpoint).__name__}")
    path = os.fspath(checkpoint)
    if isinstance(path, bytes):
        raise ValueError("checkpoint: expected a text path, got bytes")
    if not path or "\0" in path:
        raise ValueError(f"checkpoint: not a usable file path: {path!r}")
    if os.path.splitext(path)[1].lower() in (".parquet", ".pq", ".csv", ".feather", ".arrow"):
        raise ValueError(f"checkpoint: {path!r}: the checkpoint is a JSON Lines file (one checksummed record per "
                         "row, see motionlab.experiments); name it *.jsonl and save the returned table with "
                         "df.to_parquet / df.to_csv if you want those formats")
    if os.path.isdir(path):
        raise ValueError(f"checkpoint: {path!r} is a directory, expected a file path")
    parent = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(parent):
        raise ValueError(f"checkpoint: the directory {parent!r} does not exist")
    return path


def _check_timeout_arg(timeout, n_workers, client) -> Optional[float]:
    if timeout is None:
        return None
    if isinstance(timeout, bool) or not isinstance(timeout, numbers.Real) or not (
            math.isfinite(float(timeout)) and float(timeout) > 0):
        raise ValueError(f"timeout: expected a positive finite number of seconds, got {timeout!r}")
    if n_workers is None and client is None:
        raise ValueError("timeout: a per-task timeout needs worker processes (this process cannot stop a hung "
                         "native call): give n_workers (1 or more) or a Dask client")
    return float(timeout)


# ------------------------------------------------------------- checkpoints
#: The first field of a checkpoint's header line (the format and its version).
CHECKPOINT_FORMAT = "motionlab-sweep-1"

_SCALARS = (str, int, float, bool, type(None))


def _enc(v):
    """One value as JSON that decodes to an equal value of the same type:
    str, int, bool and None as themselves, finite floats through repr
    (shortest round trip, exact), non-finite floats and anything else
    (numpy integers, tuples ...) tagged."""
    if v is None or isinstance(v, (bool, str)):
        return v
    if isinstance(v, int) and type(v) is int:
        return v
    if isinstance(v, float):
        f = float(v)
        return f if math.isfinite(f) else {"$float": repr(f)}
    return {"$pickle": base64.b64encode(pickle.dumps(v, protocol=4)).decode("ascii")}


def _dec(v):
    if isinstance(v, dict):
        if "$float" in v:
            return float(v["$float"])
        return pickle.loads(base64.b64decode(v["$pickle"]))
    return v


def _enc_dict(d: Mapping[str, Any]) -> Dict[str, Any]:
    return {k: _enc(v) for k, v in d.items()}


def _dec_dict(d: Mapping[str, Any]) -> Dict[str, Any]:
    return {k: _dec(v) for k, v in d.items()}


def _record(obj) -> bytes:
    # json.dumps escapes every control character, so a record never holds a
    # raw tab or newline: the tab before the checksum and the newline ending
    # the record are unambiguous.
    body = json.dumps(obj, separators=(",", ":"), allow_nan=False)
    return f"{body}\t{zlib.crc32(body.encode('ascii')):08x}\n".encode("ascii")


def _parse_record(line: bytes):
    """The object of one complete line, or None when its checksum fails."""
    try:
        text = line.decode("ascii")
        body, crc = text.rsplit("\t", 1)
        if len(crc) != 8 or int(crc, 16) != zlib.crc32(body.encode("ascii")):
            return None
        return json.loads(body)
    except (UnicodeDecodeError, ValueError):
        return None


def _header(task_id: str, points: List[Dict[str, Any]], seeds: List[int]) -> Dict[str, Any]:
    return {"format": CHECKPOINT_FORMAT, "task": task_id, "points": [_enc_dict(p) for p in points],
            "seeds": list(seeds)}


def _read_checkpoint(path: str):
    """Reads a checkpoint: (header, {job index: row}, end of the last good
    record, bytes dropped after it). A record counts only when its line is
    complete (ends in a newline) and its checksum holds, so an interrupted
    write (the unterminated last line) is dropped; a complete line that
    fails its checksum is damage, not an interruption, and is refused."""
    with open(path, "rb") as f:
        data = f.read()
    what = f"checkpoint: {path!r}"
    nl = data.find(b"\n")
    head = _parse_record(data[:nl]) if nl >= 0 else None
    if not isinstance(head, dict) or head.get("format") != CHECKPOINT_FORMAT:
        if data.startswith(b'{"format":"motionlab-sweep'):
            raise ValueError(f"{what} has a damaged header line (truncated or altered); it cannot be resumed: "
                             "delete it (or pass another checkpoint) to start afresh")
        raise ValueError(f"{what} is not a motionlab sweep checkpoint (no {CHECKPOINT_FORMAT} header); refusing "
                         "to overwrite it: pass another checkpoint path")
    points = [_dec_dict(p) for p in head["points"]]
    keys = [{**p, "seed": s} for p in head["points"] for s in head["seeds"]]  # as the rows store them
    rows: Dict[int, Dict[str, Any]] = {}
    pos = nl + 1
    lineno = 1
    while True:
        end = data.find(b"\n", pos)
        if end < 0:
            break  # the rest (if any) is an unterminated record: cut while being written
        lineno += 1
        rec = _parse_record(data[pos:end])
        i = rec.get("i") if isinstance(rec, dict) else None
        if (not isinstance(i, int) or not 0 <= i < len(keys) or rec.get("key") != keys[i]
                or not isinstance(rec.get("row"), dict)):
            raise ValueError(f"{what}: line {lineno} is damaged (its checksum or its grid key does not match); "
                             "this is not an interrupted write, so the file is refused rather than guessed at: "
                             "delete it to start afresh")
        rows[i] = _dec_dict(rec["row"])  # a rerun (rerun_failed) replaces the earlier record
        pos = end + 1
    return head, points, rows, pos, len(data) - pos


class _Checkpoint:
    """The append-only results file of one sweep (see the module notes)."""

    def __init__(self, path: str, header: Dict[str, Any]):
        self.path = path
        self.seconds = 0.0  # time spent encoding and writing rows
        self.fd = None
        try:
            if not os.path.exists(path) or os.path.getsize(path) == 0:
                self._create(header)
            self.fd = os.open(path, os.O_WRONLY | os.O_APPEND)
        except OSError as e:
            raise ValueError(f"checkpoint: cannot write {path!r} ({e.strerror or e})") from None
        try:
            self._lock()  # before reading: a sweep still writing the file is refused, not truncated
            old, _, self.rows, end, self.dropped = _read_checkpoint(path)
            _check_resume(path, old, header)
            os.ftruncate(self.fd, end)  # drop an unterminated last record before appending
        except BaseException:
            os.close(self.fd)
            self.fd = None
            raise
        self.stored = set(self.rows)  # the job indices the file holds a row for

    def _create(self, header) -> None:
        rec = _record(header)
        tmp = f"{self.path}.tmp{os.getpid()}"
        # the header appears whole or not at all: written aside, then linked in
        with open(tmp, "wb") as f:
            f.write(rec)
            f.flush()
            os.fsync(f.fileno())
        try:
            if os.path.exists(self.path):  # an empty file: nothing to lose
                os.replace(tmp, self.path)
            else:
                try:  # a link never replaces a file another sweep created meanwhile
                    os.link(tmp, self.path)
                except FileExistsError:
                    pass  # theirs is read (and locked) like any existing checkpoint
                except OSError:  # pragma: no cover (a file system without hard links)
                    os.replace(tmp, self.path)
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)

    def _lock(self):
        try:
            import fcntl
        except ImportError:  # pragma: no cover (Windows: no advisory lock)
            return
        try:
            fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            raise ValueError(f"checkpoint: {self.path!r} is in use by another running sweep") from None

    def write(self, i: int, key: Dict[str, Any], row: Dict[str, Any]) -> None:
        t0 = time.perf_counter()
        rec = memoryview(_record({"i": i, "key": _enc_dict(key), "row": _enc_dict(row)}))
        # One write() per record (a regular file takes it whole unless the
        # disk is full): a kill leaves at most one unterminated line.
        while rec:
            rec = rec[os.write(self.fd, rec):]
        self.stored.add(i)
        self.seconds += time.perf_counter() - t0

    def close(self) -> None:
        if self.fd is not None:
            try:
                os.fsync(self.fd)
            finally:
                os.close(self.fd)
                self.fd = None


def _check_resume(path, old, new) -> None:
    if old.get("task") != new["task"]:
        raise ValueError(f"checkpoint: {path!r} holds a sweep of task {old.get('task')!r}, not {new['task']!r}: "
                         "pass another checkpoint path, or delete the file to start afresh")
    if old.get("points") != new["points"]:
        raise ValueError(f"checkpoint: {path!r} holds a different grid ({len(old.get('points', []))} points, "
                         f"this run has {len(new['points'])} or other settings): pass another checkpoint path, or "
                         "delete the file to start afresh")
    if old.get("seeds") != new["seeds"]:
        raise ValueError(f"checkpoint: {path!r} holds other seeds ({old.get('seeds')!r}, this run has "
                         f"{new['seeds']!r}): pass another checkpoint path, or delete the file to start afresh")


# --------------------------------------------------------------- executors
class _Sink:
    """Collects finished rows: the results list, the checkpoint, the bar."""

    def __init__(self, jobs, results, ckpt, bar, resumed, raise_errors=False):
        self.jobs, self.results, self.ckpt, self.bar = jobs, results, ckpt, bar
        self.raise_errors = raise_errors
        self.resumed = resumed
        self.executed = 0
        self.failed = sum(1 for r in results if r is not None and r.get("error"))
        self.retried = 0
        if bar is not None and (resumed or self.failed):
            self._postfix()
            bar.refresh()

    def _postfix(self):
        self.bar.set_postfix_str(f"failed {self.failed}, resumed {self.resumed}", refresh=False)

    def __call__(self, i: int, row: Dict[str, Any]) -> None:
        self.results[i] = row
        self.executed += 1
        if self.ckpt is not None:
            p, s = self.jobs[i]
            try:
                self.ckpt.write(i, {**p, "seed": s}, row)
            except (pickle.PicklingError, TypeError, AttributeError, ValueError) as e:
                # an output that cannot be stored must not stop the sweep: the row records why
                row = _fault_row("error", f"{type(e).__name__}: the task's outputs cannot be stored in the "
                                          f"checkpoint ({e})", row.get("wall_time", 0.0))
                self.results[i] = row
                self.ckpt.write(i, {**p, "seed": s}, row)
        if row.get("error"):
            self.failed += 1
        if self.bar is not None:
            self._postfix()
            self.bar.update()
        if self.raise_errors and row.get("error"):
            # a task's own exception was raised where it ran; this is a crash, a timeout or an
            # unstorable output, recorded first and then raised like one
            raise RuntimeError(f"{row['status']}: {row['error']}")


def _bar(total, desc, progress, initial=0):
    if not progress:
        return None
    try:
        from tqdm.auto import tqdm
    except ImportError:  # pragma: no cover
        return None
    return tqdm(total=total, initial=initial, desc=desc, unit="run")


def _in_process(task, todo, raise_errors, sink):
    for i, p, s in todo:
        sink(i, _run_one(task, p, s, raise_errors))


def _worker_main(conn, task, raise_errors):  # pragma: no cover (runs in the worker processes)
    """A pool worker: runs the jobs the parent sends, one at a time."""
    import signal

    # Ctrl-C in a terminal reaches the whole process group: the parent
    # handles it (and stops the workers), so the workers ignore it.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    conn.send(("ready", None, None))
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):  # the parent is gone
            return
        if msg is None:
            return
        i, p, s = msg
        try:
            try:
                row = _run_one(task, p, s, raise_errors)
            except BaseException as e:  # raise_errors: the parent re-raises it
                try:
                    conn.send(("raise", i, e))
                except (EOFError, OSError):
                    raise
                except Exception:
                    conn.send(("raise", i, RuntimeError(f"{type(e).__name__}: {e}")))
                continue
            try:
                conn.send(("row", i, row))
            except (EOFError, OSError):
                raise
            except Exception as e:  # an output that cannot be pickled
                conn.send(("row", i, _fault_row("error", f"{type(e).__name__}: the task's outputs cannot be sent "
                                                         f"back from the worker ({e})", row.get("wall_time", 0.0))))
        except (EOFError, OSError):  # the parent is gone (killed): nobody to report to
            return


#: How often in a row a pool worker may die before it has run anything.
_MAX_START_FAILURES = 3


class _Worker:
    def __init__(self, ctx, task, raise_errors):
        self.conn, child = ctx.Pipe(duplex=True)
        self.proc = ctx.Process(target=_worker_main, args=(child, task, raise_errors), daemon=True,
                                name="motionlab-sweep-worker")
        self.proc.start()
        child.close()
        self.ready = False
        self.job = None  # (i, params, seed) while running one
        self.t0 = 0.0

    def stop(self, kill=False):
        try:
            if kill:
                self.proc.kill()
            else:
                self.conn.send(None)
        except Exception:
            pass
        self.proc.join(2.0 if not kill else 5.0)
        if self.proc.is_alive():
            self.proc.kill()
            self.proc.join(5.0)
        self.conn.close()


def _pool(task, todo, raise_errors, sink, n_workers, timeout):
    """A pool of spawned worker processes, one job at a time each, so the
    parent always knows which job a worker runs: a worker that dies takes
    only its own job with it (a "crashed" row), one past ``timeout`` is
    killed (a "timeout" row), and either is replaced by a fresh worker."""
    import multiprocessing
    from multiprocessing.connection import wait

    ctx = multiprocessing.get_context("spawn")
    pending = list(reversed(todo))  # pop() takes them in grid order
    workers: List[_Worker] = []
    start_failures = 0
    try:
        workers = [_Worker(ctx, task, raise_errors) for _ in range(min(n_workers, len(todo)))]
        while pending or any(w.job is not None for w in workers):
            for w in workers:
                if w.ready and w.job is None and pending:
                    w.job = pending.pop()
                    w.t0 = time.perf_counter()
                    try:
                        w.conn.send(w.job)
                    except (BrokenPipeError, OSError):  # it died idle: the job goes to another worker
                        pending.append(w.job)
                        w.job = None
                        sink.retried += 1
            wait_for = None
            if timeout is not None:
                busy = [w.t0 + timeout - time.perf_counter() for w in workers if w.job is not None]
                wait_for = max(0.0, min(busy)) if busy else None
            ready = wait([w.conn for w in workers] + [w.proc.sentinel for w in workers], wait_for)
            replace = []
            for w in workers:
                if w.conn in ready or w.proc.sentinel in ready:
                    msg = None
                    try:
                        if w.conn.poll():
                            msg = w.conn.recv()
                    except (EOFError, OSError):  # the pipe closed: the worker is gone or going
                        w.proc.join(5.0)
                    if msg is not None:
                        kind, i, payload = msg
                        if kind == "ready":
                            w.ready = True
                            start_failures = 0
                        elif kind == "row":
                            w.job = None
                            sink(i, payload)
                        else:  # "raise"
                            raise payload
                        continue
                    if not w.proc.is_alive() or w.proc.sentinel in ready:
                        w.proc.join(5.0)
                        if w.job is not None:
                            i = w.job[0]
                            sink(i, _fault_row("crashed", _death_message(w.proc.exitcode),
                                               time.perf_counter() - w.t0))
                            w.job = None
                        elif not w.ready:
                            start_failures += 1
                            if start_failures > _MAX_START_FAILURES * n_workers:
                                raise RuntimeError("n_workers: the worker processes die as they start "
                                                   f"({_death_message(w.proc.exitcode, 'before its first task')})")
                        replace.append(w)
                elif timeout is not None and w.job is not None and time.perf_counter() - w.t0 >= timeout:
                    i = w.job[0]
                    elapsed = time.perf_counter() - w.t0
                    w.job = None
                    w.stop(kill=True)
                    sink(i, _fault_row("timeout", _timeout_message(timeout, "its worker process was stopped"),
                                       elapsed))
                    replace.append(w)
            for w in replace:
                if w.proc.is_alive():
                    w.stop(kill=True)
                else:
                    w.conn.close()
                if pending:  # a fresh worker only when there is work left for it
                    workers[workers.index(w)] = _Worker(ctx, task, raise_errors)
                else:
                    workers.remove(w)
    finally:
        for w in workers:
            if w.proc.is_alive():
                w.stop(kill=bool(pending) or w.job is not None or not w.ready)


def _dask(task, todo, raise_errors, sink, client, timeout):
    try:
        import distributed
    except ImportError as e:  # pragma: no cover
        raise ValueError(f"client: running on a Dask cluster needs the 'distributed' package ({e})") from None
    own = isinstance(client, str)
    if own:
        try:
            c = distributed.Client(client, timeout=DASK_CONNECT_TIMEOUT)
        except OSError as e:
            raise ValueError(f"client: cannot connect to the Dask scheduler at {client!r} ({e})") from None
    elif hasattr(client, "submit") and hasattr(client, "gather"):
        c = client
    else:
        raise ValueError(f"client: expected a scheduler address 'tcp://host:port' or a distributed.Client, "
                         f"got {type(client).__name__}")
    try:
        t_sub = time.perf_counter()
        # A worker that dies takes its running tasks with it; the scheduler
        # reruns them elsewhere (up to its allowed-failures), so nothing here
        # needs resubmitting. A task that keeps killing workers ends as
        # KilledWorker: a "crashed" row.
        futs = [c.submit(_run_one, task, p, s, raise_errors, timeout, pure=False) for _, p, s in todo]
        index = {f.key: todo[n][0] for n, f in enumerate(futs)}
        try:
            for f in distributed.as_completed(futs):
                i = index[f.key]
                try:
                    sink(i, f.result())
                except distributed.KilledWorker as e:
                    sink(i, _fault_row("crashed", f"WorkerDied: the Dask workers running this task died "
                                                  f"({type(e).__name__}: {e})",
                                       time.perf_counter() - t_sub))
                except Exception as e:
                    if raise_errors:
                        raise
                    sink(i, _fault_row("error", f"{type(e).__name__}: {e}", time.perf_counter() - t_sub))
            sink.retried += _dask_reruns(c, [f.key for f in futs])
        except BaseException:
            c.cancel(futs)
            raise
    finally:
        if own:
            c.close()


def _dask_reruns(c, keys) -> int:
    """How many times the scheduler rescheduled our tasks because the worker
    holding them (running or queued) died: its per-task count of such deaths."""
    def count(dask_scheduler, keys):
        ts = dask_scheduler.tasks
        return sum(getattr(ts[k], "suspicious", 0) for k in keys if k in ts)

    try:
        return int(c.run_on_scheduler(count, keys=keys))
    except Exception:  # an older scheduler without the count: report none
        return 0


def default_workers() -> Optional[int]:
    """The worker count in the environment variable ``MOTIONLAB_WORKERS``
    (None when unset, empty or below 2: run in-process). The figure
    command's ``--workers N`` sets it, so the papers' tables use a pool.

    >>> import os, motionlab.experiments as ex
    >>> saved = os.environ.pop("MOTIONLAB_WORKERS", None)
    >>> ex.default_workers() is None
    True
    >>> os.environ["MOTIONLAB_WORKERS"] = "2"; ex.default_workers()
    2
    >>> _ = os.environ.pop("MOTIONLAB_WORKERS") if saved is None else os.environ.update(MOTIONLAB_WORKERS=saved)
    """
    v = os.environ.get("MOTIONLAB_WORKERS", "").strip()
    if not v:
        return None
    try:
        n = int(v)
    except ValueError:
        raise ValueError(f"MOTIONLAB_WORKERS: expected an integer, got {v!r}") from None
    return n if n >= 2 else None


class _SigtermAsInterrupt:
    """While a sweep runs in the main thread, SIGTERM (left at its default)
    raises KeyboardInterrupt like Ctrl-C, so both keep the finished rows and
    stop the workers."""

    def __enter__(self):
        import signal
        import threading

        self.old = None
        if threading.current_thread() is threading.main_thread():
            try:
                if signal.getsignal(signal.SIGTERM) == signal.SIG_DFL:
                    self.old = signal.signal(signal.SIGTERM, self._raise)
            except (ValueError, OSError, AttributeError):  # pragma: no cover
                self.old = None
        return self

    @staticmethod
    def _raise(signum, frame):
        raise KeyboardInterrupt("SIGTERM")

    def __exit__(self, *exc):
        import signal

        if self.old is not None:
            signal.signal(signal.SIGTERM, self.old)
        return False


def _table(axes, jobs, results, attrs):
    import pandas as pd

    out_cols: Dict[str, None] = {}
    for r in results:
        for k in r:
            if k not in RUN_COLUMNS:
                out_cols.setdefault(k)
    columns = list(axes) + ["seed"] + list(out_cols) + list(RUN_COLUMNS)
    rows = [{**p, "seed": s, **r} for (p, s), r in zip(jobs, results)]
    df = pd.DataFrame.from_records(rows, columns=columns)
    df.attrs.update(attrs)
    return df


def run(task: Callable[..., Mapping[str, Any]], grid: Union[Grid, Mapping[str, Any], Sequence[Mapping[str, Any]]],
        seeds: Union[int, Iterable[int]] = 1, *, n_workers: Optional[int] = None, client=None,
        progress: bool = True, raise_errors: bool = False, desc: Optional[str] = None,
        checkpoint: Union[str, "os.PathLike[str]", None] = None, timeout: Optional[float] = None,
        rerun_failed: bool = False):
    """Runs ``task(**point, seed=s)`` for every grid point and seed and
    returns a pandas DataFrame, one row per run in grid order (seeds
    fastest): the grid coordinates, ``seed``, the task's outputs, then
    ``status``, ``error`` and ``wall_time`` (seconds, measured around the
    call where it ran).

    ``seeds``: a count n (seeds 0 .. n-1) or a list of seeds. ``n_workers``:
    run in a pool of that many spawned processes (the task must be a
    picklable module-level function). ``client``: a Dask scheduler address
    or ``distributed.Client``. A run that raises becomes a row with status
    "error" and the message (other runs go on); ``raise_errors=True``
    re-raises the first error instead (a crash or a timeout as a
    ``RuntimeError``, after its row is stored). The task's ``check(**point)``
    attribute, when it has one, validates every point before anything
    runs.

    ``checkpoint``: a ``.jsonl`` file the rows are appended to as they
    finish; rerunning with the same file runs only the rows it lacks (the
    task, grid and seeds must be the same, else a ``ValueError`` naming
    ``checkpoint``), and ``rerun_failed=True`` reruns its failed rows too.
    ``timeout`` (s, needs ``n_workers`` or ``client``): a run that takes
    longer becomes a row with status "timeout"; a pool worker that dies
    (a crash in native code, a kill) becomes a row with status "crashed".
    Ctrl-C or SIGTERM stops the sweep keeping every finished row in the
    checkpoint. ``df.attrs`` records the task, the executor and the counts
    that :func:`summary` reports.

    >>> import motionlab as ml, motionlab.experiments as ex
    >>> def search(b, seed):
    ...     r = ml.EMCOA([-5.0, -5.0], [5.0, 5.0], b=b, max_iterations=5).run(ml.Sphere(2), seed=seed)
    ...     return {"cost": r.best_cost, "status": r.status.name}
    >>> df = ex.run(search, ex.grid(b=[0.5, 2.0]), seeds=[3, 4], progress=False)
    >>> df["b"].tolist(), df["seed"].tolist()
    ([0.5, 0.5, 2.0, 2.0], [3, 4, 3, 4])
    >>> list(df.columns[-3:]), df.attrs["executor"]
    (['status', 'error', 'wall_time'], 'in-process')
    """
    g = _as_grid(grid)
    seed_list = _seed_list(seeds)
    _check_task(task, g)
    if n_workers is not None and client is not None:
        raise ValueError("client: give either n_workers (a local pool) or client (a Dask cluster), not both")
    if n_workers is not None:
        if isinstance(n_workers, bool) or not isinstance(n_workers, numbers.Integral) or n_workers < 1:
            raise ValueError(f"n_workers: expected a positive integer, got {n_workers!r}")
        _check_picklable(task, "a process pool")
        try:
            pickle.dumps(g.points)
        except Exception as e:
            raise ValueError(f"grid: the settings cannot be pickled for a process pool ({type(e).__name__}: {e}); "
                             "use names or numbers (e.g. a map's name, not the map)") from None
    if not isinstance(raise_errors, bool):
        raise ValueError(f"raise_errors: expected True or False, got {raise_errors!r}")
    path = _check_checkpoint_arg(checkpoint)
    tmo = _check_timeout_arg(timeout, n_workers, client)
    if not isinstance(rerun_failed, bool):
        raise ValueError(f"rerun_failed: expected True or False, got {rerun_failed!r}")
    if rerun_failed and path is None:
        raise ValueError("rerun_failed: reruns the failed rows of a checkpoint; give checkpoint too")

    points = g.points
    jobs = [(p, s) for p in points for s in seed_list]
    results: List[Optional[Dict[str, Any]]] = [None] * len(jobs)
    ckpt = None
    rerun = 0
    if path is not None:
        if n_workers is None and client is None:
            try:  # the rows are decoded exactly; settings must survive the same encoding
                pickle.dumps(g.points)
            except Exception as e:
                raise ValueError(f"checkpoint: the grid's settings cannot be stored ({type(e).__name__}: {e}); "
                                 "use names or numbers") from None
        ckpt = _Checkpoint(path, _header(_task_id(task), points, seed_list))
        for i, row in ckpt.rows.items():
            if rerun_failed and row.get("error"):
                rerun += 1
                continue
            results[i] = row
    resumed = sum(r is not None for r in results)
    todo = [(i, p, s) for i, (p, s) in enumerate(jobs) if results[i] is None]

    if client is not None:
        executor = "dask"
    elif n_workers is not None:
        executor = f"process pool ({int(n_workers)} workers, spawn)"
    else:
        executor = "in-process"
    bar = _bar(len(jobs), desc or _name(task), progress, initial=resumed)
    sink = _Sink(jobs, results, ckpt, bar, resumed, raise_errors)
    sink.retried = rerun
    try:
        with _SigtermAsInterrupt():
            if not todo:
                pass
            elif client is not None:
                _dask(task, todo, raise_errors, sink, client, tmo)
            elif n_workers is not None:
                _pool(task, todo, raise_errors, sink, int(n_workers), tmo)
            else:
                _in_process(task, todo, raise_errors, sink)
    except KeyboardInterrupt:
        done = sum(r is not None for r in results)
        if ckpt is not None:
            done = len(ckpt.stored)  # what the file holds, even if the signal came between row and record
        if path is not None:
            sys.stderr.write(f"motionlab.experiments.run: interrupted; {done} of {len(jobs)} rows are kept in "
                             f"{path}: rerun with the same checkpoint={path!r} to run the {len(jobs) - done} "
                             "missing ones\n")
        else:
            sys.stderr.write(f"motionlab.experiments.run: interrupted after {done} of {len(jobs)} rows; they are "
                             "lost: pass checkpoint='sweep.jsonl' to keep finished rows and resume\n")
        raise
    finally:
        if ckpt is not None:
            ckpt.close()
        if bar is not None:
            bar.close()

    fails = [r for r in results if r.get("error")]
    attrs = dict(task=_name(task), executor=executor, seeds=seed_list, checkpoint=path, resumed=resumed,
                 executed=sink.executed, retried=sink.retried, failed=len(fails),
                 timeouts=sum(r.get("status") == "timeout" for r in fails),
                 crashed=sum(r.get("status") == "crashed" for r in fails),
                 checkpoint_seconds=ckpt.seconds if ckpt is not None else 0.0,
                 checkpoint_dropped_bytes=ckpt.dropped if ckpt is not None else 0)
    return _table(g.axes, jobs, results, attrs)


def summary(df) -> Dict[str, Any]:
    """The counts of a sweep's table: ``rows``, ``ok`` (no error),
    ``failed`` (an error, a timeout or a crash), ``timeouts``, ``crashed``,
    ``resumed`` (rows read back from the checkpoint), ``executed`` (runs
    made by this call), ``retried`` (runs repeated after a fault: Dask's
    restarts after a worker died, and failed rows rerun with
    ``rerun_failed``) and ``checkpoint_seconds`` (time spent writing rows).

    >>> import motionlab as ml, motionlab.experiments as ex
    >>> def search(b, seed):
    ...     r = ml.EMCOA([-5.0, -5.0], [5.0, 5.0], b=b, max_iterations=5).run(ml.Sphere(2), seed=seed)
    ...     return {"cost": r.best_cost, "status": r.status.name}
    >>> s = ex.summary(ex.run(search, ex.grid(b=1.0), seeds=2, progress=False))
    >>> s["rows"], s["failed"], s["resumed"], s["executed"]
    (2, 0, 0, 2)
    """
    import pandas as pd

    if not isinstance(df, pd.DataFrame) or "error" not in df.columns or "status" not in df.columns:
        raise ValueError("df: expected a table returned by motionlab.experiments.run")
    err = df["error"].fillna("").astype(str) != ""
    a = df.attrs
    return {"rows": int(len(df)), "ok": int((~err).sum()), "failed": int(err.sum()),
            "timeouts": int((err & (df["status"] == "timeout")).sum()),
            "crashed": int((err & (df["status"] == "crashed")).sum()),
            "resumed": int(a.get("resumed", 0)), "executed": int(a.get("executed", len(df))),
            "retried": int(a.get("retried", 0)), "checkpoint_seconds": float(a.get("checkpoint_seconds", 0.0))}


def read_checkpoint(checkpoint) -> "Any":
    """The finished rows of a checkpoint as a table (grid order; rows not
    yet run are absent), read up to its last complete record: a record cut
    by an interrupted write is dropped (``attrs['dropped_bytes']``), a
    damaged one is an error naming ``checkpoint``.

    >>> import os, tempfile
    >>> import motionlab as ml, motionlab.experiments as ex
    >>> def search(b, seed):
    ...     r = ml.EMCOA([-5.0, -5.0], [5.0, 5.0], b=b, max_iterations=5).run(ml.Sphere(2), seed=seed)
    ...     return {"cost": r.best_cost, "status": r.status.name}
    >>> path = os.path.join(tempfile.mkdtemp(), "sweep.jsonl")
    >>> _ = ex.run(search, ex.grid(b=1.0), seeds=2, progress=False, checkpoint=path)
    >>> back = ex.read_checkpoint(path)
    >>> len(back), back.attrs["total"], back.attrs["task"]
    (2, 2, 'motionlab.experiments.search')
    """
    path = _check_checkpoint_arg(checkpoint)
    if not os.path.isfile(path):
        raise ValueError(f"checkpoint: no such file {path!r}")
    head, points, rows, _, dropped = _read_checkpoint(path)
    jobs = [(p, s) for p in points for s in head["seeds"]]
    order = sorted(rows)
    return _table(Grid(points).axes, [jobs[i] for i in order], [rows[i] for i in order],
                  dict(task=head["task"], seeds=head["seeds"], total=len(jobs), dropped_bytes=dropped,
                       checkpoint=path))


# ------------------------------------------------------------ paper tasks
def tasks() -> Dict[str, Callable[..., Mapping[str, Any]]]:
    """Every paper's sweep tasks by name, ``pNNN_<name>``: the functions
    named in the ``__all__`` of each ``motionlab/papers/pNNN/tasks.py``
    (found by scanning ``motionlab.papers``, so a new paper's tasks appear
    without an edit here). Each is also an attribute of this module.

    >>> import motionlab.experiments as ex
    >>> name, task = next(iter(ex.tasks().items()))
    >>> getattr(ex, name) is task, name.startswith(task.__module__.split(".")[2] + "_")
    (True, True)
    """
    from . import papers

    out: Dict[str, Callable[..., Mapping[str, Any]]] = {}
    for paper in papers.names():
        for mod in papers.modules(paper, "tasks"):
            for n in getattr(mod, "__all__", ()):
                out[f"{paper}_{n}"] = getattr(mod, n)
    return out


def __getattr__(name: str):
    # ``experiments.pNNN_<name>``: a paper's task (see tasks()).
    task = tasks().get(name) if not name.startswith("_") else None
    if task is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return task


def __dir__():
    return sorted(set(globals()) | set(tasks()))
