"""Lesson 04 (paper 003): maps and A*, via-point paths, the optimisers, the mecanum base.

>>> import motionlab as ml
>>> ml.exercises.check("04.1", 0.6).correct      # not the length of the 8-neighbour path
False
"""
from __future__ import annotations

import math

import numpy as np

from ...exercises._registry import Malformed, exercise, floats, num, rel_close

_WHEELS = ["front-left", "front-right", "rear-left", "rear-right"]


@exercise("04.1",
          "An empty map of 20 x 20 cells of 0.1 m. The textbook A* (8 neighbours, a move costs its length) "
          "goes from the cell centre (0.05, 0.05) to the cell centre (0.55, 0.25). How long is its path, in "
          "metres? Answer one number.",
          "Count the cells in x and y; diagonal moves cost sqrt(2) cells, straight moves one.",
          expects="one number (a length in metres)")
def _ex04_1(answer):
    from ... import _core

    v = num(answer, "one number (a length in metres)")
    grid = _core.GridMap(np.zeros((20, 20), dtype=bool), 0.1)
    want = float(_core.astar(grid, (0.05, 0.05), (0.55, 0.25)).length)
    if rel_close(v, want, 1e-3):
        return True, (f"{want:.4f} m: two diagonal and three straight moves, (3 + 2 sqrt 2) x 0.1 m, "
                      f"{want / math.hypot(0.5, 0.2):.3f} times the straight line.")
    if rel_close(v, math.hypot(0.5, 0.2), 1e-3):
        return False, ("that is the straight line; on the grid A* can only move to one of the 8 neighbours, "
                       "so its path bends.")
    if rel_close(v, want / 0.1, 1e-3):
        return False, "that is in cells; the cells are 0.1 m wide: multiply by the resolution."
    if rel_close(v, 0.7, 1e-3):
        return False, "that is 4 neighbours (only straight moves); the textbook A* here also moves diagonally."
    return False, f"not {v:g}: 5 cells in x, 2 in y; how many diagonal moves does the shortest grid path use?"


@exercise("04.2",
          "On a segment at 45 degrees (v_x = v_y, no rotation) two wheels of the mecanum base stand still. "
          "Which two? Answer their indices in the order of ml.Mecanum (front-left, front-right, rear-left, "
          "rear-right), counting from 0 as Python does.",
          "Put v_x = v_y and omega = 0 into the inverse matrix of section 6 (or call ml.Mecanum().inverse).",
          expects="two integer wheel indices from 0 to 3")
def _ex04_2(answer):
    from ... import _core

    a = floats(answer, "two integer wheel indices from 0 to 3").ravel()
    if a.size != 2 or np.any(np.abs(a - np.round(a)) > 1e-9):
        raise Malformed(f"expected two integer wheel indices from 0 to 3, got {a.tolist()}")
    got = sorted(int(round(x)) for x in a)
    w = np.asarray(_core.Mecanum().inverse([1.0, 1.0, 0.0]), float)
    still = sorted(int(i) for i in np.flatnonzero(np.abs(w) < 1e-9 * np.abs(w).max()))
    moving = sorted(set(range(4)) - set(still))
    names = " and ".join(_WHEELS[i] for i in still)
    if got == still:
        return True, (f"{names} ({still}): their rows of the matrix are (1, -1, ...), so v_x - v_y = 0; "
                      f"their rollers lie along the motion.")
    if got == [i + 1 for i in still]:
        return False, f"right wheels ({names}), but counted from 1; Python (and ml.Mecanum) count from 0."
    if got == moving or got == [i + 1 for i in moving]:
        return False, ("those two spin (at the same speed); the other pair stands still. Which rows of the "
                       "matrix have v_x - v_y?")
    if got[0] == got[1] or not all(0 <= g <= 3 for g in got):
        raise Malformed(f"expected two different wheel indices from 0 to 3, got {got}")
    return False, f"not {got}: compute the four wheel speeds for v_x = v_y = 1, omega = 0."


