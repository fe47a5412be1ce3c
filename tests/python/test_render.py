"""motionlab.render through the Python binding, on every GL backend.

Pixel expectations come from the geometry asked for (axes mapping data units
to pixels), a second PNG decoder (Pillow) checks the PNG output, and the
contour points are checked against the circle they sample.
"""
import doctest
import io
import threading

import numpy as np
import pytest

import motionlab as ml
import motionlab.render as mr
from motionlab import _core

BACKENDS = ["osmesa", "egl"]


def usable(name):
    return name in mr.backends()


@pytest.fixture(params=BACKENDS)
def backend(request):
    if not usable(request.param):
        pytest.skip(request.param + " is not usable here")
    return request.param


def pixel_axes(fig):
    """Axes over the whole figure with one data unit per pixel (y up): the
    rect as given (layout "none"), no room made for tick numbers."""
    fig.layout = "none"
    return fig.axes(rect=(0, 0, 1, 1), xlim=(0, fig.width), ylim=(0, fig.height))


def test_both_backends_available_on_this_machine():
    assert set(mr.backends()) == {"osmesa", "egl"}


def test_filled_polygon_covers_expected_pixels(backend):
    fig = mr.Figure(200, 100, backend=backend)
    assert fig.backend == backend
    pixel_axes(fig).polygon([[50, 20], [150, 20], [150, 80], [50, 80]], fill="r")
    img = fig.render()
    assert img.shape == (100, 200, 3) and img.dtype == np.uint8
    assert img[50, 100].tolist() == [255, 0, 0]
    assert img[50, 20].tolist() == [255, 255, 255]
    red = np.all(np.abs(img.astype(int) - [255, 0, 0]) <= 60, axis=2).sum()
    assert abs(red - 100 * 60) <= 200


def test_horizontal_line_at_expected_row(backend):
    fig = mr.Figure(200, 100, backend=backend)
    pixel_axes(fig).line([[20, 29.5], [180, 29.5]], color="k", width=3.0)
    img = fig.render()
    dark = [r for r in range(5, 95) if img[r, 100, 0] < 128]
    assert dark == [69, 70, 71]  # pixel y 69..72 for a 3 px line centred on 70.5


def test_text_draws_dark_pixels_inside_its_box(backend):
    fig = mr.Figure(240, 100, backend=backend)
    fig.text(20, 50, "x = 1.25", size=20, color="k")
    img = fig.render()
    dark = img[:, :, 0] < 100
    box = np.zeros_like(dark)
    box[35:67, 19:200] = True
    assert dark[box].sum() > 100
    assert dark[~box].sum() == 0


def test_nearer_surface_occludes_farther_one(backend):
    for near_first in (True, False):
        fig = mr.Figure(160, 160, backend=backend)
        ax = fig.axes3d(elev=90.0, azim=-90.0, xlabel="", ylabel="", zlabel="")
        far = lambda: ax.surface([0, 1], [0, 1], np.full((2, 2), 0.2), colormap="jet",
                                 vmin=0, vmax=1, shading=False)
        near = lambda: ax.surface([0.3, 0.7], [0.3, 0.7], np.full((2, 2), 0.8), colormap="jet",
                                  vmin=0, vmax=1, shading=False)
        (near if near_first else far)()
        (far if near_first else near)()
        img = fig.render()
        cx, cy, _ = ax.project(0.5, 0.5, 0.8)
        fx, fy, _ = ax.project(0.1, 0.1, 0.2)
        expect_near = np.round(mr.colormap("jet", [0.8])[0, :3] * 255)
        expect_far = np.round(mr.colormap("jet", [0.2])[0, :3] * 255)
        assert np.abs(img[int(cy), int(cx)] - expect_near).max() <= 1
        assert np.abs(img[int(fy), int(fx)] - expect_far).max() <= 1


