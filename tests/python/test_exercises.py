"""Each checker accepts a right answer computed independently here and
rejects typical wrong answers with a specific explanation."""
import json
import math
import re
from pathlib import Path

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
    assert not fb.correct and "could not read" in fb.message and "no answer given" in fb.message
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



# ---------------------------------------------------------------- every lesson
ROOT = Path(__file__).resolve().parents[2]
LESSONS = {p.name[:2]: p for p in sorted((ROOT / "lessons").glob("0[1-9]_*.ipynb"))}
ALL_KEYS = [k for k, _ in ml.exercises.list_exercises()]


def _notebook_keys(path):
    nb = json.loads(path.read_text())
    code = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code")
    return set(re.findall(r'exercises\.check\(\s*"(\d\d\.\d+)"', code)), nb


@pytest.mark.parametrize("lesson", ["01", "02", "03", "04", "05"])
def test_lesson_has_exercises_and_notebook_matches_registry(lesson):
    keys = {k for k, _ in ml.exercises.list_exercises(lesson + ".")}
    assert len(keys) >= 3
    used, nb = _notebook_keys(LESSONS[lesson])
    assert used == keys, f"lesson {lesson}: only in notebook {used - keys}, only in registry {keys - used}"
    if lesson != "01":   # lesson 01 prints the task; the others carry it in a markdown cell
        text = " ".join(" ".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown").split())
        for k in keys:
            assert " ".join(ml.exercises.task(k).split()) in text, f"task of {k} not in lesson {lesson}"
        ids = [c.get("id") for c in nb["cells"]]
        assert all(ids) and len(set(ids)) == len(ids)


MALFORMED = [None, float("nan"), "some text", [1.0, 2.0, 3.0, 4.0, 5.0], [[1.0, float("inf")]], {"a": 1}, [[1, 2], [3]]]


@pytest.mark.parametrize("key", ALL_KEYS)
@pytest.mark.parametrize("bad", MALFORMED, ids=["none", "nan", "text", "shape5", "inf", "dict", "ragged"])
def test_malformed_answer_is_feedback_naming_the_expected(key, bad):
    fb = ml.exercises.check(key, bad)
    assert isinstance(fb, ml.exercises.Feedback) and not fb.correct
    assert "expected" in fb.message.lower(), fb.message


@pytest.mark.parametrize("key", [k for k in ALL_KEYS if not k.startswith("01.")])
def test_checkers_are_fast(key):
    import time
    t0 = time.perf_counter()
    ml.exercises.check(key, 1.0)
    assert time.perf_counter() - t0 < 1.0


def _hint(key, answer, words):
    fb = ml.exercises.check(key, answer)
    assert not fb.correct and words in fb.message, fb.message


# ---------------------------------------------------------------- lesson 02
def _seg_dist(p, a, b):
    p, a, b = map(np.asarray, (p, a, b))
    t = np.clip((p - a) @ (b - a) / ((b - a) @ (b - a)), 0, 1)
    return float(np.linalg.norm(p - a - t * (b - a)))


def _Po(D, s=2.0, r=0.3, beta=2.0, m=10.0):   # the piecewise formula of lesson 2, written out here
    return 0.0 if D >= s else beta * (s - D) if D >= r else beta * (s - r) + m * (r - D)


def test_02_1_gradient_length():
    p, a, b = np.array([6.5, 4.8]), [3.0, 7.0], [7.0, 3.0]
    h = 1e-6
    g = [(_Po(_seg_dist(p + h * e, a, b)) - _Po(_seg_dist(p - h * e, a, b))) / (2 * h) for e in np.eye(2)]
    assert ml.exercises.check("02.1", np.linalg.norm(g)).correct
    _hint("02.1", _Po(_seg_dist(p, a, b)), "value P_o")
    _hint("02.1", 10.0, "contact distance")
    u = (p - [10, 10]) / np.linalg.norm(p - [10, 10])
    _hint("02.1", np.linalg.norm(np.asarray(g) + u), "attraction included")


def test_02_2_contact_value():
    assert ml.exercises.check("02.2", _Po(0.15)).correct
    _hint("02.2", 10.0 * 0.15, "starts from the value")
    _hint("02.2", 2.0 * (2.0 - 0.15), "gentle piece")


def test_02_3_fitness_maxima_are_ik():
    # law of cosines, independent of the core; checked against the fitness space's maxima
    x, y = 1.7, 0.5
    c2 = (x * x + y * y - 2) / 2
    sols = [[math.atan2(y, x) - math.atan2(math.sin(q2), 1 + math.cos(q2)), q2]
            for q2 in (math.acos(c2), -math.acos(c2))]
    assert ml.exercises.check("02.3", sols).correct
    assert ml.exercises.check("02.3", sols[::-1]).correct
    assert ml.exercises.check("02.3", np.array(sols) + [2 * math.pi, 0]).correct   # angles modulo 2 pi
    _hint("02.3", np.degrees(sols), "degrees")
    _hint("02.3", [[q1, q1 + q2] for q1, q2 in sols], "absolute direction")
    _hint("02.3", [sols[0], sols[0]], "same pose")
    sc = ml.scenarios.p000.cspace2()
    fs = ml.fitness_space(sc["arm"], sc["field"], sc["goal"], resolution=64, samples_per_link=8)
    top = np.array([m[:2] for m in fs.maxima[:2]])
    for q in sols:   # each IK pose is within a cell or two of a maximum
        d = np.abs(np.remainder(top - q + np.pi, 2 * np.pi) - np.pi).max(axis=1).min()
        assert d < 2.5 * 2 * np.pi / 64


def test_02_4_sampling_bound():
    assert ml.exercises.check("02.4", 40 / (2 * 15)).correct
    _hint("02.4", 40 / 15, "whole spacing")
    _hint("02.4", 40 / 32, "S - 1 gaps")
    # the bound holds for the sampled C-space potential of section 3 (one obstacle, exact = 0 samples)
    sc = ml.scenarios.p000.cspace2()
    exact = ml.cspace_potential(sc["arm"], sc["field"], resolution=48, samples_per_link=0)
    approx = ml.cspace_potential(sc["arm"], sc["field"], resolution=48, samples_per_link=16)
    assert (exact - approx).min() > -1e-9                      # sampling only underestimates
    assert (exact - approx).max() <= 2 * 40 / (2 * 15) + 1e-9  # two links, each short by at most the bound


def test_02_5_cells():
    assert ml.exercises.check("02.5", 2 ** 42).correct         # 64^7 = 2^42
    _hint("02.5", 448, "adds the axes")
    _hint("02.5", 7.0 ** 64, "swapped")


# ---------------------------------------------------------------- lesson 03
def test_03_1_decode():
    u = 0b0111
    right = -u * math.radians(3.0) / 15
    assert ml.exercises.check("03.1", right).correct
    _hint("03.1", -1.4, "degrees")
    _hint("03.1", -right, "wrong sign")
    _hint("03.1", -14 * math.radians(3.0) / 15, "backwards")


def test_03_2_exhaustive_count():
    assert ml.exercises.check("03.2", len(range(-15, 16)) ** 7).correct
    _hint("03.2", 2 ** 35, "+0 and -0")
    _hint("03.2", 7 * 31, "multiply")


def test_03_3_fitness():
    q, L, goal = np.array([0.3, 0.6, 0.9]), 0.7, np.array([1.9, -0.5])
    ang = np.cumsum(q)
    tip = L * np.array([np.cos(ang).sum(), np.sin(ang).sum()])
    e, R = np.linalg.norm(tip - goal), np.linalg.norm(tip)
    f = 1 / (1 + e + 0.05 * (1 - R / (3 * L)))
    assert ml.exercises.check("03.3", f).correct
    _hint("03.3", 1 / f, "cost")
    _hint("03.3", 1 / (1 + e), "extension term")


def test_03_4_distal_propagation():
    c, kappa = [0.2, 0.0, 0.8], 0.5
    total = [sum(kappa ** (j - i) * c[j] for j in range(i, 3)) for i in range(3)]
    assert ml.exercises.check("03.4", total).correct
    towards_tip = [sum(kappa ** (i - j) * c[j] for j in range(0, i + 1)) for i in range(3)]
    _hint("03.4", towards_tip, "towards the tip")
    _hint("03.4", np.subtract(total, c), "own correction")
    # the planner's correction obeys the same rule: kappa = 0.5 against its own (kappa = 0) corrections
    case = ml.scenarios.p000.case("3dof", "static", "II")
    args = (case.cell.arm_a, np.asarray(case.start_a) + 0.3, case.goal_a, 1.0, case.cell.arm_b, case.start_b)
    own, _ = ml.fugatp_correction(*args, kappa=0.0)
    prop, _ = ml.fugatp_correction(*args, kappa=0.5)
    n = len(own)
    want = [sum(0.5 ** (j - i) * own[j] for j in range(i, n)) for i in range(n)]
    np.testing.assert_allclose(prop, want, atol=1e-12)


# ---------------------------------------------------------------- lesson 04
def test_04_1_grid_path():
    dx, dy = 5, 2
    octile = (max(dx, dy) - min(dx, dy) + math.sqrt(2) * min(dx, dy)) * 0.1
    assert ml.exercises.check("04.1", octile).correct
    _hint("04.1", math.hypot(0.5, 0.2), "straight line")
    _hint("04.1", octile / 0.1, "in cells")


def test_04_2_mecanum_wheels():
    k, r = 0.228 + 0.158, 0.0475   # the matrix of lesson 4, section 6, written out here
    B = np.array([[1, -1, -k], [1, 1, k], [1, 1, -k], [1, -1, k]]) / r
    still = np.flatnonzero(np.abs(B @ [1.0, 1.0, 0.0]) < 1e-12)
    assert ml.exercises.check("04.2", still).correct
    assert ml.exercises.check("04.2", still[::-1].tolist()).correct
    _hint("04.2", still + 1, "counted from 1")
    _hint("04.2", [1, 2], "spin")
    assert "integer" in ml.exercises.check("04.2", [0.5, 3]).message


def test_04_3_rastrigin():
    x = np.full(10, 0.5)
    assert ml.exercises.check("04.3", 10 * 10 + np.sum(x ** 2 - 10 * np.cos(2 * np.pi * x))).correct
    _hint("04.3", np.sum(x ** 2 - 10 * np.cos(2 * np.pi * x)), "10 n")
    _hint("04.3", 100 + np.sum(x ** 2 - 10 * np.cos(np.radians(2 * np.pi * x))), "degrees")


def test_04_4_decision_variables():
    assert ml.exercises.check("04.4", 6 * 2).correct
    _hint("04.4", 6, "two numbers")
    _hint("04.4", 16, "start and the goal")
    env = ml.scenarios.p003.env("u_shape")
    assert ml.ViaPointCost(env.map, env.start, env.goal, k=6).lower.size == 12


# ---------------------------------------------------------------- lesson 05
def test_05_1_lcp():
    M, q = np.array([[2.0, 1.0], [1.0, 2.0]]), np.array([-5.0, 1.0])
    sols = []
    for S in ([], [0], [1], [0, 1]):      # enumerate the index sets by hand
        z = np.zeros(2)
        if S:
            z[S] = np.linalg.solve(M[np.ix_(S, S)], -q[S])
        w = M @ z + q
        if (z >= -1e-12).all() and (w >= -1e-12).all():
            sols.append(z)
    assert len(sols) == 1
    assert ml.exercises.check("05.1", sols[0]).correct
    _hint("05.1", np.linalg.solve(M, -q), "z2 < 0")
    _hint("05.1", M @ sols[0] + q, "that is w")


def test_05_2_murty_pivots():
    assert ml.exercises.check("05.2", 1 + 2 ** 5 - 1).correct
    _hint("05.2", 2 ** 5 - 1, "brings z0 in")
    _hint("05.2", 5, "one pivot per variable")


def test_05_3_contact_impulse():
    # the library's contact step with the exercise's numbers (wall face at x = 1)
    wall = ml.PointRobot(polygons=[[(1, -1), (2, -1), (2, 1), (1, 1)]], mass=2.0)
    s = ml.complementarity_step(wall, np.array([0.97, 0.0]), np.array([3.0, 0.0]), h=0.01, eps=0.01)
    assert ml.exercises.check("05.3", float(np.sum(s.p))).correct
    _hint("05.3", 2 * (3 - 0.03 / 0.01), "all the way to the wall")
    _hint("05.3", 3 - 0.02 / 0.01, "m times it")


def test_05_4_euler_step():
    # the largest step with no contact impulse, by bisection on the library's step
    wall = ml.PointRobot(polygons=[[(1, -1), (2, -1), (2, 1), (1, 1)]])
    q0, v0 = np.array([0.95, 0.0]), np.array([1.0, 0.0])
    lo, hi = 1e-4, 0.2
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        p = ml.complementarity_step(wall, q0, v0, h=mid, eps=0.01).p
        lo, hi = (mid, hi) if np.sum(p) <= 1e-12 else (lo, mid)
    assert ml.exercises.check("05.4", lo).correct
    _hint("05.4", 0.05, "reaches the wall")
    _hint("05.4", 0.06, "psi - eps")


def test_03_5_centre_of_sets():
    w, c = [0.2, 0.3, 0.6], [-1.0, 0.0, 1.0]
    assert ml.exercises.check("03.5", sum(a * b for a, b in zip(w, c)) / sum(w)).correct
    _hint("03.5", sum(a * b for a, b in zip(w, c)), "weighted sum")
    _hint("03.5", 1.0, "strongest rule")


def test_04_5_median_over_successful_runs():
    runs = [("reached", 14.2), ("collision", 9.8), ("reached", 13.1), ("reached", 15.6), ("collision", 8.9)]
    ok = sorted(length for status, length in runs if status == "reached")
    assert ml.exercises.check("04.5", ok[len(ok) // 2]).correct
    _hint("04.5", sorted(length for _, length in runs)[2], "colliding runs")
    _hint("04.5", sum(ok) / len(ok), "mean of the successful")


def test_each_lesson_belongs_to_the_paper_that_declares_it():
    # a lesson's exercises live in one paper package, the one whose LESSONS name the lesson
    from motionlab import papers

    declared = {lesson: p for p in papers.names() for lesson in papers.info(p).lessons}
    assert sorted(declared) == ml.exercises.lessons() == ["01", "02", "03", "04", "05"]
    for lesson, p in declared.items():
        assert ml.exercises.paper(lesson) == p
    assert (ml.exercises.paper("03"), ml.exercises.paper("04")) == ("p000", "p003")
    with pytest.raises(ValueError, match="^lesson"):
        ml.exercises.paper("00")
