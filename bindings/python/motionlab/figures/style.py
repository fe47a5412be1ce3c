"""What every figure and table shares. Markers: a start is a black disc, a goal
a black star, each on a thin white halo so that it stands out on dark maps
and heatmaps. No planner, arm or obstacle is drawn in black discs or stars,
so the two never read as "the GA's" or "A*'s" (whose colours are C2 and C1).

Tables: every numeric column's name ends in its unit, one of ``UNITS``
(``length_best_m``, ``time_mean_s``, ``successes_count``,
``success_fraction``); success is a count or a fraction, never "90 %";
values are :func:`rounded` to the digits they mean; the paper's values sit
in ``paper_*`` columns beside ours.

>>> from motionlab.figures import style
>>> style.START["shape"], style.GOAL["shape"]
('o', '*')
>>> import motionlab.render as mr
>>> ax = mr.Figure(64, 64).axes()
>>> style.mark_start(ax, (0.2, 0.2)); style.mark_goal(ax, (0.8, 0.8), label="G (goal)")
"""
from __future__ import annotations

import numpy as np

#: Unit suffixes of numeric table columns: SI units, ``lu`` (paper 001's
#: workspace length unit, which the paper does not name), and the
#: dimensionless ``count``, ``fraction`` and ``index``.
UNITS = ("m", "s", "ms", "rad", "rad_s", "N_m", "N_m_s", "lu", "count", "fraction", "index")


def has_unit(column: str) -> bool:
    """True when the column name ends in one of ``UNITS`` (after an underscore).

    >>> has_unit("length_best_m"), has_unit("cost best"), has_unit("dt_s")
    (True, False, True)
    """
    return any(column.endswith("_" + u) for u in UNITS)


#: Renderer markers of a start and a goal (``Axes.markers`` keywords).
START = {"color": "k", "shape": "o", "size": 11.0}
GOAL = {"color": "k", "shape": "*", "size": 17.0}
#: The halo behind each: a white marker this many pixels larger.
HALO = 5.0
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


def rounded(v, decimals):
    """``v`` rounded to ``decimals`` decimal places for a table: the digits the
    quantity means, so a CSV shows 0.0 and not 2.3e-11 of round-off. NaN, None
    and non-numbers pass through; an int stays an int.

    >>> rounded(2.26201e-11, 6), rounded(21.38333, 2), rounded(3, 2), rounded(float("nan"), 2)
    (0.0, 21.38, 3, nan)
    """
    if isinstance(v, (bool, np.bool_)) or v is None:
        return v
    if isinstance(v, (int, np.integer)):
        return int(v)
    try:
        x = float(v)
    except (TypeError, ValueError):
        return v
    if not np.isfinite(x):
        return x
    return round(x, decimals) + 0.0  # + 0.0 turns -0.0 into 0.0
