"""IK through the Python bindings: round trips, statuses, limits, the
textbook one-step update, half-angle branches and boundaries, validation."""
import math

import numpy as np
import pytest

import motionlab as ml


def wrap(a):
    return np.remainder(np.asarray(a) + np.pi, 2 * np.pi) - np.pi


def test_status_enum_names():
    names = {s.name for s in (ml.IKStatus.converged, ml.IKStatus.max_iterations,
                              ml.IKStatus.unreachable, ml.IKStatus.singular)}
    assert names == {"converged", "max_iterations", "unreachable", "singular"}


@pytest.mark.parametrize("n", [2, 3, 7])
def test_round_trip_random_targets(n):
    rng = np.random.default_rng(100 + n)
    done = 0
    while done < 40:
        arm = ml.PlanarArm(rng.uniform(0.3, 2.0, n), base=rng.uniform(-2, 2, 2),
                           base_angle=rng.uniform(-3, 3))
        target = arm.end_effector(rng.uniform(-np.pi, np.pi, n))
        d = np.linalg.norm(target - arm.base)
        width = arm.reach - arm.inner_reach
        if d > arm.reach - 0.05 * width or d < arm.inner_reach + 0.05 * width:
            continue
        done += 1
        r = ml.ik_jacobian(arm, target, rng.uniform(-np.pi, np.pi, n))
        assert r.status == ml.IKStatus.converged
        assert r.status.name == "converged"
        assert np.linalg.norm(arm.end_effector(r.q) - target) <= 1e-10
        assert r.error == pytest.approx(np.linalg.norm(arm.end_effector(r.q) - target), abs=1e-15)
        assert r.q.shape == (n,)
        assert not r.limited


def test_result_repr_and_readonly():
    arm = ml.PlanarArm([1.0, 1.0])
    r = ml.ik_jacobian(arm, (1.0, 1.0), (0.3, 0.3))
    assert repr(r).startswith("IKResult(status=converged")
    with pytest.raises(AttributeError):
        r.error = 1.0


def test_unreachable_outside_and_inside():
    arm = ml.PlanarArm([1.0, 1.0, 1.0], base=(0.5, -1.0))
    r = ml.ik_jacobian(arm, (0.5 + 5.0, -1.0), (0.4, 0.3, 0.2))
    assert r.status.name == "unreachable"
    assert r.error == pytest.approx(2.0, abs=1e-6)
    np.testing.assert_allclose(arm.end_effector(r.q), (3.5, -1.0), atol=1e-3)
    # loose tolerance still never reports converged beyond reach
    r = ml.ik_jacobian(arm, (0.5 + 3.001, -1.0), (0.4, 0.3, 0.2), tol=0.1)
    assert r.status.name == "unreachable" and r.error < 0.1
    # inside the hole of a (3, 1) arm: folded, pointing at the target
    arm2 = ml.PlanarArm([3.0, 1.0])
    r = ml.ik_jacobian(arm2, (0.0, 0.5), (0.3, 0.4))
    assert r.status.name == "unreachable"
    assert r.error == pytest.approx(1.5, abs=1e-6)
    np.testing.assert_allclose(arm2.end_effector(r.q), (0.0, 2.0), atol=1e-3)


def test_singular_stretched_start():
    arm = ml.PlanarArm([1.0, 1.0])
    # fixed damping iterates from q0 as given: J^T e = 0, no update exists
    r = ml.ik_jacobian(arm, (1.5, 0.0), (0.0, 0.0), damping=0.0)
    assert r.status.name == "singular"
    assert r.error == pytest.approx(0.5)
    assert ml.ik_jacobian(arm, (1.5, 0.0), (0.3, -0.5)).status.name == "converged"
    # adaptive (default): the stretched start is reshaped into the curl at the
    # target's distance, here the closed-form two-link solution
    r = ml.ik_jacobian(arm, (1.5, 0.0), (0.0, 0.0))
    assert r.status.name == "converged"
    assert abs(r.q[1]) == pytest.approx(math.acos((1.5 ** 2 - 2.0) / 2.0), abs=1e-9)
    np.testing.assert_allclose(arm.end_effector(r.q), (1.5, 0.0), atol=1e-10)


