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
    assert len(ml.exercises.list_exercises("01")) == 5
