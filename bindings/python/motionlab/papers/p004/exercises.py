"""Lesson 05 (paper 004): LCPs and Lemke, contact time stepping, kinodynamic planning.

>>> import motionlab as ml
>>> ml.exercises.check("05.1", (2.5, 0.0)).correct
True
"""
from __future__ import annotations

import numpy as np

from ...exercises._registry import close, exercise, num, rel_close, vec

_M = np.array([[2.0, 1.0], [1.0, 2.0]])
_Q = np.array([-5.0, 1.0])


@exercise("05.1",
          "Solve the LCP with M = [[2, 1], [1, 2]] and q = (-5, 1): find z >= 0 with w = M z + q >= 0 and "
          "z_i w_i = 0. Answer z (two numbers).",
          "Try the index sets: which z_i may be positive? Check every w_i and z_i for its sign.",
          expects="two numbers z = (z1, z2)")
def _ex05_1(answer):
    from ... import _core

    z = vec(answer, 2, "two numbers z = (z1, z2)")
    want = np.asarray(_core.lcp_lemke(_M, _Q).z, float)
    if close(z, want, 1e-4):
        w = _M @ want + _Q
        return True, (f"z = {np.round(want, 4).tolist()}, w = {np.round(w, 4).tolist()}: z2 = 0 because the "
                      f"second constraint is slack (w2 > 0).")
    if close(z, np.linalg.solve(_M, -_Q), 1e-4):
        return False, ("that solves M z + q = 0, but z2 < 0 is not allowed: set z2 = 0 and let w2 be "
                       "positive instead.")
    if close(z, _M @ want + _Q, 1e-4):
        return False, "that is w = M z + q; the question asks for z."
    w = _M @ z + _Q
    if np.any(z < -1e-9) or np.any(w < -1e-9):
        return False, f"z = {np.round(z, 4).tolist()} gives w = {np.round(w, 4).tolist()}: both must be >= 0."
    return False, f"z and w are non-negative but z . w = {float(z @ w):.4g}, not 0."


def _murty(n):
    M = np.eye(n) + 2 * np.triu(np.ones((n, n)), 1)
    q = -np.array([sum(2.0 ** j for j in range(i, n + 1)) for i in range(1, n + 1)])
    return M, q


@exercise("05.2",
          "Murty's family: M = I + 2 (strict upper triangle of ones), q_i = -(2^i + ... + 2^n), here n = 5. "
          "How many pivots does ml.lcp_lemke report (its .pivots, which counts the first pivot that brings "
          "z0 in)? Answer one integer.",
          "After z0 enters, Lemke's method visits 2^n - 1 complementary bases on this family.",
          expects="one integer (a pivot count)")
def _ex05_2(answer):
    from ... import _core

    v = num(answer, "one integer (a pivot count)")
    n = 5
    want = int(_core.lcp_lemke(*_murty(n)).pivots)
    if v == want:
        return True, (f"{want} pivots = 1 (z0 enters) + 2^5 - 1: exponential in n. A positive definite M of a "
                      f"few contacts is solved in a handful of pivots.")
    if v == want - 1:
        return False, "that is 2^n - 1, the complementary pivots only; .pivots also counts the one that brings z0 in."
    if v == n or v == n + 1:
        return False, "one pivot per variable is what a friendly problem needs; on this family Lemke needs 2^n."
    return False, f"not {v:g}: run ml.lcp_lemke on n = 3, 4, 5 and look at how the count grows."


@exercise("05.3",
          "A point of mass m = 2 kg moves at v_n = 3 m/s straight toward a wall, psi = 0.03 m away; safety "
          "distance eps = 0.01 m, step h = 0.01 s, no applied force. What normal impulse p (N s) does the "
          "contact LCP give in one step? Answer one number.",
          "The step must end exactly at eps: the normal velocity after it is (psi - eps) / h, and p removes "
          "the rest of the momentum.",
          expects="one number (an impulse in N s)")
def _ex05_3(answer):
    p = num(answer, "one number (an impulse in N s)")
    m, vn, psi, eps, h = 2.0, 3.0, 0.03, 0.01, 0.01
    want = max(0.0, m * (vn - (psi - eps) / h))
    if rel_close(p, want, 1e-4):
        return True, (f"p = m (v_n - (psi - eps) / h) = {want:g} N s: the normal speed drops to "
                      f"{(psi - eps) / h:g} m/s, just enough to end the step at the safety distance.")
    if rel_close(p, max(0.0, m * (vn - psi / h)), 1e-4, 1e-9):
        return False, ("you let the point go all the way to the wall; the step ends at the safety distance "
                       "eps, so it may only travel psi - eps.")
    if rel_close(p, vn - (psi - eps) / h, 1e-4):
        return False, "that is the change of velocity; the impulse is the change of momentum, m times it."
    if rel_close(p, -want, 1e-4):
        return False, "the impulse of a contact only pushes (p >= 0 in the LCP); give its size."
    return False, f"not {p:g}: what normal velocity ends the step exactly at eps?"


@exercise("05.4",
          "Without contact handling, a point moves at v_n = 1 m/s toward a wall from psi = 0.05 m, with "
          "safety distance eps = 0.01 m. What is the largest step h (s) for which one explicit Euler step "
          "does not bring it closer than eps? Answer one number.",
          "One step moves the point by h v_n.",
          expects="one positive number (a time step in seconds)")
def _ex05_4(answer):
    h = num(answer, "one positive number (a time step in seconds)")
    vn, psi, eps = 1.0, 0.05, 0.01
    want = (psi - eps) / vn
    if rel_close(h, want, 1e-3):
        return True, (f"h = (psi - eps) / v_n = {want:g} s; any larger step jumps into the margin, and at "
                      f"h > psi / v_n = {psi / vn:g} s it jumps through the wall's face: a coarse Euler step "
                      f"cannot see thin obstacles.")
    if rel_close(h, psi / vn, 1e-3):
        return False, "that step reaches the wall itself; the point must stay eps away from it."
    if rel_close(h, (psi + eps) / vn, 1e-3):
        return False, "the margin shortens the allowed travel: psi - eps, not psi + eps."
    if h > want:
        return False, f"too large: after h = {h:g} s the gap is {psi - h * vn:.4g} m < eps."
    return False, f"safe, but not the largest: the gap after one step is still {psi - h * vn:.4g} m > eps."