def _seven_link_targets(seed, m):
    rng = np.random.default_rng(seed)
    arm = ml.PlanarArm(rng.uniform(0.5, 1.5, 7), base=(0.1, -0.2), base_angle=0.3)
    return arm, [arm.end_effector(q) for q in rng.uniform(-np.pi, np.pi, (m, 7))]


@pytest.mark.parametrize("seed", [1, 2])
def test_singular_start_converges_like_a_generic_start(seed):
    # 200 reachable targets each: from the stretched start q0 = 0 the solver
    # converges on (nearly) the same targets as from q0 = 0.3 per joint.
    arm, targets = _seven_link_targets(seed, 200)
    ok = {}
    for name, q0 in (("zero", np.zeros(7)), ("generic", np.full(7, 0.3))):
        n_ok = 0
        for t in targets:
            r = ml.ik_jacobian(arm, t, q0)
            if r.status.name == "converged":
                assert np.linalg.norm(arm.end_effector(r.q) - t) <= 1e-10
                n_ok += 1
        ok[name] = n_ok
    assert ok["zero"] >= 190 and ok["generic"] >= 190
    assert abs(ok["zero"] - ok["generic"]) <= 3


def test_joint_limits():
    arm = ml.PlanarArm([1.0, 1.0])
    r_target = math.sqrt(2 + 2 * math.cos(1.0))
    r = ml.ik_jacobian(arm, (r_target, 0.0), (0.2, 0.3), lower=[-np.inf, -0.5], upper=[np.inf, 0.5])
    assert r.limited
    assert r.status.name == "joint_limit"      # the limit, not the budget, stops it
    assert r.iterations < 200
    assert abs(r.q[1]) == 0.5
    assert r.error == pytest.approx(math.sqrt(2 + 2 * math.cos(0.5)) - r_target, abs=1e-6)
    # a solution inside the limits is found and respected
    r = ml.ik_jacobian(arm, arm.end_effector([0.4, 0.8]), (0.0, 0.2), lower=[-1, 0.1], upper=[1, 1.5])
    assert r.status.name == "converged"
    assert -1 <= r.q[0] <= 1 and 0.1 <= r.q[1] <= 1.5


def test_one_undamped_step_is_textbook_update():
    L1, L2 = 1.2, 0.9
    arm = ml.PlanarArm([L1, L2])
    q0 = np.array([0.4, 0.9])
    target = np.array([0.6, 1.4])
    J = np.array([[-L1 * math.sin(q0[0]) - L2 * math.sin(q0.sum()), -L2 * math.sin(q0.sum())],
                  [L1 * math.cos(q0[0]) + L2 * math.cos(q0.sum()), L2 * math.cos(q0.sum())]])
    e = target - np.array([L1 * math.cos(q0[0]) + L2 * math.cos(q0.sum()),
                           L1 * math.sin(q0[0]) + L2 * math.sin(q0.sum())])
    expected = q0 + np.linalg.solve(J, e)
    r = ml.ik_jacobian(arm, target, q0, damping=0.0, max_iterations=1)
    assert r.iterations == 1
    np.testing.assert_allclose(r.q, expected, atol=1e-12)
    lam = 0.25
    expected_damped = q0 + J.T @ np.linalg.solve(J @ J.T + lam**2 * np.eye(2), e)
    r = ml.ik_jacobian(arm, target, q0, damping=lam, max_iterations=1)
    np.testing.assert_allclose(r.q, expected_damped, atol=1e-12)


