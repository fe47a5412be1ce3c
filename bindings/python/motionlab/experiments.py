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

Built-in tasks for the papers: :func:`p003_global_plan` (one plan with GA,
COA, MCOA, EMCOA or A* on a paper-003 map, then driven),
:func:`p000_fugatp_case` (the fuzzy-GA planner on one case of paper 000) and
:func:`p004_rrt` (a kinodynamic RRT on an example of paper 004).

>>> import motionlab.experiments as ex
>>> g = ex.grid(scenario="two_walls", algorithm=["emcoa", "mcoa"], max_iterations=5)
>>> df = ex.run(ex.p003_global_plan, g, seeds=2, progress=False)
>>> df[["algorithm", "seed", "status"]].values.tolist()[:2]
[['emcoa', 0, 'reached'], ['emcoa', 1, 'reached']]
>>> len(df), df.to_csv(index=False).splitlines()[0].split(",")[:4]
(4, ['scenario', 'algorithm', 'max_iterations', 'seed'])
"""
from __future__ import annotations

import inspect
import itertools
import math
import numbers
import os
import pickle
import sys
import time
from typing import Any, Callable, Dict, Iterable, Iterator, List, Mapping, Optional, Sequence, Union

__all__ = ["Grid", "grid", "run", "default_workers", "p003_global_plan", "p000_fugatp_case", "p004_rrt"]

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


def _run_one(task: Callable, params: Dict[str, Any], seed: int, raise_errors: bool) -> Dict[str, Any]:
    """Runs one (point, seed); module level so worker processes can unpickle it."""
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


# --------------------------------------------------------------- executors
def _bar(total, desc, progress):
    if not progress:
        return None
    try:
        from tqdm.auto import tqdm
    except ImportError:  # pragma: no cover
        return None
    return tqdm(total=total, desc=desc, unit="run")


def _in_process(task, jobs, raise_errors, bar):
    out = []
    for params, seed in jobs:
        out.append(_run_one(task, params, seed, raise_errors))
        if bar is not None:
            bar.update()
    return out


def _pool(task, jobs, raise_errors, bar, n_workers):
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    out: List[Optional[dict]] = [None] * len(jobs)
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=n_workers, mp_context=ctx) as pool:
        futs = {pool.submit(_run_one, task, p, s, raise_errors): i for i, (p, s) in enumerate(jobs)}
        try:
            for f in as_completed(futs):
                out[futs[f]] = f.result()  # re-raises a task's error when raise_errors
                if bar is not None:
                    bar.update()
        except BaseException:
            for f in futs:
                f.cancel()
            raise
    return out


def _dask(task, jobs, raise_errors, bar, client):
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
    out: List[Optional[dict]] = [None] * len(jobs)
    try:
        futs = [c.submit(_run_one, task, p, s, raise_errors, pure=False) for p, s in jobs]
        index = {f.key: i for i, f in enumerate(futs)}
        try:
            for f in distributed.as_completed(futs):
                out[index[f.key]] = f.result()
                if bar is not None:
                    bar.update()
        except BaseException:
            c.cancel(futs)
            raise
    finally:
        if own:
            c.close()
    return out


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


def run(task: Callable[..., Mapping[str, Any]], grid: Union[Grid, Mapping[str, Any], Sequence[Mapping[str, Any]]],
        seeds: Union[int, Iterable[int]] = 1, *, n_workers: Optional[int] = None, client=None,
        progress: bool = True, raise_errors: bool = False, desc: Optional[str] = None):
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
    re-raises the first error instead. The task's ``check(**point)``
    attribute, when it has one, validates every point before anything
    runs. ``df.attrs`` records the task and the executor.

    >>> import motionlab.experiments as ex
    >>> df = ex.run(ex.p004_rrt, ex.grid(example=2, variant=["euler", "complementarity"], budget=20),
    ...             seeds=[3, 4], progress=False)
    >>> df[["variant", "seed"]].values.tolist()
    [['euler', 3], ['euler', 4], ['complementarity', 3], ['complementarity', 4]]
    >>> list(df.columns[-3:]), df.attrs["executor"]
    (['status', 'error', 'wall_time'], 'in-process')
    """
    import pandas as pd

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

    points = g.points
    jobs = [(p, s) for p in points for s in seed_list]
    bar = _bar(len(jobs), desc or _name(task), progress)
    try:
        if client is not None:
            results = _dask(task, jobs, raise_errors, bar, client)
            executor = "dask"
        elif n_workers is not None:
            results = _pool(task, jobs, raise_errors, bar, int(n_workers))
            executor = f"process pool ({int(n_workers)} workers, spawn)"
        else:
            results = _in_process(task, jobs, raise_errors, bar)
            executor = "in-process"
    finally:
        if bar is not None:
            bar.close()

    out_cols: Dict[str, None] = {}
    for r in results:
        for k in r:
            if k not in RUN_COLUMNS:
                out_cols.setdefault(k)
    columns = g.axes + ["seed"] + list(out_cols) + list(RUN_COLUMNS)
    rows = [{**p, "seed": s, **r} for (p, s), r in zip(jobs, results)]
    df = pd.DataFrame.from_records(rows, columns=columns)
    df.attrs.update(task=_name(task), executor=executor, seeds=seed_list)
    return df


