"""Paper 004's sweep task: one kinodynamic RRT on example 1 or 2, for
``motionlab.experiments`` (the sweep behind table 2).

>>> import motionlab.experiments as ex
>>> from motionlab.papers.p004 import tasks
>>> df = ex.run(tasks.rrt, ex.grid(example=2, budget=10), seeds=2, progress=False)
>>> df["nodes"].tolist() == [tasks.rrt(2, budget=10, seed=s)["nodes"] for s in (0, 1)]
True
"""
from __future__ import annotations

import math
import numbers
from typing import Optional

from ... import _core
from . import scenario

__all__ = ["rrt"]


def _check(example=2, variant="complementarity", dt=2.0, budget=100, scene=None, **options):
    if example not in (1, 2) or isinstance(example, bool):
        raise ValueError(f"example: must be 1 or 2 (got {example!r})")
    if variant not in ("euler", "complementarity"):
        raise ValueError(f"variant: expected 'euler' (the basic RRT) or 'complementarity', got {variant!r}")
    if isinstance(dt, bool) or not isinstance(dt, numbers.Real) or not (dt > 0 and math.isfinite(dt)):
        raise ValueError(f"dt: must be a positive finite duration (got {dt!r})")
    if isinstance(budget, bool) or not isinstance(budget, numbers.Integral) or budget < 1:
        raise ValueError(f"budget: must be a positive number of tree nodes (got {budget!r})")
    if scene is not None and scene not in scenario.VARIANTS[example]:
        raise ValueError(f"scene: example {example} has the scenes {list(scenario.VARIANTS[example])} "
                         f"(got {scene!r})")


def rrt(example: int = 2, variant: str = "complementarity", dt: float = 2.0, budget: int = 100,
             seed: int = 0, scene: Optional[str] = None, **options) -> dict:
    """Paper 004, one run: a kinodynamic RRT (``KinoRRT``) on example 1 or 2
    with ``variant`` ``"euler"`` (the basic RRT) or ``"complementarity"``,
    input duration ``dt`` (s) and a budget of ``budget`` tree nodes;
    ``scene`` names a variant of the example (``scenario.VARIANTS``;
    None = the default, for example 2 the narrow passages); ``options`` go
    to ``KinoRRT`` (e.g. ``input_set="both_signs"``).

    Outputs: ``success``, ``nodes``, ``iterations``, ``propagations``,
    ``rejected`` and ``status``.

    >>> from motionlab.papers.p004 import tasks
    >>> r = tasks.rrt(2, "complementarity", dt=2.0, budget=30, seed=0)
    >>> sorted(r)
    ['iterations', 'nodes', 'propagations', 'rejected', 'status', 'success']
    """
    _check(example, variant, dt, budget, scene)
    e = scenario.example(example, scene)
    rrt = _core.KinoRRT(e["robot"], e["start"], e["goal"], propagation=variant, seed=seed, max_nodes=int(budget),
                        **scenario.rrt_options(e, dt=float(dt), **options))
    r = rrt.plan()
    return {"success": r.status == _core.PlanStatus.reached, "nodes": int(r.n_nodes),
            "iterations": int(r.iterations), "propagations": int(r.propagations), "rejected": int(r.rejected),
            "status": r.status.name}


rrt.check = _check
