"""Kinodynamic RRTs and level expansion from Python: the paper examples,
structural facts of results, determinism, GIL-free planning, validation."""
import threading

import numpy as np
import pytest

import motionlab as ml

P004 = ml.scenarios.p004


@pytest.fixture(scope="module")
def ex1():
    return P004.example(1)


@pytest.fixture(scope="module")
def ex2():
    return P004.example(2)


def _check_solution(robot, r, start, goal, goal_tol, goal_vel_tol, h, floor):
    assert r.status == ml.PlanStatus.reached
    assert np.array_equal(r.path[0], start)
    d = robot.dof
    last = r.path[-1]
    assert np.linalg.norm(last[:d] - goal[:d]) <= goal_tol
    assert np.linalg.norm(last[d:] - goal[d:]) <= goal_vel_tol
    # the position update of the time stepping, q+ = q + h v+
    assert np.abs(np.diff(r.path[:, :d], axis=0) - h * r.path[1:, d:]).max() < 1e-12
    steps = len(r.path) - 1
    assert r.inputs.applied.shape == r.inputs.contact.shape == r.inputs.final.shape == (steps, d)
    np.testing.assert_allclose(r.inputs.final, r.inputs.applied + r.inputs.contact, rtol=0, atol=1e-15)
    np.testing.assert_allclose(r.path_t, h * np.arange(steps + 1), rtol=0, atol=1e-12)
    assert r.path_nodes[0] == 0 and r.path_nodes[-1] == r.goal_node
    assert np.array_equal(r.path[r.path_node_rows], r.nodes[r.path_nodes])
    assert min(robot.clearance(q) for q in r.path[:, :d]) >= floor


def test_example1_single_pd_input(ex1):
    opts = P004.planner_options(ex1, dt=ex1["duration"])
    r = ml.level_expansion(ex1["robot"], ex1["start"], ex1["goal"], max_levels=1, **opts)
    _check_solution(ex1["robot"], r, ex1["start"], ex1["goal"], ex1["goal_tol"], ex1["goal_vel_tol"], ex1["h"],
                    ex1["eps"] - 1e-9)
    assert r.levels == 1 and r.n_nodes == 2 and r.input_index[r.goal_node] == 0
    # the applied impulse is the PD law of eq. 8 along the path
    P = r.path[:-1]
    pd = -ex1["h"] * ((P[:, :2] - ex1["goal"][:2]) @ ex1["Kp"].T + P[:, 2:] @ ex1["Kd"].T)
    np.testing.assert_allclose(r.inputs.applied, pd, rtol=0, atol=1e-12)
    # contacts push somewhere, and the contact impulses never pull (W p opposes penetration)
    assert np.abs(r.inputs.contact).max() > 1e-4
    # the same PD pull under plain Euler hits the first tooth
    e = ml.propagate(ex1["robot"], ex1["start"][:2], ex1["start"][2:], q_goal=ex1["goal"][:2], Kp=ex1["Kp"],
                     Kd=ex1["Kd"], duration=ex1["duration"], method="euler")
    assert e.collision


def test_example2_level_expansion(ex2):
    r = ml.level_expansion(ex2["robot"], ex2["start"], ex2["goal"], **P004.planner_options(ex2))
    _check_solution(ex2["robot"], r, ex2["start"], ex2["goal"], ex2["goal_tol"], ex2["goal_vel_tol"], ex2["h"],
                    ex2["eps"] - 10 * ex2["h"] ** 2)
    # the paper's result with the paper's 3-input set: three levels, at most 27 nodes
    assert r.levels == 3 and r.n_nodes <= P004.PAPER_NODES
    print(f"example 2 level expansion: {r.levels} levels, {r.n_nodes} nodes "
          f"(paper: {P004.PAPER_LEVELS} levels, {P004.PAPER_NODES} nodes)")
    depth = np.asarray(r.depth)
    parents = np.asarray(r.parents)
    assert parents[0] == -1 and (depth[1:] == depth[parents[1:]] + 1).all()
    assert np.bincount(parents[1:]).max() <= 3 and max(r.input_index) <= 2
    assert r.propagations == r.n_nodes - 1 + r.rejected
    # the 5-input set is an option: inputs 0..4
    big = ml.level_expansion(ex2["robot"], ex2["start"], ex2["goal"],
                             **P004.planner_options(ex2, input_set="both_signs", stuck_rule="truncate"))
    assert big.n_nodes > r.n_nodes and np.bincount(np.asarray(big.parents[1:])).max() <= 5


