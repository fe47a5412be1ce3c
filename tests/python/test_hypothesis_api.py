"""Property-based fuzzing of every public Python entry point of motionlab.

For each public function, constructor and method (enumerated from
``motionlab._core``, ``motionlab._core._render``, ``motionlab.scenarios.*``
and paper 003's ``runner`` and ``tasks``) an entry in ``ENTRIES`` says how to draw its
nearly-valid arguments; each example either keeps them all, or swaps one or
several of them for something hostile (see ``_hostile.py``). The property:
the call returns a valid result (enum statuses are members, no NaN from
finite input, no inf from finite moderate input) or raises ValueError /
TypeError whose message starts with an argument's name. Every call runs
under a wall-clock guard, so a hang kills the run with a traceback.

Profiles: ``ci`` (default; bounded, derandomised) and ``long`` (selected
with ``HYPOTHESIS_PROFILE=long``; see ``tools/fuzz_python.sh``). When
``MOTIONLAB_FUZZ_SUMMARY`` names a file, the number of examples per entry
and how they ended are written there as JSON.
"""
from __future__ import annotations

import collections
import functools
import inspect
import itertools
import json
import math
import os
import types

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, example, given, settings
from hypothesis import strategies as st

import motionlab as ml
from motionlab.papers.p003 import runner as p003
from motionlab.papers.p003 import tasks as p003_tasks
import motionlab.render as mr
from motionlab import _core, papers, scenarios

from _hostile import (Entry, check_call, hostile, ints, mat, num, point, pos, vec)

_HC = [HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.filter_too_much,
       HealthCheck.function_scoped_fixture]
_N = os.environ.get("MOTIONLAB_FUZZ_EXAMPLES")  # examples per entry point, to override a profile's
settings.register_profile("ci", max_examples=30, derandomize=True, deadline=None, database=None,
                          suppress_health_check=_HC, print_blob=True)
settings.register_profile("long", max_examples=int(_N or 2000), deadline=None, database=None,
                          suppress_health_check=_HC, print_blob=True)
# "dev": a quick look while fixing (no shrinking)
settings.register_profile("dev", max_examples=int(_N or 15), derandomize=True, deadline=None, database=None,
                          suppress_health_check=_HC, phases=[Phase.explicit, Phase.generate])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))

# ------------------------------------------------------------------ objects
SQUARE = [(1.0, -1.0), (2.0, -1.0), (2.0, 1.0), (1.0, 1.0)]


def arm2():
    return ml.PlanarArm([1.0, 1.0])


def arm3():
    return ml.PlanarArm([1.0, 0.8, 0.5], base=(0.2, 0.1), base_angle=0.3)


def pfield():
    return ml.PotentialField([100.0, 100.0], [[30.0, 10.0], [30.0, 50.0], [50.0, 10.0]])


def lfield():
    return ml.LineObstacleField([[0.5, 1.5, 1.5, 1.5]], (1.5, 0.2))


def gridmap():
    occ = np.zeros((20, 20), bool)
    occ[5:15, 10] = True
    return ml.GridMap(occ, 0.1)


def point_robot():
    return ml.PointRobot(polygons=[SQUARE])


def two_link():
    return ml.TwoLinkDynamics([(1.5, 0.5, 0.2)])


def spline():
    return ml.cubic_spline([0.0, 1.0, 2.0], [[0.0, 1.0], [0.5, 1.0], [1.2, 1.0]])


def via_cost():
    occ = np.zeros((10, 10), bool)
    occ[:8, 5] = True
    return ml.ViaPointCost(ml.GridMap(occ, 1.0), (1.5, 1.5), (8.5, 1.5), k=1, r_o=0.0, inflate=0.0)


@functools.lru_cache(maxsize=None)
def fugatp_result():
    case = scenarios.p000.case("3dof", "static", "I")
    return ml.plan_fugatp(case.cell, case, seed=0, max_segments=5)


def figure():
    return mr.Figure(width=48, height=36, samples=1)


def axes():
    return figure().axes(xlim=(0, 1), ylim=(0, 1))


def axes3d():
    return figure().axes3d()


# ------------------------------------------------------------ strategies
def choice(*xs):
    return st.sampled_from(xs)


def maybe(s):
    return st.one_of(st.none(), s)


Q2 = vec(2, -3.2, 3.2)
Q3 = vec(3, -3.2, 3.2)
P2 = point(-3.0, 3.0)
PTS = st.one_of(point(-3.0, 3.0), mat(st.integers(0, 6), 2, -3.0, 3.0))
GRID_PTS = st.one_of(point(-0.2, 2.2), mat(st.integers(0, 6), 2, -0.2, 2.2))
BOOL_OCC = st.integers(1, 8).flatmap(lambda n: st.lists(st.lists(st.booleans(), min_size=n, max_size=n),
                                                         min_size=1, max_size=8))
AXIS = st.integers(2, 8).map(lambda n: np.linspace(-1.0, 1.0, n))
COLOR = st.one_of(choice("C0", "k", "red", "tab:blue", "#336699"), st.tuples(pos(0, 1), pos(0, 1), pos(0, 1)))
SEED = ints(0, 2 ** 32)
COST2 = choice(ml.Sphere(2), ml.Rastrigin(2), lambda X: np.sum(np.atleast_2d(X) ** 2, axis=1))
PGONS = st.lists(st.just(SQUARE), max_size=2)
CIRCLES = st.lists(st.tuples(num(-3, 3), num(-3, 3), pos(0.05, 1.0)), max_size=3)
PSD2 = st.tuples(pos(0.5, 3), num(-0.4, 0.4), pos(0.5, 3)).map(lambda t: [[t[0], t[1]], [t[1], t[2]]])
CASE = st.fixed_dictionaries({"start_a": Q3, "goal_a": point(0.5, 1.8), "start_b": Q3,
                              "goal_b": point(2.0, 3.0), "mode": choice("static", "dynamic")})
FUZZY_INPUTS = st.one_of(vec(5, -1, 1), st.fixed_dictionaries({}))


def lcp_pair(n_lo=1, n_hi=4):
    return st.integers(n_lo, n_hi).flatmap(lambda n: st.tuples(mat(n, n, -3, 3), vec(n, -3, 3)))


E = Entry
ENTRIES: dict = {}


def add(name, **kw):
    assert name not in ENTRIES, name
    ENTRIES[name] = E(**kw)


def f(fn):
    return lambda _o: fn


def m(meth):
    return lambda o: getattr(o, meth)