def test_png_outputs_decode_to_rendered_pixels(backend, tmp_path):
    from PIL import Image  # an independent PNG decoder

    fig = mr.Figure(120, 90, background="#e0f0ff", backend=backend)
    ax = fig.axes(title="png")
    ax.line([[0.1, 0.1], [0.9, 0.8]], color="C1", width=2)
    img = fig.render()
    path = tmp_path / "f.png"
    fig.save_png(str(path))
    assert np.array_equal(np.asarray(Image.open(path).convert("RGB")), img)
    data = fig._repr_png_()
    assert isinstance(data, bytes) and data[:8] == b"\x89PNG\r\n\x1a\n"
    assert np.array_equal(np.asarray(Image.open(io.BytesIO(data)).convert("RGB")), img)


def test_environment_variable_forces_backend(backend, monkeypatch):
    monkeypatch.setenv("MOTIONLAB_GL_BACKEND", backend)
    assert mr.Figure(16, 16).backend == backend
    monkeypatch.setenv("MOTIONLAB_GL_BACKEND", "directx")
    with pytest.raises(ValueError, match="^MOTIONLAB_GL_BACKEND"):
        mr.Figure(16, 16)


def _sample_figure(backend):
    fig = mr.Figure(320, 240, backend=backend)
    xs = np.linspace(-1, 1, 40)
    X, Y = np.meshgrid(xs, xs)
    Z = np.exp(-2 * (X**2 + Y**2))
    ax = fig.axes(rect=(0.15, 0.15, 0.45, 0.7), xlim=(-1, 1), ylim=(-1, 1), title="field",
                  xlabel="x", ylabel="y", grid=True)
    ax.contour(xs, xs, Z, levels=6)
    ax.quiver([[-0.5, -0.5]], [[0.4, 0.6]], color="b")
    ax.markers([[0, 0.5], [0.5, 0]], color="k", shape="^", label="nodes")
    ax.legend()
    ax3 = fig.axes3d(rect=(0.62, 0.0, 0.38, 1.0), xlim=(-1, 1), ylim=(-1, 1))
    ax3.surface(xs, xs, Z, wireframe=True)
    return fig.render()


def test_backends_produce_nearly_identical_images():
    if not (usable("osmesa") and usable("egl")):
        pytest.skip("needs both backends")
    a = _sample_figure("osmesa").astype(float)
    b = _sample_figure("egl").astype(float)
    assert np.abs(a - b).mean() < 0.5


