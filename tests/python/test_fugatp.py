"""Fuzzy-GA two-arm planner through the Python bindings and the p000 case table."""
import math
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

import motionlab as ml

ROOT = Path(__file__).resolve().parents[2]


def test_scenario_cases_match_the_spec_table():
    cases = ml.scenarios.p000.cases()
    assert len(cases) == 11
    assert [c for c in cases if c[1] == "dynamic"] == [("7dof", "dynamic", n) for n in ("I", "II", "III")]
    c = ml.scenarios.p000.case("7dof", "static", "V")
    # Degrees in the file, radians here.
    np.testing.assert_allclose(c.start_a, np.radians([85, -25, -25, -35, 0, 0, 0]))
    assert c.goal_a == (2.75, -1.705) and c.mode == "static" and not c.dynamic
    assert c.paper == {"segments": 170, "seconds": 35, "per_segment": 0.20}
    cell = c.cell
    assert cell.arm_b.base.tolist() == [5.95, 0.0]
    assert cell.arm_b.base_angle == pytest.approx(math.pi)
    # B's zero pose ends at the B goal of tables 1-2 (x_B - reach).
    np.testing.assert_allclose(cell.arm_b.end_effector(np.zeros(7)), [1.75, 0.0], atol=1e-12)
    with pytest.raises(ValueError, match="^name: no case"):
        ml.scenarios.p000.case("7dof", "static", "VI")
    with pytest.raises(ValueError, match="^dof"):
        ml.scenarios.p000.case("5dof", "static", "I")


def test_octave_case_table_matches_the_yaml():
    data = yaml.safe_load((ROOT / "data/p000/cases.yaml").read_text())
    text = (ROOT / "bindings/octave/inst/ml_p000_case.m").read_text()
    rows = re.findall(r"'(\wdof)', '(\w+)',\s+'(\w+)',\s+\[([^\]]*)\],\s+\[([^\]]*)\],\s+\[([^\]]*)\],\s+"
                      r"\[([^\]]*)\],\s+\[([^\]]*)\]", text)
    assert len(rows) == 11
    for dof, mode, name, sa, ga, sb, gb, paper in rows:
        spec = data["cases"][dof][mode][name]
        num = lambda s: [float(x) for x in s.split()]  # noqa: E731
        assert num(sa) == spec["start_a"] and num(ga) == spec["goal_a"]
        assert num(sb) == spec["start_b"] and num(gb) == spec["goal_b"]
        p = data["paper_results"][dof][mode][name]
        assert num(paper) == [p["segments"], p["seconds"], p["per_segment"]]


def test_fitness_matches_eq4_by_hand():
    arm = ml.PlanarArm([0.7, 0.7, 0.7])
    q = [0.4, -0.3, 0.2]
    tip = arm.end_effector(q)
    goal = (1.0, -0.5)
    err = math.hypot(tip[0] - goal[0], tip[1] - goal[1])
    R = math.hypot(*tip)
    assert ml.fugatp_fitness(arm, q, goal, lambda_ext=0.3) == pytest.approx(1 / (1 + err + 0.3 * (1 - R / 2.1)))


def test_plan_reaches_and_records_consistently():
    case = ml.scenarios.p000.case("3dof", "static", "I")
    r = ml.plan_fugatp(case.cell, case, seed=2)
    assert r.status == ml.PlanStatus.reached and r.status.name == "reached"
    k = r.segments
    assert r.q_a.shape == (k + 1, 3) and r.dq_a.shape == (k, 3) and r.min_distance.shape == (k,)
    np.testing.assert_allclose(np.diff(r.q_a, axis=0), r.dq_a, atol=1e-12)
    tip = case.cell.arm_a.end_effector(r.q_a[-1])
    assert math.hypot(tip[0] - case.goal_a[0], tip[1] - case.goal_a[1]) < 0.01
    assert r.min_distance.min() > 0.1
    np.testing.assert_array_equal(r.dq_b, 0.0)  # B frozen
    tr = r.trajectory(dt=0.05)
    np.testing.assert_allclose(tr.times, 0.05 * np.arange(k + 1))
    np.testing.assert_allclose(tr.q[:, :3], r.q_a)
    # Central differences with rest before/after: numpy's gradient on the padded series.
    padded = np.vstack([r.q_a[:1], r.q_a, r.q_a[-1:]])
    np.testing.assert_allclose(tr.qd[:, :3], (padded[2:] - padded[:-2]) / 0.1, atol=1e-9)
    assert "reached" in repr(r)


