"""Lesson 01 (paper 001, the two-link arm): kinematics, IK, splines, fields.

>>> import motionlab as ml
>>> ml.exercises.check("01.1", (190.0, 51.96)).correct
True
"""
from __future__ import annotations

import math

import numpy as np

from ...exercises._registry import exercise as _exercise
from ...exercises._registry import Malformed, floats, mat, num, vec


def _vec(answer, n, what):
    return vec(answer, n, what)


# ---------------------------------------------------------------- lesson 01
@_exercise("01.1",
           "Arm L1 = L2 = 60 with its base at (100, 0), joint angles q = (pi/3, -pi/3). "
           "Where is the end effector? Answer (x, y).",
           "x = x0 + L1 cos q1 + L2 cos(q1 + q2); the second angle is relative to the first link.",
           expects="two numbers (x, y)")
def _ex01_1(answer):
    x, y = _vec(answer, 2, "(x, y)")
    q1, q2 = math.pi / 3, -math.pi / 3
    ex = 100 + 60 * math.cos(q1) + 60 * math.cos(q1 + q2)
    ey = 60 * math.sin(q1) + 60 * math.sin(q1 + q2)
    err = math.hypot(x - ex, y - ey)
    if err < 0.05:
        return True, f"the end effector is at ({ex:.2f}, {ey:.2f})."
    swapped = math.hypot(x - (100 + 60 * math.cos(q1) + 60 * math.cos(q2)), y - (60 * math.sin(q1) + 60 * math.sin(q2)))
    if swapped < 0.05:
        return False, "you used q2 as an absolute angle; it is measured from the first link, so use q1 + q2."
    if math.hypot(x - (ex - 100), y - ey) < 0.05:
        return False, "close: you forgot the base offset (100, 0)."
    return False, f"your point is {err:.2f} away from the end effector."


@_exercise("01.2",
           "The 2-link Jacobian loses rank at some elbow angles q2. Give all q2 in [0, 2*pi) "
           "where det J = 0 (a list of numbers, radians).",
           "Compute det J symbolically: it only depends on q2.",
           expects="a list of angles in radians")
def _ex01_2(answer):
    vals = sorted(float(v) % (2 * math.pi) for v in np.atleast_1d(floats(answer, 'a list of angles in radians')))
    want = [0.0, math.pi]
    if len(vals) != 2:
        return False, f"det J = L1 L2 sin(q2) has exactly two zeros in [0, 2 pi); you gave {len(vals)} values, expected two angles."
    ok = all(min(abs(v - w), abs(v - w - 2 * math.pi)) < 1e-3 for v, w in zip(vals, want))
    if ok:
        return True, "det J = L1 L2 sin q2: the arm is singular when stretched out (0) or folded back (pi)."
    return False, "det J = L1 L2 sin(q2); where is sin zero?"


@_exercise("01.3",
           "Arm L1 = 1, L2 = 0.5 at the origin. Give both IK solutions for the target (1.2, 0.4) as "
           "[[q1_up, q2_up], [q1_down, q2_down]] with q2_up < 0.",
           "Use the half-angle formula; check yourself with ml.ik_halfangle and the arm's fk.",
           expects="a 2x2 array [[q1_up, q2_up], [q1_down, q2_down]] in radians")
def _ex01_3(answer):
    a = mat(answer, (2, 2), "[[q1_up, q2_up], [q1_down, q2_down]]")
    L1, L2, tx, ty = 1.0, 0.5, 1.2, 0.4

    def fk(q):
        return np.array([L1 * math.cos(q[0]) + L2 * math.cos(q[0] + q[1]),
                         L1 * math.sin(q[0]) + L2 * math.sin(q[0] + q[1])])

    errs = [float(np.linalg.norm(fk(q) - [tx, ty])) for q in a]
    if max(errs) > 1e-3:
        bad = "first" if errs[0] > 1e-3 else "second"
        return False, f"the {bad} configuration puts the end effector {max(errs):.3g} away from the target."
    if abs(a[0, 1] - a[1, 1]) < 1e-6:
        return False, "both rows are the same configuration; the other branch has the opposite sign of q2."
    if not a[0, 1] < 0 < a[1, 1]:
        return False, "both reach the target, but the labels are swapped: elbow up is the one with q2 < 0."
    return True, "both branches reach the target; they mirror each other about the base-target line."


