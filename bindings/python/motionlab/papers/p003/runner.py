"""Paper 003 end to end: the four global planners behind one call and the
traversal of a plan by the holonomic base (the runs behind tables 3 and 4
of docs/models/p003.md).

``plan_global(env, method, seed)`` plans once on an environment's known map
with ``"astar"`` (the costmap A*, the paper's global planner),
``"astar_length"`` (the textbook A*), ``"ga"``, ``"coa"``, ``"mcoa"`` or
``"emcoa"`` and returns a :class:`GlobalPlanResult`. Every path is scored by
one function, :func:`path_cost` (the via-point cost of docs/models/p003.md).
``run_once(...)`` is one run of the comparison on a known map (plan, then
drive the plan) or on ``u_shape_unknown`` / ``u_shape_unknown/A`` .. ``/E``
(drive with LiDAR and replanning); the seed comparison itself is
``motionlab.papers.p003.tasks.compare``, whose rows ``write_csv`` stores and
``summarize`` turns into success rate, mean +- sd and best.

>>> import motionlab as ml
>>> from motionlab.papers.p003 import runner as p003
>>> r = p003.plan_global("u_shape", "astar")
>>> r.status, r.collision_free, round(r.length, 2) > 4.0
('reached', True, True)

From a shell: ``python -m motionlab.papers.p003 compare --seeds 30 --out
results.csv`` (add ``--workers 2`` for a local process pool, ``--client
tcp://host:8786`` for a Dask cluster).
"""
from __future__ import annotations

import csv
import dataclasses
import math
import os
import time
from typing import List, Optional, Sequence

import numpy as np

from ... import _core as core
from . import scenario

METHODS = ("astar", "astar_length", "ga", "coa", "mcoa", "emcoa")
#: The maps of scenarios.p003.names() and the five scenarios of the unknown map.
UNKNOWN = tuple(f"u_shape_unknown/{x}" for x in "ABCDE")

# The paper's settings (docs/models/p003.md; the same numbers as the native
# adapter behind navigate(planner="...")): k = 6 via points, r_o = 0.6 m,
# gamma = 1, C_coll = 1000, robot radius 0.2 m; GA population 600 and
# crossover probability 0.95 (fig. 8); cuckoo table 2 (N_pop = 14, eggs 3-6,
# alpha = 5, sigma = 0.09, b = 1) with 100 iterations. The GA's generation
# count is our choice (the paper gives none): 15 generations spend about
# the evaluations of one EMCOA run (~9000).
SETTINGS = {
    "via_points": 6,
    "safety_radius": 0.6,
    "gamma": 1.0,
    "collision_cost": 1000.0,
    "robot_radius": 0.2,
    # A*: the costmap variant (the paper's ROS global planner), see path_cost.
    "astar_variant": "costmap",
    "ga": {"population": 600, "generations": 15, "crossover_prob": 0.95, "crossover": "blend",
           "selection": "tournament"},
    "cuckoo": {"population": 14, "max_eggs": 6, "min_eggs": 3, "alpha": 5.0, "sigma": 0.09, "b": 1.0,
               "max_iterations": 100, "immigration": "direct"},
}

# Paper tables 3 and 4 (traversed time s, path length m; best of 30 runs).
PAPER_TABLE3 = {"emcoa": (21.46, 6.68), "ga": (32.67, 10.48), "astar": (24.81, 8.13)}
PAPER_TABLE4 = {"emcoa": (23.46, 7.31), "ga": (None, None), "astar": (30.82, 8.39)}
PAPER_CPU = {"emcoa": 2.5, "ga": 2.4, "astar": 6.0}  # s per global plan on a 1.66 GHz Atom


@dataclasses.dataclass
class GlobalPlanResult:
    """One global plan: ``status`` ("reached" when the path is collision-free
    on the inflated map, else "no_path"), ``path`` (k, 2), ``length`` (m),
    ``cost`` (``path_cost`` of the path, every method), ``evaluations`` (A*: expanded
    nodes), ``cpu_time`` (s, this thread), ``history`` (best cost per
    iteration; empty for A*), ``collision_free`` (checked on the inflated map
    by exact grid traversal)."""

    method: str
    seed: int
    status: str
    path: np.ndarray
    length: float
    cost: float
    evaluations: int
    cpu_time: float
    history: np.ndarray
    collision_free: bool


