"""Each checker accepts a right answer computed independently here and
rejects typical wrong answers with a specific explanation."""
import math

import numpy as np
import pytest

import motionlab as ml


def test_01_1_fk():
    x = 100 + 60 * math.cos(math.pi / 3) + 60 * math.cos(0.0)
    y = 60 * math.sin(math.pi / 3)
    assert ml.exercises.check("01.1", (x, y)).correct
    fb = ml.exercises.check("01.1", (x - 100, y))
    assert not fb.correct and "base" in fb.message
    fb = ml.exercises.check("01.1", (100 + 30 + 60 * math.cos(-math.pi / 3), y + 60 * math.sin(-math.pi / 3)))
    assert not fb.correct and "q1 + q2" in fb.message


def test_01_2_singular_angles():
    assert ml.exercises.check("01.2", [0.0, math.pi]).correct
    assert ml.exercises.check("01.2", [2 * math.pi, -math.pi]).correct   # same angles mod 2 pi
    assert not ml.exercises.check("01.2", [math.pi / 2, 3 * math.pi / 2]).correct
    assert not ml.exercises.check("01.2", [0.0]).correct


def test_01_3_both_branches():
    L1, L2, x, y = 1.0, 0.5, 1.2, 0.4
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)   # law of cosines, independent of the core
    sols = []
    for q2 in (-math.acos(c2), math.acos(c2)):
        q1 = math.atan2(y, x) - math.atan2(L2 * math.sin(q2), L1 + L2 * math.cos(q2))
        sols.append([q1, q2])
    assert ml.exercises.check("01.3", sols).correct
    assert not ml.exercises.check("01.3", sols[::-1]).correct
    assert not ml.exercises.check("01.3", [sols[0], sols[0]]).correct
    assert not ml.exercises.check("01.3", [[0, 0], [0, 0]]).correct


def test_01_4_node_spacing():
    # v0 = v2 = 0, equal spacing: C2 via velocity v1 = 3 (p2 - p0) / (4 ts); the velocity
    # peak is checked numerically on a dense grid of the two cubics built here.
    def max_speed(ts):
        p0, p1, p2 = 0.0, 1.0, 1.5
        v1 = 3 * (p2 - p0) / (4 * ts)
        t = np.linspace(0, ts, 20001)
        peak = 0.0
        for a, b, va, vb in ((p0, p1, 0.0, v1), (p1, p2, v1, 0.0)):
            # Hermite cubic velocity on [0, ts]
            s = t / ts
            dh00, dh10, dh01, dh11 = 6 * s**2 - 6 * s, 3 * s**2 - 4 * s + 1, -6 * s**2 + 6 * s, 3 * s**2 - 2 * s
            v = (dh00 * a + dh01 * b) / ts + dh10 * va + dh11 * vb
            peak = max(peak, np.abs(v).max())
        return peak

    ts_min = max_speed(1.0) / 2.0
    assert ml.exercises.check("01.4", ts_min).correct
    assert not ml.exercises.check("01.4", 0.9 * ts_min).correct
    assert not ml.exercises.check("01.4", 1.5 * ts_min).correct


def test_01_5_trap():
    assert ml.exercises.check("01.5", (50.0, 50.0)).correct
    fb = ml.exercises.check("01.5", (30.0, 80.0))
    assert not fb.correct and "reached" in fb.message


def test_unknown_exercise_and_bad_answer():
    with pytest.raises(ValueError, match="exercise"):
        ml.exercises.check("99.9", 1)
    fb = ml.exercises.check("01.1", "not a number")
    assert not fb.correct and "could not read" in fb.message
    assert len(ml.exercises.list_exercises("01")) == 8


@pytest.mark.parametrize("key", [f"01.{i}" for i in range(1, 9)])
def test_placeholder_answer_is_feedback_not_an_error(key):
    # The lesson's answer cells hold None until the student fills them in.
    fb = ml.exercises.check(key, None)
    assert not fb.correct and "could not read" in fb.message
    fb = ml.exercises.check(key, float("nan"))
    assert not fb.correct


