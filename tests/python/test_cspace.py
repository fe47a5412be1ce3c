"""C-space maps, C-space potential and fitness space (docs/models/p000.md) through Python."""
from collections import deque

import numpy as np
import pytest

import motionlab as ml

P000 = ml.scenarios.p000


def direct_collides(arm, q, segments, circles, clearance):
    """The collision rule checked link by link with the shared geometry."""
    J = arm.fk(q)
    for a, b in zip(J[:-1], J[1:]):
        for s in segments:
            if ml.segment_segment_distance(a, b, s[:2], s[2:]).distance <= clearance:
                return True
        for c in circles:
            if ml.point_segment_distance(c[:2], a, b).distance - c[2] <= clearance:
                return True
    return False


def components26(M):
    """Connected components of a periodic 3-D boolean grid, 26-neighbours."""
    n = M.shape
    label = np.full(M.shape, -1, int)
    offs = [(a, b, c) for a in (-1, 0, 1) for b in (-1, 0, 1) for c in (-1, 0, 1) if (a, b, c) != (0, 0, 0)]
    count = 0
    for start in map(tuple, np.argwhere(M)):
        if label[start] >= 0:
            continue
        label[start] = count
        todo = deque([start])
        while todo:
            i, j, k = todo.popleft()
            for a, b, c in offs:
                nb = ((i + a) % n[0], (j + b) % n[1], (k + c) % n[2])
                if M[nb] and label[nb] < 0:
                    label[nb] = count
                    todo.append(nb)
        count += 1
    return count


def test_axis_is_cell_centres():
    q = ml.cspace_axis(8)
    np.testing.assert_allclose(q, -np.pi + (np.arange(8) + 0.5) * 2 * np.pi / 8, rtol=0, atol=1e-15)


def test_two_dof_map_matches_direct_checks_and_layout():
    arm = ml.PlanarArm([1.0, 0.8], base=(0.1, -0.2), base_angle=0.3)
    segs = np.array([[1.2, -0.2, 1.2, 0.4], [-0.5, 1.0, 0.3, 1.4]])
    circ = np.array([[-1.0, -1.0, 0.3]])
    n = 128
    q = ml.cspace_axis(n)
    rng = np.random.default_rng(0)
    for clearance in (0.0, 0.1):
        M = ml.cspace_map(arm, segments=segs, circles=circ, clearance=clearance, resolution=n)
        assert M.shape == (n, n) and M.dtype == bool
        cells = rng.integers(0, n, (1000, 2))
        expect = np.array([direct_collides(arm, (q[i1], q[i2]), segs, circ, clearance) for i1, i2 in cells])
        got = M[cells[:, 1], cells[:, 0]]  # rows are q2, columns q1
        np.testing.assert_array_equal(got, expect)
        assert 50 < expect.sum() < 950


def test_three_dof_map_matches_direct_checks_and_layout():
    sc = P000.cspace3()
    arm = sc["arm"]
    n = 40
    q = ml.cspace_axis(n)
    M = ml.cspace_map(arm, segments=sc["segments"], circles=sc["circles"], resolution=n)
    assert M.shape == (n, n, n)
    rng = np.random.default_rng(1)
    cells = rng.integers(0, n, (1000, 3))
    expect = np.array([direct_collides(arm, q[c], sc["segments"], sc["circles"], 0.0) for c in cells])
    np.testing.assert_array_equal(M[cells[:, 0], cells[:, 1], cells[:, 2]], expect)  # M[i1, i2, i3]
    assert expect.sum() > 50


def test_scenario_three_dof_has_three_separate_forbidden_regions():
    sc = P000.cspace3()
    M = ml.cspace_map(sc["arm"], segments=sc["segments"], circles=sc["circles"], resolution=sc["resolution"])
    assert components26(M) == 3


def test_segment_objects_and_empty_obstacles():
    arm = ml.PlanarArm([1.0, 1.0])
    a = ml.cspace_map(arm, segments=[(1.2, -0.2, 1.2, 0.4)], resolution=32)
    b = ml.cspace_map(arm, segments=[ml.Segment((1.2, -0.2), (1.2, 0.4))], resolution=32)
    np.testing.assert_array_equal(a, b)
    assert not ml.cspace_map(arm, resolution=16).any()
    assert not ml.cspace_map(arm, segments=[], circles=np.zeros((0, 3)), resolution=16).any()


def test_cspace_potential_matches_brute_force():
    sc = P000.cspace2()
    arm, f = sc["arm"], sc["field"]
    n, S = 48, 7
    P = ml.cspace_potential(arm, f, resolution=n, samples_per_link=S)
    assert P.shape == (n, n)
    q = ml.cspace_axis(n)
    rng = np.random.default_rng(3)
    t = np.linspace(0.0, 1.0, S)
    for i1, i2 in rng.integers(0, n, (300, 2)):
        J = arm.fk((q[i1], q[i2]))
        pts = np.vstack([np.outer(1 - t, J[k]) + np.outer(t, J[k + 1]) for k in range(2)])
        assert P[i2, i1] == pytest.approx(float(f.repulsive(pts).max()), abs=1e-12)
    # The potential is positive exactly where some link comes within s of the segment.
    M = ml.cspace_map(arm, segments=sc["segments"], clearance=f.s * 0.999, resolution=n)
    assert not P[~M].any()


