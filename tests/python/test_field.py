"""Potential field and gradient-descent planner through the Python bindings."""
import doctest
import math

import numpy as np
import pytest

import motionlab as ml

PAPER_OBSTACLES = [(30, 10), (30, 50), (50, 10)]


def paper_field():
    return ml.PotentialField((100, 100), PAPER_OBSTACLES, zeta=1.0, d=20.0, eta=2e4, rho0=15.0)


def reference_potential(P, goal, obstacles, zeta, d, eta, rho0):
    """Independent numpy evaluation of the field's formulas (docs/models/p001.md) (outside obstacles)."""
    P = np.atleast_2d(np.asarray(P, float))
    rf = np.hypot(P[:, 0] - goal[0], P[:, 1] - goal[1])
    U = np.where(rf <= d, 0.5 * zeta * rf**2, d * zeta * rf - 0.5 * zeta * d**2)
    for ob in obstacles:
        R = ob[2] if len(ob) == 3 else 0.0
        rho = np.hypot(P[:, 0] - ob[0], P[:, 1] - ob[1]) - R
        U = U + np.where(rho <= rho0, 0.5 * eta * (1 / rho - 1 / rho0) ** 2, 0.0)
    return U


def test_closed_form_values_and_shapes():
    f = paper_field()
    assert f.potential((103, 104)) == pytest.approx(12.5)
    assert f.potential((118, 124)) == pytest.approx(400.0)
    np.testing.assert_allclose(f.force((118, 124)), [-12.0, -16.0], atol=1e-12)
    assert isinstance(f.potential((1.0, 2.0)), float)
    assert f.force((1.0, 2.0)).shape == (2,)
    P = np.array([[0, 0], [31, 12], [60, 20], [101, 99]], float)
    assert f.potential(P).shape == (4,)
    assert f.force(P).shape == (4, 2)
    np.testing.assert_allclose(f.potential(P), f.attractive(P) + f.repulsive(P), rtol=1e-14)
    np.testing.assert_allclose(f.force(P), f.attractive_force(P) + f.repulsive_force(P), atol=1e-12)
    np.testing.assert_allclose(f.goal, [100, 100])
    np.testing.assert_array_equal(f.obstacles, np.array(PAPER_OBSTACLES, float))
    assert (f.zeta, f.d, f.eta, f.rho0) == (1.0, 20.0, 2e4, 15.0)
    assert "PotentialField" in repr(f)


def test_against_numpy_reference_circles():
    obs = [(30, 10, 4), (60, 70, 8), (20, 80, 0)]
    f = ml.PotentialField((100, 100), obs, zeta=1.5, d=12.0, eta=3e3, rho0=10.0)
    rng = np.random.default_rng(3)
    P = rng.uniform(-10, 110, size=(2000, 2))
    P = P[f.clearance(P) > 0.5]
    ref = reference_potential(P, (100, 100), obs, 1.5, 12.0, 3e3, 10.0)
    np.testing.assert_allclose(f.potential(P), ref, rtol=1e-12, atol=1e-12)


def test_force_is_minus_gradient():
    f = ml.PotentialField((100, 100), [(30, 10, 3), (30, 50, 0), (50, 10, 5)])
    rng = np.random.default_rng(11)
    P = rng.uniform(-10, 110, size=(3000, 2))
    P = P[f.clearance(P) > 1.0][:500]
    h = 1e-5
    ex, ey = np.array([h, 0]), np.array([0, h])
    g = np.column_stack([(f.potential(P + ex) - f.potential(P - ex)) / (2 * h),
                         (f.potential(P + ey) - f.potential(P - ey)) / (2 * h)])
    F = f.force(P)
    err = np.linalg.norm(F + g, axis=1)
    assert np.all(err <= 1e-5 * (1 + np.linalg.norm(F, axis=1)))
    assert np.sum(f.clearance(P) < 15.0) > 20  # repulsive zone sampled


