"""The renderer's constrained layout (docs/rendering.md): measured from the
figures' own output, not from the layout's bookkeeping. Text boxes come
from the SVG's text records (position, size, advance), the blank margins
from the PNG's pixels, and the data a legend hides from the SVG's data
paths and images, sampled every 2 pixels (the renderer itself counts on a
raster of 4-pixel cells)."""
import base64
import io
import re
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import motionlab.render as mr

SVG = "{http://www.w3.org/2000/svg}"
XLINK = "{http://www.w3.org/1999/xlink}"
# DejaVu Sans: accented capitals reach 0.76 of the size above the baseline,
# descenders 0.24 below; boxes a little inside that (0.72 / 0.2) so rows of
# text set at 1.5 line spacing do not count as touching.
ASCENT, DESCENT = 0.72, 0.2
MAX_BLANK = 0.06
# No figure is excused: the two whose one box has a fixed shape (p000 fig 1,
# a 3-D box; p004 fig 5, a square C-space beside its legend) take a canvas
# of their content's aspect instead (add a name here only with its reason).
BLANK_EXCEPTIONS: dict = {}


# ----------------------------------------------------------------- measures
def text_boxes(svg):
    """(x0, y0, x1, y1, text) of every text record in figure pixels."""
    out = []
    for t in ET.fromstring(svg).iter(SVG + "text"):
        s = t.text or ""
        if not s.strip():
            continue
        size = float(t.get("font-size"))
        adv = float(t.get("textLength", 0.6 * size * len(s)))
        tr = t.get("transform")
        if tr:  # translate(x y) rotate(-90): reads upwards from (x, y)
            x, y = map(float, re.match(r"translate\(([-\d.e]+) ([-\d.e]+)\)", tr).groups())
            out.append((x - ASCENT * size, y - adv, x + DESCENT * size, y, s))
        else:
            x, y = float(t.get("x")), float(t.get("y"))
            out.append((x, y - ASCENT * size, x + adv, y + DESCENT * size, s))
    return out


def overlaps(boxes, tol=0.5):
    """Pairs of boxes whose interiors overlap by more than tol pixels each way."""
    bad = []
    for i, a in enumerate(boxes):
        for b in boxes[i + 1:]:
            if min(a[2], b[2]) - max(a[0], b[0]) > tol and min(a[3], b[3]) - max(a[1], b[1]) > tol:
                bad.append((a[4], b[4]))
    return bad


def blank_margins(img):
    """Blank rows/columns on the left, right, top and bottom as fractions of
    the canvas (pixels that differ from the background corner by > 8 of 255)."""
    ink = np.abs(img.astype(int) - img[0, 0].astype(int)).max(axis=2) > 8
    h, w = ink.shape
    cols, rows = np.nonzero(ink.any(axis=0))[0], np.nonzero(ink.any(axis=1))[0]
    if not len(cols):
        return 1.0, 1.0, 1.0, 1.0
    return cols[0] / w, (w - 1 - cols[-1]) / w, rows[0] / h, (h - 1 - rows[-1]) / h


def _path_points(d):
    """Vertices of the runs of an SVG path made of M/L/Z commands."""
    runs, cur = [], None
    for cmd, nums in re.findall(r"([MLZ])([^MLZ]*)", d):
        v = [float(t) for t in re.findall(r"[-\d.e]+", nums)]
        if cmd == "M":
            cur = [v[0:2]]
            runs.append(cur)
            cur.extend(v[k:k + 2] for k in range(2, len(v) - 1, 2))
        elif cmd == "L":
            cur.extend(v[k:k + 2] for k in range(0, len(v) - 1, 2))
        elif cmd == "Z" and cur:
            cur.append(cur[0])
    return [np.asarray(r, float) for r in runs if r]


def _samples(run, step=2.0):
    if len(run) == 1:
        return run
    out = [run[:1]]
    for a, b in zip(run[:-1], run[1:]):
        n = max(1, int(np.ceil(np.hypot(*(b - a)) / step)))
        out.append(a + (b - a) * (np.arange(1, n + 1) / n)[:, None])
    return np.concatenate(out)