def test_dynamic_case_moves_both_arms():
    case = ml.scenarios.p000.case("7dof", "dynamic", "II")
    r = ml.plan_fugatp(case.cell, case, seed=0)
    assert r.status.name == "reached" and r.dynamic
    assert r.error_a[-1] < 0.01 and r.error_b[-1] < 0.01
    assert np.abs(r.dq_b).max() > 0
    assert r.min_distance.min() > 0.1


def test_fuzzy_off_collides_and_ga_off_stalls():
    # Against a moving arm only the units keep the arms apart.
    dyn = ml.scenarios.p000.case("7dof", "dynamic", "II")
    r = ml.plan_fugatp(dyn.cell, dyn, seed=0, fuzzy=False)
    assert r.status.name == "collision"
    assert r.min_distance[-1] <= 0.1
    # Eq. 4 alone (no units, no obstacle term, no detour) runs into B.
    case = ml.scenarios.p000.case("3dof", "static", "II")
    r = ml.plan_fugatp(case.cell, case, seed=0, fuzzy=False, apf_weight=0.0, apf_weight_settled=0.0, detour=0.0)
    assert r.status.name == "collision"
    assert r.min_distance[-1] <= 0.1
    with pytest.raises(ValueError, match="fuzzy_gate"):
        ml.plan_fugatp(case.cell, case, fuzzy_gate=2)  # 0 and 1 are accepted as false and true (Octave spells them so)
    r = ml.plan_fugatp(case.cell, case, seed=0, ga=False)
    assert r.status.name in ("local_minimum", "oscillation")


def test_seeded_runs_are_identical():
    case = ml.scenarios.p000.case("7dof", "static", "I")
    a = ml.plan_fugatp(case.cell, case, seed=5, max_segments=50)
    b = ml.plan_fugatp(case.cell, case, seed=5, max_segments=50)
    np.testing.assert_array_equal(a.q_a, b.q_a)
    np.testing.assert_array_equal(a.dq_ga_a, b.dq_ga_a)


def test_correction_inputs_and_propagation():
    cell = ml.TwoArmCell.paper(3)
    q = [0.3, -0.15, -0.2]
    own, inputs = ml.fugatp_correction(cell.arm_a, q, (1.9, -0.5), 2.0, cell.arm_b, [0, 0, 0], kappa=0.0)
    prop, _ = ml.fugatp_correction(cell.arm_a, q, (1.9, -0.5), 2.0, cell.arm_b, [0, 0, 0], kappa=0.5)
    np.testing.assert_allclose(prop, [own[0] + 0.5 * own[1] + 0.25 * own[2], own[1] + 0.5 * own[2], own[2]],
                               atol=1e-15)
    assert inputs.shape == (3, 3)
    apf = ml.fugatp_link_apf(cell.arm_a, q, cell.arm_b, [0, 0, 0])
    assert np.all(np.diff(apf) <= 0)  # links i..n: fewer links, less potential
    np.testing.assert_allclose(inputs[:, 1], np.minimum(1.0, apf / (1.0 * (0.5 - 0.1))))