@_exercise("01.4",
           "Two cubics through p0 = 0, p1 = 1, p2 = 1.5 with v0 = v2 = 0 and equal node spacing ts. "
           "What is the smallest ts (seconds) for which |q'(t)| <= 2 rad/s everywhere?",
           "With zero end velocities every velocity scales as 1/ts: solve once with ts = 1 and rescale. "
           "The maximum can be inside a segment, not only at the nodes.",
           expects="one positive number (seconds)")
def _ex01_4(answer):
    from ... import _core

    ts = num(answer, "one node spacing in seconds")
    if not math.isfinite(ts) or ts <= 0:
        raise Malformed(f"expected a positive node spacing in seconds, got {ts}")
    want = _core.min_node_spacing(0.0, 0.0, 1.0, 1.5, 0.0, 2.0)
    via_only = abs(_core.two_cubic(0.0, 0.0, 1.0, 1.5, 0.0, 1.0).via_velocity) / 2.0
    if abs(ts - want) <= 1e-3 * want:
        return True, f"ts_min = {want:.4f} s."
    if abs(ts - via_only) <= 1e-3 * max(via_only, 1e-12):
        return False, "that keeps the velocity at the via node within the limit, but the peak is inside a segment."
    if ts < want:
        return False, f"too short: with ts = {ts:.4g} the velocity exceeds 2 rad/s somewhere."
    return False, f"feasible, but not the smallest: the velocity never reaches 2 rad/s with ts = {ts:.4g}."


@_exercise("01.5",
           "Place ONE point obstacle (x, y) so that plain gradient descent from (0, 0) to (100, 100) "
           "(zeta=1, d=20, eta=2e4, rho0=15) does not reach the goal. Answer (x, y).",
           "Where do the attractive and repulsive forces point in exactly opposite directions?",
           expects="two numbers (x, y)")
def _ex01_5(answer):
    from ... import _core

    ox, oy = _vec(answer, 2, "(x, y)")
    if math.hypot(ox, oy) < 1e-9 or math.hypot(ox - 100, oy - 100) < 1e-9:
        return False, "the obstacle may not sit exactly on the start or the goal."
    f = _core.PotentialField([100.0, 100.0], [[ox, oy]], zeta=1.0, d=20.0, eta=2e4, rho0=15.0)
    p = _core.plan_gradient(f, [0.0, 0.0], step=1.0, goal_tol=1.0, max_iterations=5000)
    if p.status.name == "reached":
        return False, "the planner still reached the goal: the forces only cancel on the start-goal line."
    return True, f"trapped: the planner stops with status '{p.status.name}' after {p.iterations} steps."


@_exercise("01.6",
           "One joint moves rest to rest from 0 to 1.5 rad along a single cubic. Limits: |q'| <= 2 rad/s, "
           "|q''| <= 1 rad/s^2, |q'''| <= 5 rad/s^3. What is the shortest duration T (seconds)?",
           "Write the cubic as q = D (3 s^2 - 2 s^3) with s = t / T. Its peak speed is 1.5 D / T, its peak "
           "acceleration 6 D / T^2 and its (constant) jerk 12 D / T^3: each limit is a lower bound on T.",
           expects="one positive number (seconds)")