def _env(env):
    if isinstance(env, str):
        if env not in scenario.names():
            raise ValueError(f"env: unknown p003 environment {env!r} (one of {scenario.names()})")
        return scenario.env(env)
    if not isinstance(env, scenario.Environment):
        raise ValueError(f"env: expected an environment name or a scenarios.p003.Environment, got {env!r}")
    return env


def _method(method, allowed, what="planner"):
    if not isinstance(method, str) or method not in allowed:
        raise ValueError(f"method: unknown {what} {method!r} (one of {tuple(allowed)})")
    return method


def via_point_cost(env, start=None, goal=None):
    """The via-point cost of an environment with the paper's settings.

    >>> from motionlab.papers.p003 import runner as p003
    >>> c = p003.via_point_cost("u_shape")
    >>> c.dim
    12
    """
    e = _env(env)
    s = SETTINGS
    return core.ViaPointCost(e.map, e.start if start is None else start, e.goal if goal is None else goal,
                             k=s["via_points"], r_o=s["safety_radius"], gamma=s["gamma"],
                             c_coll=s["collision_cost"], inflate=s["robot_radius"])


def optimizer(method: str, lower, upper, **overrides):
    """The GA or cuckoo optimiser of ``method`` with the paper's settings.

    >>> from motionlab.papers.p003 import runner as p003
    >>> type(p003.optimizer("emcoa", [0, 0], [1, 1])).__name__
    'EMCOA'
    """
    _method(method, ("ga", "coa", "mcoa", "emcoa"), "optimiser")
    if method == "ga":
        return core.GA.real(lower, upper, **{**SETTINGS["ga"], **overrides})
    cls = {"coa": core.COA, "mcoa": core.MCOA, "emcoa": core.EMCOA}.get(method)
    if cls is None:
        raise ValueError(f"method: unknown optimiser {method!r} (use 'ga', 'coa', 'mcoa' or 'emcoa')")
    opts = dict(SETTINGS["cuckoo"])
    if method != "emcoa":
        opts.pop("b")  # the non-uniformity only exists in EMCOA
    if method == "coa":
        opts.pop("sigma")  # the original COA has no mutation step
    return cls(lower, upper, **{**opts, **overrides})


def path_cost(map, path, decimate: bool = False):
    """The via-point cost terms (``PathCostTerms``) of a polyline on ``map``
    with the paper's settings: the one function every table scores paths
    with, whichever planner made them. ``decimate`` first drops vertices
    closer than one map cell to the previous kept one (an executed
    trajectory sampled every control step), so the clearance term samples
    about one point per cell as it does for a planned path.

    >>> from motionlab import scenarios
    >>> from motionlab.papers.p003 import runner as p003
    >>> e = scenarios.p003.env("u_shape")
    >>> t = p003.path_cost(e.map, [e.start, [0.0, -1.0], e.goal])
    >>> t.cost > t.length, t.samples > 10
    (True, True)
    """
    if not isinstance(decimate, (bool, np.bool_)):
        raise ValueError(f"decimate: expected True or False, got {decimate!r}")
    if not isinstance(map, core.GridMap):
        raise ValueError(f"map: expected a GridMap, got {type(map).__name__}")
    try:
        P = np.asarray(path, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"path: expected an (m, 2) array of numbers, got {path!r}") from None
    if P.ndim != 2 or P.shape[1] != 2 or len(P) < 2:
        raise ValueError(f"path: expected an (m, 2) polyline with m >= 2, got shape {P.shape}")
    if decimate:
        keep = [0]
        for i in range(1, len(P) - 1):
            if np.linalg.norm(P[i] - P[keep[-1]]) >= map.resolution:
                keep.append(i)
        keep.append(len(P) - 1)
        P = P[keep]
    s = SETTINGS
    return core.polyline_cost(map, P, r_o=s["safety_radius"], gamma=s["gamma"], c_coll=s["collision_cost"],
                              inflate=s["robot_radius"])