# ---- kinematics / IK
add("PlanarArm", target=f(ml.PlanarArm), args=dict(lengths=vec(st.integers(1, 4), 0.1, 3), base=P2,
                                                    base_angle=num(-4, 4)))
for _meth, _arg in [("fk", "q"), ("end_effector", "q"), ("jacobian", "q"), ("segments", "q")]:
    add(f"PlanarArm.{_meth}", target=m(_meth), make=arm2, args={_arg: Q2})
add("PlanarArm.fk_batch", target=m("fk_batch"), make=arm2, args=dict(Q=mat(st.integers(0, 5), 2, -3, 3)))
add("ik_jacobian", target=f(ml.ik_jacobian),
    args=dict(arm=st.just(arm2()), target=P2, q0=Q2, tol=pos(1e-12, 1e-3), max_iterations=ints(1, 50),
              damping=maybe(pos(1e-4, 1)), lower=maybe(vec(2, -4, -1)), upper=maybe(vec(2, 1, 4))))
add("ik_halfangle", target=f(ml.ik_halfangle),
    args=dict(L1=pos(0.1, 3), L2=pos(0.1, 3), targets=PTS, base=P2, base_angle=num(-4, 4)),
    nonfinite=("elbow_up", "elbow_down"))  # documented: NaN angles for unreachable targets
# ---- splines
add("cubic_spline", target=f(ml.cubic_spline),
    args=dict(t_nodes=st.just([0.0, 1.0, 2.5]), Q_nodes=mat(3, 2, -3, 3), v_start=maybe(vec(2, -1, 1)),
              v_end=maybe(vec(2, -1, 1))))
add("CubicSpline.__call__", target=lambda o: o, make=spline,
    args=dict(t=st.one_of(num(-1, 3), vec(st.integers(0, 5), -1, 3)), derivative=ints(0, 3)))
add("two_cubic", target=f(ml.two_cubic),
    args=dict(p0=num(), v0=num(-1, 1), p1=num(), p2=num(), v2=num(-1, 1), ts=pos(0.1, 3), t0=num(0, 1)))
add("TwoCubic.__call__", target=lambda o: o, make=lambda: ml.two_cubic(0.0, 0.0, 0.5, 1.2, 0.0, ts=1.0),
    args=dict(t=st.one_of(num(-1, 3), vec(st.integers(0, 5), -1, 3)), derivative=ints(0, 3)))
add("min_node_spacing", target=f(ml.min_node_spacing),
    args=dict(p0=num(), v0=num(-1, 1), p1=num(), p2=num(), v2=num(-1, 1), v_max=pos(0.1, 5)), nonfinite=("*",))
add("time_optimal_spline", target=f(ml.time_optimal_spline),
    args=dict(Q_nodes=mat(st.integers(2, 4), 2, -2, 2), v_max=pos(0.5, 2), a_max=pos(0.5, 3),
              j_max=pos(1, 20), v_start=maybe(vec(2, -0.1, 0.1)), v_end=maybe(vec(2, -0.1, 0.1)),
              xtol_rel=pos(1e-8, 1e-3), ftol_rel=pos(1e-8, 1e-3), max_evaluations=ints(1, 40)),
    weight=0.5)
# ---- potential field (paper 001)
add("PotentialField", target=f(ml.PotentialField),
    args=dict(goal=point(0, 100), obstacles=mat(st.integers(0, 4), 2, 0, 100), zeta=pos(0.1, 3), d=pos(1, 30),
              eta=pos(1, 3e4), rho0=pos(1, 20)))
for _meth in ("potential", "attractive", "repulsive", "force", "attractive_force", "repulsive_force",
              "clearance"):
    add(f"PotentialField.{_meth}", target=m(_meth), make=pfield,
        args=dict(P=st.one_of(point(0, 110), mat(st.integers(0, 5), 2, 0, 110))), nonfinite=("*",))
add("PotentialField.grid", target=m("grid"), make=pfield,
    args=dict(xs=vec(st.integers(0, 6), 0, 110), ys=vec(st.integers(0, 6), 0, 110)), nonfinite=("*",))
add("plan_gradient", target=f(ml.plan_gradient),
    args=dict(field=st.just(pfield()), start=point(0, 100), step=pos(0.5, 3), goal_tol=pos(0.5, 3),
              max_iterations=ints(1, 200), escape=st.booleans(), seed=SEED, n_walk=ints(1, 10), max_escapes=ints(0, 3)),
    names=("field",))
add("plan_arm_trajectory", target=f(ml.plan_arm_trajectory),
    args=dict(arm=st.just(ml.PlanarArm([60.0, 60.0], base=(100.0, 0.0))), field=st.just(pfield()),
              start=point(0, 60), n_nodes=ints(2, 8), elbow=choice("up", "down"), v_max=pos(0.1, 2),
              step=pos(0.5, 3), goal_tol=pos(0.5, 3), max_iterations=ints(1, 200), escape=st.booleans(),
              seed=SEED, n_walk=ints(1, 10), max_escapes=ints(0, 3)), weight=0.5)
# ---- geometry
add("Segment", target=f(ml.Segment), args=dict(a=P2, b=P2))
add("Segment.distance", target=m("distance"), make=lambda: ml.Segment((0, 0), (1, 1)), args=dict(points=PTS))
add("point_segment_distance", target=f(ml.point_segment_distance), args=dict(p=P2, a=P2, b=P2))
add("segment_segment_distance", target=f(ml.segment_segment_distance), args=dict(p0=P2, p1=P2, q0=P2, q1=P2))
add("segment_intersection", target=f(ml.segment_intersection), args=dict(p0=P2, p1=P2, q0=P2, q1=P2))
add("segments_intersect", target=f(ml.segments_intersect), args=dict(p0=P2, p1=P2, q0=P2, q1=P2))
add("point_polygon_distance", target=f(ml.point_polygon_distance),
    args=dict(p=P2, vertices=st.one_of(st.just(SQUARE), mat(st.integers(3, 6), 2, -3, 3))))
add("contour_lines", target=f(ml.contour_lines),
    args=dict(xs=st.just(np.linspace(-1, 1, 5)), ys=st.just(np.linspace(-1, 1, 4)), Z=mat(4, 5, -1, 1),
              level=num(-1, 1)))
# ---- line field, C-space (paper 000)
add("LineObstacleField", target=f(ml.LineObstacleField),
    args=dict(segments=mat(st.integers(0, 3), 4, -2, 2), goal=P2, s=pos(0.5, 3), r=pos(0.05, 1),
              beta=pos(0.5, 3), m=pos(1, 20)))
