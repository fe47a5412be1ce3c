"""Complementarity time stepping from Python: a point on a flat floor,
non-penetration over random runs, the recorded impulses, early stops,
Euler collision rejection and argument errors."""
import numpy as np
import pytest

import motionlab as ml

FLOOR = [(-50, -5), (50, -5), (50, 0), (-50, 0)]


def test_step_onto_floor_lands_on_the_margin():
    robot = ml.PointRobot(polygons=[FLOOR])
    r = ml.complementarity_step(robot, (0.3, 0.015), (0.2, -1.0))
    assert r.status == ml.StepStatus.ok and r.contacts == 1
    assert r.q[1] == pytest.approx(0.01, abs=1e-14)
    # v+_y = (eps - y) / h, p = v+_y - v_y (unit mass)
    assert r.v[1] == pytest.approx(-0.5, abs=1e-12)
    assert r.p[0] == pytest.approx(0.5, abs=1e-12)
    np.testing.assert_allclose(r.Wp, [0, 0.5], atol=1e-12)


def test_random_runs_never_penetrate_convex_obstacles():
    tri = [(1, 0), (2, 0), (1.5, 1.2)]
    robot = ml.PointRobot(polygons=[tri, FLOOR], circles=[(0.3, 1.5, 0.4)])
    rng = np.random.default_rng(2)
    pushed = 0
    for _ in range(30):
        q0 = rng.uniform((-0.5, 0.1), (3, 2.5))
        if robot.clearance(q0) < 0.01:
            continue
        p = ml.propagate(robot, q0, rng.normal(size=2), q_goal=rng.uniform((-0.5, -1), (3, 2.5)),
                         Kp=4 * np.eye(2), Kd=0.5 * np.eye(2), duration=3.0)
        assert p.status != ml.StepStatus.blocked
        qs = p.q
        assert min(robot.clearance(x) for x in qs) >= 0.01 - 1e-12
        pushed += np.abs(p.Wp).max() > 0
    assert pushed > 5


def test_propagation_records_the_equations_of_motion():
    arm = ml.TwoLinkDynamics([(1.2, 0.9, 0.3), (-0.5, 1.0, 0.25), (0.4, -1.3, 0.35)])
    qg, h = np.array([2.5, -0.5]), 0.01
    p = ml.propagate(arm, (0.2, 0.3), (0, 0), q_goal=qg, Kp=3 * np.eye(2), Kd=4 * np.eye(2), duration=3.0)
    assert p.q.shape == (p.steps + 1, 2) and p.Wp.shape == (p.steps, 2)
    for k in range(p.steps):
        q, v, v1 = p.q[k], p.v[k], p.v[k + 1]
        C = arm.coriolis(q, v)
        np.testing.assert_allclose(arm.mass(q) @ (v1 - v), -h * C @ v + p.Wp[k] + p.P_app[k], atol=1e-12)
        np.testing.assert_allclose(p.P_app[k], -h * (3 * (q - qg) + 4 * v), atol=1e-14)
    assert np.abs(p.Wp).max() > 0


def test_blocked_stuck_infeasible():
    gap = ml.PointRobot(polygons=[[(-1, -1), (0, -1), (0, 1), (-1, 1)], [(0.015, -1), (1, -1), (1, 1), (0.015, 1)]])
    r = ml.complementarity_step(gap, (0.0075, 0), (0, 0.3))
    assert r.status.name == "blocked" and r.lcp_status.name == "ray_termination"
    floor = ml.PointRobot(polygons=[FLOOR])
    p = ml.propagate(floor, (0.5, 0.01), (0, 0), q_goal=(0.5, -2), duration=1.0)
    assert p.status.name == "stuck" and p.steps == 2
    r = ml.complementarity_step(floor, (0, 1), (0, 0), u=(2.5, 0), u_max=2)
    assert r.status.name == "infeasible_input"
    r = ml.complementarity_step(floor, (0, 1), (0, 0), u=(1.5, -2), u_max=2)
    assert r.status.name == "ok"
    p = ml.propagate(floor, (0, 0.5), (0, -1), duration=2.0, u_max=(2, 2))
    assert p.status.name == "infeasible_input" and p.stopped_early


def test_euler_stops_before_collision():
    floor = ml.PointRobot(polygons=[FLOOR])
    p = ml.propagate(floor, (0, 0.505), (0.1, -1), duration=2.0, method="euler")
    assert p.status.name == "blocked" and p.collision and p.steps == 50
    free = ml.propagate(floor, (0, 2), (0, 0), q_goal=(1, 3), duration=1.0, method="euler")
    comp = ml.propagate(floor, (0, 2), (0, 0), q_goal=(1, 3), duration=1.0)
    np.testing.assert_allclose(free.q, comp.q, atol=1e-14)


def test_errors():
    robot = ml.PointRobot()
    with pytest.raises(ValueError, match="^q"):
        ml.complementarity_step(robot, (0, 0, 0), (0, 0))
    with pytest.raises(ValueError, match="^v0"):
        ml.propagate(robot, (0, 0), (np.nan, 0))
    with pytest.raises(ValueError, match="^u"):
        ml.propagate(robot, (0, 0), (0, 0), u=(1, 0), q_goal=(1, 1))
    with pytest.raises(ValueError, match="^Kp"):
        ml.propagate(robot, (0, 0), (0, 0), q_goal=(1, 1), Kp=np.eye(3))
    with pytest.raises(ValueError, match="^h"):
        ml.propagate(robot, (0, 0), (0, 0), h=0)
    with pytest.raises(ValueError, match="^duration"):
        ml.propagate(robot, (0, 0), (0, 0), duration=-1)
    with pytest.raises(ValueError, match="^method"):
        ml.propagate(robot, (0, 0), (0, 0), method="rk4")
    with pytest.raises(ValueError, match="^lcp"):
        ml.propagate(robot, (0, 0), (0, 0), lcp="dantzig")
    with pytest.raises(ValueError, match="^u_min"):
        ml.propagate(robot, (0, 0), (0, 0), u_min=(1, 1), u_max=(0, 0))


def test_a_state_inside_an_obstacle_is_an_error():
    # docs/models/conventions.md: like the planners' start, a state in collision is invalid input
    wall = ml.PointRobot(polygons=[[(1, -5), (2, -5), (2, 5), (1, 5)]])
    with pytest.raises(ValueError, match="^q: is in collision"):
        ml.complementarity_step(wall, (1.5, 0), (0, 0))
    with pytest.raises(ValueError, match="^q0: is in collision"):
        ml.propagate(wall, (1.5, 0), (0, 0), q_goal=(3, 1))
    arm = ml.TwoLinkDynamics([(1.5, 0.0, 0.2)])  # the tip of the stretched arm (2, 0) is free, link 2 crosses
    with pytest.raises(ValueError, match="^q0: is in collision"):
        ml.propagate(arm, (0.0, 0.0), (0, 0))
    assert ml.propagate(wall, (0.5, 0), (0, 0), duration=0.05).q[0].tolist() == [0.5, 0.0]  # free start: fine
