"""Lesson 03 (paper 000): the GA step, the fuzzy units, the two-arm planner.

>>> import motionlab as ml
>>> ml.exercises.check("03.1", -0.1).correct     # not the encoded increment
False
"""
from __future__ import annotations

import math

import numpy as np

from ...exercises._registry import close, exercise, num, rel_close, vec

_BITS = [1, 0, 1, 1, 1]
_Q = (0.3, 0.6, 0.9)
_GOAL = (1.9, -0.5)
_OWN = (0.2, 0.0, 0.8)
_KAPPA = 0.5


@exercise("03.1",
          "One joint's 5-bit substring of a 3-dof chromosome is 1 0 1 1 1 (first bit the sign, 1 meaning "
          "negative, then four magnitude bits, most significant first; dq_max = 3 degrees, "
          "m_inc = dq_max / 15). Which increment does it encode? Answer one number in radians.",
          "The four magnitude bits are an unsigned integer u in 0..15; the increment is +-u m_inc. "
          "ml.GA.binary(1, 5, m_inc).decode(bits) checks it.",
          expects="one number (an angle in radians)")
def _ex03_1(answer):
    from ... import _core

    v = num(answer, "one number (an angle in radians)")
    m_inc = math.radians(3.0) / 15
    want = float(_core.GA.binary(1, 5, m_inc).decode(_BITS)[0])
    if rel_close(v, want, 1e-3):
        return True, f"u = 0111 = 7, negative: dq = -7 m_inc = {want:.6f} rad (-1.4 degrees)."
    if rel_close(v, math.degrees(want), 1e-3):
        return False, "that is the angle in degrees; the GA and every motionlab angle work in radians."
    if rel_close(v, -want, 1e-3) or rel_close(v, -math.degrees(want), 1e-3):
        return False, "right size, wrong sign: the first bit is the sign, and 1 means negative."
    lsb = -int("1110", 2) * m_inc          # magnitude bits read least significant first
    if rel_close(v, lsb, 1e-3) or rel_close(v, math.degrees(lsb), 1e-3):
        return False, "you read the magnitude bits backwards; the first of them is the most significant."
    return False, f"not {v:g}: the magnitude is the integer of the four bits after the sign, times m_inc."


@exercise("03.2",
          "The lesson checks one GA step against an exhaustive search over every increment the chromosome "
          "can encode: each joint takes one of the values u m_inc with u = -15 .. 15. How many candidates "
          "would that search evaluate for a 7-dof arm? Answer one number.",
          "Count the different values one joint can take, then combine the joints.",
          expects="one number (a count)")
def _ex03_2(answer):
    v = num(answer, "one number (a count)")
    want = 31.0 ** 7
    if rel_close(v, want, 1e-9):
        return True, (f"31^7 = {want:.6g}: against 30 + 25 x 29 = 755 evaluations of the GA; even the 3-dof "
                      f"search (31^3 = 29791) is forty times the GA's budget.")
    if rel_close(v, 32.0 ** 7, 1e-9):
        return False, ("32 bit patterns per joint, but +0 and -0 are the same increment: 31 different values.")
    if rel_close(v, 7 * 31, 1e-9) or rel_close(v, 7 * 32, 1e-9):
        return False, "the joints' choices multiply (every combination is one candidate); they do not add."
    if rel_close(v, 31.0 ** 3, 1e-9):
        return False, "that is the 3-dof count of the lesson; the question asks for 7 joints."
    return False, f"not {v:g}: one joint has 31 values; how many combinations for 7 joints?"


def _fitness_parts():
    # the fitness of the GA step written out: 1 / (1 + e + lambda_ext (1 - R / R_max))
    L = 0.7
    ang = np.cumsum(_Q)
    tip = np.array([L * np.cos(ang).sum(), L * np.sin(ang).sum()])
    e = float(np.linalg.norm(tip - _GOAL))
    R, R_max = float(np.linalg.norm(tip)), 3 * L
    return e, R, R_max


@exercise("03.3",
          "Arm A of the 3-dof cell (three links of 0.7, base at the origin) in the pose q = (0.3, 0.6, 0.9) "
          "rad, goal (1.9, -0.5). What is the fitness f = 1 / (1 + e + lambda_ext (1 - R / R_max)) of that "
          "pose with lambda_ext = 0.05 (section 2)? Answer one number.",
          "e is the tip's distance to the goal, R the base-tip distance, R_max the sum of the links; "
          "ml.fugatp_fitness(arm, q, goal) computes it.",
          expects="one number (the fitness f)")