for _meth in ("potential", "attractive", "repulsive", "repulsive_vector", "gradient"):
    add(f"LineObstacleField.{_meth}", target=m(_meth), make=lfield, args=dict(P=PTS), nonfinite=("*",))
add("LineObstacleField.grid", target=m("grid"), make=lfield,
    args=dict(xs=vec(st.integers(0, 5), -2, 2), ys=vec(st.integers(0, 5), -2, 2),
              part=choice("total", "attractive", "repulsive")), nonfinite=("*",))
add("cspace_axis", target=f(ml.cspace_axis), args=dict(resolution=ints(1, 64)))
add("cspace_map", target=f(ml.cspace_map),
    args=dict(arm=st.just(arm2()), segments=maybe(mat(st.integers(0, 2), 4, -2, 2)), circles=maybe(CIRCLES),
              clearance=pos(0, 0.3), resolution=ints(1, 24)))
add("cspace_potential", target=f(ml.cspace_potential),
    args=dict(arm=st.just(arm2()), field=st.just(lfield()), resolution=ints(1, 16), samples_per_link=ints(1, 8)),
    nonfinite=("*",))
add("fitness_space", target=f(ml.fitness_space),
    args=dict(arm=st.just(arm2()), field=st.just(lfield()), goal=point(-1.5, 1.5), resolution=ints(1, 16),
              samples_per_link=ints(1, 8)), nonfinite=("*",))
# ---- fuzzy-GA two-arm planner
add("TwoArmCell", target=f(ml.TwoArmCell), args=dict(arm_a=st.just(arm3()), arm_b=st.just(arm3())))
add("TwoArmCell.paper", target=f(ml.TwoArmCell.paper), args=dict(dof=choice(3, 7, 5, 0, -1)))
add("TwoArmCell.min_distance", target=m("min_distance"), make=lambda: ml.TwoArmCell.paper(3),
    args=dict(q_a=Q3, q_b=Q3))
add("plan_fugatp", target=f(ml.plan_fugatp),
    args=dict(cell=st.just(ml.TwoArmCell.paper(3)), case=CASE, seed=SEED, fuzzy=st.booleans(), ga=st.booleans(),
              max_segments=ints(1, 4), population=ints(4, 8), generations=ints(1, 3),
              variant=choice("enhanced", "paper", "papers")),
    names=("goal_a", "goal_b", "start_a", "start_b", "mode", "case"), weight=0.3)
add("FugatpResult.trajectory", target=m("trajectory"), make=fugatp_result, args=dict(dt=pos(0.01, 0.5)))
add("fugatp_fitness", target=f(ml.fugatp_fitness),
    args=dict(arm=st.just(arm3()), q=Q3, goal=P2, lambda_ext=pos(0, 1)))
add("fugatp_link_apf", target=f(ml.fugatp_link_apf),
    args=dict(arm=st.just(arm3()), q=Q3, other=st.just(ml.PlanarArm([1.0, 1.0, 1.0], base=(3.0, 0.0))),
              q_other=Q3, s=pos(0.5, 3), r=pos(0.05, 1)))
add("fugatp_correction", target=f(ml.fugatp_correction),
    args=dict(arm=st.just(arm3()), q=Q3, goal=P2, start_error=pos(0.01, 3),
              other=st.just(ml.PlanarArm([1.0, 1.0, 1.0], base=(3.0, 0.0))), q_other=Q3))
add("fuzzy_correction_unit", target=f(ml.fuzzy_correction_unit), args={})
# ---- fuzzy systems
_FLL = ml.fuzzy_correction_unit().to_fll()
add("FuzzySystem", target=f(ml.FuzzySystem), args=dict(name=choice("f", "unit", "")))
add("FuzzySystem.from_fll", target=f(ml.FuzzySystem.from_fll),
    args=dict(text=st.one_of(st.just(_FLL), st.integers(0, len(_FLL)).map(lambda k: _FLL[:k]))),
    names=("line", "fll"))
_FS = ml.fuzzy_correction_unit
_IN0 = _FS().inputs[0]
_OUT0 = _FS().outputs[0]
add("FuzzySystem.add_input", target=m("add_input"), make=lambda: ml.FuzzySystem(),
    args=dict(name=choice("x", "y"), lo=num(-5, 0), hi=num(0.1, 5)))
add("FuzzySystem.add_output", target=m("add_output"), make=lambda: ml.FuzzySystem(),
    args=dict(name=choice("u", "v"), lo=num(-5, 0), hi=num(0.1, 5), default=num(-1, 1)))
add("FuzzySystem.add_term", target=m("add_term"), make=_FS,
    args=dict(variable=choice(_IN0, _OUT0, "nope"), name=choice("new", "T1"),
              kind=choice("triangle", "trapezoid", "gaussian", "zz"), params=vec(st.integers(2, 4), -1, 1)))
add("FuzzySystem.add_rules", target=m("add_rules"), make=_FS,
    args=dict(text=st.one_of(st.just(f"if {_IN0} is bogus then {_OUT0} is x"), st.text(max_size=30))),
    names=("rule", "rules", "line"))
add("FuzzySystem.to_fll", target=m("to_fll"), make=_FS, args={})
add("FuzzySystem.evaluate", target=m("evaluate"), make=_FS,
    args=dict(inputs=st.one_of(vec(len(_FS().inputs), -2, 2), mat(st.integers(0, 4), len(_FS().inputs), -2, 2)),
              defuzzifier=maybe(choice("centroid", "bisector", "mom", "zz"))))
add("FuzzySystem.membership", target=m("membership"), make=_FS,
    args=dict(variable=choice(_IN0, _OUT0, "nope"), term=choice(*_FS().terms(_IN0), "nope"),
              x=st.one_of(num(-2, 2), vec(st.integers(0, 4), -2, 2))))
add("FuzzySystem.terms", target=m("terms"), make=_FS, args=dict(variable=choice(_IN0, _OUT0, "nope")))
add("FuzzySystem.universe", target=m("universe"), make=_FS, args=dict(variable=choice(_IN0, _OUT0, "nope")))
# ---- optimisers
for _cls in ("COA", "MCOA", "EMCOA"):
    add(_cls, target=f(getattr(ml, _cls)),
        args=dict(lower=vec(2, -3, -0.1), upper=vec(2, 0.1, 3), population=ints(2, 10), max_iterations=ints(0, 4)),
        positional=("lower", "upper"), nonfinite=("target_cost",))
    add(f"{_cls}.run", target=m("run"),
        make=(lambda c=_cls: getattr(ml, c)([-1, -1], [1, 1], population=6, max_iterations=3)),
        args=dict(cost=COST2, seed=maybe(SEED), vectorized=st.booleans()))
