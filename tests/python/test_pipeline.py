import numpy as np
import pytest

import motionlab as ml


def _setup():
    arm = ml.PlanarArm([60.0, 60.0], base=(100.0, 0.0))
    f = ml.PotentialField([100, 100], [[30, 10], [30, 50], [50, 10]])
    return arm, f


def test_pipeline_nodes_ik_and_timing():
    arm, f = _setup()
    tr = ml.plan_arm_trajectory(arm, f, [0, 0], n_nodes=9, v_max=0.5)
    assert tr.status == ml.PipelineStatus.ok and tr.status.name == "ok"
    assert tr.q_nodes.shape == (9, 2) and tr.nodes.shape == (9, 2)
    # FK of the joint spline at the node times lands on the Cartesian nodes
    Q = tr.spline(tr.t_nodes)
    P = np.array([arm.end_effector(q) for q in Q])
    np.testing.assert_allclose(P, tr.nodes, atol=1e-8)
    # equal node spacing and the velocity limit met (dense check, not only nodes)
    np.testing.assert_allclose(np.diff(tr.t_nodes), tr.ts, rtol=1e-12)
    t = np.linspace(tr.t_nodes[0], tr.t_nodes[-1], 20001)
    v = np.abs(tr.spline(t, derivative=1)).max()
    assert v <= 0.5 + 1e-9 and v > 0.5 * 0.999


def test_pipeline_statuses():
    arm, f = _setup()
    short = ml.PlanarArm([30.0, 30.0], base=(100.0, 0.0))
    assert ml.plan_arm_trajectory(short, f, [0, 0]).status.name == "unreachable"
    trap = ml.PotentialField([100, 100], [[50, 50]])
    tr = ml.plan_arm_trajectory(arm, trap, [0, 0])
    assert tr.status.name == "path_failed" and tr.path.status.name != "reached"


@pytest.mark.parametrize("kwargs, arg", [
    (dict(start=[np.nan, 0]), "start"),
    (dict(start=[0, 0, 0]), "start"),
    (dict(start=[0, 0], elbow="sideways"), "elbow"),
    (dict(start=[0, 0], n_nodes=1), "n_nodes"),
    (dict(start=[0, 0], v_max=-1.0), "v_max"),
    (dict(start=[30, 10]), "start"),
])
def test_pipeline_validation(kwargs, arg):
    arm, f = _setup()
    with pytest.raises(ValueError, match=arg):
        ml.plan_arm_trajectory(arm, f, **kwargs)
