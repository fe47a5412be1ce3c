"""Vector output (SVG, PDF) and print resolution of motionlab.render.

The SVG is checked as XML and against what was asked for (each series'
colour, each text); the PDF is checked by two independent programs from
poppler: pdftotext must find the same words, and pdftoppm's rasterisation
of the PDF must look like the GL rendering of the same figure.
"""
import shutil
import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import motionlab.render as mr

SVG_NS = "{http://www.w3.org/2000/svg}"
TOOLS = all(shutil.which(t) for t in ("rsvg-convert", "pdftoppm", "pdftotext"))
needs_tools = pytest.mark.skipif(not TOOLS, reason="rsvg-convert / poppler-utils missing (tools/setup.sh installs them)")

SERIES = {"C0": "#1f77b4", "C1": "#ff7f0e", "C2": "#2ca02c"}


@pytest.fixture(params=["osmesa", "egl"])
def backend(request):
    if request.param not in mr.backends():
        pytest.skip(request.param + " is not usable here")
    return request.param


def composite(backend=None, w=480, h=360):
    """Lines, markers, polygon, circle, quiver, contour, legend, text and a 3-D surface
    (rects as given: the checks compare pixel positions asked for while building)."""
    fig = mr.Figure(w, h, backend=backend, layout="none")
    ax = fig.axes(rect=(0.14, 0.2, 0.44, 0.68), xlim=(0, 10), ylim=(0, 10), title="series & <text>",
                  xlabel="x (m)", ylabel="y (m)", grid=True)
    x = np.linspace(0, 10, 30)
    ax.line(np.c_[x, 5 + 3 * np.sin(x)], color="C0", width=2.0, label="sine")
    ax.line(np.c_[x, 0.8 * x], color="C1", width=2.0, style="dashed", label="ramp")
    ax.markers([[2, 8], [4, 8], [6, 8]], color="C2", size=10, shape="s", label="marks")
    ax.polygon([[7, 1], [9, 1], [8, 3]], fill=(0.6, 0.6, 0.6), edge="k")
    ax.circle([2, 2], 1.0, fill=None, edge="k", width=1.5)
    ax.quiver([[5, 1]], [[1, 1]], color="k")
    ax.legend("upper left")
    ax3 = fig.axes3d(rect=(0.62, 0.1, 0.36, 0.8), xlim=(-1, 1), ylim=(-1, 1), zlim=(0, 2), title="bowl")
    g = np.linspace(-1, 1, 15)
    X, Y = np.meshgrid(g, g)
    ax3.surface(g, g, X ** 2 + Y ** 2)
    fig.text(w / 2, 12, "Figure 1", anchor="center")
    return fig


def svg_root(fig):
    root = ET.fromstring(fig.svg().encode("utf-8"))
    assert root.tag == SVG_NS + "svg"
    return root


def texts(root):
    return [t.text for t in root.iter(SVG_NS + "text")]


def test_svg_is_xml_with_every_text_and_series(backend):
    fig = composite(backend)
    root = svg_root(fig)
    assert (root.get("width"), root.get("height")) == ("480", "360")
    got = texts(root)
    for s in ("series & <text>", "x (m)", "y (m)", "sine", "ramp", "marks", "bowl", "Figure 1"):
        assert s in got, (s, got)
    assert any(t.strip() in ("0", "2", "4", "6", "8", "10") for t in got)   # tick numbers
    strokes = {p.get("stroke") for p in root.iter(SVG_NS + "path")}
    fills = {p.get("fill") for p in root.iter(SVG_NS + "path")}
    assert SERIES["C0"] in strokes and SERIES["C1"] in strokes and SERIES["C2"] in fills
    # the dashed series is dashed in the SVG too, the solid one is not
    dashed = [p for p in root.iter(SVG_NS + "path") if p.get("stroke") == SERIES["C1"] and p.get("stroke-dasharray")]
    assert dashed
    # the surface: many shaded triangles (one path each), not one blob
    tri = [p for p in root.iter(SVG_NS + "path") if p.get("d", "").count("L") == 2 and p.get("d").endswith("Z")]
    assert len(tri) >= 2 * 14 * 14


def test_svg_paths_are_where_the_raster_draws_them(backend):
    fig = mr.Figure(200, 100, backend=backend, layout="none")  # one data unit per pixel
    ax = fig.axes(rect=(0, 0, 1, 1), xlim=(0, 200), ylim=(0, 100))
    ax.line([[20, 29.5], [180, 29.5]], color="k", width=3.0)
    img = fig.render()
    dark_rows = [r for r in range(100) if img[r, 100, 0] < 128]
    path = next(p for p in svg_root(fig).iter(SVG_NS + "path") if p.get("stroke") == "#000000")
    d = path.get("d").replace("M", "").replace("L", "").split()
    y = float(d[1])
    assert float(d[0]) == 20 and float(d[2]) == 180 and y == float(d[3])
    assert path.get("stroke-width") == "3"
    assert min(dark_rows) <= y <= max(dark_rows) + 1          # same row as the raster line


def test_painter_order_draws_far_before_near(backend):
    fig = mr.Figure(200, 200, backend=backend)
    ax3 = fig.axes3d(xlim=(-1, 1), ylim=(-1, 1), zlim=(-1, 1), elev=90, azim=-90)
    g = np.linspace(-1, 1, 2)
    ax3.surface(g, g, np.full((2, 2), -0.5), colormap="gray", shading=False)  # far plane
    ax3.surface(g, g, np.full((2, 2), 0.5), colormap="viridis", shading=False)  # near plane
    tris = [p for p in svg_root(fig).iter(SVG_NS + "path") if p.get("d", "").count("L") == 2]
    # The raster shows the near (top) surface in the middle: the SVG must draw it last.
    img = fig.render()
    centre = img[100, 100].astype(int)
    last = tris[-1].get("fill")
    rgb = [int(last[i:i + 2], 16) for i in (1, 3, 5)]
    assert np.abs(centre - rgb).max() <= 3, (centre, last)


