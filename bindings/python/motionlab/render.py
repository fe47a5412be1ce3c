"""Offscreen figures drawn by motionlab's OpenGL renderer (OSMesa or EGL).

The drawing itself is C++ (``motionlab._core._render``); this module only
re-exports it and adds small conveniences (colour names, colour parsing).

>>> import motionlab.render as mr
>>> fig = mr.Figure(width=320, height=240)
>>> ax = fig.axes(xlim=(0, 1), ylim=(0, 1), title="path", xlabel="x", ylabel="y")
>>> ax.line([[0, 0], [0.5, 0.8], [1, 1]], color="C3", width=2.0, label="path")
>>> ax.legend()
>>> fig.render().shape
(240, 320, 3)
"""
from ._core import _render as _r

Figure = _r.Figure
Axes = _r.Axes
Axes3D = _r.Axes3D
to_rgba = _r.to_rgba
colormap = _r.colormap
named_colors = _r.named_colors

#: Colour maps the renderer tabulates.
COLORMAPS = tuple(_r.colormaps())
#: Every colour name the renderer understands, mapped to (r, g, b, a).
COLORS = dict(_r.named_colors())
#: The ten-colour cycle 'C0'..'C9' (matplotlib's tab10) as (r, g, b, a).
CYCLE = tuple(COLORS["C%d" % k] for k in range(10))


def backends():
    """Names of the GL backends usable on this machine, in preference order.

    >>> set(backends()) <= {"osmesa", "egl"}
    True
    """
    return list(_r.backends())


def colormaps():
    """Names of the colour maps, e.g. for a selection widget.

    >>> "coolwarm" in colormaps()
    True
    """
    return list(COLORMAPS)


__all__ = ["Figure", "Axes", "Axes3D", "backends", "colormaps", "colormap", "to_rgba", "named_colors",
           "COLORS", "COLORMAPS", "CYCLE"]