@pytest.mark.parametrize("kwargs, fragment", [
    (dict(tol=0.0), "tol"),
    (dict(tol=-1.0), "tol"),
    (dict(tol=float("nan")), "tol"),
    (dict(max_iterations=0), "max_iterations"),
    (dict(damping=-1.0), "damping"),
    (dict(lower=[0.0]), "lower"),
    (dict(lower=[0.0, float("nan")]), "lower"),
    (dict(upper=[0.0, 1.0, 2.0]), "upper"),
    (dict(lower=[0.0, 1.0], upper=[1.0, 0.5]), "lower"),
])
def test_ik_jacobian_invalid_options(kwargs, fragment):
    arm = ml.PlanarArm([1.0, 1.0])
    with pytest.raises(ValueError, match=fragment):
        ml.ik_jacobian(arm, (1.0, 0.5), (0.1, 0.2), **kwargs)


def test_ik_jacobian_invalid_target_and_q0():
    arm = ml.PlanarArm([1.0, 1.0])
    with pytest.raises(ValueError, match="target"):
        ml.ik_jacobian(arm, (float("nan"), 0.5), (0.1, 0.2))
    with pytest.raises(ValueError, match="target"):
        ml.ik_jacobian(arm, (1.0, 0.5, 0.0), (0.1, 0.2))
    with pytest.raises(ValueError, match="q0"):
        ml.ik_jacobian(arm, (1.0, 0.5), (0.1,))
    with pytest.raises(ValueError, match="q0"):
        ml.ik_jacobian(arm, (1.0, 0.5), (0.1, float("inf")))


def test_halfangle_single_round_trip_and_labels():
    L1, L2 = 60.0, 45.0
    base = np.array([100.0, 0.0])
    rng = np.random.default_rng(9)
    arm = ml.PlanarArm([L1, L2], base=base)
    for _ in range(50):
        r = rng.uniform(L1 - L2, L1 + L2)
        a = rng.uniform(-0.45 * np.pi, 0.45 * np.pi)  # target to the right of the base
        t = base + r * np.array([math.cos(a), math.sin(a)])
        s = ml.ik_halfangle(L1, L2, t, base=base)
        assert s.reachable is True
        assert s.elbow_up.shape == (2,)
        assert s.elbow_up[1] < 0 < s.elbow_down[1]
        np.testing.assert_allclose(arm.end_effector(s.elbow_up), t, atol=1e-11)
        np.testing.assert_allclose(arm.end_effector(s.elbow_down), t, atol=1e-11)
        # elbow above the base-target line for elbow up
        elbow_up = arm.fk(s.elbow_up)[1] - base
        d = t - base
        assert d[0] * elbow_up[1] - d[1] * elbow_up[0] > 0


def test_halfangle_batch_boundaries_and_unreachable():
    L1, L2 = 1.5, 1.0
    T = np.array([[2.5, 0.0], [0.0, 0.5], [0.0, 2.5], [3.0, 0.0], [0.1, 0.1], [1.0, 1.0]])
    s = ml.ik_halfangle(L1, L2, T, base=(0.0, 0.0), base_angle=0.0)
    assert s.elbow_up.shape == (6, 2) and s.reachable.dtype == bool
    assert s.reachable.tolist() == [True, True, True, False, False, True]
    assert s.elbow_up[0, 1] == 0.0 and s.elbow_down[0, 1] == 0.0
    assert s.elbow_up[1, 1] == -math.pi and s.elbow_down[1, 1] == math.pi
    assert np.isnan(s.elbow_up[3]).all() and np.isnan(s.elbow_down[4]).all()
    # the textbook formulas with numpy's arctan2
    x, y = 1.0, 1.0
    r2 = x * x + y * y
    q2 = 2 * math.atan2(math.sqrt((L1 + L2) ** 2 - r2), math.sqrt(r2 - (L1 - L2) ** 2))
    q1 = math.atan2(y, x) - math.atan2(L2 * math.sin(q2), L1 + L2 * math.cos(q2))
    np.testing.assert_allclose(s.elbow_down[5], (q1, q2), atol=1e-13)
    # at the base with equal links: q1 = 0, q2 = +-pi
    b = ml.ik_halfangle(1.0, 1.0, (2.0, 3.0), base=(2.0, 3.0), base_angle=0.7)
    assert b.reachable and b.elbow_down.tolist() == [0.0, math.pi]
    assert "HalfAngleIK(" in repr(b)


