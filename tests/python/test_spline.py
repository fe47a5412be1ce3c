"""Cubic-spline trajectories through the Python bindings (docs/models/p001.md).

Values are checked against hand derivations and properties, never against
numbers printed by the library itself.
"""
import doctest

import numpy as np
import pytest

import motionlab as ml


# ---------------------------------------------------------------- two cubics
def _poly(c, t, d=0):
    """d-th derivative of c[0] + c[1] t + c[2] t^2 + c[3] t^3 (numpy's own polynomial code)."""
    return np.polynomial.polynomial.polyval(t, np.polynomial.polynomial.polyder(c, d) if d else c)


def test_two_cubic_conditions_and_via_velocity():
    rng = np.random.default_rng(1)
    for _ in range(5):
        p0, v0, p1, p2, v2, t0 = rng.uniform(-2, 2, 6)
        ts = rng.uniform(0.2, 2.0)
        c = ml.two_cubic(p0, v0, p1, p2, v2, ts, t0=t0)
        a, b = c.coeffs
        t1, t2 = t0 + ts, t0 + 2 * ts
        assert c.coeffs.shape == (2, 4)
        np.testing.assert_allclose(c.t_nodes, [t0, t1, t2], atol=1e-15)
        assert _poly(a, t0) == pytest.approx(p0, abs=1e-12)
        assert _poly(a, t0, 1) == pytest.approx(v0, abs=1e-12)
        assert _poly(a, t1) == pytest.approx(p1, abs=1e-12)
        assert _poly(b, t1) == pytest.approx(p1, abs=1e-12)
        assert _poly(a, t1, 1) == pytest.approx(_poly(b, t1, 1), abs=1e-12)
        assert _poly(a, t1, 2) == pytest.approx(_poly(b, t1, 2), abs=1e-12)
        assert _poly(b, t2) == pytest.approx(p2, abs=1e-12)
        assert _poly(b, t2, 1) == pytest.approx(v2, abs=1e-12)
        # C2 pair of equal-length Hermite cubics: v1 = (3 (p2 - p0)/h - v0 - v2)/4.
        assert c.via_velocity == pytest.approx((3 * (p2 - p0) / ts - v0 - v2) / 4, abs=1e-11)


def test_two_cubic_paper_fig3():
    # By hand (ts = 1): piece 2 is q' = 0.9 + 0.6 tau - 1.5 tau^2, peak 0.96 at tau = 0.2.
    c = ml.two_cubic(0.0, 0.0, 0.5, 1.2, 0.0, 1.0)
    assert c.via_velocity == pytest.approx(0.9, abs=1e-13)
    assert c.max_velocity == pytest.approx(0.96, abs=1e-13)
    assert ml.min_node_spacing(0.0, 0.0, 0.5, 1.2, 0.0, 1.0) == pytest.approx(0.96, abs=1e-13)


def test_two_cubic_evaluation_shapes_and_derivatives():
    c = ml.two_cubic(0.3, -0.4, 1.1, -0.2, 0.7, 0.8, t0=1.5)
    assert isinstance(c(2.0), float)
    t = np.linspace(1.5, 3.1, 7)
    assert c(t).shape == (7,)
    eps = 1e-6
    tm = np.array([1.6, 2.0, 2.45, 2.9, 3.05])  # away from the via node, where jerk jumps
    for k in (1, 2, 3):
        fd = (c(tm + eps, derivative=k - 1) - c(tm - eps, derivative=k - 1)) / (2 * eps)
        np.testing.assert_allclose(c(tm, derivative=k), fd, atol=1e-6)
    dense = np.abs(c(np.linspace(1.5, 3.1, 20001), derivative=1)).max()
    assert dense - 1e-12 <= c.max_velocity <= dense + 1e-6
    assert "TwoCubic" in repr(c)


@pytest.mark.parametrize(
    "kwargs, name",
    [
        (dict(ts=0.0), "ts"),
        (dict(ts=-1.0), "ts"),
        (dict(p0=float("nan")), "p0"),
        (dict(v2=float("inf")), "v2"),
    ],
)
def test_two_cubic_invalid(kwargs, name):
    args = dict(p0=0.0, v0=0.0, p1=1.0, p2=2.0, v2=0.0, ts=1.0)
    args.update(kwargs)
    with pytest.raises(ValueError, match=f"^{name}"):
        ml.two_cubic(**args)