add("GA.real", target=f(ml.GA.real),
    args=dict(lower=vec(2, -3, -0.1), upper=vec(2, 0.1, 3), population=ints(2, 10), generations=ints(0, 4),
              crossover=choice("blend", "uniform", "single_point", "arith"), seed=SEED),
    positional=("lower", "upper"), nonfinite=("target_cost",))
add("GA.binary", target=f(ml.GA.binary),
    args=dict(n_vars=ints(1, 3), bits=ints(1, 12), scale=st.one_of(pos(0.01, 2), vec(2, 0.01, 2)),
              population=ints(2, 10), generations=ints(0, 4)),
    positional=("n_vars", "bits", "scale"), nonfinite=("target_cost",))
add("GA.run", target=m("run"), make=lambda: ml.GA.real([-1, -1], [1, 1], population=6, generations=3),
    args=dict(cost=COST2, seed=maybe(SEED), vectorized=st.booleans()))
add("GA.decode", target=m("decode"), make=lambda: ml.GA.binary(2, 4, 0.5),
    args=dict(bits=st.lists(st.integers(0, 1), min_size=8, max_size=8)))
for _cls in ("Sphere", "Rastrigin", "Rosenbrock", "Ackley"):
    add(_cls, target=f(getattr(ml, _cls)), args=dict(dim=ints(1, 5)))
add("Objective.__call__", target=lambda o: o, make=lambda: ml.Rosenbrock(2),
    args=dict(X=st.one_of(vec(2, -3, 3), mat(st.integers(0, 4), 2, -3, 3))), positional=("X",))
add("cuckoo_immigrate", target=f(ml.cuckoo_immigrate),
    args=dict(x=num(-2, 2), best=num(-2, 2), lower=num(-3, -2), upper=num(2, 3), mc=pos(0, 3), u=pos(0, 1),
              immigration=choice("eq3", "direct", "zz")))
add("emcoa_motion_coefficient", target=f(ml.emcoa_motion_coefficient),
    args=dict(U=pos(0, 1), b=pos(0.1, 3), inside=st.booleans(), cap=pos(1, 10)))
# ---- grid maps, A*, mobile base (paper 003)
add("GridMap", target=f(ml.GridMap), args=dict(occupied=BOOL_OCC, resolution=pos(0.01, 1), origin=P2))
add("GridMap.load", target=f(ml.GridMap.load),
    args=dict(path=choice("/nonexistent/map.yaml", "", str(scenarios.data_dir() / "p003" / "zigzag.yaml"))),
    exceptions=(OSError,))
add("GridMap.save", target=m("save"), make=gridmap, args=dict(path=choice("/nonexistent/dir/m.yaml", "")),
    exceptions=(OSError,))
for _meth in ("to_cell", "is_occupied", "clearance_at"):
    add(f"GridMap.{_meth}", target=m(_meth), make=gridmap, args=dict(P=GRID_PTS))
add("GridMap.to_world", target=m("to_world"), make=gridmap,
    args=dict(C=st.one_of(st.tuples(ints(-2, 25), ints(-2, 25)), mat(st.integers(0, 4), 2, -2, 25))))
add("GridMap.inflate", target=m("inflate"), make=gridmap, args=dict(radius=pos(0, 0.5)))
add("GridMap.clearance", target=m("clearance"), make=gridmap, args={})
add("GridMap.copy", target=m("copy"), make=gridmap, args={})
add("GridMap.segment_collides", target=m("segment_collides"), make=gridmap, args=dict(a=point(-0.2, 2.2),
                                                                                      b=point(-0.2, 2.2)))
add("GridMap.polyline_collides", target=m("polyline_collides"), make=gridmap,
    args=dict(P=mat(st.integers(0, 5), 2, -0.2, 2.2)))
for _meth in ("sample_polyline", "polyline_clearance"):
    add(f"GridMap.{_meth}", target=m(_meth), make=gridmap,
        args=dict(P=mat(st.integers(0, 5), 2, -0.2, 2.2), spacing=pos(0, 0.5)))
add("GridMap.add_obstacle", target=m("add_obstacle"), make=gridmap,
    args=dict(polygon=maybe(st.just(SQUARE)), circle=maybe(st.tuples(num(0, 2), num(0, 2), pos(0.05, 0.5))),
              rectangle=maybe(st.tuples(num(0, 1), num(0, 1), num(1, 2), num(1, 2))),
              cells=maybe(mat(st.integers(0, 3), 2, 0, 19).map(lambda a: np.asarray(a, int))),
              state=choice("occupied", "free", "unknown")))
add("astar", target=f(ml.astar),
    args=dict(map=st.just(gridmap()), start=point(0.0, 2.0), goal=point(0.0, 2.0), inflate=pos(0, 0.3),
              variant=choice("length", "costmap", "zz"), r_o=pos(0, 0.8), gamma=pos(0, 2)),
    nonfinite=("length", "cost"))
add("polyline_cost", target=f(ml.polyline_cost),
    args=dict(map=st.just(gridmap()), path=mat(st.integers(1, 5), 2, -0.2, 2.2), r_o=pos(0, 0.5),
              gamma=pos(0, 2), c_coll=pos(0, 1e3), inflate=pos(0, 0.2)))
add("ViaPointCost", target=f(ml.ViaPointCost),
    args=dict(map=st.just(gridmap()), start=point(0, 0.9), goal=point(1.1, 2.0), k=ints(1, 4), r_o=pos(0, 0.5),
              gamma=pos(0.1, 2), c_coll=pos(1, 1e3), inflate=pos(0, 0.2)))
for _meth in ("cost", "terms", "path", "length", "collision_free"):
    add(f"ViaPointCost.{_meth}", target=m(_meth), make=via_cost,
        args=dict(x=st.one_of(vec(2, 0, 10), mat(st.integers(0, 3), 2, 0, 10))), positional=("x",))
add("follow_path", target=f(ml.follow_path),
    args=dict(path=mat(st.integers(1, 5), 2, -2, 2), v_max=pos(0.1, 1), a_max=pos(0.1, 1), dt=pos(0.02, 0.2),
              v0=pos(0, 0.1)))
add("Lidar", target=f(ml.Lidar),
    args=dict(range_min=pos(0.01, 0.1), range_max=pos(1, 6), fov=pos(0.5, 6.2), step=pos(0.01, 0.2),
              rate=pos(1, 20), noise_sigma=pos(0, 0.1), seed=SEED))
