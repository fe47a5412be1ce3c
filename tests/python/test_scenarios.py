import numpy as np
import pytest

import motionlab as ml


def test_p001_scenario_is_paper_table3():
    sc = ml.scenarios.p001.load()
    assert sc["field"]["obstacles"] == [[30.0, 10.0], [30.0, 50.0], [50.0, 10.0]]
    assert sc["field"]["start"] == [0.0, 0.0] and sc["field"]["goal"] == [100.0, 100.0]


def test_p001_arm_reaches_every_path_point():
    # docs/models/p001.md: every path point must satisfy |L1 - L2| <= r <= L1 + L2 for the chosen arm
    arm = ml.scenarios.p001.arm()
    f = ml.scenarios.p001.field()
    p = ml.plan_gradient(f, ml.scenarios.p001.start())
    r = np.linalg.norm(p.path - np.asarray(arm.base), axis=1)
    L1, L2 = arm.lengths
    assert (r <= L1 + L2).all() and (r >= abs(L1 - L2)).all()


def test_p001_default_path_leaves_the_diagonal_and_reaches_the_goal():
    # issue 14 acceptance: the default field's path bends round the obstacles
    # (more than min_offset away from the start-goal diagonal) and still arrives
    sc = ml.scenarios.p001.load()
    fs = sc["field"]
    f = ml.scenarios.p001.field()
    p = ml.plan_gradient(f, ml.scenarios.p001.start(), step=fs["step"], goal_tol=fs["goal_tol"])
    assert p.status.name == "reached"
    assert np.linalg.norm(p.path[-1] - fs["goal"]) < fs["goal_tol"]
    # distance to the line y = x through start (0, 0) and goal (100, 100), by hand
    off = np.abs(p.path[:, 1] - p.path[:, 0]) / np.sqrt(2.0)
    assert sc["table2_scan"]["min_offset"] >= 10.0
    assert off.max() > sc["table2_scan"]["min_offset"], off.max()
    assert f.clearance(p.path).min() > 1.0                 # and keeps clear of every obstacle
    # it turns to the side of the swapped reading of table 2 (y > x), not to (6, 4)
    first = p.path[np.argmax(off > 1.0)]
    assert first[1] > first[0]


def test_p001_literal_table2_turn_is_impossible_for_any_gains():
    # At (5, 5) the downhill direction never has Fx > 0 > Fy (a step to (6, 4)):
    # the nearest obstacle (30, 10) pushes mostly in -x, and (30, 50), which
    # pushes more in -y, is farther away, so the repulsion's x part is the larger.
    rng = np.random.default_rng(1)
    for _ in range(300):
        eta = 10 ** rng.uniform(2, 8)
        rho0 = rng.uniform(1.0, 200.0)
        d = rng.uniform(1.0, 200.0)
        F = ml.scenarios.p001.field(eta=eta, rho0=rho0, d=d).force(np.array([5.0, 5.0]))
        assert not (F[0] > 0 > F[1]), (eta, rho0, d, F)
        assert F[1] >= F[0] - 1e-12 * np.abs(F).max()


def test_p001_trap_keeps_its_own_gains():
    t = ml.scenarios.p001.field("trap")
    assert (t.eta, t.rho0) == (2e4, 15.0)


def test_load_returns_a_copy():
    a = ml.scenarios.p001.load()
    a["field"]["goal"] = [0, 0]
    assert ml.scenarios.p001.load()["field"]["goal"] == [100.0, 100.0]


def test_unknown_field_scenario():
    with pytest.raises(ValueError, match="name"):
        ml.scenarios.p001.field("nope")


@pytest.mark.parametrize(
    "call, arg",
    [
        (lambda: ml.scenarios.load_yaml(None), "relpath"),
        (lambda: ml.scenarios.load_yaml("nope.yaml"), "relpath"),
        (lambda: ml.scenarios.load_yaml("p001\0.yaml"), "relpath"),  # was "embedded null byte"
        (lambda: ml.scenarios.load_yaml("../../README.md"), "relpath"),  # outside the data folder
        (lambda: ml.scenarios.p001.field(np.zeros(0)), "name"),  # used to be numpy's truth-value error
        (lambda: ml.scenarios.p001.start("zz"), "name"),  # used to be a KeyError
        (lambda: ml.scenarios.p000.case("3dof", "zz", "I"), "mode"),
        (lambda: ml.scenarios.p000.case("3dof", "static", -3), "name"),
        (lambda: ml.scenarios.p000.case(True, "static", "I"), "dof"),
        (lambda: ml.scenarios.p000.cell(np.array([3])), "dof"),
    ],
)
def test_scenario_helpers_name_the_bad_argument(call, arg):
    with pytest.raises(ValueError, match=f"^{arg}:"):
        call()