def test_validation():
    case = ml.scenarios.p000.case("3dof", "static", "I")
    cell = case.cell
    good = dict(start_a=case.start_a, goal_a=case.goal_a, start_b=case.start_b, goal_b=case.goal_b, mode="static")
    assert ml.plan_fugatp(cell, good, max_segments=3).status.name == "max_iterations"
    with pytest.raises(ValueError, match="^goal_a"):
        ml.plan_fugatp(cell, {**good, "goal_a": (5.0, 0.0)})
    with pytest.raises(ValueError, match="^goal_a"):
        ml.plan_fugatp(cell, {**good, "goal_a": (float("nan"), 0.0)})
    with pytest.raises(ValueError, match="^start_a"):
        ml.plan_fugatp(cell, {**good, "start_a": [0.0] * 7})
    with pytest.raises(ValueError, match="^case.mode"):
        ml.plan_fugatp(cell, {**good, "mode": "sideways"})
    with pytest.raises(ValueError, match="^case"):
        ml.plan_fugatp(cell, {"start_a": case.start_a})
    with pytest.raises(ValueError, match="^colour"):
        ml.plan_fugatp(cell, good, colour=1)
    with pytest.raises(ValueError, match="^population"):
        ml.plan_fugatp(cell, good, population=0)
    with pytest.raises(ValueError, match="^population"):
        ml.plan_fugatp(cell, good, population=2.5)
    with pytest.raises(ValueError, match="^q_a"):
        cell.min_distance([0, 0], [0, 0, 0])


def test_trajectory_dt_whose_square_underflows_is_an_error():
    # found by fuzzing: dt = 1e-300 gave qdd = 0/0 = NaN for joints at rest
    case = ml.scenarios.p000.case("3dof", "static", "I")
    r = ml.plan_fugatp(case.cell, case, seed=0, max_segments=5)
    with pytest.raises(ValueError, match="^dt: too small"):
        r.trajectory(1e-300)
    t = r.trajectory(0.5)  # a normal dt still gives the central differences
    np.testing.assert_allclose(t.qd[1], (t.q[2] - t.q[0]) / 1.0)
    np.testing.assert_allclose(t.qdd[1], (t.q[2] - 2 * t.q[1] + t.q[0]) / 0.25)


def test_paper_variant_is_eq4_plus_the_units():
    case = ml.scenarios.p000.case("3dof", "static", "II")
    on = ml.plan_fugatp(case.cell, case, seed=3, variant="paper")
    off = ml.plan_fugatp(case.cell, case, seed=3, variant="paper", fuzzy=False)
    # Until the units first act the two runs are the same eq. 4 GA steps (no obstacle term in the GA).
    acts = np.flatnonzero(np.abs(on.dq_fuzzy_a).sum(axis=1) > 0)
    assert acts.size > 0
    k = int(acts[0])
    np.testing.assert_array_equal(on.dq_ga_a[: k + 1], off.dq_ga_a[: k + 1])
    # The units are its only avoidance: with them it keeps r and reaches, without them it collides.
    assert on.status.name == "reached" and on.min_distance.min() > 0.1
    assert off.status.name == "collision" and off.min_distance[-1] <= 0.1
    # The variant's defaults are overridable: with the enhanced planner's kappa and gain it stalls here.
    weak = ml.plan_fugatp(case.cell, case, seed=3, variant="paper", kappa=0.5, correction_gain=1.0, s=0.5)
    assert weak.status.name in ("oscillation", "local_minimum")


def test_variant_errors_name_variant():
    case = ml.scenarios.p000.case("3dof", "static", "I")
    with pytest.raises(ValueError, match="^variant"):
        ml.plan_fugatp(case.cell, case, variant="papers")
    with pytest.raises(ValueError, match="^variant"):
        ml.plan_fugatp(case.cell, case, variant=1)
    with pytest.raises(ValueError, match="^correction_gain"):
        ml.plan_fugatp(case.cell, case, correction_gain=0.0)
    import motionlab.experiments as ex

    with pytest.raises(ValueError, match="^variant"):
        ex.p000_fugatp_case("3dof", "static", "I", variant="fuzzy")
    r = ex.p000_fugatp_case("3dof", "static", "II", seed=0, variant="paper")
    assert r["reached"] and r["route"] in ("cw", "ccw") and r["max_correction_deg"] > 3.0