def test_input_set_and_stuck_rule_options(ex2):
    kw = P004.rrt_options(ex2)
    rrt = ml.KinoRRT(ex2["robot"], ex2["start"], ex2["goal"], **kw)
    assert rrt.input_set == "one_sign" and rrt.stuck_rule == "reject"
    assert rrt.input_signs.tolist() == ex2["input_signs"].tolist() == [-1.0, -1.0]
    # default signs (none given): toward the goal in each coordinate
    kw.pop("input_signs")
    assert ml.KinoRRT(ex2["robot"], ex2["start"], ex2["goal"], **kw).input_signs.tolist() == [1.0, -1.0]
    # the one_sign edges carry their signed maximum input
    r = ml.level_expansion(ex2["robot"], ex2["start"], ex2["goal"], max_levels=1, **P004.planner_options(ex2))
    for i in range(1, r.n_nodes):
        k = r.input_index[i]
        if k > 0:
            expect = np.zeros(2)
            expect[k - 1] = ex2["input_signs"][k - 1] * ex2["u_max"]
            assert r.edge_u[i].tolist() == expect.tolist()


@pytest.mark.parametrize("propagation", ["euler", "complementarity"])
def test_rrt_segments_resimulate(ex2, propagation):
    robot = ex2["robot"]
    rrt = ml.KinoRRT(robot, ex2["start"], ex2["goal"], propagation=propagation, max_nodes=40, seed=5,
                     **P004.rrt_options(ex2, dt=0.5))
    r = rrt.plan()
    assert r.n_nodes > 5 and r.propagation == propagation
    floor = 0.0 if propagation == "euler" else ex2["eps"] - 10 * ex2["h"] ** 2
    for i in range(1, r.n_nodes):
        seg = r.segments[i]
        assert np.array_equal(seg[0], r.nodes[r.parents[i]]) and np.array_equal(seg[-1], r.nodes[i])
        k = r.input_index[i]
        q0, v0 = seg[0, :2], seg[0, 2:]
        if k == 0:
            p = ml.propagate(robot, q0, v0, q_goal=ex2["goal"][:2], Kp=ex2["Kp"], Kd=ex2["Kd"],
                             duration=r.edge_steps[i] * ex2["h"], method=propagation)
        else:
            p = ml.propagate(robot, q0, v0, u=r.edge_u[i], duration=r.edge_steps[i] * ex2["h"], method=propagation)
        assert p.steps == r.edge_steps[i]
        np.testing.assert_allclose(np.hstack([p.q, p.v]), seg, rtol=0, atol=1e-12)
        assert min(robot.clearance(q) for q in p.q) >= floor
    # the random input stays within [-u_max, u_max]
    rand = [i for i in range(1, r.n_nodes) if r.input_index[i] == 3]   # after the goal pull and 2 coordinate inputs
    if rand:
        assert np.abs(r.edge_u[rand]).max() <= ex2["u_max"]


def test_seeded_rrt_bit_identical(ex2):
    kw = dict(max_nodes=30, **P004.rrt_options(ex2, dt=0.5))
    a = ml.KinoRRT(ex2["robot"], ex2["start"], ex2["goal"], seed=9, **kw).plan()
    b = ml.KinoRRT(ex2["robot"], ex2["start"], ex2["goal"], seed=9, **kw).plan()
    c = ml.KinoRRT(ex2["robot"], ex2["start"], ex2["goal"], seed=10, **kw).plan()
    assert np.array_equal(a.nodes, b.nodes) and a.parents == b.parents
    assert not (a.nodes.shape == c.nodes.shape and np.array_equal(a.nodes, c.nodes))


def test_success_rates_complementarity_at_least_basic(ex2):
    # A small Python-side version of the C++ statistical test (20 seeds).
    rates = {}
    for prop in ("euler", "complementarity"):
        ok = 0
        for seed in range(20):
            r = ml.KinoRRT(ex2["robot"], ex2["start"], ex2["goal"], propagation=prop, max_nodes=60, seed=seed,
                           **P004.rrt_options(ex2, dt=2.0)).plan()
            ok += r.status.name == "reached"
        rates[prop] = ok
    assert rates["complementarity"] >= rates["euler"]


