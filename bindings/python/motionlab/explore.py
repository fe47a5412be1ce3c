"""Interactive explorers for the lessons: a few controls (ipywidgets) drive a
drawing function backed by the fast core, and the picture updates in place.

The picture is an ordinary PNG display output that is *updated* (a display
id), not a widget: an executed notebook therefore keeps the last picture as a
static figure, which JupyterLab without a kernel, an untrusted notebook and
the exported HTML all show. Only the controls need a live kernel.

>>> import motionlab as ml
>>> from motionlab.explore import Explorer, slider
>>> def draw(k):
...     fig = ml.render.Figure(width=160, height=120)
...     ax = fig.axes(xlim=(0, 1), ylim=(0, 1), title=f"k = {k}")
...     ax.line([[0, 0], [1, k]], color="C0")
...     return fig, f"slope {k}"
>>> ex = Explorer(draw, k=slider(0.5, 0.0, 1.0, 0.1))
>>> ex.set(k=0.8).status
'slope 0.8'
>>> ex.png[:4] == b"\\x89PNG"
True

`draw(**values)` returns a :class:`motionlab.render.Figure` (or a matplotlib
figure), optionally with a one-line status text. :meth:`Explorer.set` is what
the controls call; the tests call it too.
"""
from __future__ import annotations

import io
import weakref
from typing import Callable, Dict, Optional

__all__ = ["Explorer", "slider", "int_slider", "choice", "instances"]

_LIVE: "weakref.WeakSet[Explorer]" = weakref.WeakSet()


def _widgets():
    try:
        import ipywidgets
    except ImportError as e:  # pragma: no cover - ipywidgets comes with the lessons extra
        raise ImportError("motionlab.explore needs ipywidgets: pip install 'motionlab[lessons]'") from e
    return ipywidgets


def slider(value: float, min: float, max: float, step: float, description: str = ""):
    """A float slider (released-only updates: each position is one core call)."""
    w = _widgets()
    return w.FloatSlider(value=value, min=min, max=max, step=step, description=description,
                         continuous_update=False, readout_format=".3g")


def int_slider(value: int, min: int, max: int, step: int = 1, description: str = ""):
    w = _widgets()
    return w.IntSlider(value=value, min=min, max=max, step=step, description=description,
                       continuous_update=False)


def choice(value, options, description: str = ""):
    """A drop-down of `options` (a list, or a dict label -> value)."""
    w = _widgets()
    return w.Dropdown(value=value, options=options, description=description)


def _to_png(fig) -> bytes:
    if hasattr(fig, "savefig"):  # matplotlib
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=fig.dpi, bbox_inches="tight")
        try:
            import matplotlib.pyplot as plt

            plt.close(fig)
        except Exception:  # pragma: no cover
            pass
        return buf.getvalue()
    png = fig._repr_png_() if hasattr(fig, "_repr_png_") else None
    if not isinstance(png, (bytes, bytearray)) or not png.startswith(b"\x89PNG"):
        raise TypeError("draw() must return a motionlab.render.Figure or a matplotlib figure")
    return bytes(png)


class Explorer:
    """Controls -> draw(**values) -> a picture that updates in place.

    Parameters: `draw`, the drawing function; one keyword per control, whose
    name is the keyword `draw` receives (a widget from :func:`slider`,
    :func:`int_slider`, :func:`choice` or any ipywidgets value widget).
    Attributes after each drawing: `png` (bytes), `status` (the text draw
    returned, or ""), `values` (the values drawn), `draws` (how many times).
    """

    def __init__(self, draw: Callable, **controls):
        if not callable(draw):
            raise TypeError("draw: must be callable")
        if not controls:
            raise ValueError("controls: give at least one control, e.g. gain=slider(1, 0, 2, 0.1)")
        for name, c in controls.items():
            if not hasattr(c, "value") or not hasattr(c, "observe"):
                raise TypeError(f"{name}: must be an ipywidgets value widget (slider, dropdown ...)")
        self._draw = draw
        self.controls: Dict[str, object] = dict(controls)
        self.png: bytes = b""
        self.status: str = ""
        self.values: Dict[str, object] = {}
        self.draws = 0
        self._handle = None
        self._status_widget = None
        for c in self.controls.values():
            c.observe(self._changed, names="value")
        self._redraw()
        _LIVE.add(self)

    def _changed(self, _change) -> None:
        self._redraw()

    def _redraw(self) -> None:
        values = {k: c.value for k, c in self.controls.items()}
        out = self._draw(**values)
        fig, status = (out if isinstance(out, tuple) else (out, ""))
        self.png = _to_png(fig)
        self.status = str(status)
        self.values = values
        self.draws += 1
        if self._handle is not None:
            from IPython.display import Image

            self._handle.update(Image(data=self.png, format="png"))
        if self._status_widget is not None:
            self._status_widget.value = self.status

    def set(self, **values) -> "Explorer":
        """Sets controls by name (as a student moving them would) and redraws once."""
        unknown = set(values) - set(self.controls)
        if unknown:
            raise ValueError(f"{sorted(unknown)[0]}: no such control (controls: {', '.join(self.controls)})")
        for c in self.controls.values():
            c.unobserve(self._changed, names="value")
        try:
            for k, v in values.items():
                self.controls[k].value = v
        finally:
            for c in self.controls.values():
                c.observe(self._changed, names="value")
        self._redraw()
        return self

    def show(self) -> "Explorer":
        """Displays the controls, the status line and the picture (call it once, in the cell)."""
        from IPython.display import Image, display

        w = _widgets()
        self._status_widget = w.Label(value=self.status)
        display(w.VBox([w.HBox(list(self.controls.values()), layout=w.Layout(flex_flow="row wrap")),
                        self._status_widget]))
        self._handle = display(Image(data=self.png, format="png"), display_id=True)
        return self

    def _ipython_display_(self) -> None:
        self.show()

    def __repr__(self) -> str:
        vals = ", ".join(f"{k}={v!r}" for k, v in self.values.items())
        return f"Explorer({vals}; {self.status or 'no status'})"


def instances() -> list:
    """The explorers alive in this process (the lesson tests move their controls)."""
    return list(_LIVE)


def _drive_all(explorers=None) -> list:
    """Moves every control of every live explorer (or of `explorers`) to
    another value and checks that the picture changes. Used by
    tests/python/test_lessons.py in each lesson's kernel; returns one line
    per control."""
    lines = []
    for ex in (instances() if explorers is None else explorers):
        for name, c in ex.controls.items():
            old_png, old = ex.png, c.value
            new = _other_value(c)
            ex.set(**{name: new})
            changed = ex.png != old_png
            lines.append(f"{name}: {old!r} -> {new!r}: {'changed' if changed else 'UNCHANGED'}")
            ex.set(**{name: old})
    return lines


def _other_value(c):
    opts = getattr(c, "options", None)
    if opts is not None:
        values = list(opts.values()) if isinstance(opts, dict) else [o[1] if isinstance(o, tuple) else o
                                                                          for o in opts]
        return next(v for v in values if v != c.value)
    lo, hi = c.min, c.max
    # A value a third of the range away, inside the range.
    step = (hi - lo) / 3.0
    v = c.value + step if c.value + step <= hi else c.value - step
    if isinstance(c.value, int):
        v = int(round(v))
    return v