def plan_global(env, method: str = "emcoa", seed: "int | np.random.Generator | np.random.SeedSequence" = 0,
                **overrides) -> GlobalPlanResult:
    """Plans once on ``env`` (a name or a ``scenarios.p003.Environment``; its
    known ``map``) from its start to its goal. ``overrides`` go to the
    optimiser (e.g. ``max_iterations=20``, ``population=50``,
    ``immigration="direct"``). ``cost`` is :func:`path_cost` of the path for
    every method.

    >>> from motionlab.papers.p003 import runner as p003
    >>> r = p003.plan_global("two_walls", "emcoa", seed=1, max_iterations=10)
    >>> r.method, r.path.shape[1], len(r.history)
    ('emcoa', 2, 11)
    """
    _method(method, METHODS)
    seed = core._seed(seed)  # the seed rule of every entry point (docs/api.md, "Seeds"); the record keeps the int
    e = _env(env)
    rr = SETTINGS["robot_radius"]
    inflated = e.map.inflate(rr)
    t0 = time.thread_time()
    if method in ("astar", "astar_length"):
        # optimiser overrides do not apply to A* (a sweep may pass them to every method)
        variant = SETTINGS["astar_variant"] if method == "astar" else "length"
        a = core.astar(e.map, e.start, e.goal, inflate=rr, variant=variant, r_o=SETTINGS["safety_radius"],
                       gamma=SETTINGS["gamma"])
        cpu = time.thread_time() - t0
        ok = a.status == core.PlanStatus.reached
        path = np.asarray(a.path) if ok else np.zeros((0, 2))
        if ok:  # the exact start and goal in place of their cell centres
            path = path.copy()
            path[0], path[-1] = e.start, e.goal
            if inflated.polyline_collides(path):
                path = np.asarray(a.path)
        length = float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum()) if ok else math.inf
        free = bool(ok and not inflated.polyline_collides(path))
        cost = path_cost(e.map, path).cost if ok else math.inf
        return GlobalPlanResult(method, seed, "reached" if free else "no_path", path, length, cost,
                                int(a.expanded), cpu, np.zeros(0), free)
    cost = via_point_cost(e)
    opt = optimizer(method, cost.lower, cost.upper, **overrides)
    r = opt.run(cost, seed=seed)
    cpu = time.thread_time() - t0
    path = cost.path(r.best)
    free = bool(cost.terms(r.best).collisions == 0 and not inflated.polyline_collides(path))
    return GlobalPlanResult(method, seed, "reached" if free else "no_path", path, float(cost.length(r.best)),
                            float(path_cost(e.map, path).cost), int(r.evaluations), cpu, np.asarray(r.history),
                            free)


# ---------------------------------------------------------------- comparison
CSV_COLUMNS = ["env", "method", "seed", "success", "status", "time", "length", "cost", "cpu_time", "replans",
               "collided"]


def env_names() -> list:
    """What ``run_once`` and ``compare`` accept: the shipped maps and the
    scenarios ``u_shape_unknown/A`` .. ``/E`` (``u_shape_unknown`` alone is E).

    >>> from motionlab.papers.p003 import runner as p003
    >>> p003.env_names()[-1]
    'u_shape_unknown/E'
    """
    return scenario.names() + list(UNKNOWN)


def run_once(env_name: str, method: str, seed: int, **overrides) -> dict:
    """One run of the comparison.

    A map of ``scenarios.p003.names()`` (``u_shape``, ``two_walls``,
    ``zigzag``): plan on the known map (``overrides`` go to the optimiser),
    then drive the plan (``follow_path``). ``u_shape_unknown/A`` .. ``/E``
    (``u_shape_unknown`` = E): driven by ``navigate`` with LiDAR and
    replanning with the paper's settings; success = reached without
    touching the true map. ``cost`` is ``path_cost`` of the plan on the
    known map (also for a failed plan, whose cost then carries the collision
    term), or of the executed trajectory on the scenario's true map (NaN
    unless it succeeded);
    ``replans`` counts the planner calls after the first. Besides
    ``CSV_COLUMNS`` the row holds ``evaluations`` (NaN when driven by
    navigate).

    >>> from motionlab.papers.p003 import runner as p003
    >>> row = p003.run_once("u_shape", "astar", 0)
    >>> row["success"], row["time"] > row["length"] / 0.3, row["cost"] >= row["length"]
    (True, True, True)
    """
    if not isinstance(env_name, str):
        raise ValueError(f"env_name: expected one of {env_names()}, got {env_name!r}")
    _method(method, METHODS)
    rr = SETTINGS["robot_radius"]
    if env_name == "u_shape_unknown" or env_name in UNKNOWN:
        if overrides:
            raise ValueError(f"{next(iter(overrides))}: navigate plans with the paper's settings; they cannot be "
                             f"changed for {env_name!r}")
        sc = scenario.scenario(env_name[-1] if "/" in env_name else "E")
        n = core.navigate(sc.world, sc.map, sc.start, sc.goal, planner=method, seed=seed, robot_radius=rr)
        ok = n.status == core.PlanStatus.reached and not n.collided
        cost = path_cost(sc.world, n.trajectory[:, 1:3], decimate=True).cost if ok else math.nan
        return {"env": env_name, "method": method, "seed": seed, "success": ok, "status": n.status.name,
                "time": n.time if ok else math.nan, "length": n.length if ok else math.nan, "cost": cost,
                "cpu_time": n.planning_time / max(1, len(n.log)), "replans": n.replans, "collided": n.collided,
                "evaluations": math.nan}
    if env_name in scenario.names():
        p = plan_global(env_name, method, seed, **overrides)
        row = {"env": env_name, "method": method, "seed": seed, "success": p.collision_free, "status": p.status,
               "cpu_time": p.cpu_time, "replans": 0, "collided": False, "cost": p.cost,
               "evaluations": p.evaluations}
        if p.collision_free:
            f = core.follow_path(p.path)
            row.update(time=f.time, length=f.length)
        else:
            row.update(time=math.nan, length=math.nan)
        return row
    raise ValueError(f"env_name: expected one of {env_names()}, got {env_name!r}")


