"""Paper 000: line obstacles, C-space, and the fuzzy-GA planner for two arms.

The data live in ``data/p000/``; the choices the paper leaves open are the
ones of docs/models/p000.md and are marked in the files.
"""
from __future__ import annotations

from ...scenarios import load_yaml  # noqa: F401

# ---- C-space and fitness scenarios (docs/models/p000.md-2) ----------------------------

CSPACE_FILE = "p000/cspace.yaml"


def cspace_data() -> dict:
    """The C-space and field scenarios of ``data/p000/cspace.yaml`` as plain data.

    >>> import motionlab as ml
    >>> ml.scenarios.p000.cspace_data()["cspace2"]["goal"]
    [1.7, 0.5]
    """
    return load_yaml(CSPACE_FILE)


def _arm(a):
    from ... import _core

    return _core.PlanarArm(a["lengths"], base=tuple(a["base"]), base_angle=a["base_angle"])


def line_field(**overrides):
    """``LineObstacleField`` of fig. 1: segment (3, 7)-(7, 3), goal (10, 10),
    s = 2, r = 0.3, beta = 2, m = 10 (keyword arguments override them).

    >>> import motionlab as ml
    >>> f = ml.scenarios.p000.line_field()
    >>> f.repulsive((5.0, 5.0)), f.attractive((10.0, 13.0))
    (6.4, 3.0)
    """
    from ... import _core

    sc = cspace_data()["line_field"]
    params = {k: sc[k] for k in ("s", "r", "beta", "m")}
    params.update(overrides)
    return _core.LineObstacleField(sc["segments"], sc["goal"], **params)


def cspace2() -> dict:
    """The two-link scene of fig. 2-4 as a dict: ``arm``, ``segments`` (k, 4),
    ``goal``, ``field`` (the ``LineObstacleField`` over the segments),
    ``clearance``, ``resolution``, ``samples_per_link`` and ``domain``.

    >>> import motionlab as ml
    >>> sc = ml.scenarios.p000.cspace2()
    >>> sc["arm"].lengths.tolist(), sc["segments"].tolist(), sc["field"].s
    ([1.0, 1.0], [[1.2, -1.0, 1.2, -0.4]], 0.25)
    """
    import numpy as np

    from ... import _core

    sc = cspace_data()["cspace2"]
    segs = np.asarray(sc["segments"], float)
    out = {k: sc[k] for k in ("goal", "clearance", "resolution", "samples_per_link", "domain", "spec_segment")}
    out["arm"] = _arm(sc["arm"])
    out["segments"] = segs
    out["field"] = _core.LineObstacleField(segs, sc["goal"], **sc["field"])
    return out


def cspace3() -> dict:
    """The three-link scene of fig. 5 as a dict: ``arm``, ``segments`` (k, 4),
    ``circles`` (k, 3), ``clearance``, ``resolution`` and ``domain``.

    >>> import motionlab as ml
    >>> sc = ml.scenarios.p000.cspace3()
    >>> sc["arm"].n, sc["segments"].shape, sc["circles"].shape
    (3, (1, 4), (2, 3))
    """
    import numpy as np

    sc = cspace_data()["cspace3"]
    out = {k: sc[k] for k in ("clearance", "resolution", "domain")}
    out["arm"] = _arm(sc["arm"])
    out["segments"] = np.asarray(sc["segments"], float).reshape(-1, 4)
    out["circles"] = np.asarray(sc["circles"], float).reshape(-1, 3)
    return out



# ---- two-arm cell cases (docs/models/p000.md, tables 1-5) -----------------------------
#
# The eleven cases of paper 000 tables 1, 2 and 4 live in data/p000/cases.yaml
# (angles in degrees there); case() converts them to radians and builds the
# cell of docs/models/p000.md

import dataclasses as _dc
import math as _math

_CASES_FILE = "p000/cases.yaml"


