"""Paper 003's sweep tasks and the seed comparison built on them.

:func:`global_plan` is one run for ``motionlab.experiments``: plan on a map
with one planner and drive the plan (or drive with LiDAR and replanning on
the unknown map). :func:`compare` runs it over maps, planners and seeds and
returns the rows of tables 3 and 4; :func:`main` is its command line,
``python -m motionlab.papers.p003 compare --seeds 30 --out results.csv``.

>>> import motionlab.experiments as ex
>>> from motionlab.papers.p003 import tasks
>>> df = ex.run(tasks.global_plan, ex.grid(scenario="two_walls", algorithm="emcoa", max_iterations=5),
...             seeds=2, progress=False)
>>> df["status"].tolist()
['reached', 'reached']
"""
from __future__ import annotations

import argparse
import os
from typing import List, Optional, Sequence

import numpy as np

from ... import experiments as ex
from . import runner as p003

__all__ = ["global_plan"]

_ALIASES = {"a*": "astar"}


def _algorithm(algorithm) -> str:
    a = str(algorithm).lower()
    a = _ALIASES.get(a, a)
    if a not in p003.METHODS:
        raise ValueError(f"algorithm: unknown planner {algorithm!r} (one of {p003.METHODS} or 'A*')")
    return a


def _check(scenario="u_shape", algorithm="emcoa", **settings):
    if scenario not in p003.env_names():
        raise ValueError(f"scenario: unknown paper-003 map {scenario!r} (one of {p003.env_names()})")
    a = _algorithm(algorithm)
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


def global_plan(scenario: str = "u_shape", algorithm: str = "emcoa", seed: int = 0, **settings) -> dict:
    """Paper 003, one run: plan from start to goal on a map with ``algorithm``
    (``"ga"``, ``"coa"``, ``"mcoa"``, ``"emcoa"``, ``"astar"``/``"A*"`` - the
    costmap A* - or ``"astar_length"``, the textbook A*) and drive the plan
    with the holonomic base (``runner.run_once``). ``scenario`` is one of
    ``runner.env_names()``: a map of ``scenarios.p003.names()``, or
    ``"u_shape_unknown/A"`` .. ``"/E"`` (``"u_shape_unknown"`` = E), driven
    with LiDAR and replanning. ``settings`` go to the optimiser (``b``,
    ``population``, ``max_iterations``, ``generations``, ``immigration`` ...).

    Outputs: ``success`` (collision-free and, when driven, reached),
    ``time`` (traversed, s) and ``length`` (m) (NaN unless success),
    ``cost`` (``runner.path_cost`` of the plan, or of the executed trajectory
    on the true map, NaN when that run failed), ``evaluations`` (cost evaluations; A*: expanded nodes; NaN
    when driven by navigate), ``cpu_time`` (s per global plan),
    ``replans``, ``collided`` and ``status``.

    >>> from motionlab.papers.p003 import tasks
    >>> r = tasks.global_plan("u_shape", "A*")
    >>> r["success"], r["status"], round(r["length"], 2) > 4
    (True, 'reached', True)
    """
    _check(scenario, algorithm, **settings)
    row = p003.run_once(scenario, _algorithm(algorithm), seed, **settings)
    return {k: row[k] for k in ("success", "time", "length", "cost", "evaluations", "cpu_time", "replans",
                                "collided", "status")}


global_plan.check = _check


def compare(envs: Sequence[str] = ("u_shape", "u_shape_unknown"),
            methods: Sequence[str] = ("emcoa", "mcoa", "ga", "astar"), seeds: int = 30,
            out: Optional[str] = None, progress: bool = True, n_workers: Optional[int] = None,
            client=None) -> List[dict]:
    """Runs every (env, method, seed) with seeds 0 .. seeds-1 and returns the
    rows (columns ``CSV_COLUMNS``) in that order; writes them to the CSV
    ``out`` when given. ``cpu_time`` is the CPU time of one global plan (for
    navigate: the mean over its planner calls). The runs go through
    ``motionlab.experiments`` (task :func:`global_plan`): ``n_workers`` runs
    them in a local process pool, ``client`` on a Dask cluster, with the
    same rows.

    >>> from motionlab.papers.p003 import runner, tasks
    >>> rows = tasks.compare(envs=["u_shape"], methods=["astar"], seeds=2, progress=False)
    >>> len(rows), sorted(rows[0]) == sorted(runner.CSV_COLUMNS)
    (2, True)
    """
    if isinstance(envs, str) or not all(isinstance(e, str) for e in p003._iter_or_none(envs, "envs")):
        raise ValueError(f"envs: expected a list of environment names, got {envs!r}")
    if isinstance(methods, str) or not all(isinstance(m, str) for m in p003._iter_or_none(methods, "methods")):
        raise ValueError(f"methods: expected a list of planner names, got {methods!r}")
    for m in methods:
        if m not in p003.METHODS:
            raise ValueError(f"methods: unknown planner {m!r} (one of {p003.METHODS})")
    for e in envs:
        if e not in p003.env_names():
            raise ValueError(f"envs: unknown map {e!r} (one of {p003.env_names()})")
    if isinstance(seeds, bool) or not isinstance(seeds, (int, np.integer)) or int(seeds) < 1:
        raise ValueError(f"seeds: must be an integer of at least 1 (got {seeds!r})")
    if not isinstance(progress, (bool, np.bool_)):
        raise ValueError(f"progress: expected True or False, got {progress!r}")
    if out is not None and (not isinstance(out, (str, os.PathLike)) or "\0" in os.fspath(out)):
        raise ValueError(f"out: expected a file path or None, got {out!r}")
    g = ex.grid(scenario=list(envs), algorithm=list(methods))
    df = ex.run(global_plan, g, seeds=int(seeds), n_workers=n_workers, client=client, progress=bool(progress),
                raise_errors=True, desc="p003 compare")
    df = df.rename(columns={"scenario": "env", "algorithm": "method"})
    rows = [{k: r[k] for k in p003.CSV_COLUMNS} for r in df.to_dict("records")]
    if out is not None:
        p003.write_csv(rows, out)
    return rows




def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m motionlab.papers.p003", description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("compare", help="the 30-seed comparison of docs/models/p003.md")
    c.add_argument("--seeds", type=int, default=30)
    c.add_argument("--out", default="results.csv")
    c.add_argument("--envs", nargs="+", default=["u_shape", "u_shape_unknown"])
    c.add_argument("--methods", nargs="+", default=["emcoa", "mcoa", "ga", "astar"])
    c.add_argument("--workers", type=int, default=None, help="run in a local pool of N processes")
    c.add_argument("--client", default=None, help="run on the Dask scheduler at this address (tcp://host:port)")
    if argv is not None and (isinstance(argv, str) or not all(isinstance(a, str) for a in p003._iter_or_none(argv, "argv"))):
        raise ValueError(f"argv: expected a list of strings, got {argv!r}")
    args = ap.parse_args(argv)
    rows = compare(args.envs, args.methods, args.seeds, out=args.out, n_workers=args.workers, client=args.client)
    for s in p003.summarize(rows):
        print(f"{s['env']:16s} {s['method']:6s} success {100 * s['success_rate']:5.1f} %  "
              f"time {s['time_mean']:7.2f} +- {s['time_sd']:5.2f} (best {s['time_best']:6.2f}) s  "
              f"length {s['length_mean']:5.2f} +- {s['length_sd']:4.2f} (best {s['length_best']:5.2f}) m  "
              f"cpu {1000 * s['cpu_time_mean']:7.1f} ms")
    print(f"rows written to {args.out}")
    return 0
