"""Line-obstacle potential field (docs/models/p000.md) through the Python bindings."""
import numpy as np
import pytest

import motionlab as ml

S, R, BETA, M = 2.0, 0.3, 2.0, 10.0


def po_reference(DO, s=S, r=R, beta=BETA, m=M):
    """The piecewise formula of docs/models/p000.md, written out independently."""
    DO = np.asarray(DO, float)
    return np.where(DO >= s, 0.0, np.where(DO >= r, beta * (s - DO), beta * (s - r) + m * (r - DO)))


def brute_distance(P, seg, n=4001):
    """Distance from points to a segment by dense sampling of the segment."""
    t = np.linspace(0.0, 1.0, n)
    pts = np.outer(1 - t, seg[:2]) + np.outer(t, seg[2:])
    return np.min(np.linalg.norm(P[:, None, :] - pts[None, :, :], axis=2), axis=1)


def test_piecewise_profile_along_a_normal():
    f = ml.LineObstacleField([(0.0, -5.0, 0.0, 5.0)], goal=(50.0, 0.0))
    d = np.linspace(0.0, 3.0, 301)
    P = np.c_[d, np.zeros_like(d)]
    np.testing.assert_allclose(f.repulsive(P), po_reference(d), atol=1e-12)
    assert f.repulsive((0.0, 0.0)) == pytest.approx(BETA * (S - R) + M * R)
    assert f.contact_value == pytest.approx(6.4)


def test_continuous_at_r_and_zero_beyond_s():
    f = ml.LineObstacleField([(0.0, -5.0, 0.0, 5.0)], goal=(50.0, 0.0))
    eps = 1e-9
    assert f.repulsive((R - eps, 0.0)) == pytest.approx(f.repulsive((R + eps, 0.0)), abs=1e-6)
    assert f.repulsive((S - eps, 0.0)) == pytest.approx(0.0, abs=1e-6)
    P = np.c_[np.linspace(S, 10.0, 50), np.linspace(-3, 3, 50)]
    assert np.all(f.repulsive(P) == 0.0)


def test_several_segments_add_and_random_points_match_brute_force():
    segs = np.array([[3.0, 7.0, 7.0, 3.0], [1.0, 1.0, 2.0, 1.0], [8.0, 2.0, 8.0, 5.0]])
    f = ml.LineObstacleField(segs, goal=(10.0, 10.0))
    rng = np.random.default_rng(4)
    P = rng.uniform(0.0, 12.0, (300, 2))
    expect = sum(po_reference(brute_distance(P, s)) for s in segs)
    np.testing.assert_allclose(f.repulsive(P), expect, atol=2e-2)  # m * half the sample spacing, per segment
    np.testing.assert_allclose(f.attractive(P), np.linalg.norm(P - (10.0, 10.0), axis=1), rtol=1e-14)
    np.testing.assert_allclose(f.potential(P), f.attractive(P) + f.repulsive(P), rtol=1e-14)
    # Same obstacles as a list of Segment objects.
    g = ml.LineObstacleField([ml.Segment(s[:2], s[2:]) for s in segs], goal=(10.0, 10.0))
    np.testing.assert_array_equal(g.potential(P), f.potential(P))
    np.testing.assert_array_equal(g.segments, segs)


def test_repulsive_vector_is_po_times_away_direction():
    segs = [(0.0, 0.0, 0.0, 4.0), (3.0, -1.0, 5.0, 1.0)]
    f = ml.LineObstacleField(segs, goal=(9.0, 9.0))
    rng = np.random.default_rng(8)
    P = rng.uniform(-2.0, 6.0, (100, 2))
    V = f.repulsive_vector(P)
    for p, v in zip(P, V):
        expect = np.zeros(2)
        for s in segs:
            r = ml.point_segment_distance(p, s[:2], s[2:])
            expect += po_reference(r.distance) * r.direction
        np.testing.assert_allclose(v, expect, atol=1e-12)
    assert f.repulsive_vector((-1.0, 2.0)).tolist() == [-2.0, 0.0]


