"""motionlab.explore: controls drive a drawing, the picture follows."""
import numpy as np
import pytest

import motionlab as ml

pytest.importorskip("ipywidgets")
from motionlab.explore import Explorer, _drive_all, choice, instances, int_slider, slider  # noqa: E402


def _draw(k, n=3, colour="C0"):
    fig = ml.render.Figure(width=160, height=120)
    ax = fig.axes(xlim=(0, 1), ylim=(0, 1), title=f"k = {k:.2f}, n = {n}")
    x = np.linspace(0, 1, n)
    ax.line(np.column_stack([x, k * x]), color=colour)
    return fig, f"k {k:.2f} n {n} {colour}"


def test_moving_a_control_redraws_with_its_value():
    ex = Explorer(_draw, k=slider(0.5, 0.0, 1.0, 0.1), n=int_slider(3, 2, 10), colour=choice("C0", ["C0", "C3"]))
    first, draws = ex.png, ex.draws
    assert first.startswith(b"\x89PNG") and ex.status == "k 0.50 n 3 C0"
    ex.controls["k"].value = 0.9          # what a student's drag does
    assert ex.draws == draws + 1 and ex.status == "k 0.90 n 3 C0" and ex.png != first
    ex.set(n=7, colour="C3")              # several at once: one redraw
    assert ex.draws == draws + 2 and ex.values == {"k": 0.9, "n": 7, "colour": "C3"}
    assert ex.status == "k 0.90 n 7 C3"


def test_the_same_values_give_the_same_picture():
    ex = Explorer(_draw, k=slider(0.5, 0.0, 1.0, 0.1))
    a = ex.png
    ex.set(k=0.2)
    ex.set(k=0.5)
    assert ex.png == a


def test_drive_all_moves_every_control_and_restores_it():
    ex = Explorer(_draw, k=slider(0.5, 0.0, 1.0, 0.1), colour=choice("C0", {"blue": "C0", "red": "C3"}))
    assert ex in instances()
    lines = _drive_all([ex])
    assert any(ln.startswith("k: 0.5 -> ") and ln.endswith("changed") for ln in lines)
    assert any(ln.startswith("colour: 'C0' -> 'C3'") and ln.endswith("changed") for ln in lines)
    assert ex.values == {"k": 0.5, "colour": "C0"}


def test_bad_arguments_name_what_is_wrong():
    with pytest.raises(TypeError, match="draw"):
        Explorer(42, k=slider(0.5, 0, 1, 0.1))
    with pytest.raises(ValueError, match="controls"):
        Explorer(_draw)
    with pytest.raises(TypeError, match="k: must be an ipywidgets"):
        Explorer(_draw, k=0.5)
    ex = Explorer(_draw, k=slider(0.5, 0, 1, 0.1))
    with pytest.raises(ValueError, match="gain: no such control"):
        ex.set(gain=1.0)
    with pytest.raises(TypeError, match="draw\\(\\) must return"):
        Explorer(lambda k: "not a figure", k=slider(0.5, 0, 1, 0.1))


def test_matplotlib_figures_work_too():
    mpl = pytest.importorskip("matplotlib.figure")

    def draw(k):
        f = mpl.Figure(figsize=(2, 1.5))
        f.add_subplot(111).plot([0, 1], [0, k])
        return f

    ex = Explorer(draw, k=slider(0.5, 0, 1, 0.1))
    a = ex.png
    ex.set(k=1.0)
    assert a.startswith(b"\x89PNG") and ex.png != a and ex.status == ""