def test_fitness_maxima_are_the_half_angle_ik_solutions():
    sc = P000.cspace2()
    arm, f, goal = sc["arm"], sc["field"], sc["goal"]
    n = sc["resolution"]
    h = 2 * np.pi / n
    fs = ml.fitness_space(arm, f, goal, resolution=n, samples_per_link=sc["samples_per_link"])
    assert fs.F.shape == (n, n) and fs.Po.shape == (n, n)
    ik = ml.ik_halfangle(1.0, 1.0, goal)
    top = np.array([m[:2] for m in fs.maxima[:2]])

    def within_one_cell(sol):
        d = np.abs(np.remainder(top - sol + np.pi, 2 * np.pi) - np.pi)
        return bool(np.any(np.all(d <= h, axis=1)))

    assert within_one_cell(ik.elbow_up) and within_one_cell(ik.elbow_down)
    # values sorted, F follows its formula
    vals = [m[2] for m in fs.maxima]
    assert vals == sorted(vals, reverse=True)
    Q1, Q2 = np.meshgrid(fs.q1, fs.q2)
    tips = arm.fk_batch(np.c_[Q1.ravel(), Q2.ravel()])[:, -1, :]
    err = np.linalg.norm(tips - goal, axis=1).reshape(n, n)
    np.testing.assert_allclose(fs.F, 1.0 / (fs.Po + np.exp(err)), rtol=1e-12)
    i1, i2 = fs.maxima_index[0]
    assert fs.F[i2, i1] == fs.maxima[0][2]


def test_fitness_without_obstacles_has_exactly_two_maxima():
    arm = ml.PlanarArm([1.0, 1.0])
    none = ml.LineObstacleField([], (0.0, 0.0))
    rng = np.random.default_rng(5)
    for _ in range(10):
        r, a = rng.uniform(0.2, 1.9), rng.uniform(-np.pi, np.pi)
        fs = ml.fitness_space(arm, none, (r * np.cos(a), r * np.sin(a)), resolution=96)
        assert len(fs.maxima) == 2


def test_validation_names_the_argument():
    arm2 = ml.PlanarArm([1.0, 1.0])
    f = P000.cspace2()["field"]
    cases = [
        (lambda: ml.cspace_map(ml.PlanarArm([1.0] * 4)), "arm"),
        (lambda: ml.cspace_map(ml.PlanarArm([1.0])), "arm"),
        (lambda: ml.cspace_map(arm2, resolution=1), "resolution"),
        (lambda: ml.cspace_map(arm2, resolution=2.5), "resolution"),
        (lambda: ml.cspace_map(arm2, clearance=-1.0), "clearance"),
        (lambda: ml.cspace_map(arm2, clearance=float("nan")), "clearance"),
        (lambda: ml.cspace_map(arm2, segments=[(0, 0, 1)]), "segments"),
        (lambda: ml.cspace_map(arm2, segments=[(0, 0, 1, float("nan"))]), "segments"),
        (lambda: ml.cspace_map(arm2, circles=[(0, 0, -1)]), "circles"),
        (lambda: ml.cspace_map(arm2, circles=[(0, 0)]), "circles"),
        (lambda: ml.cspace_potential(ml.PlanarArm([1.0] * 3), f), "arm"),
        (lambda: ml.cspace_potential(arm2, f, samples_per_link=1), "samples_per_link"),
        (lambda: ml.cspace_potential(arm2, f, resolution=0), "resolution"),
        (lambda: ml.fitness_space(arm2, f, (float("nan"), 0.0)), "goal"),
        (lambda: ml.fitness_space(arm2, f, (1.0, 0.0, 0.0)), "goal"),
        (lambda: ml.fitness_space(ml.PlanarArm([1.0] * 3), f, (1.0, 0.0)), "arm"),
        (lambda: ml.cspace_axis(1), "resolution"),
    ]
    for fn, name in cases:
        with pytest.raises(ValueError, match=rf"^{name}:"):
            fn()


def test_cspace_axis_has_the_maps_cell_limit():
    # cspace_axis(10**9) used to allocate 8 GB; the limit is the maps' (2^27 cells)
    with pytest.raises(ValueError, match=r"^resolution: must lie in \[2, 134217728\]"):
        ml.cspace_axis(10 ** 9)
    assert ml.cspace_axis(2).tolist() == pytest.approx([-np.pi / 2, np.pi / 2])