def test_halfangle_agrees_with_jacobian():
    arm = ml.PlanarArm([1.4, 0.9], base=(0.5, 0.5), base_angle=0.2)
    s = ml.ik_halfangle(1.4, 0.9, (1.8, 1.2), base=(0.5, 0.5), base_angle=0.2)
    r = ml.ik_jacobian(arm, (1.8, 1.2), s.elbow_up + 0.1)
    assert r.status.name == "converged"
    np.testing.assert_allclose(wrap(r.q - s.elbow_up), 0.0, atol=1e-8)


@pytest.mark.parametrize("args, fragment", [
    ((0.0, 1.0, (1.0, 0.0)), "L1"),
    ((-1.0, 1.0, (1.0, 0.0)), "L1"),
    ((1.0, float("nan"), (1.0, 0.0)), "L2"),
    ((1.0, 1.0, (float("nan"), 0.0)), "targets"),
    ((1.0, 1.0, [[1.0, 2.0, 3.0]]), "targets"),
    ((1.0, 1.0, (1.0, 2.0, 3.0)), "targets"),
])
def test_halfangle_invalid(args, fragment):
    with pytest.raises(ValueError, match=fragment):
        ml.ik_halfangle(*args)


def test_halfangle_invalid_base():
    with pytest.raises(ValueError, match="base"):
        ml.ik_halfangle(1.0, 1.0, (1.0, 0.0), base=(float("inf"), 0.0))
    with pytest.raises(ValueError, match="base_angle"):
        ml.ik_halfangle(1.0, 1.0, (1.0, 0.0), base_angle=float("nan"))


def test_overflowing_sizes_are_rejected_not_crashing():
    # Regression: (L1 + L2)^2 = inf once made the half-angle kernel index its
    # arctangent table with NaN (a segfault); now it is an argument error.
    with pytest.raises(ValueError, match="^L1"):
        ml.ik_halfangle(1e308, 1.0, [1.0, 1.0])
    with pytest.raises(ValueError, match="^base"):
        ml.ik_halfangle(1.0, 1.0, [1.0, 1.0], base=(1e200, 0.0))
    with pytest.raises(ValueError, match="^lengths"):
        ml.PlanarArm([1e200, 1e200])
    with pytest.raises(ValueError, match="^base"):
        ml.PlanarArm([1.0], base=(1e200, 1e200))
    # huge but finite targets are simply unreachable
    s = ml.ik_halfangle(1.0, 1.0, [[1e200, 1e200], [1.0, 1.0]])
    assert s.reachable.tolist() == [False, True]


def _halfangle_targets(m, seed=3):
    rng = np.random.default_rng(seed)
    # a few beyond reach or inside the hole, the rest inside the annulus
    r = rng.uniform(0.2, 2.8, m)
    a = rng.uniform(-np.pi, np.pi, m)
    return np.c_[0.5 + r * np.cos(a), -0.2 + r * np.sin(a)]


