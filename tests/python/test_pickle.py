"""The model objects pickle (and deep-copy) and come back behaving
identically: the same outputs, bit for bit, on the same inputs. One object
also goes through a spawned process pool, the way a sweep sends it to a
worker."""
import copy
import pickle
from concurrent.futures import ProcessPoolExecutor
import multiprocessing

import numpy as np
import pytest

import motionlab as ml
from motionlab import _pickle

RNG = np.random.default_rng(20261219)


def _grid():
    m = ml.GridMap(np.zeros((30, 40), bool), 0.25, origin=(-1.0, 0.5))
    m.add_obstacle(rectangle=(2.0, 1.5, 3.0, 5.5))
    m.add_obstacle(circle=(6.0, 3.0, 0.6), state="unknown")
    return m


def _fuzzy():
    fs = ml.fuzzy_correction_unit()
    fs.defuzzifier = "centroid"
    return fs


def _handmade_fuzzy():
    fs = ml.FuzzySystem("tip")
    fs.add_input("service", 0.0, 10.0)
    fs.add_term("service", "poor", "left_shoulder", [0.0, 5.0])
    fs.add_term("service", "good", "triangle", [0.1, 5.3, 9.7])
    fs.add_term("service", "great", "right_shoulder", [1.0 / 3.0, 10.0])
    fs.add_output("tip", 0.0, 30.0, default=7.25)
    fs.add_term("tip", "low", "triangle", [0.0, 5.0, 10.0])
    fs.add_term("tip", "high", "trapezoid", [10.0, 20.0, 25.0, 30.0])
    fs.add_rules("if service is poor then tip is low\nif service is great or service is good then tip is high with 0.7")
    return fs


def _cost():
    env = ml.scenarios.p003.env("u_shape")
    return ml.ViaPointCost(env.map, env.start, env.goal, k=3, r_o=0.5, gamma=1.5, c_coll=500.0, inflate=0.1)


def _points(n=40, lo=-5.0, hi=5.0):
    return RNG.uniform(lo, hi, (n, 2))


def _same(a, b):
    """Bitwise equality of nested outputs (arrays by dtype, shape and bytes)."""
    if isinstance(a, (list, tuple)):
        return type(a) is type(b) and len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()
    if isinstance(a, float):
        return isinstance(b, float) and a.hex() == b.hex()
    return a == b


def _opt_run(opt, cost):
    r = opt.run(cost, seed=5)
    return [r.best, r.best_cost, r.evaluations, list(r.history), r.status.name]


# name -> (make the object, its behaviour: obj -> comparable outputs)
CASES = {
    "PlanarArm": (lambda: ml.PlanarArm([0.7, 1.3, 0.45], base=(0.25, -1.0), base_angle=0.3),
                  lambda a: [a.fk_batch(RNG.uniform(-3, 3, (20, 3))), a.jacobian([0.1, 0.2, 0.3]), a.reach]),
    "TwoArmCell": (lambda: ml.TwoArmCell.paper(3),
                   lambda c: [c.min_distance(q, -q) for q in RNG.uniform(-2, 2, (10, 3))]),
    "Segment": (lambda: ml.Segment((0.1, 0.2), (1.7, -0.3)), lambda s: [s.distance(_points()), s.length]),
    "PotentialField": (lambda: ml.PotentialField((100, 100), [(30, 10, 2.0), (30, 50, 0.0)], zeta=1.3, d=17.0,
                                                 eta=1.5e4, rho0=12.0),
                       lambda f: [f.potential(_points(50, 0, 100)), f.force(_points(50, 0, 100)),
                                  f.grid(np.linspace(0, 100, 7), np.linspace(0, 100, 5)),
                                  ml.plan_gradient(f, (0, 0), escape=True, seed=3).path]),
    "LineObstacleField": (lambda: ml.LineObstacleField([[1, 1, 2, 3], [0, -1, 0, -1]], (4, 4), s=1.7, r=0.2,
                                                       beta=1.5, m=8.0),
                          lambda f: [f.potential(_points()), f.gradient(_points()), f.repulsive_vector(_points())]),
    "GridMap": (_grid, lambda m: [m.occupied, m.unknown, m.clearance(), m.bounds, m.inflate(0.3).occupied,
                                  ml.astar(m, (0.0, 1.0), (8.0, 7.0)).path]),
    "FuzzySystem": (_fuzzy, lambda fs: [fs.evaluate(RNG.uniform(-1, 1, (30, 3))), fs.to_fll(), fs.name,
                                        fs.defuzzifier]),
    "Sphere": (lambda: ml.Sphere(3), lambda f: f(RNG.uniform(-2, 2, (8, 3)))),
    "Rastrigin": (lambda: ml.Rastrigin(2), lambda f: f(RNG.uniform(-2, 2, (8, 2)))),
    "Rosenbrock": (lambda: ml.Rosenbrock(4), lambda f: f(RNG.uniform(-2, 2, (8, 4)))),
    "Ackley": (lambda: ml.Ackley(2), lambda f: f(RNG.uniform(-2, 2, (8, 2)))),
    "ViaPointCost": (_cost, lambda c: [c(RNG.uniform(c.lower, c.upper, (25, c.dim))), c.lower, c.upper,
                                       c.terms(RNG.uniform(c.lower, c.upper)).cost]),
    "GA": (lambda: ml.GA.real([-2, -1], [2, 3], population=12, generations=6, selection="roulette",
                              crossover="uniform", mutation_sigma=0.3, elites=2, seed=9),
           lambda g: _opt_run(g, ml.Rastrigin(2)) + [g.options]),
    "COA": (lambda: ml.COA([-3] * 2, [3] * 2, max_iterations=6, motion_coefficient=1.7, seed=2),
            lambda o: _opt_run(o, ml.Rastrigin(2)) + [o.options]),
    "MCOA": (lambda: ml.MCOA([-3] * 2, [3, 4], max_iterations=6, sigma=0.2, immigration="eq3"),
             lambda o: _opt_run(o, ml.Rastrigin(2)) + [o.options]),
    "EMCOA": (lambda: ml.EMCOA([-3] * 2, [3] * 2, max_iterations=6, b=2.0, mc_cap=5.0, population=10),
              lambda o: _opt_run(o, ml.Rastrigin(2)) + [o.options]),
    "Mecanum": (lambda: ml.Mecanum(0.05, 0.2, 0.17),
                lambda b: [b.inverse(RNG.uniform(-1, 1, (9, 3))), b.forward(RNG.uniform(-1, 1, (9, 4)))]),
    "PointRobot": (lambda: ml.PointRobot(polygons=[[(0, 0), (1, 0), (1, 1), (0, 1)]], circles=[(3, 0.5, 0.5)],
                                         mass=2.5),
                   lambda r: [[r.clearance(p) for p in _points(10, 1.2, 2.8)], r.mass((0.1, 0.2)),
                              ml.propagate(r, (2.0, 2.0), (0.0, 0.0), u=(-1.0, -1.5), duration=0.5).q]),
    "TwoLinkDynamics": (lambda: ml.TwoLinkDynamics([(1.5, 0.5, 0.2)], m1=1.2, l2=0.8, I2=0.05),
                        lambda r: [r.mass((0.3, -0.2)), r.coriolis((0.3, -0.2), (0.5, 0.1)), r.clearance((0.1, 0.4)),
                                   r.params]),
}