def test_two_cubic_eval_invalid():
    c = ml.two_cubic(0.0, 0.0, 1.0, 2.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="^derivative"):
        c(0.5, derivative=4)
    with pytest.raises(ValueError, match="^t"):
        c([0.5, float("nan")])
    with pytest.raises(ValueError, match="^t"):
        c(np.zeros((2, 2)))


# ---------------------------------------------------------- min node spacing
@pytest.mark.parametrize("v0, v2", [(0.0, 0.0), (0.4, -0.3), (-0.8, 0.9), (0.95, 0.95)])
def test_min_node_spacing_tight_and_minimal(v0, v2):
    p0, p1, p2, vmax = 0.1, 0.9, -0.4, 1.0
    ts = ml.min_node_spacing(p0, v0, p1, p2, v2, vmax)
    assert ml.two_cubic(p0, v0, p1, p2, v2, ts).max_velocity == pytest.approx(vmax, rel=1e-9)
    assert ml.two_cubic(p0, v0, p1, p2, v2, 0.99 * ts).max_velocity > vmax
    assert ml.two_cubic(p0, v0, p1, p2, v2, 2.0 * ts).max_velocity <= vmax * (1 + 1e-12)


def test_min_node_spacing_degenerate_and_invalid():
    assert ml.min_node_spacing(0.3, 0.0, 0.3, 0.3, 0.0, 1.0) == 0.0
    with pytest.raises(ValueError, match="^v0"):
        ml.min_node_spacing(0.0, 1.5, 1.0, 2.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="^v2"):
        ml.min_node_spacing(0.0, 0.0, 1.0, 2.0, -1.5, 1.0)
    with pytest.raises(ValueError, match="^v_max"):
        ml.min_node_spacing(0.0, 0.0, 1.0, 2.0, 0.0, 0.0)


# ------------------------------------------------------------- N-node spline
def _random_spline(rng, N=12, n=3):
    t = np.cumsum(np.r_[0.0, rng.uniform(0.1, 1.5, N - 1)]) - 0.5
    Q = rng.uniform(-2, 2, (N, n))
    vs, ve = rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)
    return t, Q, vs, ve, ml.cubic_spline(t, Q, v_start=vs, v_end=ve)


def test_cubic_spline_properties():
    rng = np.random.default_rng(2)
    t, Q, vs, ve, sp = _random_spline(rng)
    N, n = Q.shape
    assert sp.n_joints == n and sp.n_segments == N - 1
    np.testing.assert_array_equal(sp.t_nodes, t)
    assert sp.coefficients.shape == (N - 1, n, 4)
    assert sp(t).shape == (N, n)
    assert sp(0.3).shape == (n,)
    np.testing.assert_allclose(sp(t), Q, atol=1e-12)
    np.testing.assert_allclose(sp(t[0], 1), vs, atol=1e-12)
    np.testing.assert_allclose(sp(t[-1], 1), ve, atol=1e-12)
    # C2 at the interior knots, from the local coefficients.
    c = sp.coefficients
    h = np.diff(t)[:-1, None]
    end = [c[:-1, :, 0] + c[:-1, :, 1] * h + c[:-1, :, 2] * h**2 + c[:-1, :, 3] * h**3,
           c[:-1, :, 1] + 2 * c[:-1, :, 2] * h + 3 * c[:-1, :, 3] * h**2,
           2 * c[:-1, :, 2] + 6 * c[:-1, :, 3] * h]
    start = [c[1:, :, 0], c[1:, :, 1], 2 * c[1:, :, 2]]
    for a, b in zip(end, start):
        np.testing.assert_allclose(a, b, atol=1e-9)
    # Exact extremes bound dense samples from above, and only just.
    ts = np.linspace(t[0], t[-1], 40001)
    dense_v = np.abs(sp(ts, 1)).max(axis=0)
    assert np.all(sp.max_velocity >= dense_v - 1e-12)
    assert np.all(sp.max_velocity <= dense_v + 1e-5)
    np.testing.assert_allclose(sp.max_jerk, np.abs(sp(ts, 3)).max(axis=0), atol=1e-12)
    assert "CubicSpline" in repr(sp)