def _shortest_cubic_time(D, vmax, amax, jmax):
    # Bisection on T with the derivatives of the rest-to-rest cubic sampled
    # densely (numpy polynomials), independent of the checker's closed forms.
    s = np.linspace(0.0, 1.0, 4001)
    shape = np.polynomial.Polynomial([0.0, 0.0, 3.0, -2.0]) * D

    def feasible(T):
        peaks = [np.abs(shape.deriv(k)(s)).max() / T**k for k in (1, 2, 3)]
        return all(p <= lim for p, lim in zip(peaks, (vmax, amax, jmax)))

    lo, hi = 1e-3, 100.0
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if feasible(mid) else (mid, hi)
    return hi


def test_01_6_time_optimal_cubic():
    T = _shortest_cubic_time(1.5, 2.0, 1.0, 5.0)
    fb = ml.exercises.check("01.6", T)
    assert fb.correct and "acceleration" in fb.message
    fb = ml.exercises.check("01.6", 1.5 * 1.5 / 2.0)          # the velocity bound alone
    assert not fb.correct and "velocity limit exactly" in fb.message
    fb = ml.exercises.check("01.6", (12 * 1.5 / 5.0) ** (1 / 3))   # the jerk bound alone
    assert not fb.correct and "jerk limit exactly" in fb.message
    assert "too short" in ml.exercises.check("01.6", 0.8 * T).message
    assert "not the shortest" in ml.exercises.check("01.6", 1.3 * T).message
    # the library's optimiser agrees on this one-segment case
    r = ml.time_optimal_spline([0.0, 1.5], v_max=2.0, a_max=1.0, j_max=5.0)
    assert abs(r.total_time - T) < 1e-4 * T


def test_01_7_attractive_force():
    zeta, d, goal = 1.0, 20.0, np.array([100.0, 100.0])

    def U(x):   # the attractive potential written out here
        rho = np.linalg.norm(x - goal)
        return 0.5 * zeta * rho**2 if rho <= d else d * zeta * rho - 0.5 * zeta * d**2

    h, x = 1e-5, np.zeros(2)
    F = -np.array([(U(x + h * e) - U(x - h * e)) / (2 * h) for e in np.eye(2)])
    assert ml.exercises.check("01.7", F).correct
    fb = ml.exercises.check("01.7", -F)
    assert not fb.correct and "sign" in fb.message
    fb = ml.exercises.check("01.7", (100.0, 100.0))
    assert not fb.correct and "parabolic" in fb.message
    fb = ml.exercises.check("01.7", F / np.linalg.norm(F))
    assert not fb.correct and "unit vector" in fb.message
    assert not ml.exercises.check("01.7", (0.0, 0.0)).correct


def test_01_8_error_exponent():
    # measured independently: a two-link arm, one undamped Newton step towards
    # a target h away along a fixed direction; the error's log-log slope is 2
    L1 = L2 = 1.0

    def fk(q):
        return np.array([L1 * math.cos(q[0]) + L2 * math.cos(q[0] + q[1]),
                         L1 * math.sin(q[0]) + L2 * math.sin(q[0] + q[1])])

    def jac(q):
        s1, c1 = math.sin(q[0]), math.cos(q[0])
        s12, c12 = math.sin(q[0] + q[1]), math.cos(q[0] + q[1])
        return np.array([[-L1 * s1 - L2 * s12, -L2 * s12], [L1 * c1 + L2 * c12, L2 * c12]])

    q = np.array([0.4, 1.1])
    hs = np.array([1e-3, 1e-2])
    errs = []
    for h in hs:
        target = fk(q) + h * np.array([0.6, 0.8])
        q1 = q + np.linalg.solve(jac(q), target - fk(q))
        errs.append(np.linalg.norm(fk(q1) - target))
    p = np.log(errs[1] / errs[0]) / np.log(hs[1] / hs[0])
    assert abs(p - 2) < 0.05
    assert ml.exercises.check("01.8", p).correct
    fb = ml.exercises.check("01.8", 1)
    assert not fb.correct and "one order higher" in fb.message
    assert not ml.exercises.check("01.8", 3).correct
