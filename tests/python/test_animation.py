"""motionlab.render.animation: frames to an APNG or GIF that a notebook shows
as a plain image (no trust, no network)."""
import io

import numpy as np
import pytest

ml = pytest.importorskip("motionlab")
mr = pytest.importorskip("motionlab.render")
Image = pytest.importorskip("PIL.Image")


def _decode(a):
    im = Image.open(io.BytesIO(a.data))
    frames = []
    for k in range(im.n_frames):
        im.seek(k)
        frames.append(np.asarray(im.convert("RGB")))
    return im, frames


def _moving_square(n, w=40, h=30):
    """Frames with a red square moving right, one pixel column per frame, so
    each decoded frame can be told apart from its neighbours."""
    out = []
    for k in range(n):
        a = np.full((h, w, 3), 255, np.uint8)
        a[10:20, 2 + k:12 + k] = (220, 30, 30)
        out.append(a)
    return out


@pytest.mark.parametrize("fmt", ["png", "gif"])
def test_decodes_with_the_frames_size_and_loop(fmt):
    src = _moving_square(7)
    a = mr.animation(src, fps=8, format=fmt)
    im, frames = _decode(a)
    assert im.format == ("PNG" if fmt == "png" else "GIF")
    assert im.is_animated and im.n_frames == 7 == a.n_frames
    assert im.size == (40, 30) == a.size
    assert im.info.get("loop") == 0                       # repeats forever
    # 8 fps = 125 ms a frame (a GIF counts in hundredths of a second)
    assert abs(im.info.get("duration") - 125) <= (1 if fmt == "png" else 10)
    # Each frame comes back as drawn: flat colours survive the shared palette.
    for k, (got, want) in enumerate(zip(frames, src)):
        assert np.abs(got.astype(int) - want).max() <= 8, k
        red = np.argwhere((got[..., 0] > 180) & (got[..., 1] < 80))
        assert red[:, 1].min() == 2 + k


def test_full_rgb_png_is_lossless():
    rng = np.random.default_rng(3)
    src = [rng.integers(0, 256, (12, 16, 3), dtype=np.uint8) for _ in range(4)]
    _, frames = _decode(mr.animation(src, fps=2, colors=None))
    assert all(np.array_equal(g, s) for g, s in zip(frames, src))


def test_renderer_and_matplotlib_figures_are_frames():
    def renderer_frames():
        for k in range(3):
            fig = mr.Figure(width=120, height=90)
            fig.axes(xlim=(0, 3), ylim=(0, 1), title=f"frame {k}").markers([[k + 0.5, 0.5]], size=12)
            yield fig
    a = mr.animation(renderer_frames(), fps=4)
    assert (a.n_frames, a.size) == (3, (120, 90))

    matplotlib = pytest.importorskip("matplotlib")
    import matplotlib.figure
    fig = matplotlib.figure.Figure(figsize=(2.0, 1.5), dpi=50)
    ax = fig.add_subplot()
    line, = ax.plot([], [], "o")
    ax.set(xlim=(0, 4), ylim=(0, 1))

    def redraw():   # one figure redrawn and yielded again: each frame is taken when reached
        for k in range(4):
            line.set_data([k + 0.5], [0.5])
            yield fig
    im, frames = _decode(mr.animation(redraw(), fps=4))
    assert im.n_frames == 4 and im.size == (100, 75)
    assert all(not np.array_equal(frames[k], frames[k + 1]) for k in range(3))


def test_notebook_output_is_an_image_mime_type():
    import base64
    a = mr.animation(_moving_square(2), fps=1)
    bundle = a._repr_mimebundle_()
    assert set(bundle) == {"image/png", "text/plain"}     # no text/html, no script
    assert base64.b64decode(bundle["image/png"]) == a.data
    assert "2 frames" in bundle["text/plain"]


def test_save(tmp_path):
    a = mr.animation(_moving_square(3), fps=5, format="gif")
    a.save(tmp_path / "a.gif")
    assert Image.open(tmp_path / "a.gif").n_frames == 3


@pytest.mark.parametrize("kwargs, name", [
    (dict(frames=[]), "frames"),
    (dict(frames=[np.zeros((4, 4, 3), np.uint8), np.zeros((5, 4, 3), np.uint8)]), "frames"),
    (dict(frames=[np.zeros((4, 4, 2), np.uint8)]), "frames"),
    (dict(frames=[np.full((2, 2, 3), np.nan)]), "frames"),
    (dict(fps=0), "fps"), (dict(fps=float("inf")), "fps"), (dict(fps=True), "fps"),
    (dict(format="mp4"), "format"), (dict(colors=1), "colors"), (dict(colors=None, format="gif"), "colors"),
    (dict(loop=-1), "loop"),
])
def test_bad_input_names_the_argument(kwargs, name):
    args = dict(frames=_moving_square(2))
    args.update(kwargs)
    with pytest.raises(ValueError, match=name):
        mr.animation(**args)
    with pytest.raises(TypeError, match="frames"):
        mr.animation(42)