add("Lidar.beam_angles", target=m("beam_angles"), make=ml.Lidar, args={})
add("Lidar.scan", target=m("scan"), make=lambda: ml.Lidar(step=0.05),
    args=dict(map=st.just(gridmap()), pose=st.one_of(vec(3, 0, 2), st.tuples(num(0, 2), num(0, 2), num(-4, 4)))),
    nonfinite=("ranges",))
add("Lidar.reset", target=m("reset"), make=ml.Lidar, args=dict(seed=SEED))
add("Mecanum", target=f(ml.Mecanum), args=dict(r=pos(0.01, 0.1), half_wheelbase=pos(0.1, 0.5),
                                               half_track=pos(0.1, 0.5)))
add("Mecanum.inverse", target=m("inverse"), make=ml.Mecanum,
    args=dict(twist=st.one_of(vec(3, -1, 1), mat(st.integers(0, 4), 3, -1, 1))))
add("Mecanum.forward", target=m("forward"), make=ml.Mecanum,
    args=dict(wheels=st.one_of(vec(4, -10, 10), mat(st.integers(0, 4), 4, -10, 10))))
add("navigate", target=f(ml.navigate),
    args=dict(world_map=st.just(gridmap()), known_map=st.just(gridmap()), start=point(0.2, 0.8),
              goal=point(1.2, 1.8), planner=choice("astar", "ga", "emcoa", "zz"), seed=SEED, robot_radius=pos(0, 0.1),
              body_radius=pos(0, 0.1), v_max=pos(0.1, 1), a_max=pos(0.1, 1), dt=pos(0.05, 0.2),
              goal_tol=pos(0.05, 0.3), max_time=pos(0.5, 20), max_replans=ints(0, 2)),
    nonfinite=("length", "time"), weight=0.3)
# ---- contact dynamics, kinodynamic RRT (paper 004)
add("PointRobot", target=f(ml.PointRobot), args=dict(polygons=PGONS, circles=CIRCLES, mass=pos(0.1, 5)))
add("TwoLinkDynamics", target=f(ml.TwoLinkDynamics),
    args=dict(circles=CIRCLES, m1=pos(0.1, 3), m2=pos(0.1, 3), l1=pos(0.1, 2), l2=pos(0.1, 2), r1=pos(0.05, 1),
              r2=pos(0.05, 1), I1=pos(0.01, 1), I2=pos(0.01, 1)))
_ROBOTS = itertools.cycle((point_robot, two_link))  # Robot's methods on both concrete robots
_mk = lambda: next(_ROBOTS)()  # noqa: E731
add("Robot.mass", target=m("mass"), make=_mk, args=dict(q=Q2))
add("Robot.coriolis", target=m("coriolis"), make=_mk, args=dict(q=Q2, v=vec(2, -2, 2)))
add("Robot.contacts", target=m("contacts"), make=_mk, args=dict(q=Q2, activation=pos(0, 5)))
add("Robot.clearance", target=m("clearance"), make=_mk, args=dict(q=Q2), nonfinite=("*",))
add("Robot.in_collision", target=m("in_collision"), make=_mk, args=dict(q=Q2, margin=pos(0, 0.5)))
add("Robot.kinetic_energy", target=m("kinetic_energy"), make=_mk, args=dict(q=Q2, v=vec(2, -2, 2)))
add("TwoLinkDynamics.elbow", target=m("elbow"), make=two_link, args=dict(q=Q2))
add("TwoLinkDynamics.tip", target=m("tip"), make=two_link, args=dict(q=Q2))
_DYN_ROBOT = choice(point_robot(), two_link())
# "Mq": M and q drawn together so the valid path is square and matching
add("lcp_lemke", target=f(ml.lcp_lemke), args=dict(Mq=lcp_pair(), max_pivots=ints(0, 50)), names=("M", "q"),
    positional=("M", "q"))
add("lcp_enum", target=f(ml.lcp_enum), args=dict(Mq=lcp_pair(1, 3)), names=("M", "q"), positional=("M", "q"))
add("lcp_pgs", target=f(ml.lcp_pgs), args=dict(Mq=lcp_pair(), omega=pos(0.1, 1.9), tol=pos(1e-12, 1e-3),
                                                max_iterations=ints(0, 200)), names=("M", "q"), positional=("M", "q"))
add("complementarity_step", target=f(ml.complementarity_step),
    args=dict(robot=_DYN_ROBOT, q=Q2, v=vec(2, -1, 1), u=maybe(vec(2, -1, 1)), q_goal=maybe(Q2), Kp=maybe(PSD2),
              Kd=maybe(PSD2), h=pos(1e-3, 0.05), eps=pos(1e-3, 0.05), activation_extra=pos(0, 0.2),
              lcp=choice("lemke", "pgs", "enum", "zz")))
add("propagate", target=f(ml.propagate),
    args=dict(robot=_DYN_ROBOT, q0=Q2, v0=vec(2, -1, 1), u=maybe(vec(2, -1, 1)), q_goal=maybe(Q2),
              Kp=maybe(PSD2), Kd=maybe(PSD2), duration=pos(0.01, 0.3), h=pos(0.005, 0.05), eps=pos(1e-3, 0.05),
              method=choice("complementarity", "euler", "zz"), lcp=choice("lemke", "pgs")),
    nonfinite=("min_clearance",))
_RRT_ARGS = dict(robot=_DYN_ROBOT, start=vec(4, -1, 1), goal=vec(4, -1, 1), dt=pos(0.05, 1), h=pos(0.01, 0.05),
                 eps=pos(1e-3, 0.05), u_max=pos(0.1, 3), Kp=maybe(PSD2), Kd=maybe(PSD2), goal_tol=pos(0.01, 0.5))
add("KinoRRT", target=f(ml.KinoRRT),
    args=dict(_RRT_ARGS, propagation=choice("complementarity", "euler"), max_nodes=ints(1, 6), max_iterations=ints(0, 8),
              seed=SEED, lower=maybe(vec(4, -3, -1.5)), upper=maybe(vec(4, 1.5, 3)), goal_bias=pos(0, 1),
              input_set=choice("one_sign", "both_signs", "zz"), input_signs=maybe(choice((1, -1), (-1, -1), (1, 0))),
              stuck_rule=choice("reject", "truncate", "zz")))
add("KinoRRT.plan", target=m("plan"),
    make=lambda: ml.KinoRRT(point_robot(), (0, 0, 0, 0), (3, 0, 0, 0), dt=0.5, max_nodes=6, seed=1), args={},
    nonfinite=("*",))
