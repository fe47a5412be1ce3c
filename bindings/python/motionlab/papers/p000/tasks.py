"""Paper 000's sweep task: the fuzzy-GA planner on one case of tables 1, 2
and 4, for ``motionlab.experiments`` (the sweep behind tables 3 and 5).

>>> import motionlab.experiments as ex
>>> from motionlab.papers.p000 import tasks
>>> df = ex.run(tasks.fugatp_case, ex.grid(dof="3dof", kind="static", case="I"), seeds=2, progress=False)
>>> df["reached"].tolist()
[True, True]
"""
from __future__ import annotations

import math
import time

from ... import _core
from . import scenario

__all__ = ["fugatp_case"]


def _check(dof="7dof", kind="static", case="I", **options):
    if kind not in ("static", "dynamic"):
        raise ValueError(f"kind: expected 'static' or 'dynamic', got {kind!r}")
    try:
        scenario.case(dof, kind, case)
    except ValueError as e:  # scenario.case calls them dof, mode and name; the task says dof, kind, case
        msg = str(e)
        for theirs, ours in (("mode:", "kind:"), ("name:", "case:")):
            if msg.startswith(theirs):
                msg = ours + msg[len(theirs):]
        raise ValueError(msg) from None
    v = options.get("variant", "enhanced")
    if v not in ("enhanced", "paper"):
        raise ValueError(f"variant: expected 'enhanced' (our planner) or 'paper' (the paper's structure), got {v!r}")


def fugatp_case(dof: str = "7dof", kind: str = "static", case: str = "I", seed: int = 0, **options) -> dict:
    """Paper 000, one run: the fuzzy-GA planner (``plan_fugatp``) on a case
    of tables 1, 2 and 4 (``scenario.case(dof, kind, case)``);
    ``options`` go to the planner, e.g. ``variant="paper"`` (the paper's
    structure) or ``"enhanced"`` (the default), ``fuzzy=False``.

    Outputs: ``reached`` (bool), ``segments``, ``min_distance`` (smallest
    link-link distance over the motion), ``evaluations``, ``seconds``
    (wall time of the planner call), ``s_per_segment``, ``status``,
    ``route`` (``"cw"`` / ``"ccw"``: the way A's shoulder turns from start
    to end, which tells apart the two ways round B of the bimodal cases)
    and ``max_correction_deg`` (largest fuzzy correction of one joint in one
    segment, either arm).

    >>> from motionlab.papers.p000 import tasks
    >>> r = tasks.fugatp_case("3dof", "static", "I", seed=0)
    >>> r["reached"], r["segments"] > 0, r["min_distance"] > 0
    (True, True, True)
    """
    _check(dof, kind, case, **options)
    c = scenario.case(dof, kind, case)
    t0 = time.perf_counter()
    r = _core.plan_fugatp(c.cell, c, seed=seed, **options)
    t = time.perf_counter() - t0
    md = r.min_distance
    qa = r.q_a
    turn = float(qa[-1, 0] - qa[0, 0])
    corr = max([float(abs(x).max()) for x in (r.dq_fuzzy_a, r.dq_fuzzy_b) if x.size] or [0.0])
    return {"reached": r.status.name == "reached", "segments": int(r.segments),
            "min_distance": float(md.min()) if len(md) else math.nan, "evaluations": int(r.evaluations),
            "seconds": t, "s_per_segment": t / max(int(r.segments), 1), "status": r.status.name,
            "route": "ccw" if turn > 0 else "cw", "max_correction_deg": math.degrees(corr)}


fugatp_case.check = _check