def test_every_pickled_class_has_a_case():
    assert sorted(_pickle.PICKLED) == sorted(CASES), "add a case for each class motionlab._pickle registers"


def _check(name, clone):
    make, behave = CASES[name]
    a = make()
    b = clone(a)
    assert type(b) is type(a)
    state = RNG.bit_generator.state
    out_a = behave(a)
    RNG.bit_generator.state = state  # the same inputs for the copy
    out_b = behave(b)
    assert _same(out_a, out_b), name


@pytest.mark.parametrize("protocol", [2, pickle.HIGHEST_PROTOCOL])
@pytest.mark.parametrize("name", sorted(CASES))
def test_round_trip_behaves_identically(name, protocol):
    _check(name, lambda o: pickle.loads(pickle.dumps(o, protocol=protocol)))


@pytest.mark.parametrize("name", ["GridMap", "ViaPointCost", "EMCOA", "FuzzySystem"])
def test_deepcopy_behaves_identically(name):
    _check(name, copy.deepcopy)


def test_handmade_fuzzy_system_round_trip():
    a = _handmade_fuzzy()
    b = pickle.loads(pickle.dumps(a))
    x = np.linspace(-1.0, 11.0, 97)[:, None]  # also outside the range (clamped) and where no rule fires
    assert _same(a.evaluate(x), b.evaluate(x))
    assert b.evaluate({"service": 0.0})["tip"] == a.evaluate({"service": 0.0})["tip"]


def test_binary_ga_round_trip():
    a = ml.GA.binary(3, 7, [0.1, 0.03, 1.0 / 3.0], generations=5, crossover="single_point")
    b = pickle.loads(pickle.dumps(a))
    assert _same([b.coding, b.bits, b.scale, b.lower, b.upper], [a.coding, a.bits, a.scale, a.lower, a.upper])
    assert _same(_opt_run(a, ml.Sphere(3)), _opt_run(b, ml.Sphere(3)))


def test_unpickled_map_is_independent():
    a = _grid()
    b = pickle.loads(pickle.dumps(a))
    b.add_obstacle(circle=(0.0, 1.0, 0.3))
    assert not a.is_occupied((0.0, 1.0)) and b.is_occupied((0.0, 1.0))


# ---- a spawned worker --------------------------------------------------------
def _plan_in_worker(opt, cost):
    """Runs in the worker process: the optimiser and the cost arrive pickled."""
    r = opt.run(cost, seed=11)
    return r.best, r.best_cost, r.evaluations


def test_objects_work_through_a_spawn_pool():
    cost = _cost()
    opt = ml.EMCOA(cost.lower, cost.upper, max_iterations=4, population=8)
    with ProcessPoolExecutor(max_workers=1, mp_context=multiprocessing.get_context("spawn")) as pool:
        best, best_cost, evaluations = pool.submit(_plan_in_worker, opt, cost).result(timeout=120)
    here = opt.run(cost, seed=11)
    assert best.tobytes() == here.best.tobytes()
    assert best_cost.hex() == here.best_cost.hex()
    assert evaluations == here.evaluations
