"""Paper 000 figures 1-5 (line field and C-space) run at reduced size and say
what they show."""
import re

import numpy as np
import pytest

import motionlab as ml
import motionlab.figures as mf

EXPECTED = ["p000_fig01_line_field_surface", "p000_fig02_arm_cspace", "p000_fig03_potential_workspace_cspace",
            "p000_fig04_fitness_space", "p000_fig05_cspace_3dof"]


def _png_size(path):
    with open(path, "rb") as fh:
        head = fh.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n"
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def test_items_are_registered():
    names = [i.name for i in mf.items("p000")]
    for n in EXPECTED:
        assert n in names
    for i in mf.items("p000"):
        if i.name in EXPECTED:
            assert i.paper_says and i.kind == "fig"


@pytest.fixture(scope="module")
def outputs(tmp_path_factory):
    out = tmp_path_factory.mktemp("p000_cspace")
    return {o.item.name: o for o in (mf.produce(i, out, quick=True) for i in mf.items("p000") if i.name in EXPECTED)}


def test_quick_figures_are_written_at_the_quick_size(outputs):
    assert sorted(outputs) == sorted(EXPECTED)
    for o in outputs.values():
        assert o.path.is_file()
        # 512 wide; a figure whose content is wider than 4:3 may take a shorter canvas (fig 1)
        w, h = _png_size(o.path)
        assert w == 512 and 256 <= h <= 384, (o.item.name, w, h)
        assert o.notes


def test_fitness_notes_report_maxima_within_one_cell_of_the_ik(outputs):
    notes = outputs["p000_fig04_fitness_space"].notes
    away = [float(x) for x in re.findall(r"([0-9.]+) and ([0-9.]+) cells away", notes)[0]]
    assert all(a <= 1.0 for a in away)


def test_fig5_draws_three_coloured_regions():
    fig, notes = mf.p000_cspace.fig05_cspace_3dof(quick=True)
    img = fig.render()[..., :3].astype(int)
    img = img[:, int(0.5 * img.shape[1]):]  # the 3-D panel only (the arms on the left are coloured too)
    # each obstacle's voxels have their own hue; lit faces keep it dominant
    red = (img[..., 0] > img[..., 1] + 60) & (img[..., 0] > img[..., 2] + 60)
    blue = (img[..., 2] > img[..., 0] + 60) & (img[..., 2] > img[..., 1] + 20)
    green = (img[..., 1] > img[..., 0] + 40) & (img[..., 1] > img[..., 2] + 40)
    assert red.sum() > 200 and blue.sum() > 200 and green.sum() > 200
    assert "32^3 voxels" in notes


def mesh_value(xs, ys, Z, P):
    """The surface the renderer draws through the grid nodes, at the points P:
    each cell is cut along its rising diagonal (node (i, j) to (i + 1, j + 1),
    as core/render/axes3d.cpp does) and each triangle is linear."""
    j = np.clip(np.searchsorted(xs, P[:, 0]) - 1, 0, len(xs) - 2)
    i = np.clip(np.searchsorted(ys, P[:, 1]) - 1, 0, len(ys) - 2)
    u = (P[:, 0] - xs[j]) / (xs[j + 1] - xs[j])
    v = (P[:, 1] - ys[i]) / (ys[i + 1] - ys[i])
    a, b, c, e = Z[i, j], Z[i, j + 1], Z[i + 1, j + 1], Z[i + 1, j]
    return np.where(u >= v, a + u * (b - a) + v * (c - b), a + u * (c - e) + v * (e - a))


def test_mesh_value_reproduces_a_plane_and_the_nodes():
    xs, ys = np.array([0.0, 1.0, 3.0]), np.array([0.0, 2.0, 2.5])
    Z = 2 * xs[None, :] - ys[:, None] + 1
    P = np.random.default_rng(0).uniform([0, 0], [3, 2.5], (50, 2))
    np.testing.assert_allclose(mesh_value(xs, ys, Z, P), 2 * P[:, 0] - P[:, 1] + 1, atol=1e-12)


@pytest.mark.parametrize("quick", [True, False])
def test_fig1_ridge_is_smooth_on_the_drawn_surface(quick):
    # Along the segment the true P is smooth (|x - goal| plus the constant Po on
    # the segment). The drawn surface, linear over each triangle, must follow it
    # without a row of spikes: with a plain 181 x 181 grid (0.067 apart) the
    # surface dips by m * 0.067 / sqrt(2) = 0.47 between nodes on the ridge.
    f = ml.scenarios.p000.line_field()
    seg = np.asarray(ml.scenarios.p000.cspace_data()["line_field"]["segments"][0], float)
    t = np.linspace(0.05, 0.95, 2001)
    P = np.outer(1 - t, seg[:2]) + np.outer(t, seg[2:])
    true = f.potential(P)

    def ripple(xs, ys):
        dev = mesh_value(xs, ys, f.grid(xs, ys), P) - true
        return float(dev.max() - dev.min()), float(np.abs(dev).max())

    old = np.linspace(0.0, 12.0, 181)
    assert ripple(old, old)[0] > 0.4                     # the artefact the old grid had
    xs, ys = mf.p000_cspace.line_field_grid(quick)
    h = mf.p000_cspace.RIDGE_H[quick]
    rip, err = ripple(xs, ys)
    # nodes half a row either side of the ridge: the ridge is drawn m h / sqrt(8) low, with a
    # ripple of a quarter of the nodes' row distance times m
    assert rip <= 0.26 * f.m * h / np.sqrt(2) + 1e-9, rip
    assert err <= 0.76 * f.m * h / np.sqrt(2) + 1e-9, err
    if not quick:
        assert err < 0.15 and rip < 0.05, (err, rip)


def test_fig3_link_potential_is_the_potential_at_the_nearest_point():
    # Po falls with the distance, so the largest Po along a link is Po at the
    # link's point nearest to the segment: check against a dense scan of each link.
    sc = ml.scenarios.p000.cspace2()
    arm, f = sc["arm"], sc["field"]
    n = 24
    C = mf.p000_cspace.link_potential(arm, f, n, 4)
    q = ml.cspace_axis(n)
    t = np.linspace(0.0, 1.0, 4001)
    rng = np.random.default_rng(3)
    near = np.argwhere(C > 0)
    for i2, i1 in near[rng.choice(len(near), 12, replace=False)]:
        J = arm.fk([q[i1], q[i2]])
        dense = max(float(np.max(f.repulsive(np.outer(1 - t, a) + np.outer(t, b)))) for a, b in zip(J[:-1], J[1:]))
        assert C[i2, i1] == pytest.approx(dense, abs=f.m * 1.0 / 4000), (i1, i2)
    # where a link crosses the obstacle the value is the contact value itself, not a sample's
    sampled = ml.cspace_potential(arm, f, resolution=n, samples_per_link=4)
    assert C.max() == pytest.approx(f.contact_value) and sampled.max() < f.contact_value
    assert np.all(C >= sampled)