def _iter_or_none(x, name):
    try:
        return list(x)
    except TypeError:
        raise ValueError(f"{name}: expected a list, got {x!r}") from None


def _check_rows(rows, columns):
    if isinstance(rows, (str, bytes, dict)):
        raise ValueError(f"rows: expected a list of row dicts, got {type(rows).__name__}")
    rows = _iter_or_none(rows, "rows")
    for r in rows:
        if not isinstance(r, dict) or any(k not in r for k in columns):
            raise ValueError(f"rows: every row must be a dict with the keys {list(columns)}")
    return rows


def write_csv(rows: List[dict], path) -> None:
    """Writes comparison rows with the columns ``CSV_COLUMNS``.

    >>> import os, tempfile
    >>> from motionlab.papers.p003 import runner as p003
    >>> path = os.path.join(tempfile.mkdtemp(), "rows.csv")
    >>> p003.write_csv([], path); open(path).read().split(",")[:2]
    ['env', 'method']
    """
    rows = _check_rows(rows, CSV_COLUMNS)
    if not isinstance(path, (str, os.PathLike)) or "\0" in os.fspath(path):
        raise ValueError(f"path: expected a file path, got {path!r}")
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=CSV_COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{r[k]:.6g}" if isinstance(r[k], float) else r[k]) for k in CSV_COLUMNS})


def summarize(rows: List[dict]) -> List[dict]:
    """Per (env, method): runs, success rate, mean, sd and best (smallest) of
    time and length over the successful runs (NaN when none), and of cpu_time
    over all runs (planning costs time whether or not it succeeds).

    >>> from motionlab.papers.p003 import runner as p003
    >>> rows = [{"env": "e", "method": "m", "success": True, "time": t, "length": 1.0, "cpu_time": 0.1}
    ...         for t in (1.0, 3.0)]
    >>> s = p003.summarize(rows)[0]
    >>> s["success_rate"], s["time_mean"], s["time_best"], round(s["time_sd"], 6)
    (1.0, 2.0, 1.0, 1.414214)
    """
    rows = _check_rows(rows, ("env", "method", "success", "time", "length", "cpu_time"))
    out = []
    keys = []
    for r in rows:
        k = (r["env"], r["method"])
        if k not in keys:
            keys.append(k)
    for env, method in keys:
        rs = [r for r in rows if r["env"] == env and r["method"] == method]
        ok = [r for r in rs if r["success"]]
        d = {"env": env, "method": method, "runs": len(rs), "success_rate": len(ok) / len(rs)}
        for q in ("time", "length", "cpu_time"):
            v = np.array([r[q] for r in (rs if q == "cpu_time" else ok)], float)
            d[f"{q}_mean"] = float(v.mean()) if len(v) else math.nan
            d[f"{q}_sd"] = float(v.std(ddof=1)) if len(v) > 1 else (0.0 if len(v) else math.nan)
            d[f"{q}_best"] = float(v.min()) if len(v) else math.nan
        out.append(d)
    return out
