"""Math text ($...$) and colour bars of motionlab.render, on both GL backends.

Math text is checked through what each backend draws: the SVG lists every
run with its size and baseline, and the raster shows a superscript's ink
above the base letter's. Colour bars are checked by the colour map's own
values read back from the pixels, and by the numbers they carry.
"""
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import motionlab.render as mr

NS = "{http://www.w3.org/2000/svg}"


@pytest.fixture(params=["osmesa", "egl"])
def backend(request):
    if request.param not in mr.backends():
        pytest.skip(request.param + " is not usable here")
    return request.param


def runs(fig):
    """(text, size, x, y) of every SVG text, in drawing order."""
    out = []
    for t in ET.fromstring(fig.svg()).iter(NS + "text"):
        out.append((t.text, float(t.get("font-size")), float(t.get("x", "nan")), float(t.get("y", "nan"))))
    return out


def one_label(text, backend, size=40.0):
    fig = mr.Figure(400, 120, backend=backend)
    fig.text(20, 60, text, size=size)
    return fig


def test_greek_letters_and_symbols(backend):
    got = runs(one_label(r"$\alpha + \Delta\theta \leq \infty$", backend))
    # typed spaces are dropped, as in TeX; operators and relations get their own
    assert [r[0] for r in got] == ["α + Δθ ≤ ∞"]
    got = runs(one_label(r"gain $\eta$ (N$\cdot$m)", backend))
    assert [r[0] for r in got] == ["gain η (N·m)"]


def test_superscript_and_subscript_are_smaller_and_shifted(backend):
    got = runs(one_label("$x^2 y_i$", backend))
    assert [r[0] for r in got] == ["x", "2", "y", "i"]
    (_, s0, x0, b0), (_, s1, x1, b1), (_, s2, _, b2), (_, s3, _, b3) = got
    assert s1 == s3 == 28 and s0 == s2 == 40             # scripts at 0.7 of the size
    assert b1 < b0 and b3 > b2 and b0 == b2              # up, down, base line shared
    assert x1 > x0


def test_nested_scripts_and_groups(backend):
    got = runs(one_label("$e^{-t_{k}}$", backend))
    assert [r[0] for r in got] == ["e", "−t", "k"]              # a leading minus stays tight
    assert got[2][1] < got[1][1] < got[0][1]              # each level smaller
    assert got[2][3] > got[1][3]                          # the sub-subscript sits lower


def test_binary_minus_after_an_operand(backend):
    assert [r[0] for r in runs(one_label("$a-b$", backend))] == ["a − b"]
    assert [r[0] for r in runs(one_label("$x^2-1$", backend))] == ["x", "2", " − 1"]
    assert [r[0] for r in runs(one_label(r"$(-1)\times 2$", backend))] == ["(−1) × 2"]


def test_mathrm_keeps_spaces_and_dollars_escape(backend):
    assert [r[0] for r in runs(one_label(r"$\mathrm{max iter}_{k}$", backend))] == ["max iter", "k"]
    assert [r[0] for r in runs(one_label(r"cost \$5", backend))] == ["cost $5"]
    assert [r[0] for r in runs(one_label("odd $ count", backend))] == ["odd $ count"]


def test_superscript_ink_sits_above_the_base_letter(backend):
    plain = one_label("x2", backend).render()
    sup = one_label("$x^2$", backend).render()

    def ink_rows(img, cols):
        dark = img[:, cols, :].mean(axis=2).min(axis=1) < 128
        rows = np.nonzero(dark)[0]
        return rows.min(), rows.max()

    # the "2" is right of the "x" in both; in the superscript it ends higher
    top_p, bottom_p = ink_rows(plain, slice(48, 80))
    top_s, bottom_s = ink_rows(sup, slice(48, 80))
    assert bottom_s < bottom_p - 5, (bottom_s, bottom_p)
    assert (bottom_s - top_s) < (bottom_p - top_p)       # and it is smaller


def test_math_text_in_titles_labels_and_legends(backend):
    fig = mr.Figure(320, 240, backend=backend)
    ax = fig.axes(xlim=(0, 1), ylim=(0, 1), title=r"$\rho_0$ scan", xlabel=r"$q_1$ (rad)", ylabel=r"$\tau$")
    ax.line([[0, 0], [1, 1]], label=r"$\eta = 10^5$")
    ax.legend()
    texts = [r[0] for r in runs(fig)]
    for piece in ("ρ", "0", " scan", "q", "1", " (rad)", "τ", "η = 10", "5"):
        assert piece in texts, (piece, texts)


def test_colorbar_3d_reads_the_colormap_and_makes_room(backend):
    g = np.linspace(-1, 1, 21)
    Z = np.add.outer(g ** 2, g ** 2)

    def fig(with_bar):
        f = mr.Figure(480, 360, backend=backend)
        ax = f.axes3d(xlim=(-1, 1), ylim=(-1, 1), zlim=(0, 2))
        ax.surface(g, g, Z, vmin=0, vmax=2, shading=False)
        ax.line([[-1, -1, 0], [1, 1, 2]], color="r", label="diag")
        if with_bar:
            ax.colorbar("viridis", 0, 2, label="U")
        return f

    with_bar, without = fig(True), fig(False)
    img = with_bar.render().astype(int)
    # the bar: a column whose colour runs from viridis(1) at the top to viridis(0) at the bottom
    top, bottom = [np.array(mr.colormap("viridis", [t])[0][:3]) * 255 for t in (1.0, 0.0)]
    col = None
    for c in range(479, 240, -1):
        px = img[:, c, :]
        hits_top = np.nonzero(np.abs(px - top).max(axis=1) <= 12)[0]
        hits_bot = np.nonzero(np.abs(px - bottom).max(axis=1) <= 12)[0]
        if len(hits_top) and len(hits_bot) and hits_top.max() < hits_bot.min():
            col = c
            break
    assert col is not None, "no colour bar column found"
    texts = [r[0] for r in runs(with_bar)]
    assert texts[-4:] == ["0", "1", "2", "U"]                # the bar's numbers and label, drawn last
    # the box moved left to make room: the red line's pixels are left of where they were
    red = lambda im: np.nonzero((im[:, :, 0] > 200) & (im[:, :, 1] < 60) & (im[:, :, 2] < 60))[1]
    assert red(img).max() < red(without.render().astype(int)).max()
    assert red(img).max() < col


def test_colorbar_arguments_are_checked():
    ax = mr.Figure(64, 64).axes3d()
    with pytest.raises(ValueError, match="vmax"):
        ax.colorbar("viridis", 1.0, 1.0)
    with pytest.raises(ValueError, match="colormap"):
        ax.colorbar("nope", 0.0, 1.0)
    with pytest.raises(ValueError, match="vmin"):
        ax.colorbar("viridis", float("nan"), 1.0)