def test_inside_obstacle_is_inf_and_nan_free():
    f = ml.PotentialField((100, 100), [(0, 0, 5)])
    assert math.isinf(f.potential((1, 1))) and f.potential((1, 1)) > 0
    F = f.force((1, 2))
    assert np.all(np.isfinite(F))
    assert np.dot(F, [1, 2]) > 0  # pushes out
    U, Fx, Fy = f.grid(np.linspace(-10, 10, 21), np.linspace(-10, 10, 21))
    assert not np.isnan(U).any() and np.isfinite(Fx).all() and np.isfinite(Fy).all()


def test_grid_layout_and_pointwise():
    f = ml.PotentialField((100, 100), [(30, 10, 3), (30, 50, 0)])
    xs = np.linspace(-10, 110, 37)
    ys = np.linspace(-10, 110, 23)
    U, Fx, Fy = f.grid(xs, ys)
    assert U.shape == Fx.shape == Fy.shape == (23, 37)
    X, Y = np.meshgrid(xs, ys)
    P = np.column_stack([X.ravel(), Y.ravel()])
    np.testing.assert_array_equal(U, f.potential(P).reshape(X.shape))
    F = f.force(P)
    np.testing.assert_array_equal(Fx, F[:, 0].reshape(X.shape))
    np.testing.assert_array_equal(Fy, F[:, 1].reshape(X.shape))
    assert f.potential((xs[5], ys[2])) == U[2, 5]


def test_repulsion_zero_beyond_rho0():
    f = ml.PotentialField((100, 100), [(0, 0)], rho0=15.0)
    assert f.repulsive((0, 15.001)) == 0.0
    assert np.all(f.repulsive_force((16, 0)) == 0.0)
    assert f.repulsive((0, 14.0)) > 0.0


def test_paper_scenario_reached():
    f = paper_field()
    p = ml.plan_gradient(f, (0, 0), step=1.0, goal_tol=1.0)
    assert p.status == ml.PlanStatus.reached
    assert p.status.name == "reached"
    assert p.final_distance < 1.0
    assert p.path.shape == (p.iterations + 1, 2)
    np.testing.assert_array_equal(p.path[0], [0, 0])
    assert np.linalg.norm(p.path[-1] - [100, 100]) == pytest.approx(p.final_distance)
    steps = np.linalg.norm(np.diff(p.path, axis=0), axis=1)
    np.testing.assert_allclose(steps, 1.0, atol=1e-12)
    assert np.all(f.clearance(p.path) > 0)
    assert p.escapes == 0 and p.walk_segments == []
    assert "reached" in repr(p)


def test_trap_and_escape_statistics():
    f = ml.PotentialField((100, 100), [(50, 50)])
    p = ml.plan_gradient(f, (0, 0))
    assert p.status.name in ("local_minimum", "oscillation")
    assert p.final_distance > 1.0
    reached = 0
    for seed in range(20):
        q = ml.plan_gradient(f, (0, 0), escape=True, seed=seed, n_walk=20, max_escapes=10)
        assert q.escapes >= 1
        assert len(q.walk_segments) >= 1
        for b, e in q.walk_segments:
            seg = q.path[b:e]
            np.testing.assert_allclose(np.linalg.norm(np.diff(seg, axis=0), axis=1), 1.0, atol=1e-12)
        if q.status == ml.PlanStatus.reached:
            reached += 1
            assert q.final_distance < 1.0
    assert reached >= 17


def test_seeded_runs_identical_and_max_iterations():
    f = ml.PotentialField((100, 100), [(50, 50)])
    a = ml.plan_gradient(f, (0, 0), escape=True, seed=np.int64(5))
    b = ml.plan_gradient(f, (0, 0), escape=True, seed=5)
    np.testing.assert_array_equal(a.path, b.path)
    assert a.walk_segments == b.walk_segments
    m = ml.plan_gradient(paper_field(), (0, 0), max_iterations=3)
    assert m.status == ml.PlanStatus.max_iterations and m.iterations == 3 and m.path.shape == (4, 2)