def legend_checks(svg, cell=4.0):
    """For every legend inside an axes: (data it hides, data under each other
    corner box of the same size, the box's area in cells). Data = the cells of
    a 4-px raster over the axes that the axes' data paths pass through
    (outlines sampled every 2 px) or that its heatmap images' pixels cover
    where they differ from the image's most common colour."""
    from PIL import Image

    root = ET.fromstring(svg)
    clips = {}
    for cp in root.iter(SVG + "clipPath"):
        r = cp.find(SVG + "rect")
        clips[cp.get("id")] = tuple(float(r.get(k)) for k in ("x", "y", "width", "height"))
    marks = {}
    for g in root.iter(SVG + "g"):
        cid = re.search(r"#(clip\d+)", g.get("clip-path", ""))
        if not cid:
            continue
        x, y, w, h = clips[cid.group(1)]
        nx, ny = int(np.ceil(w / cell)), int(np.ceil(h / cell))
        grid = marks.setdefault(cid.group(1), np.zeros((ny, nx), bool))

        def mark(P):
            i, j = np.floor((P[:, 0] - x) / cell).astype(int), np.floor((P[:, 1] - y) / cell).astype(int)
            ok = (i >= 0) & (j >= 0) & (i < nx) & (j < ny)
            grid[j[ok], i[ok]] = True

        for el in g:
            if el.get("class") != "data":
                continue
            if el.tag == SVG + "path":
                runs = _path_points(el.get("d"))
                for run in runs:
                    mark(_samples(run))
                allp = np.concatenate(runs) if runs else np.zeros((0, 2))
                lo, hi = (allp.min(axis=0), allp.max(axis=0)) if len(allp) else (0, 0)
                if el.get("fill", "none") != "none" and len(allp) and (hi - lo).max() <= 32:
                    # A marker hides its whole square (the renderer counts it so).
                    gx, gy = np.meshgrid(np.arange(lo[0], hi[0] + 1, 1.0), np.arange(lo[1], hi[1] + 1, 1.0))
                    mark(np.c_[gx.ravel(), gy.ravel()])
            elif el.tag == SVG + "image":
                raw = base64.b64decode(el.get(XLINK + "href").split(",", 1)[1])
                im = np.asarray(Image.open(io.BytesIO(raw)).convert("RGBA"))
                keys, counts = np.unique(im.reshape(-1, 4), axis=0, return_counts=True)
                mask = (im != keys[np.argmax(counts)]).any(axis=2) & (im[..., 3] > 0)
                ix0, iy0, iw, ih = (float(el.get(k)) for k in ("x", "y", "width", "height"))
                cw, ch = iw / im.shape[1], ih / im.shape[0]
                # Sample each pixel at its centre and corners (pixels span cells).
                iy, ix = np.nonzero(mask)
                for fx in (0.02, 0.5, 0.98):
                    for fy in (0.02, 0.5, 0.98):
                        mark(np.c_[ix0 + (ix + fx) * cw, iy0 + (iy + fy) * ch])
    out = []
    for el in root.iter(SVG + "path"):
        # The legend's frame: its one grey outline.
        if el.get("class") != "legend" or el.get("fill") != "none" or el.get("stroke") != "#c7c7c7":
            continue
        (box,) = _path_points(el.get("d"))
        lx0, ly0 = box.min(axis=0) - 0.5
        lx1, ly1 = box.max(axis=0) + 0.5
        bw, bh = lx1 - lx0, ly1 - ly0
        owner = [c for c, (x, y, w, h) in clips.items() if x <= lx0 and lx1 <= x + w and y <= ly0 and ly1 <= y + h]
        if not owner:
            continue  # an outside legend
        x, y, w, h = clips[owner[0]]
        grid = marks.get(owner[0], np.zeros((1, 1), bool))

        def hidden(x0, y0):
            # A cell in from each side: the two rasters need not align.
            i0, i1 = int(np.ceil((x0 - x) / cell)) + 1, int(np.floor((x0 + bw - x) / cell)) - 1
            j0, j1 = int(np.ceil((y0 - y) / cell)) + 1, int(np.floor((y0 + bh - y) / cell)) - 1
            return int(grid[max(0, j0):max(0, j1), max(0, i0):max(0, i1)].sum())

        inset = 10
        corners = [(x + w - inset - bw, y + inset), (x + inset, y + inset), (x + inset, y + h - inset - bh),
                   (x + w - inset - bw, y + h - inset - bh)]
        mine = hidden(lx0, ly0)
        others = [hidden(cx, cy) for cx, cy in corners if abs(cx - lx0) > 2 or abs(cy - ly0) > 2]
        out.append((mine, others, bw * bh / cell ** 2))
    return out


