"""Lesson 02 (paper 000): line-obstacle fields, C-space, the GA's fitness space.

>>> import motionlab as ml
>>> [k for k, _ in ml.exercises.list_exercises("02.")][:2], ml.exercises.paper("02")
(['02.1', '02.2'], 'p000')
"""
from __future__ import annotations

import math

import numpy as np

from ...exercises._registry import exercise, mat, num, rel_close, wrap

_MID = np.array([5.0, 5.0])                 # midpoint of the segment (3, 7)-(7, 3)
_NORMAL = np.array([1.0, 1.0]) / math.sqrt(2.0)


def _field():
    from . import scenario
    return scenario.line_field()


def _segment_distance(p, a, b):
    # nearest point of the segment a-b to p, by projection
    p, a, b = (np.asarray(v, float) for v in (p, a, b))
    t = np.clip(np.dot(p - a, b - a) / np.dot(b - a, b - a), 0.0, 1.0)
    return float(np.linalg.norm(p - (a + t * (b - a))))


@exercise("02.1",
          "The field of section 1 (ml.scenarios.p000.line_field(): the segment from (3, 7) to (7, 3), "
          "s = 2, r = 0.3, beta = 2, m = 10, goal (10, 10)). How long is the gradient of the repulsive "
          "part P_o at the point (6.5, 4.8)? Answer one number.",
          "Find D_O first (the distance to the segment) and see which piece of P_o(D_O) applies there; the "
          "chain rule gives |grad P_o| = |P_o'(D_O)|.",
          expects="one number (the length of grad P_o)")
def _ex02_1(answer):
    g = num(answer, "one number (the length of grad P_o)")
    f = _field()
    p = np.array([6.5, 4.8])
    u = (p - f.goal) / np.linalg.norm(p - f.goal)         # grad P_a, a unit vector
    grad_total = np.asarray(f.gradient(p), float)
    want = float(np.linalg.norm(grad_total - u))
    D = _segment_distance(p, [3.0, 7.0], [7.0, 3.0])
    if rel_close(g, want, 1e-3, 1e-6):
        return True, (f"|grad P_o| = {want:g}: D_O = {D:.3f} lies between r and s, where P_o falls with slope "
                      f"beta. The push is the same everywhere in that band, however close to the obstacle.")
    if rel_close(g, float(f.repulsive(p)), 1e-3, 1e-6):
        return False, ("that is the value P_o (the length of the paper's vector P_o (cos phi, sin phi)), not the "
                       "length of the gradient; the gradient's length is the slope of P_o(D_O).")
    if rel_close(g, float(np.linalg.norm(grad_total)), 1e-3, 1e-6):
        return False, ("that is |grad P|, attraction included; subtract grad P_a, the unit vector from the goal, "
                       "to keep the obstacle's part only.")
    if rel_close(g, f.m, 1e-3):
        return False, (f"m is the slope inside the contact distance r = {f.r:g}; the point is D_O = {D:.3f} "
                       f"from the segment, in the band r <= D_O < s.")
    return False, f"not {g:g}: D_O = {D:.3f} here; which piece of P_o(D_O) is that, and what is its slope?"


@exercise("02.2",
          "Same field as 02.1. What is P_o at distance D_O = r/2 = 0.15 from the segment (inside the "
          "contact zone)? Answer one number.",
          "P_o is continuous: the steep piece starts from the value the gentle piece has at r.",
          expects="one number (the value of P_o)")
def _ex02_2(answer):
    v = num(answer, "one number (the value of P_o)")
    f = _field()
    D = 0.5 * f.r
    want = float(f.repulsive(_MID + D * _NORMAL))
    if rel_close(v, want, 1e-3):
        return True, (f"P_o = beta (s - r) + m (r - D_O) = {want:g}: the contact piece continues from "
                      f"beta (s - r) = {f.beta * (f.s - f.r):g} at r with the steeper slope m.")
    if rel_close(v, f.m * (f.r - D), 1e-3):
        return False, (f"that is only the steep piece's rise m (r - D_O); it starts from the value "
                       f"beta (s - r) = {f.beta * (f.s - f.r):g} that P_o already has at r.")
    if rel_close(v, f.beta * (f.s - D), 1e-3):
        return False, ("that is the gentle piece beta (s - D_O) carried on past r; inside r the slope is m, "
                       "not beta.")
    return False, f"not {v:g}: write down the three pieces of P_o(D_O) and take the one for D_O < r."