def test_enum_names():
    assert [s.name for s in (ml.PlanStatus.reached, ml.PlanStatus.local_minimum,
                             ml.PlanStatus.oscillation, ml.PlanStatus.max_iterations)] == \
        ["reached", "local_minimum", "oscillation", "max_iterations"]


@pytest.mark.parametrize("kwargs, name", [
    (dict(goal=(np.nan, 0)), "goal"),
    (dict(goal=(1, 2, 3)), "goal"),
    (dict(zeta=0.0), "zeta"),
    (dict(d=-1.0), "d"),
    (dict(eta=0.0), "eta"),
    (dict(rho0=float("inf")), "rho0"),
    (dict(obstacles=[(1, 2, 3, 4)]), "obstacles"),
    (dict(obstacles=[(10, 10, -1)]), "obstacles"),
    (dict(obstacles=[(10, np.nan)]), "obstacles"),
    (dict(obstacles="abc"), "obstacles"),
    (dict(goal=(30, 10)), "goal"),  # on a point obstacle
])
def test_field_validation(kwargs, name):
    args = dict(goal=(100, 100), obstacles=PAPER_OBSTACLES)
    args.update(kwargs)
    with pytest.raises(ValueError, match="^" + name):
        ml.PotentialField(**args)


def test_empty_obstacles_allowed():
    for obs in ([], np.zeros((0, 2)), np.zeros((0, 3))):
        f = ml.PotentialField((0, 0), obs)
        assert f.repulsive((1, 1)) == 0.0


@pytest.mark.parametrize("kwargs, name", [
    (dict(start=(np.nan, 0)), "start"),
    (dict(start=(30, 10)), "start"),      # exactly on a point obstacle
    (dict(start=(0, 0, 0)), "start"),
    (dict(step=0.0), "step"),
    (dict(step=-1.0), "step"),
    (dict(goal_tol=0.0), "goal_tol"),
    (dict(goal_tol=float("nan")), "goal_tol"),
    (dict(max_iterations=-1), "max_iterations"),
    (dict(max_iterations=2.5), "max_iterations"),
    (dict(seed=-1), "seed"),
    (dict(n_walk=0), "n_walk"),
    (dict(max_escapes=-2), "max_escapes"),
])
def test_planner_validation(kwargs, name):
    args = dict(start=(0, 0))
    args.update(kwargs)
    with pytest.raises(ValueError, match="^" + name):
        ml.plan_gradient(paper_field(), **args)


def test_start_inside_circle_rejected():
    f = ml.PotentialField((100, 100), [(0, 0, 3)])
    with pytest.raises(ValueError, match="^start"):
        ml.plan_gradient(f, (1, 1))


def test_evaluation_validation():
    f = paper_field()
    with pytest.raises(ValueError, match="^P"):
        f.potential([[1, 2, 3]])
    with pytest.raises(ValueError, match="^P"):
        f.force([np.inf, 0])
    with pytest.raises(ValueError, match="^xs"):
        f.grid([], [1, 2])
    with pytest.raises(ValueError, match="^ys"):
        f.grid([1, 2], [0, np.nan])


def test_docstring_examples():
    objs = [ml.PotentialField, ml.GradientPath, ml.plan_gradient, ml.PlanStatus]
    objs += [getattr(ml.PotentialField, n) for n in ("potential", "attractive", "repulsive", "force",
                                                     "attractive_force", "repulsive_force", "clearance", "grid")]
    failures = 0
    for obj in objs:
        for t in doctest.DocTestFinder(recurse=False).find(obj, name=getattr(obj, "__name__", "obj"), globs={}):
            assert t.examples, obj
            failures += doctest.DocTestRunner().run(t).failed
    assert failures == 0


def test_max_iter_is_bounded():
    # every iteration stores a path point: 1e9 iterations with a tiny step used to run for minutes
    f = ml.PotentialField([100.0, 100.0], [[30.0, 10.0]])
    with pytest.raises(ValueError, match=r"^max_iterations: must lie in \[0, 10000000\]"):
        ml.plan_gradient(f, [0.0, 0.0], step=1e-9, max_iterations=10 ** 9)
