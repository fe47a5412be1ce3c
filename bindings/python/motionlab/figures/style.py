"""The marker vocabulary every figure shares: a start is a black disc, a goal
a black star, each on a thin white halo so that it stands out on dark maps
and heatmaps. No planner, arm or obstacle is drawn in black discs or stars,
so the two never read as "the GA's" or "A*'s" (whose colours are C2 and C1).

>>> from motionlab.figures import style
>>> style.START["shape"], style.GOAL["shape"]
('o', '*')
>>> import motionlab.render as mr
>>> ax = mr.Figure(64, 64).axes()
>>> style.mark_start(ax, (0.2, 0.2)); style.mark_goal(ax, (0.8, 0.8), label="G (goal)")
"""
from __future__ import annotations

import numpy as np

#: Renderer markers of a start and a goal (``Axes.markers`` keywords).
START = {"color": "k", "shape": "o", "size": 11.0}
GOAL = {"color": "k", "shape": "*", "size": 17.0}
#: The halo behind each: a white marker this many pixels larger.
HALO = 4.0
#: The same for matplotlib's ``Axes.plot`` (marker face black, edge white).
MPL_START = {"marker": "o", "color": "k", "mec": "w", "mew": 1.2, "ms": 8, "ls": "none"}
MPL_GOAL = {"marker": "*", "color": "k", "mec": "w", "mew": 1.0, "ms": 13, "ls": "none"}


def _mark(ax, p, spec, label, size, halo):
    P = np.atleast_2d(np.asarray(p, float))
    s = float(size if size is not None else spec["size"])
    ax.markers(P, color=halo, size=s + HALO, shape=spec["shape"])  # halo first, unlabelled
    ax.markers(P, color=spec["color"], size=s, shape=spec["shape"], label=label)


def mark_start(ax, p, label="start", size=None, halo="w"):
    """Start markers at ``p`` ((2,) or (k, 2); (k, 3) on 3-D axes) on renderer axes ``ax``."""
    _mark(ax, p, START, label, size, halo)


def mark_goal(ax, p, label="goal", size=None, halo="w"):
    """Goal markers at ``p`` on renderer axes ``ax``. With two arms the halo may
    take the arm's colour (a black star ringed in blue: arm A's goal)."""
    _mark(ax, p, GOAL, label, size, halo)