@exercise("02.3",
          "Arm L1 = L2 = 1 at the origin, goal (1.7, 0.5) (section 4). The fitness space has its two "
          "maxima at the two IK solutions. Give both as [[q1, q2], [q1, q2]] in radians, in either order, "
          "q2 measured from link 1.",
          "Use the half-angle (or law-of-cosines) IK of lesson 1 and check each pose with the arm's fk.",
          expects="a 2x2 array [[q1, q2], [q1, q2]] in radians")
def _ex02_3(answer):
    from ... import _core

    a = mat(answer, (2, 2), "[[q1, q2], [q1, q2]] in radians")
    s = _core.ik_halfangle(1.0, 1.0, [1.7, 0.5])
    sols = np.array([s.elbow_up, s.elbow_down], float)

    def matches(cand, tol=2e-3):
        for order in ((0, 1), (1, 0)):
            if all(np.all(np.abs(wrap(cand[i] - sols[j])) < tol) for i, j in zip((0, 1), order)):
                return True
        return False

    if matches(a):
        return True, (f"the maxima sit at {np.round(sols[0], 4).tolist()} and {np.round(sols[1], 4).tolist()}: "
                      "elbow up and elbow down, mirror images about the base-goal line.")
    if matches(np.radians(a)):
        return False, "those are degrees; the C-space axes (and every motionlab angle) are in radians."
    absolute = np.c_[a[:, 0], a[:, 1] - a[:, 0]]
    if matches(absolute):
        return False, ("your second angles are the absolute direction of link 2 (q1 + q2); q2 is measured "
                       "from link 1.")
    if abs(wrap(a[0, 0] - a[1, 0])) < 1e-6 and abs(wrap(a[0, 1] - a[1, 1])) < 1e-6:
        return False, "both rows are the same pose; the other maximum has the opposite sign of q2."
    return False, "at least one pose does not put the tip on (1.7, 0.5); check it with the arm's fk."


@exercise("02.4",
          "A link of length 1 is sampled at S = 16 evenly spaced points, the first and the last at its ends. "
          "Inside the contact zone P_o falls with slope m = 40 (the field of section 3). By how much, at "
          "most, can the sampled P_o of the link fall short of the exact one? Answer one number.",
          "How far can the true closest point be from the nearest sample? Then P_o changes by m per unit "
          "of distance.",
          expects="one number (the largest shortfall of P_o)")
def _ex02_4(answer):
    v = num(answer, "one number (the largest shortfall of P_o)")
    m, S = 40.0, 16
    want = m / (2 * (S - 1))          # half a spacing, times the slope
    if rel_close(v, want, 1e-3):
        return True, (f"m / (2 (S - 1)) = {want:.4g}: the closest point is at most half a spacing 1/(S - 1) "
                      f"from a sample, and the distance grows by at most that much.")
    if rel_close(v, m / (S - 1), 1e-3):
        return False, ("that is a whole spacing; the true closest point lies between two samples, so the "
                       "nearer one is at most half a spacing away.")
    if rel_close(v, m / (2 * S), 1e-3) or rel_close(v, m / S, 1e-3):
        return False, "S points with both ends included leave S - 1 gaps, not S."
    return False, f"not {v:g}: first bound the distance error, then multiply by the slope m."


@exercise("02.5",
          "The paper's two-arm planner uses arms with seven joints. How many cells does a C-space map with "
          "64 cells per joint have? Answer one number.",
          "Each joint adds one axis to the grid.",
          expects="one number (a count of cells)")
def _ex02_5(answer):
    v = num(answer, "one number (a count of cells)")
    want = 64.0 ** 7
    if rel_close(v, want, 1e-6):
        return True, (f"64^7 = {want:.4g} cells: at a million cells per second that is about 50 days for one "
                      "map, which is why the paper plans in the workspace.")
    if rel_close(v, 7 * 64, 1e-6):
        return False, "that adds the axes; the cells of a grid multiply: 64 x 64 x ... for seven joints."
    if rel_close(v, 7.0 ** 64, 1e-6):
        return False, "base and exponent swapped: 64 choices for each of 7 joints."
    return False, f"not {v:g}: with 2 joints it is 64^2 = 4096 cells; now 7 joints."
