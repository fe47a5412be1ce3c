"""3-D surfaces with a wireframe, on every GL backend.

GL draws a surface's wireframe in the fragment shader of the faces when the
grid has no holes; a grid with a NaN node (and the vector output) keeps the
stroked lines. The two are independent ways to the same picture, so each
checks the other; the lines' places and darkness are checked against the
axes' projection, and hidden lines against a nearer surface.
"""
import numpy as np
import pytest

import motionlab.render as mr

BACKENDS = ["osmesa", "egl"]
WIRE = np.array([0.1, 0.1, 0.1]) * 255  # the wireframe's colour, alpha 0.5, 0.8 px wide


@pytest.fixture(params=BACKENDS)
def backend(request):
    if request.param not in mr.backends():
        pytest.skip(request.param + " is not usable here")
    return request.param


def _bump(backend, Z, wireframe=True, elev=35.0, azim=-125.0):
    fig = mr.Figure(400, 300, backend=backend)
    ax = fig.axes3d(xlim=(-1, 1), ylim=(-1, 1), zlim=(0, 1), elev=elev, azim=azim,
                    xlabel="", ylabel="", zlabel="")
    xs = np.linspace(-1, 1, Z.shape[1])
    ys = np.linspace(-1, 1, Z.shape[0])
    ax.surface(xs, ys, Z, colormap="viridis", vmin=0, vmax=1, wireframe=wireframe)
    return fig.render().astype(float), ax


def test_shader_wireframe_matches_stroked_one(backend):
    g = np.linspace(-1, 1, 61)
    X, Y = np.meshgrid(g, g)
    Z = 0.8 * np.exp(-3 * (X ** 2 + Y ** 2))
    shader, ax = _bump(backend, Z)
    Zh = Z.copy()
    Zh[0, 0] = np.nan  # a hole: this grid's wireframe is stroked
    stroked, _ = _bump(backend, Zh)
    plain, _ = _bump(backend, Z, wireframe=False)
    # away from the hole's corner
    hx, hy, _ = ax.project(-1.0, -1.0, Z[0, 0])
    keep = np.ones(shader.shape[:2], bool)
    keep[max(0, int(hy) - 25):int(hy) + 25, max(0, int(hx) - 25):int(hx) + 25] = False
    lines_shader = np.abs(shader - plain).sum(axis=2)[keep]
    lines_stroked = np.abs(stroked - plain).sum(axis=2)[keep]
    assert lines_stroked.mean() > 3.0  # the strokes draw a visible grid
    # the same total ink within 15 %, and the same picture within 1.5 of 255 on average
    assert abs(lines_shader.mean() / lines_stroked.mean() - 1.0) < 0.15
    assert np.abs(shader - stroked)[keep].mean() < 1.5


def test_wire_lines_sit_on_grid_lines(backend):
    # Seen from above, a flat surface: lines at every other node (61 nodes: spacing 2).
    Z = np.full((61, 61), 0.5)
    img, ax = _bump(backend, Z, elev=90.0, azim=-90.0)
    plain, _ = _bump(backend, Z, wireframe=False, elev=90.0, azim=-90.0)
    xs = np.linspace(-1, 1, 61)
    _, y_row, _ = ax.project(0.0, xs[31], 0.5)  # midway between two lines along x
    row = int(y_row)
    face = plain[row, :, :]
    ink = (face - img[row, :, :]).sum(axis=1)  # darkening along one pixel row
    expect = 0.5 * (face - WIRE).sum(axis=1)  # a line fully over one pixel, alpha 0.5
    on_line, between = [], []
    for k in range(4, 56, 2):  # the lines' columns, away from the edges
        x_line, _, _ = ax.project(xs[k], 0.0, 0.5)
        x_mid, _, _ = ax.project(0.5 * (xs[k] + xs[k + 2]), 0.0, 0.5)
        c = int(np.floor(x_line))
        on_line.append(ink[c - 1:c + 2].sum() / expect[c])  # the line's ink over its three columns
        between.append(ink[int(x_mid)])
    # each line puts 0.8 px of width at alpha 0.5 into its columns
    assert np.allclose(on_line, 0.8, atol=0.15), on_line
    assert np.max(between) <= 1.0  # nothing between the lines


def test_far_wireframe_hidden_by_nearer_surface(backend):
    fig = mr.Figure(200, 200, backend=backend)
    ax = fig.axes3d(elev=90.0, azim=-90.0, xlabel="", ylabel="", zlabel="")
    g = np.linspace(0, 1, 41)
    ax.surface(g, g, np.full((41, 41), 0.2), colormap="jet", vmin=0, vmax=1, shading=False, wireframe=True)
    ax.surface([0.25, 0.75], [0.25, 0.75], np.full((2, 2), 0.8), colormap="jet", vmin=0, vmax=1,
               shading=False)
    img = fig.render().astype(int)
    expect = np.round(mr.colormap("jet", [0.8])[0, :3] * 255)
    x0, y0, _ = ax.project(0.3, 0.7, 0.8)
    x1, y1, _ = ax.project(0.7, 0.3, 0.8)
    patch = img[int(y0) + 1:int(y1), int(x0) + 1:int(x1)]
    assert patch.size > 0
    assert np.abs(patch - expect).max() <= 1  # no line of the far grid shows through
    # ...while the far grid's lines do show beside it
    fx, fy, _ = ax.project(0.1, 0.1, 0.2)
    far = img[int(fy) - 8:int(fy) + 8, int(fx) - 8:int(fx) + 8]
    far_face = np.round(mr.colormap("jet", [0.2])[0, :3] * 255)
    assert np.abs(far - far_face).sum(axis=2).max() > 30