add("level_expansion", target=f(ml.level_expansion),
    args=dict(_RRT_ARGS, max_levels=ints(0, 2), max_nodes=ints(1, 6), propagation=choice("complementarity", "euler"),
              input_set=choice("one_sign", "both_signs"), stuck_rule=choice("reject", "truncate")),
    nonfinite=("*",), weight=0.5)
# ---- renderer
add("render.Figure", target=f(mr.Figure), args=dict(width=ints(1, 64), height=ints(1, 64), background=COLOR,
                                                    samples=ints(0, 4), backend=maybe(choice("osmesa", "egl", "zz")),
                                                    layout=choice("constrained", "none", "zz")))
add("render.Figure.axes", target=m("axes"), make=figure,
    args=dict(rect=maybe(st.tuples(pos(0, 0.3), pos(0, 0.3), pos(0.3, 0.7), pos(0.3, 0.7))),
              xlim=st.one_of(point(-1, 1), st.none(), choice("angle", "zz")),
              ylim=st.one_of(point(-1, 1), st.none(), choice("angle", "zz")), title=choice("", "t"),
              equal_aspect=st.booleans(), grid=st.booleans()))
add("render.Figure.suptitle", target=m("suptitle"), make=figure, args=dict(s=choice("", "a title")))
add("render.Figure.axes3d", target=m("axes3d"), make=figure,
    args=dict(xlim=point(-1, 1), ylim=point(-1, 1), zlim=point(-1, 1), elev=num(-90, 90), azim=num(-360, 360)))
add("render.Figure.text", target=m("text"), make=figure, args=dict(x_px=num(0, 48), y_px=num(0, 36), s=choice("a", ""),
                                                                   size=pos(1, 20), color=COLOR))
add("render.Figure.render", target=m("render"), make=figure, args={})
add("render.Figure.save_png", target=m("save_png"), make=figure, args=dict(path=choice("/nonexistent/dir/x.png", "")),
    exceptions=(OSError,))
add("render.Figure.svg", target=m("svg"), make=figure, args={})
add("render.Figure.save_svg", target=m("save_svg"), make=figure, args=dict(path=choice("/nonexistent/dir/x.svg", "")),
    exceptions=(OSError,))
add("render.Figure.save_pdf", target=m("save_pdf"), make=figure, args=dict(path=choice("/nonexistent/dir/x.pdf", "")),
    exceptions=(OSError, RuntimeError))
add("render.Figure.save", target=m("save"), make=figure,
    args=dict(path=choice("/nonexistent/dir/x.png", "/nonexistent/x.svg", "x.jpg", ""),
              dpi=maybe(num(-10, 400))), exceptions=(OSError, RuntimeError))
_PLOT = mat(st.integers(0, 5), 2, -1, 2)
add("render.Axes.to_pixel", target=m("to_pixel"), make=axes, args=dict(x=num(-1, 2), y=num(-1, 2)))
add("render.Axes.line", target=m("line"), make=axes, args=dict(P=_PLOT, color=COLOR, width=pos(0.1, 4),
                                                               style=choice("solid", "dashed", "zz"), label=maybe(choice("l"))))
add("render.Axes.polygon", target=m("polygon"), make=axes, args=dict(P=_PLOT, fill=COLOR, edge=maybe(COLOR),
                                                                     width=pos(0.1, 4)))
add("render.Axes.circle", target=m("circle"), make=axes, args=dict(center=point(-1, 2), radius=pos(0, 1),
                                                                   fill=maybe(COLOR), edge=COLOR))
add("render.Axes.markers", target=m("markers"), make=axes, args=dict(P=_PLOT, color=COLOR, size=pos(0, 10),
                                                                     shape=choice("o", "s", "x", "zz")))
add("render.Axes.quiver", target=m("quiver"), make=axes, args=dict(P=mat(3, 2, -1, 2), V=mat(3, 2, -1, 1),
                                                                   color=COLOR, scale=pos(0.1, 2), width=pos(0.1, 2)))
add("render.Axes.contour", target=m("contour"), make=axes,
    args=dict(xs=st.just(np.linspace(0, 1, 5)), ys=st.just(np.linspace(0, 1, 4)), Z=mat(4, 5, -1, 1),
              levels=st.one_of(ints(1, 5), vec(st.integers(1, 4), -1, 1)), colormap=choice("viridis", "zz")))
add("render.Axes.heatmap", target=m("heatmap"), make=axes,
    args=dict(xs=st.just(np.linspace(0, 1, 5)), ys=st.just(np.linspace(0, 1, 4)), Z=mat(4, 5, -1, 1),
              colormap=choice("viridis", "coolwarm", "zz"), vmin=maybe(num(-2, -1)), vmax=maybe(num(1, 2))))
add("render.Axes.text", target=m("text"), make=axes, args=dict(x=num(0, 1), y=num(0, 1), s=choice("a", ""),
                                                               size=pos(1, 20), color=COLOR))
add("render.Axes.colorbar", target=m("colorbar"), make=axes, args=dict(colormap=choice("viridis", "zz"),
                                                                       vmin=num(-2, -1), vmax=num(1, 2)))
add("render.Axes.legend", target=m("legend"), make=axes,
    args=dict(loc=choice("upper right", "lower left", "best", "outside", "zz")))
_PLOT3 = mat(st.integers(0, 5), 3, -1, 1)
add("render.Axes3D.surface", target=m("surface"), make=axes3d,
    args=dict(xs=st.just(np.linspace(0, 1, 5)), ys=st.just(np.linspace(0, 1, 4)), Z=mat(4, 5, -1, 1),
              colormap=choice("viridis", "zz"), shading=st.booleans(), wireframe=st.booleans()))
add("render.Axes3D.line", target=m("line"), make=axes3d, args=dict(P=_PLOT3, color=COLOR, width=pos(0.1, 4)))
add("render.Axes3D.markers", target=m("markers"), make=axes3d, args=dict(P=_PLOT3, color=COLOR, size=pos(0, 10)))
add("render.Axes3D.voxels", target=m("voxels"), make=axes3d,
    args=dict(xs=st.just(np.linspace(0, 1, 3)), ys=st.just(np.linspace(0, 1, 4)), zs=st.just(np.linspace(0, 1, 3)),
              occupied=st.lists(st.booleans(), min_size=2 * 3 * 2, max_size=2 * 3 * 2).map(
                  lambda b: np.array(b).reshape(2, 3, 2)), color=COLOR, alpha=pos(0, 1)))