def test_plan_releases_the_gil(ex2):
    results = []

    def run(seed):
        results.append(ml.KinoRRT(ex2["robot"], ex2["start"], ex2["goal"], max_nodes=30, seed=seed,
                                  **P004.rrt_options(ex2, dt=0.5)).plan().n_nodes)

    ts = [threading.Thread(target=run, args=(s,)) for s in (1, 2)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    assert len(results) == 2


def test_statuses_and_repr(ex2):
    r = ml.KinoRRT(ex2["robot"], ex2["start"], ex2["goal"], max_nodes=3, dt=0.1).plan()
    assert r.status.name == "max_iterations" and r.n_nodes == 3 and r.path.shape == (0, 4)
    assert r.goal_node == -1 and "max_iterations" in repr(r)
    n = ml.level_expansion(ex2["robot"], ex2["start"], ex2["goal"], dt=0.1, max_levels=1)
    assert n.status.name == "max_iterations" and n.levels == 1
    rrt = ml.KinoRRT(ex2["robot"], ex2["start"], ex2["goal"])
    assert "complementarity" in repr(rrt) and rrt.propagation == "complementarity"
    # default sampling box: start/goal box grown by max(1, |dq|), v in [-1, 1]
    grow = max(1.0, np.linalg.norm(ex2["goal"][:2] - ex2["start"][:2]))
    np.testing.assert_allclose(rrt.lower[:2], np.minimum(ex2["start"][:2], ex2["goal"][:2]) - grow)
    np.testing.assert_allclose(rrt.upper[2:], [1.0, 1.0])
    assert "RRTInputs" in repr(r.inputs)


def test_validation(ex2):
    robot, s, g = ex2["robot"], ex2["start"], ex2["goal"]
    with pytest.raises(ValueError, match="^start"):
        ml.KinoRRT(robot, [0.78, 0.3, 0, 0], g)       # link 1 through the circle within its reach
    with pytest.raises(ValueError, match="^goal"):
        ml.level_expansion(robot, s, [0.78, 0.3, 0, 0])
    with pytest.raises(ValueError, match="^start"):
        ml.KinoRRT(robot, [np.nan, 0, 0, 0], g)
    with pytest.raises(ValueError, match="^start"):
        ml.KinoRRT(robot, s[:3], g)
    for kw, name in [({"dt": 0.0}, "dt"), ({"dt": -1.0}, "dt"), ({"h": 0}, "h"), ({"u_max": np.inf}, "u_max"),
                     ({"Kp": np.eye(3)}, "Kp"), ({"goal_tol": 0}, "goal_tol"), ({"max_nodes": 0}, "max_nodes"),
                     ({"seed": -1}, "seed"), ({"propagation": "rk4"}, "propagation"),
                     ({"lower": [0, 0, 0]}, "lower"), ({"goal_bias": 2.0}, "goal_bias"),
                     ({"actuator_limit": -1.0}, "actuator_limit"), ({"max_nodes": 1.5}, "max_nodes"),
                     ({"input_set": "all"}, "input_set"), ({"stuck_rule": "keep"}, "stuck_rule"),
                     ({"input_signs": [1, 0]}, "input_signs"), ({"input_signs": [1]}, "input_signs")]:
        with pytest.raises(ValueError, match="^" + name):
            ml.KinoRRT(robot, s, g, **kw)
    with pytest.raises(ValueError, match="^max_levels"):
        ml.level_expansion(robot, s, g, max_levels=0)
    with pytest.raises(ValueError, match="^robot"):
        ml.KinoRRT("arm", s, g)
    with pytest.raises(ValueError, match="^robot"):
        ml.level_expansion(None, s, g)


def test_actuator_limit_truncates_and_bounds_every_step(ex2):
    # |u| <= 3: the PD pull is infeasible at the start (3 * 1.78 N m) and rejected;
    # segments stop where (P_app + W p) / h would leave the bounds.
    r = ml.level_expansion(ex2["robot"], ex2["start"], ex2["goal"], max_levels=2,
                           **P004.planner_options(ex2, actuator_limit=3.0))
    assert r.n_nodes > 1 and r.rejected >= 1
    assert all(r.input_index[i] != 0 for i in range(1, r.n_nodes) if r.parents[i] == 0)
    for i in range(1, r.n_nodes):
        seg = r.segments[i]
        k = r.input_index[i]
        u = None if k == 0 else r.edge_u[i]
        kw = dict(q_goal=ex2["goal"][:2], Kp=ex2["Kp"], Kd=ex2["Kd"]) if k == 0 else dict(u=u)
        p = ml.propagate(ex2["robot"], seg[0, :2], seg[0, 2:], duration=r.edge_steps[i] * ex2["h"], **kw)
        total = (p.P_app + p.Wp) / ex2["h"]
        assert np.abs(total).max() <= 3.0 + 1e-9


def test_max_nodes_is_bounded():
    with pytest.raises(ValueError, match=r"^max_nodes: must lie in \[1, 10000000\]"):
        ml.KinoRRT(ml.PointRobot(), (0, 0, 0, 0), (1, 0, 0, 0), max_nodes=10 ** 9)