def test_halfangle_out_matches_allocating_form():
    T = _halfangle_targets(501)
    kw = dict(base=(0.5, -0.2), base_angle=0.4)
    ref = ml.ik_halfangle(1.5, 1.0, T, **kw)
    assert 0 < ref.reachable.sum() < len(T)
    buf = (np.full((501, 2), 7.0), np.full((501, 2), 7.0), np.zeros(501, dtype=bool))
    res = ml.ik_halfangle(1.5, 1.0, T, **kw, out=buf)
    assert res.elbow_up is buf[0] and res.elbow_down is buf[1] and res.reachable is buf[2]
    # bitwise the same, NaN where unreachable included
    assert np.array_equal(buf[0], ref.elbow_up, equal_nan=True)
    assert np.array_equal(buf[1], ref.elbow_down, equal_nan=True)
    assert np.array_equal(buf[2], ref.reachable)
    # and each row equals the single-target form
    for i in (0, 17, 250, 500):
        s = ml.ik_halfangle(1.5, 1.0, T[i], **kw)
        assert s.reachable == bool(buf[2][i])
        assert np.array_equal(s.elbow_up, buf[0][i], equal_nan=True)
    # reuse of the same buffers for other targets, and in place over targets
    T2 = _halfangle_targets(501, seed=4)
    ml.ik_halfangle(1.5, 1.0, T2, **kw, out=buf)
    ref2 = ml.ik_halfangle(1.5, 1.0, T2, **kw)
    assert np.array_equal(buf[1], ref2.elbow_down, equal_nan=True)
    T3 = T2.copy()
    ml.ik_halfangle(1.5, 1.0, T3, **kw, out=(T3, buf[1], buf[2]))
    assert np.array_equal(T3, ref2.elbow_up, equal_nan=True)
    # the allocating batch on a non-contiguous, float32 and int input
    assert np.array_equal(ml.ik_halfangle(1.5, 1.0, np.asfortranarray(T), **kw).elbow_up,
                          ref.elbow_up, equal_nan=True)
    assert ml.ik_halfangle(1.0, 1.0, np.array([[1, 1]], dtype=np.int32)).reachable.tolist() == [True]
    # empty batch
    e = ml.ik_halfangle(1.0, 1.0, np.empty((0, 2)), out=(np.empty((0, 2)), np.empty((0, 2)),
                                                          np.empty(0, bool)))
    assert e.elbow_up.shape == (0, 2)


def _bufs(m=4):
    return [np.empty((m, 2)), np.empty((m, 2)), np.empty(m, dtype=bool)]


@pytest.mark.parametrize("make, fragment", [
    (lambda: "abc", r"^out: expected a tuple"),
    (lambda: _bufs()[:2], r"^out: expected 3 arrays"),
    (lambda: [[[0.0, 0.0]] * 4] + _bufs()[1:], r"^out\[0\] \(elbow_up\): expected a numpy array"),
    (lambda: [np.empty((4, 2), np.float32)] + _bufs()[1:], r"^out\[0\] \(elbow_up\): dtype must be float64"),
    (lambda: _bufs()[:2] + [np.empty(4)], r"^out\[2\] \(reachable\): dtype must be bool"),
    (lambda: [np.empty((5, 2))] + _bufs()[1:], r"^out\[0\] \(elbow_up\): expected shape \(4, 2\)"),
    (lambda: _bufs()[:1] + [np.empty((4, 3))] + _bufs()[2:], r"^out\[1\] \(elbow_down\): expected shape"),
    (lambda: _bufs()[:2] + [np.empty((4, 1), bool)], r"^out\[2\] \(reachable\): expected shape \(4,\)"),
    (lambda: [np.empty((2, 4)).T] + _bufs()[1:], r"^out\[0\] \(elbow_up\): must be C-contiguous"),
    (lambda: [np.empty((4, 4))[:, ::2]] + _bufs()[1:], r"^out\[0\] \(elbow_up\): must be C-contiguous"),
    (lambda: [_ro(np.empty((4, 2)))] + _bufs()[1:], r"^out\[0\] \(elbow_up\): must be writeable"),
    (lambda: _same(), r"^out: elbow_up, elbow_down and reachable must not share memory"),
])
def test_halfangle_bad_out_names_out(make, fragment):
    T = _halfangle_targets(4)
    with pytest.raises(ValueError, match=fragment):
        ml.ik_halfangle(1.5, 1.0, T, out=make())


def _ro(a):
    a.flags.writeable = False
    return a


def _same():
    a = np.empty((4, 2))
    return [a, a, np.empty(4, bool)]