def test_cubic_spline_reproduces_a_cubic_outside_the_knots():
    # A cubic is its own clamped spline; extrapolation must continue it.
    coef = [0.5, -1.0, 0.7, 0.25]
    t = np.array([-1.0, -0.2, 0.1, 0.9, 1.4, 2.5])
    d1 = np.polynomial.polynomial.polyder(coef)
    sp = ml.cubic_spline(t, _poly(coef, t), v_start=_poly(d1, t[0]), v_end=_poly(d1, t[-1]))
    te = np.array([-2.0, -0.5, 1.0, 3.5])
    for k in range(4):
        np.testing.assert_allclose(sp(te, k)[:, 0], _poly(coef, te, k), atol=1e-10)


def test_cubic_spline_three_nodes_equals_two_cubic():
    c = ml.two_cubic(0.2, -0.5, 1.3, 0.4, 0.8, 0.7, t0=0.5)
    sp = ml.cubic_spline(c.t_nodes, [0.2, 1.3, 0.4], v_start=[-0.5], v_end=[0.8])
    te = np.linspace(0.5, 1.9, 57)
    for k in range(4):
        np.testing.assert_allclose(sp(te, k)[:, 0], c(te, k), atol=1e-10)


def test_cubic_spline_against_scipy():
    interpolate = pytest.importorskip("scipy.interpolate")
    rng = np.random.default_rng(3)
    t, Q, vs, ve, sp = _random_spline(rng, N=9, n=2)
    ref = interpolate.CubicSpline(t, Q, bc_type=((1, vs), (1, ve)))
    te = np.linspace(t[0] - 0.3, t[-1] + 0.3, 301)
    for k in range(4):
        np.testing.assert_allclose(sp(te, k), ref(te, k), atol=1e-9)