# ------------------------------------------------ every figure of the command
def _renderer_figures():
    import motionlab.figures as mf

    figs = []
    for it in mf.items():
        if it.kind != "fig":
            continue
        res = it.func(quick=True)
        fig = res[0] if isinstance(res, tuple) else res
        if isinstance(fig, mr.Figure):  # the matplotlib-drawn figures lay themselves out
            figs.append((it.name, fig))
    return figs


@pytest.fixture(scope="module")
def figures():
    figs = _renderer_figures()
    return [(name, fig, fig.svg(), fig.render()) for name, fig in figs]


def test_figures_text_neither_overlaps_nor_leaves_the_canvas(figures):
    assert len(figures) >= 15
    for name, fig, svg, _ in figures:
        boxes = text_boxes(svg)
        assert boxes, name
        assert overlaps(boxes) == [], name
        for x0, y0, x1, y1, s in boxes:
            assert x0 >= -1 and y0 >= -1 and x1 <= fig.width + 1 and y1 <= fig.height + 1, (name, s)


def test_figures_leave_no_blank_bands(figures):
    for name, _, _, img in figures:
        margins = blank_margins(img)
        assert max(margins) <= BLANK_EXCEPTIONS.get(name, MAX_BLANK), (name, [round(m, 3) for m in margins])


def test_figures_legends_hide_the_least_data(figures):
    checked = 0
    for name, _, svg, _ in figures:
        for mine, others, area in legend_checks(svg):
            checked += 1
            # The two rasters differ by about a cell along each outline and
            # marker edge: near ties (4 % of the box's cells) may go either way.
            assert mine <= min(others) + 0.04 * area, (name, mine, others)
    assert checked >= 5


# ----------------------------------------------------- the layout on its own
def _composite(backend=None):
    """2 x 2 grid with titles, long labels, a colour bar and a figure title."""
    fig = mr.Figure(640, 480, backend=backend)
    fig.suptitle("a made-up composite")
    t = np.linspace(0, 10, 60)
    axes = []
    for r in range(2):
        for c in range(2):
            ax = fig.axes(rect=(0.05 + 0.48 * c, 0.53 - 0.46 * r, 0.42, 0.4), title=f"panel {2 * r + c}",
                          xlabel="a rather long x label [units]", ylabel="displacement [mm]")
            ax.line(np.c_[t, 1000 * np.sin(t + r + c)], color="C0", label="signal")
            ax.legend()
            axes.append(ax)
    axes[1].colorbar("viridis", 0.0, 12.5, label="potential U")
    return fig, axes


@pytest.mark.parametrize("backend", mr.backends())
def test_composite_layout_on_both_outputs(backend):
    fig, axes = _composite(backend)
    svg, img = fig.svg(), fig.render()
    boxes = text_boxes(svg)
    assert overlaps(boxes) == []
    assert all(b[0] >= 0 and b[1] >= 0 and b[2] <= 640 and b[3] <= 480 for b in boxes)
    assert max(blank_margins(img)) <= MAX_BLANK
    # A row's boxes share top and bottom, a column's left and right.
    px = [(ax.to_pixel(ax.xlim[0], ax.ylim[1]), ax.to_pixel(ax.xlim[1], ax.ylim[0])) for ax in axes]
    assert px[0][0][1] == px[1][0][1] and px[0][1][1] == px[1][1][1]
    assert px[0][0][0] == px[2][0][0] and px[0][1][0] == px[2][1][0]
    # The bottom row's titles sit below the top row's x labels (measured in the SVG).
    label_bottom = max(b[3] for b in boxes if b[4].startswith("a rather") and b[1] < 240)
    title_top = min(b[1] for b in boxes if b[4] in ("panel 2", "panel 3"))
    assert title_top > label_bottom
    # The figure title is the top-most text, above every panel title.
    sup = [b for b in boxes if b[4] == "a made-up composite"]
    assert len(sup) == 1 and sup[0][3] < min(b[1] for b in boxes if b[4].startswith("panel"))
    # The colour bar's label lies inside the canvas, right of its axes' box.
    (cb,) = [b for b in boxes if b[4] == "potential U"]
    assert cb[0] > px[1][1][0] and cb[2] <= 640
    # Raster and vector agree on the layout: the titles' ink lies inside the
    # SVG's text boxes, extended by a pixel of anti-aliasing.
    dark = (img.astype(int).max(axis=2) < 120)
    for b in boxes:
        if b[4].startswith("panel"):
            x0, y0, x1, y1 = int(b[0]), int(b[1]), int(np.ceil(b[2])), int(np.ceil(b[3]))
            inside = dark[max(0, y0 - 3):y1 + 3, max(0, x0 - 2):x1 + 2].sum()
            assert inside > 20, b
            band = dark[y0 - 6:y1 + 6, :]
            cols = np.nonzero(band.any(axis=0))[0]
            assert cols.size