def _ex01_6(answer):
    T = num(answer, "one duration in seconds")
    if not math.isfinite(T) or T <= 0:
        raise Malformed(f"expected a positive duration in seconds, got {T}")
    D, vmax, amax, jmax = 1.5, 2.0, 1.0, 5.0
    bounds = {"velocity": 1.5 * D / vmax, "acceleration": math.sqrt(6 * D / amax),
              "jerk": (12 * D / jmax) ** (1 / 3)}
    tight = max(bounds, key=bounds.get)
    want = bounds[tight]
    if abs(T - want) <= 1e-3 * want:
        return True, f"T = {want:.4f} s; the {tight} limit is the tight one, the others have slack."
    peaks = {"velocity": (1.5 * D / T, vmax), "acceleration": (6 * D / T**2, amax), "jerk": (12 * D / T**3, jmax)}
    peak, lim = peaks[tight]
    for name, b in bounds.items():
        if name != tight and abs(T - b) <= 1e-3 * b:
            return False, (f"that duration satisfies the {name} limit exactly, but then the {tight} peaks at "
                           f"{peak:.3g} > {lim:g}: every limit must hold at once.")
    if T < want:
        return False, f"too short: with T = {T:.4g} s the {tight} reaches {peak:.3g} > {lim:g}."
    return False, f"feasible, but not the shortest: every limit still has slack at T = {T:.4g} s."


@_exercise("01.7",
           "Attractive field only, zeta = 1 and d = 20, goal (100, 100). Which force (Fx, Fy) acts on the "
           "end effector at (0, 0)? Answer (Fx, Fy).",
           "Is (0, 0) inside the parabolic bowl (distance <= d) or on the cone? On the cone the force has "
           "the constant magnitude d * zeta and points toward the goal.",
           expects="two numbers (Fx, Fy)")
def _ex01_7(answer):
    got = _vec(answer, 2, "(Fx, Fy)")
    zeta, d = 1.0, 20.0
    e = np.array([100.0, 100.0])            # goal - x at x = (0, 0)
    rho = float(np.linalg.norm(e))
    want = d * zeta * e / rho               # cone: F = -d zeta (x - x_f) / rho
    if np.linalg.norm(got - want) < 1e-2:
        return True, (f"F = ({want[0]:.3f}, {want[1]:.3f}): on the cone the pull has the constant "
                      f"magnitude d * zeta = {d * zeta:g}, aimed at the goal.")
    if np.linalg.norm(got + want) < 1e-2:
        return False, "right size, wrong sign: F = -grad U points downhill, toward the goal."
    if np.linalg.norm(got - zeta * e) < 1e-2:
        return False, (f"that is the parabolic-bowl force -zeta (x - x_f); the point is {rho:.1f} from the "
                       f"goal, beyond d = {d:g}, so the cone's formula applies.")
    if np.linalg.norm(got - e / rho) < 1e-2:
        return False, (f"right direction, but that is a unit vector; the cone's force has magnitude "
                       f"d * zeta = {d * zeta:g}.")
    return False, f"your force is {np.linalg.norm(got - want):.3g} away from the right one."


@_exercise("01.8",
           "Table 1's error is what ONE Jacobian update leaves when the arm moves from one node to the next, "
           "a distance h along the path. It grows like h^p. What is p? Answer a number.",
           "The update solves the linearised problem exactly. Expand the forward kinematics around the "
           "current pose: which term of the Taylor series does the linearisation leave out?",
           expects="one number (the exponent p)")
def _ex01_8(answer):
    p = num(answer, "one exponent")
    if not math.isfinite(p):
        raise Malformed(f"expected a finite exponent, got {p}")
    if abs(p - 2.0) <= 0.25:
        return True, ("p = 2: fk(q + dq) = fk(q) + J dq + O(|dq|^2), and the update makes the first two terms "
                      "hit the target, so the error is the quadratic remainder; dq is proportional to h. "
                      "Halving the node spacing quarters the error (figure 8 of the p001 report).")
    if abs(p - 1.0) <= 0.25:
        return False, ("the joint step dq grows like h, but the error is what the linear model misses "
                       "after that step, which is one order higher.")
    if abs(p) <= 0.25:
        return False, "the error does depend on the spacing: with nodes closer together each update has less to do."
    return False, f"not {p:g}: compare the errors at two spacings, or think about the Taylor series of fk."