add("render.Axes3D.legend", target=m("legend"), make=axes3d, args=dict(loc=choice("upper right", "zz")))
add("render.Axes3D.colorbar", target=m("colorbar"), make=axes3d, args=dict(colormap=choice("viridis", "zz"),
                                                                            vmin=num(-1, 1), vmax=num(-1, 2)))
add("render.Axes3D.project", target=m("project"), make=axes3d, args=dict(x=num(-1, 1), y=num(-1, 1), z=num(-1, 1)))
add("render.to_rgba", target=f(mr.to_rgba), args=dict(color=COLOR))
add("render.colormap", target=f(mr.colormap), args=dict(name=choice("viridis", "coolwarm", "zz"),
                                                        t=st.one_of(pos(0, 1), vec(st.integers(0, 5), 0, 1))))
add("render.named_colors", target=f(mr.named_colors), args={})
add("render.backends", target=f(mr.backends), args={})
add("render.colormaps", target=f(mr.colormaps), args={})
# ---- scenarios (paper data)
add("scenarios.data_dir", target=f(scenarios.data_dir), args={})
add("scenarios.load_yaml", target=f(scenarios.load_yaml),
    args=dict(relpath=choice("p001/scenario.yaml", "p004/examples.yaml", "nope.yaml", "../../etc/passwd", "")))
add("scenarios.p001.load", target=f(scenarios.p001.load), args={})
add("scenarios.p001.field", target=f(scenarios.p001.field), args=dict(name=choice("field", "trap", "zz"),
                                                                      zeta=pos(0.1, 3), rho0=pos(1, 20)))
add("scenarios.p001.start", target=f(scenarios.p001.start), args=dict(name=choice("field", "trap", "zz")))
add("scenarios.p001.arm", target=f(scenarios.p001.arm), args={})
for _fn in ("cspace_data", "cspace2", "cspace3", "cases", "planner_settings"):
    add(f"scenarios.p000.{_fn}", target=f(getattr(scenarios.p000, _fn)), args={})
add("scenarios.p000.line_field", target=f(scenarios.p000.line_field), args=dict(s=pos(0.5, 3), r=pos(0.01, 0.5)))
add("scenarios.p000.cell", target=f(scenarios.p000.cell), args=dict(dof=choice("3dof", "7dof", 3, 7, "5dof", 5)))
add("scenarios.p000.case", target=f(scenarios.p000.case),
    args=dict(dof=choice("3dof", "7dof", 3, 7), mode=choice("static", "dynamic", "zz"),
              name=choice("I", "II", "III", "IV", "zz")))
add("scenarios.p003.names", target=f(scenarios.p003.names), args={})
_P3NAMES = choice(*scenarios.p003.names(), "zz")
add("scenarios.p003.description", target=f(scenarios.p003.description), args=dict(name=_P3NAMES))
add("scenarios.p003.env", target=f(scenarios.p003.env), args=dict(name=_P3NAMES))
add("scenarios.p003.scenario", target=f(scenarios.p003.scenario), args=dict(letter=choice("A", "C", "E", "Z", "")))
_SHAPE = st.one_of(st.fixed_dictionaries({"rect": st.tuples(num(0, 1), num(0, 1), num(1, 2), num(1, 2))}),
                   st.fixed_dictionaries({"circle": st.tuples(num(0, 2), num(0, 2), pos(0.05, 0.5))}),
                   st.fixed_dictionaries({"polygon": st.just(SQUARE)}),
                   st.fixed_dictionaries({"path": st.just([[0.2, 0.2], [1.0, 1.0], [1.5, 0.4]]),
                                          "width": pos(0.05, 0.3)}))
add("scenarios.p003.paint", target=f(scenarios.p003.paint),
    args=dict(grid=st.just(gridmap()), shape=_SHAPE, value=maybe(choice("occupied", "free", "unknown", "zz"))),
    names=("width", "path", "rect", "polygon", "circle", "state"))
add("scenarios.p003.render", target=f(scenarios.p003.render),
    args=dict(desc=st.just(scenarios.p003.description("two_walls")), exclude_ids=st.lists(ints(0, 8), max_size=3)),
    names=("resolution", "size", "origin", "shapes", "fill", "width", "path", "state"), weight=0.5)
add("scenarios.p004.load", target=f(scenarios.p004.load), args={})
add("scenarios.p004.example", target=f(scenarios.p004.example),
    args=dict(n=choice(1, 2, 3, 0, True), variant=maybe(choice("passages", "open", "sawtooth", "zz"))))
_EX = choice(scenarios.p004.example(1), scenarios.p004.example(2))
add("scenarios.p004.planner_options", target=f(scenarios.p004.planner_options), args=dict(ex=_EX, dt=pos(0.1, 2)))
add("scenarios.p004.rrt_options", target=f(scenarios.p004.rrt_options), args=dict(ex=_EX, dt=pos(0.1, 2)))
# ---- paper 003 runner
add("p003.via_point_cost", target=f(p003.via_point_cost),
    args=dict(env=choice("two_walls", "zigzag", "zz"), start=maybe(point(0.2, 1.0)), goal=maybe(point(0.2, 1.0))))
add("p003.optimizer", target=f(p003.optimizer),
    args=dict(method=choice("ga", "coa", "mcoa", "emcoa", "astar", "zz"), lower=vec(2, -3, -0.1), upper=vec(2, 0.1, 3)),
    nonfinite=("target_cost",))
add("p003.plan_global", target=f(p003.plan_global),
    args=dict(env=choice("two_walls", "zigzag", "zz"), method=choice("ga", "emcoa", "coa", "zz"), seed=SEED,
              max_iterations=ints(0, 2), population=ints(2, 6)),
    names=("env", "method", "seed", "max_iterations", "population", "generations", "name"),
    nonfinite=("length", "cost"), weight=0.2)
add("p003.run_once", target=f(p003.run_once),
    args=dict(env_name=choice("u_shape", "zz"), method=choice("astar", "zz"), seed=SEED),
    nonfinite=("time", "length"), weight=0.1)
add("p003.compare", target=f(p003_tasks.compare),
    args=dict(envs=st.just(["u_shape"]), methods=choice(["astar"], ["zz"]), seeds=ints(0, 1), out=st.none(),
              progress=st.just(False)), nonfinite=("*",), weight=0.1)
_ROW = st.fixed_dictionaries({"env": choice("e"), "method": choice("m", "n"), "seed": ints(0, 3), "success": st.booleans(),
                              "status": choice("reached"), "time": pos(0, 10), "length": pos(0, 10),
                              "cpu_time": pos(0, 1), "replans": ints(0, 2), "collided": st.booleans()})
