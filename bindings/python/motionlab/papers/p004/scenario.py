"""Paper 004: complementarity-based dynamic simulation for kinodynamic planning.

The paper's two simulation examples, read from ``data/p004/examples.yaml``:
``example(1)`` is the point robot in a sawtooth passage, ``example(2)`` the
gravity-free 2R arm among three circles, whose free C-space has two narrow
passages joined by a large free region (``example(2, "open")``: an earlier
scene without the passages). Each returns a dict with the robot
(``ml.PointRobot`` / ``ml.TwoLinkDynamics``), the start and goal states
``(q, v)``, the time step ``h``, safety distance ``eps``, PD gains ``Kp`` and
``Kd`` (2 x 2), the input duration ``dt``, ``u_max`` (the coordinate inputs),
the input set (``input_set``, ``input_signs``: the paper's goal pull plus
one maximum input per coordinate) and ``stuck_rule`` (``"reject"``, the
paper's), ``actuator_limit`` (None: the paper gives none), the goal region
(``goal_tol``, ``goal_vel_tol``), the RRT sampling box ``lower``/``upper``,
``duration`` (how long the single PD input is run) and the geometry for
drawing (``polygons``, ``circles``). The obstacle placements are our choice
(the paper does not print them); the file marks paper values and choices.

>>> import motionlab as ml
>>> ex = ml.scenarios.p004.example(1)
>>> ex["start"].tolist(), ex["h"], ex["Kp"].tolist()
([0.4, 0.9, 0.0, 0.0], 0.01, [[1.0, 0.0], [0.0, 1.0]])
>>> r = ml.level_expansion(ex["robot"], ex["start"], ex["goal"], **ml.scenarios.p004.planner_options(ex, dt=ex["duration"]), max_levels=1)
>>> r.status.name, r.input_index[r.goal_node]      # the single PD pull gets there
('reached', 0)
"""
from __future__ import annotations

import numpy as np

from ...scenarios import load_yaml

FILE = "p004/examples.yaml"

#: The paper's own numbers for its text results (section V).
PAPER_LEVELS = 3
PAPER_NODES = 27


def load() -> dict:
    """The raw contents of ``data/p004/examples.yaml`` (a fresh copy).

    >>> import motionlab as ml
    >>> sorted(ml.scenarios.p004.load())
    ['example1', 'example2']
    """
    return load_yaml(FILE)


#: The named variants of each example (the first is the default).
VARIANTS = {1: ("sawtooth",), 2: ("passages", "open")}


def example(n: int, variant: str | None = None) -> dict:
    """Example ``n`` (1 = point robot, sawtooth passage; 2 = 2R arm, three
    circles); ``variant`` one of ``VARIANTS[n]`` (None = the first).

    >>> import motionlab as ml
    >>> ex = ml.scenarios.p004.example(2)
    >>> ex["robot"].dof, ex["dt"], ex["goal"].tolist(), ex["variant"]
    (2, 2.0, [0.57, 0.17, 0.0, 0.0], 'passages')
    >>> ml.scenarios.p004.example(2, "open")["circles"].shape
    (3, 3)
    """
    from ... import _core

    if isinstance(n, bool) or not isinstance(n, int) or n not in (1, 2):
        raise ValueError(f"n: must be 1 or 2 (got {n!r})")
    if variant is None:
        variant = VARIANTS[n][0]
    if not isinstance(variant, str) or variant not in VARIANTS[n]:
        raise ValueError(f"variant: example {n} has the variants {list(VARIANTS[n])} (got {variant!r})")
    sc = load()[f"example{n}"]
    if variant != VARIANTS[n][0]:
        sc.update(sc["variants"][variant])
    out = {
        "number": n,
        "variant": variant,
        "title": sc["title"],
        "start": np.asarray(sc["start"], float),
        "goal": np.asarray(sc["goal"], float),
        "h": float(sc["h"]),
        "eps": float(sc["eps"]),
        "Kp": np.diag(np.asarray(sc["Kp"], float)),
        "Kd": np.diag(np.asarray(sc["Kd"], float)),
        "dt": float(sc["dt"]),
        "u_max": float(sc["u_max"]),
        "input_set": str(sc["input_set"]),
        "input_signs": np.asarray(sc["input_signs"], float),
        "stuck_rule": str(sc["stuck_rule"]),
        "actuator_limit": sc["actuator_limit"],
        "goal_tol": float(sc["goal_tol"]),
        "goal_vel_tol": float(sc["goal_vel_tol"]),
        "lower": np.asarray(sc["lower"], float),
        "upper": np.asarray(sc["upper"], float),
        "duration": float(sc["duration"]),
    }
    if sc["robot"] == "point":
        polygons = [np.asarray(p, float) for p in sc["walls"] + sc["teeth"]]
        out["polygons"] = polygons
        out["walls"] = [np.asarray(p, float) for p in sc["walls"]]
        out["teeth"] = [np.asarray(p, float) for p in sc["teeth"]]
        out["circles"] = np.zeros((0, 3))
        out["domain"] = list(map(float, sc["domain"]))
        out["robot"] = _core.PointRobot(polygons=polygons, mass=float(sc["mass"]))
    else:
        circles = np.asarray(sc["circles"], float)
        out["polygons"] = []
        out["circles"] = circles
        out["params"] = dict(sc["params"])
        out["robot"] = _core.TwoLinkDynamics(circles, **{k: float(v) for k, v in sc["params"].items()})
    return out


def _check_example(ex):
    keys = ("dt", "h", "eps", "u_max", "Kp", "Kd", "goal_tol", "goal_vel_tol", "actuator_limit", "lower", "upper",
            "input_set", "input_signs", "stuck_rule")
    if not isinstance(ex, dict) or any(k not in ex for k in keys):
        raise ValueError("ex: expected an example dict from example(n)")


def planner_options(ex: dict, **overrides) -> dict:
    """Keyword arguments of ``ml.KinoRRT`` / ``ml.level_expansion`` for an
    example: its time stepping, gains, input duration, input set and signs,
    stuck rule and goal region; ``overrides`` replace any of them (e.g.
    ``input_set="both_signs", stuck_rule="truncate"`` for the earlier rules).

    >>> import motionlab as ml
    >>> opts = ml.scenarios.p004.planner_options(ml.scenarios.p004.example(2), dt=0.5)
    >>> opts["dt"], opts["Kp"].tolist()
    (0.5, [[3.0, 0.0], [0.0, 3.0]])
    """
    _check_example(ex)
    opts = {k: ex[k] for k in ("dt", "h", "eps", "u_max", "Kp", "Kd", "goal_tol", "goal_vel_tol",
                               "actuator_limit", "input_set", "input_signs", "stuck_rule")}
    opts.update(overrides)
    return opts


def rrt_options(ex: dict, **overrides) -> dict:
    """``planner_options`` plus the sampling box (for ``ml.KinoRRT``).

    >>> import motionlab as ml
    >>> sorted(ml.scenarios.p004.rrt_options(ml.scenarios.p004.example(1)))[:3]
    ['Kd', 'Kp', 'actuator_limit']
    """
    _check_example(ex)
    opts = planner_options(ex, lower=ex["lower"], upper=ex["upper"])
    opts.update(overrides)
    return opts