@needs_tools
def test_pdf_has_the_text_and_rasterises_like_the_png(tmp_path, backend):
    fig = composite(backend)
    pdf = tmp_path / "f.pdf"
    fig.save(pdf)
    assert pdf.read_bytes()[:5] == b"%PDF-"
    words = subprocess.run(["pdftotext", str(pdf), "-"], capture_output=True, text=True, check=True).stdout
    for s in ("sine", "ramp", "marks", "bowl", "Figure 1", "x (m)"):
        assert s in words, (s, words)
    # rsvg-convert maps one pixel to 0.75 pt (96 px per inch): at 96 dpi the page is the figure's size
    subprocess.run(["pdftoppm", "-r", "96", "-png", "-singlefile", str(pdf), str(tmp_path / "page")], check=True)
    page = mr_read(tmp_path / "page.png")
    png = fig.render().astype(float)
    assert page.shape == png.shape, (page.shape, png.shape)
    diff = np.abs(page - png).mean(axis=2)
    assert diff.mean() < 6.0, diff.mean()                      # the same picture, up to anti-aliasing
    ink_png, ink_pdf = png.mean(axis=2) < 160, page.mean(axis=2) < 160
    overlap = (ink_png & ink_pdf).sum() / max(1, ink_png.sum())
    assert overlap > 0.6, overlap


def mr_read(path):
    from PIL import Image  # a second decoder, not ours

    return np.asarray(Image.open(path).convert("RGB"), dtype=float)


def test_dpi_scales_pixels_and_keeps_the_picture(backend, tmp_path):
    fig = composite(backend, 240, 180)
    base = fig.render().astype(float)
    big = fig.render(scale=3.0).astype(float)
    assert big.shape == (540, 720, 3)
    # Averaging 3x3 blocks gives back the 1x picture (lines and text scale with it).
    small = big.reshape(180, 3, 240, 3, 3).mean(axis=(1, 3))
    assert np.abs(small - base).mean() < 8.0
    fig.save(tmp_path / "f.png", dpi=300)
    from PIL import Image

    assert Image.open(tmp_path / "f.png").size == (720, 540)


def test_bad_arguments_name_themselves(tmp_path):
    fig = mr.Figure(32, 32)
    with pytest.raises(ValueError, match="^path"):
        fig.save(tmp_path / "f.jpg")
    with pytest.raises(ValueError, match="^format"):
        fig.save(tmp_path / "f.png", format="jpg")
    with pytest.raises(ValueError, match="^path"):
        fig.save(tmp_path / "nowhere" / "f.pdf")
    with pytest.raises(ValueError, match="^dpi"):
        fig.save(tmp_path / "f.png", dpi=-1)
    with pytest.raises(ValueError, match="^dpi"):
        fig.save(tmp_path / "f.svg", dpi=300)
    with pytest.raises(ValueError, match="scale"):
        fig.render(scale=float("nan"))
    with pytest.raises(ValueError, match="scale"):
        fig.render(scale=1e6)
    with pytest.raises(ValueError, match="path"):
        fig.save_svg(str(tmp_path / "missing" / "f.svg"))
    with pytest.raises(TypeError, match="svg"):
        mr.svg_to_pdf(b"<svg/>", tmp_path / "f.pdf")


@needs_tools
def test_uniform_heatmap_is_one_image_and_draws_like_the_png(tmp_path, backend):
    fig = mr.Figure(320, 240, backend=backend, layout="none")
    ax = fig.axes(rect=(0, 0, 1, 1), xlim=(-1, 1), ylim=(-1, 1))
    x = np.linspace(-0.99, 0.99, 200)
    y = np.linspace(-0.99, 0.99, 150)
    Z = np.add.outer(y ** 2, np.sin(3 * x))
    Z[70:80, 90:110] = np.nan                       # a hole stays empty (transparent)
    ax.heatmap(x, y, Z, colormap="viridis")
    doc = fig.svg()
    root = ET.fromstring(doc.encode("utf-8"))
    images = list(root.iter(SVG_NS + "image"))
    assert len(images) == 1 and len(doc) < 200_000, (len(images), len(doc))   # not 30 000 cells
    pdf = tmp_path / "h.pdf"
    fig.save(pdf)
    subprocess.run(["pdftoppm", "-r", "96", "-png", "-singlefile", str(pdf), str(tmp_path / "h")], check=True)
    page, png = mr_read(tmp_path / "h.png"), fig.render().astype(float)
    assert np.abs(page - png).mean() < 6.0
    assert page[120, 160].min() > 240 and png[120, 160].min() > 240  # the hole shows the white background


def test_non_uniform_heatmap_is_one_rectangle_per_cell(backend):
    fig = mr.Figure(160, 120, backend=backend)
    ax = fig.axes(rect=(0, 0, 1, 1), xlim=(0, 10), ylim=(0, 3))
    ax.heatmap([0.5, 1.5, 4.0, 9.0], [0.5, 1.5, 2.5], np.arange(12.0).reshape(3, 4))
    root = ET.fromstring(fig.svg().encode("utf-8"))
    assert not list(root.iter(SVG_NS + "image"))
    rects = [p for p in root.iter(SVG_NS + "path") if p.get("d", "").count("L") == 3 and p.get("d").endswith("Z")
             and p.get("fill") != "none"]                    # (the axes frame is an outline)
    assert len(rects) == 12
