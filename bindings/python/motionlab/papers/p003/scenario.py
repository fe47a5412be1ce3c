"""Paper 003: the grid-map environments of docs/models/p003.md

Each environment is described in ``data/p003/<name>.world.yaml`` (named
rectangles, polygons, circles and thick paths painted onto a grid) and
rendered by ``tools/make_maps.py`` to the ROS map files ``<name>.yaml`` +
``<name>.pgm`` that ``env`` loads. ``u_shape_unknown`` has a known map
(objects 2, 4, 5, 6 missing) and a true world map; ``scenario("A".."E")``
gives the world with only the listed unmapped objects present (paper §4.2).

>>> import motionlab as ml
>>> e = ml.scenarios.p003.env("u_shape")
>>> e.start.tolist(), e.goal.tolist(), e.map.resolution
([0.0, 0.0], [1.67, -3.24], 0.05)
>>> ml.scenarios.p003.names()
['zigzag', 'two_walls', 'u_shape', 'u_shape_unknown']
>>> s = ml.scenarios.p003.scenario("C")
>>> s.present, bool((s.world.occupied >= s.map.occupied).all())
([2, 4], True)
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np

from ...scenarios import data_dir, load_yaml

_NAMES = ["zigzag", "two_walls", "u_shape", "u_shape_unknown"]
SCENARIOS = ["A", "B", "C", "D", "E"]


def names() -> list[str]:
    """The shipped environments.

    >>> import motionlab as ml
    >>> "zigzag" in ml.scenarios.p003.names()
    True
    """
    return list(_NAMES)


def description(name: str) -> dict:
    """The parsed ``<name>.world.yaml``; for ``u_shape_unknown`` the base
    description with its ``unmapped`` ids and ``scenarios`` merged in.

    >>> import motionlab as ml
    >>> d = ml.scenarios.p003.description("u_shape_unknown")
    >>> d["unmapped"], d["scenarios"]["E"]
    ([2, 4, 5, 6], [2, 4, 5, 6])
    """
    if not isinstance(name, str) or name not in _NAMES:
        raise ValueError(f"name: unknown p003 environment {name!r} (one of {_NAMES})")
    d = load_yaml(f"p003/{name}.world.yaml")
    if "base" in d:
        base = load_yaml(f"p003/{d['base']}")
        base.update({k: v for k, v in d.items() if k != "base"})
        d = base
    return d


def _thick_segment(a, b, w):
    """Rectangle of width w around segment a-b, extended by w/2 past both ends."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = b - a
    n = np.linalg.norm(d)
    if n == 0:
        raise ValueError("path: repeated vertex")
    t = d / n * (w / 2)
    nrm = np.array([-t[1], t[0]])
    a2, b2 = a - t, b + t
    return np.array([a2 + nrm, b2 + nrm, b2 - nrm, a2 - nrm])


def paint(grid, shape: dict, value: str | None = None) -> int:
    """Paint one description shape onto ``grid`` (in place); returns the
    number of cells changed. A cell takes the value when its centre lies in
    the shape (boundary included).

    >>> import motionlab as ml, numpy as np
    >>> g = ml.GridMap(np.zeros((20, 20), bool), 0.1)
    >>> ml.scenarios.p003.paint(g, {"name": "box", "rect": [0.0, 0.0, 0.5, 0.2]})
    10
    """
    from ... import _core

    if not isinstance(grid, _core.GridMap):
        raise ValueError(f"grid: expected a GridMap, got {type(grid).__name__}")
    if not isinstance(shape, dict):
        raise ValueError(f"shape: expected a dict with one of rect, polygon, circle, path, got {type(shape).__name__}")
    if value is not None and not isinstance(value, str):
        raise ValueError(f"value: expected 'occupied', 'free' or 'unknown', got {value!r}")
    state = value or shape.get("value", "occupied")
    if not isinstance(state, str):
        raise ValueError(f"value: expected 'occupied', 'free' or 'unknown', got {state!r}")
    if "rect" in shape:
        return grid.add_obstacle(rectangle=shape["rect"], state=state)
    if "polygon" in shape:
        return grid.add_obstacle(polygon=shape["polygon"], state=state)
    if "circle" in shape:
        return grid.add_obstacle(circle=shape["circle"], state=state)
    if "path" in shape:
        try:
            pts = np.asarray(shape["path"], dtype=float)
        except (TypeError, ValueError):
            raise ValueError(f"path: shape {shape.get('name')!r} needs an (m, 2) array of points") from None
        if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) < 2 or not np.isfinite(pts).all():
            raise ValueError(f"path: shape {shape.get('name')!r} needs an (m, 2) array of >= 2 finite points")
        if "width" not in shape:
            raise ValueError(f"width: shape {shape.get('name')!r} has a path but no width")
        w = shape["width"]
        widths = w if isinstance(w, list) else [w] * (len(pts) - 1)
        if len(widths) != len(pts) - 1:
            raise ValueError(f"width: shape {shape.get('name')!r} needs one width per path segment")
        for wi in widths:
            if isinstance(wi, bool) or not isinstance(wi, (int, float)) or not (0 < wi < math.inf):
                raise ValueError(f"width: shape {shape.get('name')!r} needs positive finite widths, got {wi!r}")
        return sum(grid.add_obstacle(polygon=_thick_segment(a, b, wi), state=state)
                   for a, b, wi in zip(pts[:-1], pts[1:], widths))
    raise ValueError(f"shape: {shape.get('name')!r} has none of rect, polygon, circle, path")


