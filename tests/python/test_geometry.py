"""Segment geometry through the bindings: sampled references and bad input."""
import numpy as np
import pytest

import motionlab as ml


def _sample(a, b, n=20001):
    t = np.linspace(0, 1, n)[:, None]
    return np.asarray(a) + t * (np.asarray(b) - np.asarray(a))


def test_point_segment_matches_sampling():
    rng = np.random.default_rng(0)
    for _ in range(50):
        p, a, b = rng.uniform(-2, 2, (3, 2))
        r = ml.point_segment_distance(p, a, b)
        ref = np.min(np.linalg.norm(_sample(a, b) - p, axis=1))
        assert r.distance <= ref + 1e-12 and r.distance == pytest.approx(ref, abs=1e-3)
        np.testing.assert_allclose(r.closest + r.distance * r.direction, p, atol=1e-12)


def test_segment_distance_vectorised_equals_single():
    s = ml.Segment((0, 0), (1, 2))
    P = np.random.default_rng(1).uniform(-3, 3, (100, 2))
    np.testing.assert_allclose(s.distance(P), [s.distance(p) for p in P], rtol=0, atol=1e-14)


def test_segment_segment_and_intersection_agree():
    rng = np.random.default_rng(2)
    for _ in range(100):
        p0, p1, q0, q1 = rng.uniform(-1, 1, (4, 2))
        r = ml.segment_segment_distance(p0, p1, q0, q1)
        assert (r.distance == 0.0) == ml.segments_intersect(p0, p1, q0, q1)
        x = ml.segment_intersection(p0, p1, q0, q1)
        assert (x is not None) == (r.distance == 0.0)
        if x is not None:
            np.testing.assert_allclose(x, r.p, atol=1e-12)


@pytest.mark.parametrize("bad, name", [((np.nan, 0), "p"), ((0, 0, 0), "p"), ("x", "p")])
def test_bad_input_names_argument(bad, name):
    with pytest.raises(ValueError, match=f"^{name}"):
        ml.point_segment_distance(bad, (0, 0), (1, 0))


def test_segment_rejects_bad_points():
    with pytest.raises(ValueError, match="^b"):
        ml.Segment((0, 0), (np.inf, 0))
    with pytest.raises(ValueError, match="^points"):
        ml.Segment((0, 0), (1, 0)).distance(np.zeros((3, 3)))


def test_segment_distance_direction_is_a_unit_vector_for_tiny_coordinates():
    # found by fuzzing: at |x| ~ 1e-187 the squared distance underflows to 0
    # although the segments do not touch, and the direction was 0/0 = NaN
    r = ml.segment_segment_distance((-1.2e-187, -2.3e-107), (-1.2e-187, 0.0), (-2.5e-271, 0.0), (0.0, -2.3e-107))
    assert np.isfinite(r.direction).all()
    assert np.linalg.norm(r.direction) == pytest.approx(1.0)
    assert r.distance < 1e-100