def test_halfangle_out_other_misuse():
    T = _halfangle_targets(4)
    with pytest.raises(ValueError, match="^out: only for a batch"):
        ml.ik_halfangle(1.0, 1.0, (1.0, 0.5), out=_bufs(1))
    big = np.empty((5, 2))
    with pytest.raises(ValueError, match="^out: the output arrays may not partly overlap targets"):
        ml.ik_halfangle(1.0, 1.0, big[:4], out=(big[1:], np.empty((4, 2)), np.empty(4, bool)))
    # a bad target is still reported as targets, and out is left untouched
    bufs = _bufs()
    bufs[0][:] = 5.0
    T[2, 0] = np.nan
    with pytest.raises(ValueError, match="^targets"):
        ml.ik_halfangle(1.0, 1.0, T, out=bufs)
    assert (bufs[0] == 5.0).all()


def test_halfangle_takes_a_two_link_arm_like_ik_jacobian():
    # Issue 20: the arm form uses the arm's lengths, base and base angle.
    arm = ml.PlanarArm([1.0, 0.5], base=(1.0, 2.0), base_angle=0.3)
    targets = np.array([[1.8, 2.6], [1.2, 3.1], [9.0, 9.0]])
    a = ml.ik_halfangle(arm, targets)
    b = ml.ik_halfangle(1.0, 0.5, targets, base=(1.0, 2.0), base_angle=0.3)
    assert np.array_equal(a.elbow_up, b.elbow_up, equal_nan=True)
    assert np.array_equal(a.elbow_down, b.elbow_down, equal_nan=True)
    assert a.reachable.tolist() == [True, True, False]
    for q in (a.elbow_up[0], a.elbow_down[0]):       # both put the tip on the target
        assert np.allclose(arm.end_effector(q), targets[0], atol=1e-12)
    one = ml.ik_halfangle(arm, targets[0])
    assert np.array_equal(one.elbow_up, a.elbow_up[0])


def test_halfangle_arm_form_errors_name_the_argument():
    with pytest.raises(ValueError, match=r"^arm: the half-angle IK is for a two-link arm \(this one has 3 links\)"):
        ml.ik_halfangle(ml.PlanarArm([1.0, 1.0, 1.0]), (1.0, 1.0))
    with pytest.raises(ValueError, match="^targets"):
        ml.ik_halfangle(ml.PlanarArm([1.0, 1.0]), [[1.0, 2.0, 3.0]])
    # A wrong first argument gets the named error of the lengths form, never
    # pybind's list of signatures.
    with pytest.raises((TypeError, ValueError), match="^L1") as e:
        ml.ik_halfangle("arm", (1.0, 1.0), (1.0, 1.0))
    assert "overload" not in str(e.value)


def test_reshape_singular_start_is_an_option():
    # A stretched start with the error along the arm: J^T e = 0. Reshaped, the
    # start is the two-link solution itself (cos q2 = (d^2 - 2 L^2) / (2 L^2)
    # for d = 80, L = 60); without it the iteration cannot move and the error
    # stays |220 - 180| = 40.
    arm = ml.PlanarArm([60.0, 60.0], base=(100.0, 0.0))
    r = ml.ik_jacobian(arm, (180.0, 0.0), (0.0, 0.0))
    assert r.status.name == "converged" and r.iterations == 0
    assert abs(r.q[1]) == pytest.approx(np.arccos((80.0**2 - 2 * 60.0**2) / (2 * 60.0**2)), abs=1e-12)
    off = ml.ik_jacobian(arm, (180.0, 0.0), (0.0, 0.0), reshape_singular_start=False)
    assert off.status.name == "singular" and off.error == pytest.approx(40.0, abs=1e-12)
    with pytest.raises(ValueError, match=r"^reshape_singular_start: expected true or false, got 2$"):
        ml.ik_jacobian(arm, (180.0, 0.0), (0.0, 0.0), reshape_singular_start=2)