add("p003.path_cost", target=f(p003.path_cost),
    args=dict(map=st.just(gridmap()), path=mat(st.integers(1, 5), 2, -0.2, 2.2), decimate=st.booleans()))
add("p003.env_names", target=f(p003.env_names), args={})
add("p003.summarize", target=f(p003.summarize), args=dict(rows=st.lists(_ROW, min_size=1, max_size=4)),
    nonfinite=("*",))
add("p003.write_csv", target=f(p003.write_csv), args=dict(rows=st.lists(_ROW, max_size=3),
                                                          path=choice("/nonexistent/dir/x.csv")),
    exceptions=(OSError,))
add("p003.main", target=f(p003_tasks.main), args=dict(argv=st.just(["compare", "--seeds", "0"])),
    names=("seeds", "envs", "methods"), exceptions=(SystemExit,))  # argparse exits on unknown options

# Public names that are not entry points of their own, with the reason.
EXCLUDED = {
    "scenarios.p000.ArmCase": "frozen dataclass record; validated where it is used (plan_fugatp)",
    "scenarios.p003.Environment": "dataclass record of already-validated maps",
    "p003.GlobalPlanResult": "result dataclass",
    "p003.global_plan": "a sweep task (motionlab.experiments); its check() and the errors are tested in "
                        "test_experiments.py",
}


# ------------------------------------------------------------ enumeration
def _class_entries(prefix, cls):
    out = []
    init = vars(cls).get("__init__")
    has_ctor = init is not None and not isinstance(init, type(object.__init__))
    if dataclasses_is(cls):
        has_ctor = True
    if has_ctor:
        out.append(prefix)
    for k, v in vars(cls).items():
        if isinstance(v, property) or (k.startswith("_") and k != "__call__"):
            continue
        if isinstance(v, (staticmethod, classmethod)) or callable(v) or type(v).__name__ == "instancemethod":
            if type(v) is cls:  # enum members
                continue
            out.append(f"{prefix}.{k}")
    return out


def dataclasses_is(cls):
    import dataclasses

    return dataclasses.is_dataclass(cls)


def public_entry_points():
    """Every public callable of the package, named as in ENTRIES."""
    names = []

    def scan_module(mod, prefix, own_only, every=False):
        for n in (None if every else getattr(mod, "__all__", None)) or dir(mod):
            if n.startswith("_"):
                continue
            o = getattr(mod, n)
            if isinstance(o, types.ModuleType):
                continue
            if own_only and getattr(o, "__module__", None) != mod.__name__:
                continue
            if inspect.isclass(o):
                if issubclass(o, BaseException) or "__members__" in vars(o):
                    continue
                names.extend(_class_entries(prefix + n, o))
            elif callable(o):
                names.append(prefix + n)

    scan_module(_core, "", False)
    scan_module(_core._render, "render.", False)
    scan_module(scenarios, "scenarios.", True)
    for paper in papers.names():  # every paper's scenario module, found as the package finds them
        mod = papers.module(paper, "scenario")
        if mod is not None:
            scan_module(mod, f"scenarios.{paper}.", True)
    scan_module(p003, "p003.", True)
    scan_module(p003_tasks, "p003.", True, every=True)  # its __all__ lists the sweep tasks only
    return sorted(set(names))


def test_every_public_entry_point_has_a_strategy():
    found = set(public_entry_points())
    missing = sorted(found - set(ENTRIES) - set(EXCLUDED))
    assert not missing, f"public callables without a fuzzing entry: {missing}"
    stale = sorted(set(ENTRIES) - found)
    assert not stale, f"entries for names that are not public callables: {stale}"
    assert len(ENTRIES) > 150


def test_enumeration_sees_a_new_public_callable(monkeypatch):
    monkeypatch.setattr(_core, "brand_new_planner", lambda x: x, raising=False)
    assert "brand_new_planner" in public_entry_points()


# ------------------------------------------------------------ the property
COUNTS: collections.Counter = collections.Counter()
OUTCOMES: dict = collections.defaultdict(collections.Counter)


@pytest.fixture(scope="module", autouse=True)
def _summary():
    yield
    path = os.environ.get("MOTIONLAB_FUZZ_SUMMARY")
    if path:
        data = {"profile": os.environ.get("HYPOTHESIS_PROFILE", "ci"),
                "entries": len(ENTRIES), "total_examples": sum(COUNTS.values()),
                "per_entry": {k: {"examples": COUNTS[k], "outcomes": dict(OUTCOMES[k])} for k in sorted(COUNTS)}}
        with open(path, "w", encoding="utf-8") as fh:
            json.dump(data, fh, indent=1, sort_keys=True)


def _draw_kwargs(data, entry):
    names = list(entry.args)
    mode = data.draw(st.sampled_from(["valid", "one", "one", "several"]), label="mode")
    if not names:
        mode = "valid"
    bad = set()
    if mode == "one":
        bad = {data.draw(st.sampled_from(names), label="hostile argument")}
    elif mode == "several":
        bad = {n for n in names if data.draw(st.booleans(), label=f"{n} hostile")}
    kwargs = {}
    for n in names:
        kwargs[n] = data.draw(hostile() if n in bad else entry.args[n], label=n)
        if n in bad and n in PATH_ARGS:
            kwargs[n] = _confine(kwargs[n])
    if "Mq" in kwargs:  # LCP pairs: one hostile draw each for M and q
        mq = kwargs.pop("Mq")
        if "Mq" in bad:
            kwargs["M"], kwargs["q"] = data.draw(hostile(), label="M"), data.draw(hostile(), label="q")
        else:
            kwargs["M"], kwargs["q"] = mq
    return kwargs, bool(bad)


PATH_ARGS = {"path", "out", "relpath"}


def _confine(v):
    """A hostile file name that stays inside the scratch folder the call runs in."""
    if isinstance(v, str):
        return v.replace("/", "_").replace("~", "_")
    if isinstance(v, bytes):
        return v.replace(b"/", b"_").replace(b"~", b"_")
    return v


@pytest.mark.parametrize("name", sorted(ENTRIES))
def test_fuzz(name, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # whatever a call writes lands in a scratch folder
    entry = ENTRIES[name]
    n = max(3, int(round(settings.default.max_examples * entry.weight)))
    if not entry.args:
        n = min(n, 3)

    @settings(max_examples=n)
    @given(data=st.data())
    def run(data):
        kwargs, hostile_used = _draw_kwargs(data, entry)
        COUNTS[name] += 1
        out = check_call(entry, name, kwargs, hostile_used)
        OUTCOMES[name][out.kind] += 1

    run()