@_dc.dataclass(frozen=True)
class ArmCase:
    """One two-arm planning problem: the cell, start angles (radians), end-effector goals, mode.

    ``plan_fugatp(case.cell, case)`` accepts it directly.
    """

    name: str
    dof: int
    mode: str
    cell: object
    start_a: tuple
    goal_a: tuple
    start_b: tuple
    goal_b: tuple
    paper: dict

    @property
    def dynamic(self) -> bool:
        return self.mode == "dynamic"


def _cases_data() -> dict:
    return load_yaml(_CASES_FILE)


def cell(dof: str | int = "7dof"):
    """The two-arm cell of docs/models/p000.md (``"3dof"``/``3`` or ``"7dof"``/``7``).

    >>> import motionlab as ml
    >>> c = ml.scenarios.p000.cell("3dof")
    >>> c.arm_b.base.tolist(), round(c.arm_b.base_angle, 6)
    ([3.6, 0.0], 3.141593)
    """
    from ... import _core

    key = _dof_key(dof)
    spec = _cases_data()["cells"][key]
    lengths = spec["lengths"]
    arm_a = _core.PlanarArm(lengths)
    arm_b = _core.PlanarArm(lengths, base=(spec["x_B"], 0.0), base_angle=_math.pi)
    return _core.TwoArmCell(arm_a, arm_b)


def _dof_key(dof) -> str:
    key = f"{dof}dof" if isinstance(dof, int) and not isinstance(dof, bool) else dof
    if not isinstance(key, str) or key not in ("3dof", "7dof"):
        raise ValueError(f"dof: must be '3dof' or '7dof', got {dof!r}")
    return key


def cases() -> list:
    """All eleven cases as ``(dof, mode, name)`` tuples, in the paper's table order.

    >>> import motionlab as ml
    >>> len(ml.scenarios.p000.cases()), ml.scenarios.p000.cases()[0]
    (11, ('3dof', 'static', 'I'))
    """
    out = []
    for dof, modes in _cases_data()["cases"].items():
        for mode, named in modes.items():
            out.extend((dof, mode, name) for name in named)
    return out


def case(dof: str | int, mode: str, name: str) -> ArmCase:
    """One case of tables 1, 2 and 4 by name, e.g. ``case("7dof", "static", "III")``.

    Angles are converted from the file's degrees to radians.

    >>> import motionlab as ml
    >>> c = ml.scenarios.p000.case("7dof", "dynamic", "I")
    >>> c.mode, c.goal_a, round(c.start_a[0], 6), c.paper["segments"]
    ('dynamic', (3.8, 1.0), -0.261799, 71)
    """
    key = _dof_key(dof)
    data = _cases_data()
    modes = data["cases"][key]
    if not isinstance(mode, str) or mode not in modes:
        raise ValueError(f"mode: must be one of {sorted(modes)}, got {mode!r}")
    if not isinstance(name, str) or name not in modes[mode]:
        raise ValueError(f"name: no case {key} {mode} {name!r} (one of {list(modes[mode])}; see cases())")
    spec = modes[mode][name]
    paper = data["paper_results"][key][mode][name]
    rad = lambda v: tuple(_math.radians(x) for x in v)  # noqa: E731
    return ArmCase(
        name=f"{key} {mode} {name}",
        dof=int(key[0]),
        mode=mode,
        cell=cell(key),
        start_a=rad(spec["start_a"]),
        goal_a=tuple(float(x) for x in spec["goal_a"]),
        start_b=rad(spec["start_b"]),
        goal_b=tuple(float(x) for x in spec["goal_b"]),
        paper=dict(paper),
    )


def planner_settings() -> dict:
    """The planner parameters of docs/models/p000.md stored with the cases (goal_tol, s, r, dt).

    >>> import motionlab as ml
    >>> ml.scenarios.p000.planner_settings()["r"]
    0.1
    """
    return dict(_cases_data()["planner"])