def _run_in_threads(work, n):
    """Runs work(0) .. work(n - 1) concurrently, one thread each, and waits."""
    threads = [threading.Thread(target=work, args=(k,)) for k in range(n)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()


def test_figures_render_concurrently_in_threads(backend):
    # One figure per thread is the documented rule; render() releases the GIL.
    expected = _sample_figure(backend)
    results = [None, None]

    def work(k):
        results[k] = _sample_figure(backend)

    _run_in_threads(work, 2)
    for r in results:
        assert np.array_equal(r, expected)


def _on_new_thread(fn):
    """Runs fn on a new thread (whose GL context cache starts empty and is
    destroyed when the thread ends) and returns its result."""
    out = {}

    def run():
        try:
            out["value"] = fn()
        except BaseException as e:  # re-raised on the calling thread
            out["error"] = e

    t = threading.Thread(target=run)
    t.start()
    t.join()
    if "error" in out:
        raise out["error"]
    return out["value"]


def _assert_drawn(img):
    """Not a blank or black frame: white corner, plenty of ink, little black."""
    assert img[0, 0].tolist() == [255, 255, 255]
    s = img.astype(int).sum(axis=2)
    assert (s < 3 * 230).sum() > 2000
    assert (s < 30).sum() < img.shape[0] * img.shape[1] // 10


def _text_figure(backend):
    fig = mr.Figure(200, 90, background=(0.9, 0.9, 1.0), samples=1, backend=backend)
    fig.text(10, 45, "Qwjz 0.25 \u22127", size=23, color=(0.5, 0, 0))
    return fig.render()


def test_successive_new_figures_match_a_fresh_thread(backend):
    ref = _on_new_thread(lambda: _sample_figure(backend))
    ref_text = _on_new_thread(lambda: _text_figure(backend))
    _assert_drawn(ref)
    first = _sample_figure(backend)
    text = _text_figure(backend)  # other size, no MSAA, new glyphs in between
    second = _sample_figure(backend)
    assert np.array_equal(first, ref)
    assert np.array_equal(second, ref)
    assert np.array_equal(text, ref_text)
    assert ((text[:, :180, 0] < 200) & (text[:, :180, 2] < 100)).sum() > 20


def test_figures_render_after_a_rendering_thread_exits(backend):
    ref = _sample_figure(backend)
    _assert_drawn(ref)
    assert np.array_equal(_on_new_thread(lambda: _sample_figure(backend)), ref)
    results = [None] * 4

    def work(k):
        results[2 * k] = _sample_figure(backend)
        results[2 * k + 1] = _sample_figure(backend)

    _run_in_threads(work, 2)
    for r in results:
        assert np.array_equal(r, ref)


def test_alternating_backends_stay_correct(monkeypatch):
    if not (usable("osmesa") and usable("egl")):
        pytest.skip("needs both backends")
    ref = {b: _on_new_thread(lambda b=b: _sample_figure(b)) for b in BACKENDS}
    for b in BACKENDS:
        _assert_drawn(ref[b])
    assert np.abs(ref["osmesa"].astype(float) - ref["egl"].astype(float)).mean() < 0.5
    for _ in range(3):
        for b in BACKENDS:
            assert np.array_equal(_sample_figure(b), ref[b])
        monkeypatch.setenv("MOTIONLAB_GL_BACKEND", "egl")
        assert mr.Figure(16, 16).backend == "egl"
        monkeypatch.setenv("MOTIONLAB_GL_BACKEND", "osmesa")
        assert mr.Figure(16, 16).backend == "osmesa"
        monkeypatch.delenv("MOTIONLAB_GL_BACKEND")


def _dark(img):
    return img.astype(int).sum(axis=2) < 3 * 128


def _label_figure(backend, rect, xlabel):
    # With a rect: that rect as the box (layout "none"), to compare boxes.
    fig = mr.Figure(480, 400, backend=backend, layout="constrained" if rect is None else "none")
    ax = fig.axes(rect=rect, xlim=(0, 250), ylim=(-100, 150), title="Potential along the path",
                  xlabel=xlabel)
    ax.line([[0, 0], [100, 120], [250, -80]])
    return fig.render(), ax


def test_default_layout_fits_axis_label_at_small_size(backend):
    label = "distance along the path [m]"
    with_label, ax = _label_figure(backend, None, label)
    H, W = with_label.shape[:2]
    # The same axes without the label: the pixels that differ are the label's.
    without, _ = _label_figure(backend, ax.rect, "")
    ink = _dark(with_label) & np.any(with_label != without, axis=2)
    rows, cols = np.nonzero(ink)
    # Drawn alone with room around it, the label has this much ink (axis
    # labels are 16 px, in the axes' ink colour 0.13 grey).
    alone = mr.Figure(480, 120, backend=backend)
    alone.text(240, 60, label, size=16, anchor="center", color=(0.13, 0.13, 0.13))
    full = _dark(alone.render()).sum()
    assert full > 100
    assert abs(ink.sum() - full) <= 0.02 * full  # nothing clipped
    assert rows.max() <= H - 3 and cols.min() >= 2 and cols.max() <= W - 3
    # The tick numbers lie between the frame and the label, without touching it.
    x0, bottom = ax.to_pixel(0, -100)
    ticks = _dark(without)
    ticks[: int(bottom) + 6] = False  # the frame and the tick marks
    ticks[:, : int(x0) - 8] = False   # the lowest y tick number
    tick_rows = np.nonzero(ticks)[0]
    assert tick_rows.size > 20
    assert tick_rows.max() + 2 <= rows.min()
    # The title is not cut at the top either.
    title_rows = np.nonzero(_dark(without)[: int(ax.to_pixel(0, 150)[1]) - 2])[0]
    assert title_rows.size > 50 and title_rows.min() >= 2
    # The measurement sees clipping: the old fixed default rect cuts the label off.
    old, old_ax = _label_figure(backend, (0.1, 0.1, 0.8, 0.8), label)
    old_without, _ = _label_figure(backend, (0.1, 0.1, 0.8, 0.8), "")
    old_ink = _dark(old) & np.any(old != old_without, axis=2)
    assert old_ink.sum() < 0.9 * full


def test_explicit_rect_is_used_as_given():
    fig = mr.Figure(400, 300, layout="none")
    ax = fig.axes(rect=(0.25, 0.2, 0.5, 0.6), xlim=(0, 1), ylim=(0, 1), xlabel="x", title="t")
    assert ax.rect == pytest.approx((0.25, 0.2, 0.5, 0.6))
    assert ax.to_pixel(0, 0) == pytest.approx((100.0, 240.0))
    assert ax.to_pixel(1, 1) == pytest.approx((300.0, 60.0))
    # The automatic rect leaves more room for a y label than without one.
    plain = fig.axes(xlim=(0, 1), ylim=(0, 1)).rect
    labelled = fig.axes(xlim=(0, 1), ylim=(0, 1), ylabel="y").rect
    assert labelled[0] > plain[0] and labelled[2] < plain[2]


def _legend_figure(backend, loc, case):
    fig = mr.Figure(300, 240, backend=backend)
    ax = pixel_axes(fig)
    if case == "markers":  # three corners crowded, the lower left free
        ax.markers([[30, 210], [270, 210], [270, 30]], color="C0", size=10, label="crowd")
    else:  # a two-point line through both upper corners, markers lower left
        ax.line([[0, 200], [300, 200]], color="C1", label="line")
        ax.markers([[30, 30], [40, 30]], color="C0", label="dots")
    ax.legend(loc=loc)
    return fig.render()


@pytest.mark.parametrize("case, corner", [("markers", "lower left"), ("line", "lower right")])
def test_legend_best_takes_the_least_covered_corner(backend, case, corner):
    best = _legend_figure(backend, "best", case)
    assert np.array_equal(best, _legend_figure(backend, corner, case))
    others = [c for c in ("upper right", "upper left", "lower left", "lower right") if c != corner]
    for c in others:
        assert not np.array_equal(best, _legend_figure(backend, c, case))


def test_colour_parsing():
    assert mr.to_rgba("k") == (0.0, 0.0, 0.0, 1.0)
    assert mr.to_rgba("#ff8000")[:2] == (1.0, 128 / 255)
    assert mr.to_rgba("C0") == pytest.approx((0x1F / 255, 0x77 / 255, 0xB4 / 255, 1.0))
    assert mr.to_rgba((0.1, 0.2, 0.3)) == pytest.approx((0.1, 0.2, 0.3, 1.0))
    assert mr.to_rgba([0.1, 0.2, 0.3, 0.4]) == pytest.approx((0.1, 0.2, 0.3, 0.4))
    assert mr.COLORS["orange"] == pytest.approx((1.0, 0xA5 / 255, 0.0, 1.0))
    assert len(mr.CYCLE) == 10
    # viridis end points as published: #440154 and #fde725
    ends = np.round(mr.colormap("viridis", [0.0, 1.0])[:, :3] * 255).astype(int)
    assert ends.tolist() == [[0x44, 0x01, 0x54], [0xFD, 0xE7, 0x25]]


@pytest.mark.parametrize("kwargs, arg", [
    (dict(color="nope"), "color"),
    (dict(color=(1.0, 2.0, 0.0)), "color"),
    (dict(color=(1.0, 0.0)), "color"),
    (dict(color=("a", "b", "c")), "color"),
    (dict(color=None), "color"),
    (dict(style="dashdot"), "style"),
    (dict(width=0.0), "width"),
])
def test_line_rejects_bad_style_arguments(kwargs, arg):
    ax = mr.Figure(32, 32).axes()
    with pytest.raises(ValueError, match="^" + arg):
        ax.line([[0, 0], [1, 1]], **kwargs)


def test_bad_arrays_and_options_are_value_errors():
    fig = mr.Figure(64, 64)
    ax = fig.axes()
    xs = np.linspace(0, 1, 5)
    cases = [
        (lambda: ax.line([[0, 0], [np.nan, 1]]), "P"),
        (lambda: ax.line(np.zeros((3, 3))), "P"),
        (lambda: ax.polygon([[0, 0], [1, 1]]), "P"),
        (lambda: ax.polygon([[0, 0], [1, 0], [0, 1]], fill="#12"), "fill"),
        (lambda: ax.circle((0, 0), -1.0), "radius"),
        (lambda: ax.markers([[0, 0]], shape="q"), "shape"),
        (lambda: ax.quiver([[0, 0]], [[1, 1], [2, 2]]), "V"),
        (lambda: ax.contour(xs, xs, np.zeros((4, 5))), "Z"),
        (lambda: ax.contour(xs, xs, np.zeros((5, 5)), levels=0), "levels"),
        (lambda: ax.contour(xs, xs, np.zeros((5, 5)), levels=[0.1, np.nan]), "levels"),
        (lambda: ax.contour(xs, xs, np.zeros((5, 5)), colormap="rainbow"), "colormap"),
        (lambda: ax.contour(xs[::-1], xs, np.zeros((5, 5))), "xs"),
        (lambda: ax.heatmap(xs, xs, np.zeros((5, 4))), "Z"),
        (lambda: ax.text(0, 0, "a", anchor="middle"), "anchor"),
        (lambda: ax.legend(loc="centre"), "loc"),
        (lambda: ax.colorbar(vmin=1.0, vmax=0.0), "vmax"),
        (lambda: fig.axes(xlim=(1, 0)), "xlim"),
        (lambda: fig.axes(rect=(0, 0, 1)), "rect"),
        (lambda: fig.axes3d().voxels(xs, xs, xs, np.zeros((5, 5, 4), bool)), "occupied"),
        (lambda: fig.axes3d().line([[0, 0], [1, 1]]), "P"),
        (lambda: fig.axes3d(zlim=(0, np.inf)), "zlim"),
        (lambda: mr.Figure(0, 10), "width"),
        (lambda: mr.Figure(10, 10, samples=0), "samples"),
        (lambda: mr.Figure(10, 10, background="nope"), "background"),
        (lambda: mr.Figure(10, 10, backend="vulkan"), "backend"),
    ]
    for call, arg in cases:
        with pytest.raises(ValueError, match="^" + arg):
            call()


def test_nan_inside_fields_is_allowed_and_skipped(backend):
    fig = mr.Figure(200, 200, background="k", backend=backend)
    ax = fig.axes(rect=(0, 0, 1, 1), xlim=(-0.5, 1.5), ylim=(-0.5, 1.5))
    Z = np.array([[0.0, 1.0], [np.nan, 0.5]])
    ax.heatmap([0, 1], [0, 1], Z, colormap="gray", vmin=0, vmax=1)
    img = fig.render()
    assert img[150, 150].tolist() == [255, 255, 255]   # Z[0, 1] = 1 (bottom right)
    assert img[50, 50].tolist() == [0, 0, 0]           # the NaN cell shows the background
    xs = np.linspace(-1, 1, 21)
    X, Y = np.meshgrid(xs, xs)
    Zc = X**2 + Y**2
    Zc[10, 10] = np.nan
    ax3 = mr.Figure(64, 64, backend=backend).axes3d()
    ax3.surface(xs, xs, Zc)
    ax.contour(xs, xs, Zc, levels=[0.5])


def test_voxels_only_occupied_cells(backend):
    fig = mr.Figure(160, 160, backend=backend)
    ax = fig.axes3d(elev=90.0, azim=-90.0)
    c = np.array([0.25, 0.75])
    occ = np.zeros((2, 2, 2), bool)
    occ[0, 0, 1] = True  # x 0.25, y 0.25, z 0.75
    ax.voxels(c, c, c, occ, color="r")
    img = fig.render().astype(int)
    ix, iy, _ = ax.project(0.25, 0.25, 1.0)
    ox, oy, _ = ax.project(0.75, 0.75, 1.0)
    assert img[int(iy), int(ix), 0] > 100 and img[int(iy), int(ix), 1] < 10
    assert img[int(oy), int(ox), 1] > 200


def test_contour_lines_circle_and_errors():
    xs = ys = np.linspace(-2, 2, 81)
    X, Y = np.meshgrid(xs, ys)
    lines = ml.contour_lines(xs, ys, X**2 + Y**2, 2.25)
    assert len(lines) == 1
    loop = lines[0]
    assert loop.shape[1] == 2 and loop.shape[0] > 100
    assert np.array_equal(loop[0], loop[-1])
    h = xs[1] - xs[0]
    assert np.abs(np.hypot(loop[:, 0], loop[:, 1]) - 1.5).max() <= h * h / (8 * 1.5) + 1e-12
    assert ml.contour_lines(xs, ys, X**2 + Y**2, 100.0) == []
    with pytest.raises(ValueError, match="^Z"):
        ml.contour_lines(xs, ys, np.zeros((80, 81)), 0.0)
    with pytest.raises(ValueError, match="^level"):
        ml.contour_lines(xs, ys, X, np.nan)
    with pytest.raises(ValueError, match="^xs"):
        ml.contour_lines(xs[::-1], ys, X, 0.0)


def test_repr_and_properties():
    fig = mr.Figure(100, 50, samples=1, layout="none")
    assert fig.width == 100 and fig.height == 50 and fig.samples == 1
    assert "backend=" in repr(fig)
    ax = fig.axes(rect=(0, 0, 1, 1), xlim=(0, 1), ylim=(0, 1), equal_aspect=True)
    assert ax.xlim == pytest.approx((-0.5, 1.5))  # widened to match 100 x 50 pixels
    assert ax.ylim == (0.0, 1.0)
    assert ax.to_pixel(0.5, 0.5) == pytest.approx((50.0, 25.0))


def _docstring_objects():
    objs = [_core.contour_lines]
    for name in ("backends", "to_rgba", "named_colors", "colormaps", "colormap"):
        objs.append(getattr(_core._render, name))
    for cls in (mr.Figure, mr.Axes, mr.Axes3D):
        objs.append(cls)
        for name, member in vars(cls).items():
            if not name.startswith("__") and callable(member) and getattr(member, "__doc__", None):
                if "pybind11" not in name:
                    objs.append(getattr(cls, name))
    return objs


@pytest.mark.parametrize("obj", _docstring_objects(), ids=lambda o: getattr(o, "__qualname__", str(o)))
def test_docstring_examples_run(obj):
    test = doctest.DocTestParser().get_doctest(obj.__doc__, {}, obj.__name__, None, 0)
    assert test.examples, "every public function documents an example"
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    result = runner.run(test)
    assert result.failed == 0


def test_voxels_reads_occupied_as_numbers(backend):
    # found by fuzzing: the uint8 cast made 0.5 a free cell and NaN anything (numpy warned "invalid value")
    fig = mr.Figure(160, 160, backend=backend)
    c = np.array([0.25, 0.75])
    occ = np.zeros((2, 2, 2))
    occ[0, 0, 1] = np.nan
    with pytest.raises(ValueError, match="^occupied: must contain only finite"):
        fig.axes3d().voxels(c, c, c, occ)
    with pytest.raises(ValueError, match="^occupied"):
        fig.axes3d().voxels(c, c, c, np.full((2, 2, 2), 1j))
    occ[0, 0, 1] = 0.5  # non-zero: occupied, as numpy's bool() would say
    ax = fig.axes3d(elev=90.0, azim=-90.0)
    ax.voxels(c, c, c, occ, color="r")
    img = fig.render().astype(int)
    ix, iy, _ = ax.project(0.25, 0.25, 1.0)
    assert img[int(iy), int(ix), 0] > 100 and img[int(iy), int(ix), 1] < 10


def test_argument_names_of_fuzzing_finds():
    # found by fuzzing: levels=2**31 raised RuntimeError (failed int cast); Figure.text named "x", not "x_px"
    fig = mr.Figure(40, 30)
    xs = np.linspace(0, 1, 5)
    with pytest.raises(ValueError, match="^levels: out of range"):
        fig.axes().contour(xs, xs, np.zeros((5, 5)), levels=2 ** 31)
    with pytest.raises(ValueError, match="^x_px: must be finite"):
        fig.text(float("nan"), 0.0, "a")
    with pytest.raises(ValueError, match="^y_px: must be finite"):
        fig.text(0.0, float("inf"), "a")