# ------------------------------------------------------------ paper tasks
_P003_ALIASES = {"a*": "astar"}


def _p003_algorithm(algorithm) -> str:
    from . import p003

    a = str(algorithm).lower()
    a = _P003_ALIASES.get(a, a)
    if a not in p003.METHODS:
        raise ValueError(f"algorithm: unknown planner {algorithm!r} (one of {p003.METHODS} or 'A*')")
    return a


def _p003_check(scenario="u_shape", algorithm="emcoa", **settings):
    from . import p003, scenarios

    if scenario not in p003.env_names():
        raise ValueError(f"scenario: unknown paper-003 map {scenario!r} (one of {p003.env_names()})")
    a = _p003_algorithm(algorithm)
    if not settings:
        return
    if scenario.startswith("u_shape_unknown"):
        raise ValueError(f"{next(iter(settings))}: the settings of the planner inside navigate (scenario "
                         f"{scenario!r}) are the paper's and cannot be changed")
    if a in ("astar", "astar_length"):
        raise ValueError(f"{next(iter(settings))}: A* has no optimiser settings (sweep them for GA/COA/MCOA/"
                         "EMCOA only: add a separate ex.grid(algorithm='astar'))")
    for k, v in settings.items():
        try:  # building the optimiser once checks the name and the value
            p003.optimizer(a, [0.0], [1.0], **{k: v})
        except TypeError:
            raise ValueError(f"{k}: not a setting of {a.upper()}") from None
        except ValueError as e:
            raise ValueError(str(e) if str(e).startswith(k) else f"{k}: {e}") from None


def p003_global_plan(scenario: str = "u_shape", algorithm: str = "emcoa", seed: int = 0, **settings) -> dict:
    """Paper 003, one run: plan from start to goal on a map with ``algorithm``
    (``"ga"``, ``"coa"``, ``"mcoa"``, ``"emcoa"``, ``"astar"``/``"A*"`` - the
    costmap A* - or ``"astar_length"``, the textbook A*) and drive the plan
    with the holonomic base (``p003.run_once``). ``scenario`` is one of
    ``p003.env_names()``: a map of ``scenarios.p003.names()``, or
    ``"u_shape_unknown/A"`` .. ``"/E"`` (``"u_shape_unknown"`` = E), driven
    with LiDAR and replanning. ``settings`` go to the optimiser (``b``,
    ``population``, ``max_iterations``, ``generations``, ``immigration`` ...).

    Outputs: ``success`` (collision-free and, when driven, reached),
    ``time`` (traversed, s) and ``length`` (m) (NaN unless success),
    ``cost`` (``p003.path_cost`` of the plan, or of the executed trajectory
    on the true map, NaN when that run failed), ``evaluations`` (cost evaluations; A*: expanded nodes; NaN
    when driven by navigate), ``cpu_time`` (s per global plan),
    ``replans``, ``collided`` and ``status``.

    >>> import motionlab.experiments as ex
    >>> r = ex.p003_global_plan("u_shape", "A*")
    >>> r["success"], r["status"], round(r["length"], 2) > 4
    (True, 'reached', True)
    """
    from . import p003

    _p003_check(scenario, algorithm, **settings)
    row = p003.run_once(scenario, _p003_algorithm(algorithm), seed, **settings)
    return {k: row[k] for k in ("success", "time", "length", "cost", "evaluations", "cpu_time", "replans",
                                "collided", "status")}


p003_global_plan.check = _p003_check