def render(desc: dict, exclude_ids=()):
    """Rasterise a description to a ``GridMap``, leaving out the objects
    whose ``id`` is in ``exclude_ids``.

    >>> import motionlab as ml
    >>> d = ml.scenarios.p003.description("two_walls")
    >>> ml.scenarios.p003.render(d).width
    160
    """
    from ... import _core

    if not isinstance(desc, dict):
        raise ValueError(f"desc: expected a description dict (see description()), got {type(desc).__name__}")
    for key in ("resolution", "size", "origin", "shapes"):
        if key not in desc:
            raise ValueError(f"desc: has no {key!r}")
    try:
        exclude = set(exclude_ids)
    except TypeError:
        raise ValueError(f"exclude_ids: expected a collection of object ids, got {exclude_ids!r}") from None
    res = desc["resolution"]
    if isinstance(res, bool) or not isinstance(res, (int, float)) or not (0 < res < math.inf):
        raise ValueError(f"resolution: must be a positive number, got {res!r}")
    res = float(res)
    size = desc["size"]
    if (not isinstance(size, (list, tuple)) or len(size) != 2
            or not all(isinstance(s, (int, float)) and not isinstance(s, bool) and 0 < s < math.inf for s in size)):
        raise ValueError(f"size: expected (width, height) in metres, got {size!r}")
    if not isinstance(desc["shapes"], list):
        raise ValueError(f"shapes: expected a list of shape dicts, got {desc['shapes']!r}")
    w, h = (int(round(s / res)) for s in size)
    occ = np.full((h, w), desc.get("fill", "free") == "occupied")
    grid = _core.GridMap(occ, res, origin=desc["origin"])
    for shape in desc["shapes"]:
        if not isinstance(shape, dict):
            raise ValueError(f"shapes: expected dicts, got {shape!r}")
        if shape.get("id") in exclude:
            continue
        paint(grid, shape)
    return grid


@functools.lru_cache(maxsize=None)
def _load_map(filename: str):
    from ... import _core

    return _core.GridMap.load(str(data_dir() / "p003" / filename))


@dataclass
class Environment:
    """One environment: ``map`` is the planner's known map, ``world`` the
    true one (the same object unless parts are unmapped), ``inflate`` the
    robot radius for collision, ``present`` the unmapped object ids present
    in the world (scenarios only).

    >>> import motionlab as ml
    >>> e = ml.scenarios.p003.env("zigzag")
    >>> e.name, e.world is e.map, e.inflate
    ('zigzag', True, 0.2)
    """

    name: str
    map: object
    world: object
    start: np.ndarray
    goal: np.ndarray
    inflate: float
    description: dict = field(repr=False)
    unmapped: list = field(default_factory=list)
    present: list = field(default_factory=list)


def env(name: str) -> Environment:
    """Load a shipped environment by name (fresh map copies, safe to edit).

    >>> import motionlab as ml
    >>> e = ml.scenarios.p003.env("u_shape_unknown")
    >>> e.unmapped, int(e.world.occupied.sum()) > int(e.map.occupied.sum())
    ([2, 4, 5, 6], True)
    """
    d = description(name)
    known = _load_map(f"{name}.yaml").copy()
    world = _load_map(f"{name}_world.yaml").copy() if d.get("unmapped") else known
    return Environment(name=name, map=known, world=world, start=np.asarray(d["start"], float),
                       goal=np.asarray(d["goal"], float), inflate=float(d.get("inflate", 0.2)),
                       description=d, unmapped=list(d.get("unmapped", [])),
                       present=list(d.get("unmapped", [])))


def scenario(letter: str) -> Environment:
    """Scenario A-E of paper §4.2: the ``u_shape_unknown`` known map, and a
    world holding the known map plus the unmapped objects of that scenario
    (A: none, B: {2}, C: {2, 4}, D: {2, 4, 5}, E: {2, 4, 5, 6}).

    >>> import motionlab as ml
    >>> a = ml.scenarios.p003.scenario("A")
    >>> bool((a.world.occupied == a.map.occupied).all()), a.name
    (True, 'u_shape_unknown/A')
    """
    e = env("u_shape_unknown")
    sets = e.description["scenarios"]
    if not isinstance(letter, str) or letter not in sets:
        raise ValueError(f"letter: unknown scenario {letter!r} (one of {sorted(sets)})")
    present = list(sets[letter])
    world = e.map.copy()
    for shape in e.description["shapes"]:
        if shape.get("id") in present:
            paint(world, shape)
    e.name = f"u_shape_unknown/{letter}"
    e.world = world
    e.present = present
    return e


__all__ = ["names", "description", "env", "scenario", "render", "paint", "Environment", "SCENARIOS"]