def test_cubic_spline_invalid():
    t = [0.0, 1.0, 2.0]
    Q = np.ones((3, 2))
    with pytest.raises(ValueError, match="^t_nodes"):
        ml.cubic_spline([0.0, 1.0, 1.0], Q)
    with pytest.raises(ValueError, match="^t_nodes"):
        ml.cubic_spline([0.0], [[1.0, 1.0]])
    with pytest.raises(ValueError, match="^t_nodes"):
        ml.cubic_spline([0.0, float("nan"), 2.0], Q)
    with pytest.raises(ValueError, match="^Q_nodes"):
        ml.cubic_spline(t, np.ones((4, 2)))
    with pytest.raises(ValueError, match="^Q_nodes"):
        ml.cubic_spline(t, [[1.0, float("nan")], [1.0, 1.0], [1.0, 1.0]])
    with pytest.raises(ValueError, match="^v_start"):
        ml.cubic_spline(t, Q, v_start=[0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="^v_end"):
        ml.cubic_spline(t, Q, v_end=[float("inf"), 0.0])
    sp = ml.cubic_spline(t, Q)
    with pytest.raises(ValueError, match="^derivative"):
        sp(0.5, derivative=-1)
    with pytest.raises(ValueError, match="^t"):
        sp(np.zeros((3, 1)))


# -------------------------------------------------------------- time-optimal
def _uniform_baseline(Q, vmax, amax, jmax):
    """Uniform knots scaled onto the limits: v, a, j scale as 1/l, 1/l^2, 1/l^3."""
    sp = ml.cubic_spline(np.arange(len(Q), dtype=float), Q)
    lam = max((sp.max_velocity / vmax).max(), np.sqrt((sp.max_acceleration / amax).max()),
              np.cbrt((sp.max_jerk / jmax).max()))
    return (len(Q) - 1) * lam


def test_time_optimal_single_segment_closed_form():
    # Rest-to-rest cubic of travel D: max v 1.5 D/h, max a 6 D/h^2, jerk 12 D/h^3.
    r = ml.time_optimal_spline([0.0, 2.0], v_max=10.0, a_max=1.0, j_max=1000.0)
    assert r.total_time == pytest.approx(np.sqrt(12.0), rel=1e-9)


def test_time_optimal_feasible_tight_and_better_than_uniform():
    Q = np.array([[0.0, 0.0], [0.2, 1.0], [0.3, 1.8], [1.5, 2.0], [1.6, 1.0], [2.5, 0.0]])
    vmax, amax, jmax = np.array([1.0, 1.5]), np.array([2.0, 3.0]), np.array([10.0, 12.0])
    r = ml.time_optimal_spline(Q, vmax, amax, jmax)
    assert r.status.name in {"success", "ftol_reached", "xtol_reached"}
    assert r.durations.shape == (5,) and r.knots.shape == (6,)
    assert r.total_time == pytest.approx(r.durations.sum(), abs=1e-12)
    sp = r.spline
    ts = np.linspace(0.0, r.total_time, 20001)
    assert np.all(np.abs(sp(ts, 1)).max(axis=0) <= vmax * (1 + 1e-9))
    assert np.all(np.abs(sp(ts, 2)).max(axis=0) <= amax * (1 + 1e-9))
    assert np.all(np.abs(sp(ts, 3)).max(axis=0) <= jmax * (1 + 1e-9))
    ratios = np.r_[r.max_velocity / vmax, r.max_acceleration / amax, r.max_jerk / jmax]
    assert ratios.max() == pytest.approx(1.0, abs=1e-6)
    np.testing.assert_allclose(sp(r.knots), Q, atol=1e-12)
    assert r.total_time < 0.95 * _uniform_baseline(Q, vmax, amax, jmax)
    assert "TimeOptimalResult" in repr(r)


def test_time_optimal_end_velocities_scalar_limits():
    Q = [[0.0, 1.0], [0.5, 0.8], [1.5, 0.2], [2.0, -1.0]]
    r = ml.time_optimal_spline(Q, 1.2, 2.5, 8.0, v_start=[0.3, -0.2], v_end=[0.5, -0.4])
    np.testing.assert_allclose(r.spline(0.0, 1), [0.3, -0.2], atol=1e-12)
    np.testing.assert_allclose(r.spline(r.total_time, 1), [0.5, -0.4], atol=1e-12)
    ratios = np.r_[r.max_velocity / 1.2, r.max_acceleration / 2.5, r.max_jerk / 8.0]
    assert ratios.max() <= 1 + 1e-9
    assert ratios.max() >= 1 - 1e-6


def test_time_optimal_invalid():
    Q = [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]
    with pytest.raises(ValueError, match="^Q_nodes"):
        ml.time_optimal_spline([[0.0, 1.0]], 1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="^Q_nodes"):
        ml.time_optimal_spline(np.zeros((3, 2)), 1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="^v_max"):
        ml.time_optimal_spline(Q, 0.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="^v_max"):
        ml.time_optimal_spline(Q, [1.0, 1.0, 1.0], 1.0, 1.0)
    with pytest.raises(ValueError, match="^a_max"):
        ml.time_optimal_spline(Q, 1.0, -1.0, 1.0)
    with pytest.raises(ValueError, match="^j_max"):
        ml.time_optimal_spline(Q, 1.0, 1.0, float("nan"))
    with pytest.raises(ValueError, match="^v_start"):
        ml.time_optimal_spline(Q, 1.0, 1.0, 1.0, v_start=[2.0, 0.0])


# ------------------------------------------------------------------ doctests
@pytest.mark.parametrize("name", ["NloptStatus", "TwoCubic", "two_cubic", "min_node_spacing",
                                  "CubicSpline", "cubic_spline", "TimeOptimalResult",
                                  "time_optimal_spline"])
def test_docstring_examples(name):
    obj = getattr(ml, name)
    tests = doctest.DocTestFinder().find(obj, name, globs={})
    runner = doctest.DocTestRunner()
    for t in tests:
        runner.run(t)
    assert runner.tries > 0
    assert runner.failures == 0


def test_time_optimal_spline_limits_too_small_for_the_nodes():
    # found by fuzzing: v_max = 5e-324 overflowed the durations and the error named an internal t_nodes
    with pytest.raises(ValueError, match="^v_max: too small"):
        ml.time_optimal_spline([[0.0, 0.0], [1.0, 0.5]], 5e-324, 1.0, 1.0)


def test_time_optimal_spline_nodes_too_close_together():
    # found by the long Hypothesis profile: nodes 1e-169 apart made the
    # durations underflow and the error named an internal array
    with pytest.raises(ValueError, match="^Q_nodes: consecutive nodes are too close"):
        ml.time_optimal_spline([[1.3e-169, 0.0], [0.0, 0.0]], 1, 1, 1)