def _ex03_3(answer):
    from ... import _core

    v = num(answer, "one number (the fitness f)")
    arm = _core.PlanarArm([0.7, 0.7, 0.7])
    want = float(_core.fugatp_fitness(arm, list(_Q), list(_GOAL), lambda_ext=0.05))
    e, R, R_max = _fitness_parts()
    if rel_close(v, want, 1e-4):
        return True, (f"f = {want:.5f} (e = {e:.4f}, R = {R:.4f} of R_max = {R_max:g}); the extension term "
                      f"is small next to the error, a tie-breaker towards stretched poses.")
    if rel_close(v, 1.0 / want, 1e-4):
        return False, ("that is 1/f, the cost the minimising GA engine is given; the fitness is its inverse.")
    no_ext = 1.0 / (1.0 + e)
    if rel_close(v, no_ext, 1e-4):
        return False, (f"you left out the extension term lambda_ext (1 - R / R_max) = "
                       f"{0.05 * (1 - R / R_max):.5f}; the pose is not stretched, so it counts.")
    if rel_close(v, 1.0 / (1.0 + e + 0.05 * R / R_max), 1e-4):
        return False, "the extension term is lambda_ext (1 - R / R_max): it vanishes when the arm is stretched."
    return False, f"not {v:g}: compute the tip with the arm's fk, then e and R."


def _propagate(own, kappa):
    out, acc = [], 0.0
    for c in reversed(own):           # from the last joint to the base
        acc = c + kappa * acc
        out.append(acc)
    return np.array(out[::-1])


@exercise("03.4",
          "The fuzzy units of a 3-dof arm give the own corrections c = (0.2, 0, 0.8) (joints 1, 2, 3, in "
          "units of dq_max). With distal propagation, joint i also receives kappa^(j - i) c_j of every "
          "joint j > i, kappa = 0.5. What is the total correction of each joint? Answer three numbers.",
          "Start at the last joint (it receives nothing) and work towards the base.",
          expects="three numbers (joints 1, 2, 3)")
def _ex03_4(answer):
    v = vec(answer, 3, "three numbers (the corrections of joints 1, 2, 3)")
    want = _propagate(_OWN, _KAPPA)
    if close(v, want, 1e-6 + 1e-4 * np.abs(want).max()):
        return True, (f"total = {np.round(want, 4).tolist()}: a correction near the tip also turns the joints "
                      f"nearer the base, which move the whole outer arm.")
    towards_tip = _propagate(_OWN[::-1], _KAPPA)[::-1]
    if close(v, towards_tip, 1e-4):
        return False, ("you propagated towards the tip; a correction of joint j acts on the joints nearer the "
                       "base, i < j.")
    if close(v, want - np.array(_OWN), 1e-4):
        return False, "those are only the propagated parts; each joint keeps its own correction c_i as well."
    if close(v, _propagate(_OWN, 1.0), 1e-4):
        return False, "that is kappa = 1 (the paper variant's setting); here kappa = 0.5."
    return False, f"not {np.round(v, 4).tolist()}: joint 3 gets 0.8; joint 2 gets its own 0 plus 0.5 x 0.8; ..."


_CENTRES = (-1.0, 0.0, 1.0)
_STRENGTHS = (0.2, 0.3, 0.6)


@exercise("03.5",
          "Centre-of-sets defuzzification, as in the correction units: three rules fire with strengths "
          "0.2, 0.3 and 0.6, and their output sets have the centres -1, 0 and 1. What is the crisp "
          "correction? Answer one number.",
          "Each fired rule votes for its set's centre with its strength as the weight; a weighted average "
          "divides by the sum of the weights.",
          expects="one number (the crisp correction)")
def _ex03_5(answer):
    v = num(answer, "one number (the crisp correction)")
    w, c = np.array(_STRENGTHS), np.array(_CENTRES)
    want = float(w @ c / w.sum())
    if rel_close(v, want, 1e-3):
        return True, (f"sum(w c) / sum(w) = {w @ c:g} / {w.sum():g} = {want:.4f}: a weighted average of the "
                      f"centres, so it stays inside [-1, 1] whatever the strengths.")
    if rel_close(v, float(w @ c), 1e-3):
        return False, (f"that is the weighted sum; divide by the sum of the strengths ({w.sum():g}) to get "
                       f"the weighted average.")
    if rel_close(v, float(c[np.argmax(w)]), 1e-3):
        return False, ("that is the centre of the strongest rule only (mean of maxima); centre of sets "
                       "averages every fired rule's centre.")
    return False, f"not {v:g}: weight each centre by its rule's strength and average."
