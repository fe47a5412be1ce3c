import numpy as np
import pytest

import motionlab as ml


def test_p001_scenario_is_paper_table3():
    sc = ml.scenarios.p001.load()
    assert sc["field"]["obstacles"] == [[30.0, 10.0], [30.0, 50.0], [50.0, 10.0]]
    assert sc["field"]["start"] == [0.0, 0.0] and sc["field"]["goal"] == [100.0, 100.0]


def test_p001_arm_reaches_every_path_point():
    # spec 01: every path point must satisfy |L1 - L2| <= r <= L1 + L2 for the chosen arm
    arm = ml.scenarios.p001.arm()
    f = ml.scenarios.p001.field()
    p = ml.plan_gradient(f, ml.scenarios.p001.start())
    r = np.linalg.norm(p.path - np.asarray(arm.base), axis=1)
    L1, L2 = arm.lengths
    assert (r <= L1 + L2).all() and (r >= abs(L1 - L2)).all()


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
