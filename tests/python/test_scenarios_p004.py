"""The paper 004 scenarios: the paper's numbers, our choices checked for what
they must do, and the same data as the C++ / Octave builder."""
import numpy as np
import pytest

import motionlab as ml

P004 = ml.scenarios.p004


def test_paper_values():
    e1, e2 = P004.example(1), P004.example(2)
    assert e1["start"].tolist() == [0.4, 0.9, 0.0, 0.0] and e1["goal"].tolist() == [5.0, 0.5, 0.0, 0.0]
    assert e1["h"] == 0.01 and e1["eps"] == 0.01 and e1["robot"].mass_value == 1.0
    assert np.array_equal(e1["Kp"], np.eye(2)) and np.array_equal(e1["Kd"], np.eye(2))
    assert e2["start"].tolist() == [0.227, 1.947, 0.0, 0.0] and e2["goal"].tolist() == [0.57, 0.17, 0.0, 0.0]
    assert np.array_equal(e2["Kp"], 3 * np.eye(2)) and np.array_equal(e2["Kd"], 4 * np.eye(2))
    assert e2["dt"] == 2.0 and e2["h"] == 0.01
    p = e2["robot"].params
    assert (p["m1"], p["m2"], p["l1"], p["l2"], p["r1"], p["r2"]) == (1, 1, 1, 1, 0.5, 0.5)
    # eq. 10 with uniform rods: alpha = 1/12 + 1/12 + 1/4 + (1 + 1/4), beta = 1/2, delta = 1/12 + 1/4
    assert e2["robot"].alpha == pytest.approx(5 / 3) and e2["robot"].beta == 0.5
    assert e2["robot"].delta == pytest.approx(1 / 3)


def test_same_numbers_as_the_core_builder():
    # tests/cpp/test_rrt.cpp and ml_p004_example use the core's p004_example;
    # these are its obstacle numbers.
    e1, e2 = P004.example(1), P004.example(2)
    teeth = [[[1.0, 0.0], [2.0, 0.0], [1.5, 1.3]], [[1.8, 2.0], [2.3, 0.6], [2.8, 2.0]],
             [[2.6, 0.0], [3.6, 0.0], [3.1, 1.3]], [[3.4, 2.0], [3.9, 0.6], [4.4, 2.0]]]
    assert [t.tolist() for t in e1["teeth"]] == teeth
    assert len(e1["walls"]) == 4 and e1["domain"] == [0.0, 5.5, 0.0, 2.0]
    assert e2["circles"].tolist() == [[0.542, 0.54, 0.132], [1.326, 1.225, 0.146], [0.843, 0.905, 0.143]]
    assert P004.example(2, "open")["circles"].tolist() == [[0.155, 1.412, 0.197], [0.795, 1.112, 0.259],
                                                            [1.249, 1.225, 0.181]]
    assert e1["input_signs"].tolist() == [1, -1] and e2["input_signs"].tolist() == [-1, -1]
    assert {e1["input_set"], e2["input_set"], e1["stuck_rule"], e2["stuck_rule"]} == {"one_sign", "reject"}
    assert e1["lower"].tolist() == [0, 0, -2, -2] and e1["upper"].tolist() == [5.5, 2, 2, 2]


@pytest.mark.parametrize("n", [1, 2])
def test_choices_do_what_they_must(n):
    ex = P004.example(n)
    robot = ex["robot"]
    s, g = ex["start"][:2], ex["goal"][:2]
    assert robot.clearance(s) > ex["eps"] and robot.clearance(g) > ex["eps"]
    line = s + np.linspace(0, 1, 201)[:, None] * (g - s)
    assert min(robot.clearance(q) for q in line) < 0      # the straight line crosses an obstacle
    # the straight PD pull under plain Euler collides
    e = ml.propagate(robot, s, ex["start"][2:], q_goal=g, Kp=ex["Kp"], Kd=ex["Kd"], duration=ex["duration"],
                     method="euler")
    assert e.collision


def test_example1_not_star_shaped_teeth_overlap():
    ex = P004.example(1)
    floor_tips = [t[:, 1].max() for t in ex["teeth"] if t[:, 1].min() == 0.0]
    ceiling_tips = [t[:, 1].min() for t in ex["teeth"] if t[:, 1].max() == 2.0]
    assert min(floor_tips) > max(ceiling_tips)            # zig-zag: no straight corridor


def test_example2_open_circles_only_touch_link2():
    ex = P004.example(2, "open")
    c = ex["circles"]
    assert (np.hypot(c[:, 0], c[:, 1]) - c[:, 2] > ex["params"]["l1"]).all()


def test_example2_passages_by_cspace_sampling():
    # free width at start and goal below 0.3 rad; the open variant has none at the start
    from motionlab.papers.p004 import figures as p004

    ex = P004.example(2)
    for q in (ex["start"][:2], ex["goal"][:2]):
        assert 2 * ex["eps"] < p004.free_width(q, step=2e-3, directions=60) < 0.3
    assert p004.free_width(ex["start"][:2], scene="open", step=1e-2, directions=30) > 1.0
    # one circle within link 1's reach: its C-obstacle is a wall in q1 (the same for every q2)
    c = ex["circles"]
    inside = np.hypot(c[:, 0], c[:, 1]) - c[:, 2] < ex["params"]["l1"]
    assert inside.sum() == 1
    ang = np.arctan2(c[inside, 1], c[inside, 0])[0]
    assert all(ex["robot"].clearance((ang, q2)) < 0 for q2 in np.linspace(-np.pi, np.pi, 13))


def test_bad_example_number():
    with pytest.raises(ValueError, match="^n"):
        P004.example(3)
    with pytest.raises(ValueError, match="^n"):
        P004.example(True)
    with pytest.raises(ValueError, match="^variant"):
        P004.example(2, "closed")
    with pytest.raises(ValueError, match="^variant"):
        P004.example(1, "open")


@pytest.mark.parametrize(
    "call, arg",
    [
        (lambda: ml.scenarios.p004.example(np.zeros(0)), "n"),  # used to be numpy's truth-value error
        (lambda: ml.scenarios.p004.example(1.0), "n"),
        (lambda: ml.scenarios.p004.planner_options(None), "ex"),  # used to be a TypeError from subscripting
        (lambda: ml.scenarios.p004.rrt_options({"dt": 1.0}), "ex"),
    ],
)
def test_helpers_name_the_bad_argument(call, arg):
    with pytest.raises(ValueError, match=f"^{arg}:"):
        call()
