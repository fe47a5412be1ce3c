"""Paper 001: the two-link arm's field scenarios, read from
``data/p001/scenario.yaml`` (also ``motionlab.scenarios.p001``).

>>> import motionlab as ml
>>> ml.scenarios.p001.load()["field"]["goal"]
[100.0, 100.0]
>>> ml.scenarios.p001.field().goal.tolist()      # the PotentialField of paper table 3
[100.0, 100.0]
"""
from __future__ import annotations

from ...scenarios import load_yaml

#: The scenario file, inside the data folder.
file = "p001/scenario.yaml"

_NAMES = ("field", "trap")


def _name(name):
    if not isinstance(name, str) or name not in _NAMES:
        raise ValueError(f"name: unknown p001 field scenario {name!r} (use 'field' or 'trap')")
    return name


def load() -> dict:
    """A fresh copy of the scenario file's contents.

    >>> import motionlab as ml
    >>> sorted(ml.scenarios.p001.load())[:2]
    ['arm', 'field']
    """
    return load_yaml(file)


def field(name: str = "field", **overrides):
    """``PotentialField`` of a named field scenario (``"field"`` = paper table 3, or ``"trap"``).

    >>> import motionlab as ml
    >>> ml.scenarios.p001.field("trap").obstacles.tolist()
    [[50.0, 50.0]]
    """
    from ... import _core

    sc = load()
    _name(name)
    spec = dict(sc["field"])
    spec.update(sc[name])
    params = {k: spec[k] for k in ("zeta", "d", "eta", "rho0")}
    params.update(overrides)
    return _core.PotentialField(spec["goal"], spec["obstacles"], **params)


def start(name: str = "field"):
    """The start point of a named field scenario.

    >>> import motionlab as ml
    >>> ml.scenarios.p001.start().tolist()
    [0.0, 0.0]
    """
    import numpy as np

    _name(name)
    return np.asarray(load()[name]["start"], dtype=float)


def arm():
    """The two-link arm that follows the path (our choice: base (100, 0), L1 = L2 = 60).

    >>> import motionlab as ml
    >>> ml.scenarios.p001.arm().lengths.tolist()
    [60.0, 60.0]
    """
    from ... import _core

    a = load()["arm"]
    return _core.PlanarArm(a["lengths"], base=tuple(a["base"]), base_angle=a["base_angle"])