def test_gradient_matches_central_differences():
    f = ml.LineObstacleField([(3.0, 7.0, 7.0, 3.0), (1.0, 1.0, 2.0, 1.0)], goal=(10.0, 10.0))
    rng = np.random.default_rng(2)
    P = rng.uniform(0.0, 12.0, (600, 2))
    dist = np.stack([np.array([ml.point_segment_distance(p, s[:2], s[2:]).distance for p in P])
                     for s in f.segments])
    # away from the kinks of P: DO = 0, r, s and the goal
    ok = (np.min(np.abs(dist[:, :, None] - np.array([0.0, R, S])[None, None, :]), axis=(0, 2)) > 1e-3) & (
        np.linalg.norm(P - f.goal, axis=1) > 1e-3)
    P = P[ok]
    assert len(P) > 400
    h = 1e-6
    G = f.gradient(P)
    for c in range(2):
        e = np.zeros(2)
        e[c] = h
        fd = (f.potential(P + e) - f.potential(P - e)) / (2 * h)
        np.testing.assert_allclose(G[:, c], fd, atol=1e-5)
    assert f.gradient((1.5, 1.5)).shape == (2,)


def test_grid_equals_pointwise():
    f = ml.scenarios.p000.line_field()
    xs = np.linspace(0.0, 12.0, 41)
    ys = np.linspace(-1.0, 12.0, 29)
    X, Y = np.meshgrid(xs, ys)
    P = np.c_[X.ravel(), Y.ravel()]
    for part, fn in (("total", f.potential), ("attractive", f.attractive), ("repulsive", f.repulsive)):
        G = f.grid(xs, ys, part=part)
        assert G.shape == (len(ys), len(xs))
        np.testing.assert_array_equal(G.ravel(), fn(P))


def test_scenario_field_parameters():
    f = ml.scenarios.p000.line_field()
    assert (f.s, f.r, f.beta, f.m) == (2.0, 0.3, 2.0, 10.0)
    assert f.goal.tolist() == [10.0, 10.0]
    assert f.segments.tolist() == [[3.0, 7.0, 7.0, 3.0]]
    assert "LineObstacleField(1 segment(s)" in repr(f)


@pytest.mark.parametrize("kwargs, name", [
    (dict(segments=[(0, 0, 1, 1)], goal=(5, 5), s=1.0, r=1.0), "r"),
    (dict(segments=[(0, 0, 1, 1)], goal=(5, 5), s=1.0, r=2.0), "r"),
    (dict(segments=[(0, 0, 1, 1)], goal=(5, 5), s=-1.0, r=0.1), "s"),
    (dict(segments=[(0, 0, 1, 1)], goal=(5, 5), beta=5.0, m=5.0), "m"),
    (dict(segments=[(0, 0, 1, 1)], goal=(5, 5), beta=0.0), "beta"),
    (dict(segments=[(0, 0, 1, 1)], goal=(5, 5), s=float("nan")), "s"),
    (dict(segments=[(0, 0, 1)], goal=(5, 5)), "segments"),
    (dict(segments=[(0, 0, 1, float("inf"))], goal=(5, 5)), "segments"),
    (dict(segments=[(0, 0, 1, 1)], goal=(5, float("nan"))), "goal"),
    (dict(segments=[(0, 0, 1, 1)], goal=(5, 5, 5)), "goal"),
])
def test_constructor_validation(kwargs, name):
    with pytest.raises(ValueError, match=rf"^{name}:"):
        ml.LineObstacleField(**kwargs)


def test_evaluation_validation():
    f = ml.scenarios.p000.line_field()
    with pytest.raises(ValueError, match=r"^P:"):
        f.potential([[1.0, 2.0, 3.0]])
    with pytest.raises(ValueError, match=r"^P:"):
        f.gradient([[1.0, float("nan")]])
    with pytest.raises(ValueError, match=r"^P:"):
        f.repulsive_vector((1.0,))
    with pytest.raises(ValueError, match=r"^xs:"):
        f.grid([], [1.0])
    with pytest.raises(ValueError, match=r"^part:"):
        f.grid([1.0], [1.0], part="both")


def test_goal_on_an_obstacle_segment_is_an_error():
    # docs/models/conventions.md: a goal inside an obstacle is invalid input (the attractive minimum would sit on it)
    with pytest.raises(ValueError, match="^goal: lies on obstacle segment 1"):
        ml.LineObstacleField([[3, 7, 7, 3], [0, 0, 2, 2]], (1.0, 1.0))
    f = ml.LineObstacleField([[3, 7, 7, 3], [0, 0, 2, 2]], (1.0, 1.001))  # beside it: fine
    assert f.attractive((1.0, 1.001)) == 0.0