def test_layout_none_keeps_rects_and_constrained_fills():
    for layout, expect in (("none", (0.25, 0.2, 0.5, 0.6)), ("constrained", None)):
        fig = mr.Figure(400, 300, layout=layout)
        ax = fig.axes(rect=(0.25, 0.2, 0.5, 0.6), xlim=(0, 1), ylim=(0, 1), title="t", xlabel="x")
        if expect:
            assert ax.rect == pytest.approx(expect)
        else:  # the one cell is the whole figure: the box grows past the rect
            l, b, w, h = ax.rect
            assert l < 0.2 and b < 0.2 and l + w > 0.9 and b + h > 0.85


def test_limits_follow_the_data_and_angles():
    fig = mr.Figure(300, 300)
    ax = fig.axes()
    ax.line([[1.0, -2.0], [3.0, 6.0]])
    assert ax.xlim == pytest.approx((0.9, 3.1)) and ax.ylim == pytest.approx((-2.4, 6.4))
    hm = fig.axes(rect=(0.5, 0, 0.5, 1))
    xs = np.linspace(0, 1, 11)
    hm.heatmap(xs, xs, np.outer(xs, xs))  # an image fills its axes: no margin past the cell edges
    assert hm.xlim == pytest.approx((-0.05, 1.05)) and hm.ylim == pytest.approx((-0.05, 1.05))
    cs = mr.Figure(400, 200).axes(xlim="angle", ylim="angle", equal_aspect=True)
    assert cs.xlim == (-np.pi, np.pi) and cs.ylim == (-np.pi, np.pi)
    l, b, w, h = cs.rect
    assert w * 400 == pytest.approx(h * 200, abs=1.5)  # the box narrowed, the limits stayed
    with pytest.raises(ValueError, match="xlim"):
        mr.Figure(10, 10).axes(xlim="degrees")


def test_angle_ticks_and_clipped_grid():
    fig = mr.Figure(320, 320)
    ax = fig.axes(xlim="angle", ylim="angle", grid=True, equal_aspect=True)
    ax.markers([[0.0, 0.0]])
    svg = fig.svg()
    labels = {b[4] for b in text_boxes(svg)}
    assert {"\u2212\u03c0", "\u03c0", "0"} <= labels or {"-pi", "pi", "0"} <= labels
    # Every grid line lies inside the box (no stubs beyond +-pi).
    x0, y0 = ax.to_pixel(-np.pi, np.pi)
    x1, y1 = ax.to_pixel(np.pi, -np.pi)
    grey = [p for p in ET.fromstring(svg).iter(SVG + "path") if p.get("stroke") == "#dbdbdb"]
    assert grey
    for p in grey:
        for run in _path_points(p.get("d")):
            assert (run[:, 0] >= x0 - 1).all() and (run[:, 0] <= x1 + 1).all()
            assert (run[:, 1] >= y0 - 1).all() and (run[:, 1] <= y1 + 1).all()


def test_legend_best_and_outside():
    fig = mr.Figure(400, 300)
    ax = fig.axes(xlim=(0, 10), ylim=(0, 10))
    # Data crowds every corner but the lower right.
    for cx, cy in ((1, 9), (9, 9), (1, 1)):
        ax.markers(np.c_[cx + np.linspace(-1, 1, 9), cy + np.zeros(9)], size=6)
    ax.line([[0, 0], [1, 1]], label="a line")
    ax.legend()
    ((mine, others, area),) = legend_checks(fig.svg())
    assert mine == 0 and min(others) > 0
    # outside: right of the box, inside the canvas, and the box made room.
    fig2 = mr.Figure(400, 300)
    ax2 = fig2.axes(xlim=(0, 1), ylim=(0, 1))
    ax2.line([[0, 0], [1, 1]], label="a long legend label")
    before = ax2.rect
    ax2.legend("outside")
    after = ax2.rect
    assert after[2] < before[2] - 0.2
    (label,) = [b for b in text_boxes(fig2.svg()) if b[4] == "a long legend label"]
    assert label[0] > ax2.to_pixel(1, 0)[0] and label[2] <= 400
    assert legend_checks(fig2.svg()) == []  # not inside any axes