@exercise("04.3",
          "The Rastrigin function f(x) = 10 n + sum_i (x_i^2 - 10 cos(2 pi x_i)) in n = 10 dimensions "
          "(ml.Rastrigin(10)). What is f at x = (0.5, ..., 0.5)? Answer one number.",
          "cos(2 pi 0.5) = cos(pi) = -1; do not leave out the constant 10 n.",
          expects="one number (the function value)")
def _ex04_3(answer):
    from ... import _core

    v = num(answer, "one number (the function value)")
    n = 10
    want = float(_core.Rastrigin(n)(np.full(n, 0.5)))
    if rel_close(v, want, 1e-6):
        return True, (f"f = {want:g}: half-way between two minima each coordinate sits on a ridge of the "
                      f"cosine; the global minimum is f(0) = 0.")
    if rel_close(v, want - 10 * n, 1e-6):
        return False, "you left out the constant 10 n = 100 (it makes the minimum value 0)."
    in_degrees = 10 * n + n * (0.25 - 10 * math.cos(math.radians(2 * math.pi * 0.5)))
    if rel_close(v, in_degrees, 1e-4):
        return False, "your cosine took degrees; 2 pi x is an angle in radians."
    return False, f"not {v:g}: each of the ten terms is 0.25 - 10 cos(pi)."


@exercise("04.4",
          "A via-point path has the start, k = 6 via points and the goal (section 3). How many decision "
          "variables does the optimiser search (the length of ml.ViaPointCost(...).lower)? Answer one number.",
          "What is fixed and what moves? And how many numbers is one point in the plane?",
          expects="one integer (a count of variables)")
def _ex04_4(answer):
    from ... import _core

    v = num(answer, "one integer (a count of variables)")
    grid = _core.GridMap(np.zeros((10, 10), dtype=bool), 0.5)
    want = int(np.asarray(_core.ViaPointCost(grid, (0.5, 0.5), (4.5, 4.5), k=6).lower).size)
    if v == want:
        return True, f"{want} = 6 via points x 2 coordinates; the start and the goal are fixed."
    if v == 6:
        return False, "each via point is a point in the plane: two numbers, x and y."
    if v in (16, 8):
        return False, "the start and the goal are given, not searched: only the via points move."
    return False, f"not {v:g}: count the coordinates the optimiser may change."


_RUNS = [("reached", 14.2), ("collision", 9.8), ("reached", 13.1), ("reached", 15.6), ("collision", 8.9)]


@exercise("04.5",
          "Five seeds of a planner on one map end with (status, path length in m): (reached, 14.2), "
          "(collision, 9.8), (reached, 13.1), (reached, 15.6), (collision, 8.9). Which median length does "
          "an honest table report next to the success rate 3/5? Answer one number.",
          "A colliding path is not a path the robot can drive; its length says nothing about the "
          "planner's good runs.",
          expects="one number (a length in metres)")
def _ex04_5(answer):
    v = num(answer, "one number (a length in metres)")
    ok = [length for status, length in _RUNS if status == "reached"]
    want = float(np.median(ok))
    if rel_close(v, want, 1e-6):
        return True, (f"{want:g} m, the median of the three successful runs; the two collisions count in the "
                      f"success rate only.")
    if rel_close(v, float(np.median([length for _, length in _RUNS])), 1e-6):
        return False, ("that median includes the two colliding runs, whose short paths cut through walls; "
                       "take it over the successful runs only.")
    if rel_close(v, float(np.mean(ok)), 1e-6):
        return False, "that is the mean of the successful runs; the question asks for their median."
    if rel_close(v, float(np.mean([length for _, length in _RUNS])), 1e-6):
        return False, "that is the mean over every run, failures included; take the median of the successful ones."
    return False, f"not {v:g}: keep the runs that reached, then take the middle value."