def _p000_check(dof="7dof", kind="static", case="I", **options):
    from . import scenarios

    if kind not in ("static", "dynamic"):
        raise ValueError(f"kind: expected 'static' or 'dynamic', got {kind!r}")
    try:
        scenarios.p000.case(dof, kind, case)
    except ValueError as e:  # scenarios.p000.case calls them dof, mode and name; the task says dof, kind, case
        msg = str(e)
        for theirs, ours in (("mode:", "kind:"), ("name:", "case:")):
            if msg.startswith(theirs):
                msg = ours + msg[len(theirs):]
        raise ValueError(msg) from None


def p000_fugatp_case(dof: str = "7dof", kind: str = "static", case: str = "I", seed: int = 0, **options) -> dict:
    """Paper 000, one run: the fuzzy-GA planner (``plan_fugatp``) on a case
    of tables 1, 2 and 4 (``scenarios.p000.case(dof, kind, case)``);
    ``options`` go to the planner.

    Outputs: ``reached`` (bool), ``segments``, ``min_distance`` (smallest
    link-link distance over the motion), ``evaluations``, ``seconds``
    (wall time of the planner call), ``s_per_segment`` and ``status``.

    >>> import motionlab.experiments as ex
    >>> r = ex.p000_fugatp_case("3dof", "static", "I", seed=0)
    >>> r["reached"], r["segments"] > 0, r["min_distance"] > 0
    (True, True, True)
    """
    from . import _core, scenarios

    _p000_check(dof, kind, case)
    c = scenarios.p000.case(dof, kind, case)
    t0 = time.perf_counter()
    r = _core.plan_fugatp(c.cell, c, seed=seed, **options)
    t = time.perf_counter() - t0
    md = r.min_distance
    return {"reached": r.status.name == "reached", "segments": int(r.segments),
            "min_distance": float(md.min()) if len(md) else math.nan, "evaluations": int(r.evaluations),
            "seconds": t, "s_per_segment": t / max(int(r.segments), 1), "status": r.status.name}


def _p004_check(example=2, variant="complementarity", dt=2.0, budget=100, **options):
    if example not in (1, 2) or isinstance(example, bool):
        raise ValueError(f"example: must be 1 or 2 (got {example!r})")
    if variant not in ("euler", "complementarity"):
        raise ValueError(f"variant: expected 'euler' (the basic RRT) or 'complementarity', got {variant!r}")
    if isinstance(dt, bool) or not isinstance(dt, numbers.Real) or not (dt > 0 and math.isfinite(dt)):
        raise ValueError(f"dt: must be a positive finite duration (got {dt!r})")
    if isinstance(budget, bool) or not isinstance(budget, numbers.Integral) or budget < 1:
        raise ValueError(f"budget: must be a positive number of tree nodes (got {budget!r})")


def p004_rrt(example: int = 2, variant: str = "complementarity", dt: float = 2.0, budget: int = 100,
             seed: int = 0, **options) -> dict:
    """Paper 004, one run: a kinodynamic RRT (``KinoRRT``) on example 1 or 2
    with ``variant`` ``"euler"`` (the basic RRT) or ``"complementarity"``,
    input duration ``dt`` (s) and a budget of ``budget`` tree nodes;
    ``options`` go to ``KinoRRT``.

    Outputs: ``success``, ``nodes``, ``iterations``, ``propagations``,
    ``rejected`` and ``status``.

    >>> import motionlab.experiments as ex
    >>> r = ex.p004_rrt(2, "complementarity", dt=2.0, budget=30, seed=0)
    >>> sorted(r)
    ['iterations', 'nodes', 'propagations', 'rejected', 'status', 'success']
    """
    from . import _core, scenarios

    _p004_check(example, variant, dt, budget)
    e = scenarios.p004.example(example)
    rrt = _core.KinoRRT(e["robot"], e["start"], e["goal"], propagation=variant, seed=seed, max_nodes=int(budget),
                        **scenarios.p004.rrt_options(e, dt=float(dt), **options))
    r = rrt.plan()
    return {"success": r.status == _core.PlanStatus.reached, "nodes": int(r.n_nodes),
            "iterations": int(r.iterations), "propagations": int(r.propagations), "rejected": int(r.rejected),
            "status": r.status.name}


p004_rrt.check = _p004_check
p000_fugatp_case.check = _p000_check
