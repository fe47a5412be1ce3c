"""The paper-003 helpers: one planner call for every method, the comparison
runner's CSV, and the summary statistics."""
import csv
import math
import subprocess
import sys

import numpy as np
import pytest

import motionlab as ml
from motionlab.papers.p003 import runner as p003
from motionlab.papers.p003 import tasks


def _densely_free(inflated, path):
    for a, b in zip(path[:-1], path[1:]):
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / (0.1 * inflated.resolution))))
        for t in np.linspace(0, 1, n + 1):
            if inflated.is_occupied(a + t * (b - a)):
                return False
    return True


@pytest.mark.parametrize("method", p003.METHODS)
@pytest.mark.parametrize("env", ["two_walls", "u_shape"])
def test_reported_free_paths_are_free(env, method):
    e = ml.scenarios.p003.env(env)
    inflated = e.map.inflate(p003.SETTINGS["robot_radius"])
    for seed in range(2):
        r = p003.plan_global(e, method, seed)
        assert r.status in ("reached", "no_path")
        assert r.collision_free == (r.status == "reached")
        assert r.path[0].tolist() == pytest.approx(e.start.tolist())
        assert r.path[-1].tolist() == pytest.approx(e.goal.tolist())
        if r.collision_free:
            assert _densely_free(inflated, r.path)
            assert r.length == pytest.approx(np.linalg.norm(np.diff(r.path, axis=0), axis=1).sum())
            assert r.length >= np.linalg.norm(e.goal - e.start) - 1e-9
        assert r.cpu_time >= 0 and r.evaluations > 0
        if method == "astar":
            break  # deterministic


def test_plan_global_matches_native_adapter_for_astar():
    # The Python helper and navigate's native adapter plan the same A* path:
    # the first plan of a navigate run on the known map.
    e = ml.scenarios.p003.env("u_shape")
    p = p003.plan_global(e, "astar")
    n = ml.navigate(e.map, e.map, e.start, e.goal, planner="astar")
    np.testing.assert_allclose(n.log[0].path, p.path, atol=1e-12)
    assert n.status == ml.PlanStatus.reached and not n.collided


def test_plan_global_validation():
    with pytest.raises(ValueError, match="^method:"):
        p003.plan_global("u_shape", "dstar")
    with pytest.raises(ValueError, match="^method:"):
        p003.optimizer("pso", [0], [1])
    with pytest.raises(ValueError, match="^env_name:"):
        p003.run_once("kitchen", "astar", 0)
    with pytest.raises(ValueError, match="^b:"):
        p003.run_once("u_shape_unknown", "emcoa", 0, b=0.5)
    with pytest.raises(ValueError, match="^envs:"):
        tasks.compare(envs=["kitchen"], seeds=1, progress=False)
    with pytest.raises(ValueError, match="^methods:"):
        tasks.compare(methods=["rrt"], seeds=1, progress=False)
    with pytest.raises(ValueError, match="^seeds:"):
        tasks.compare(seeds=0, progress=False)


def test_compare_csv_columns_and_rows(tmp_path):
    out = tmp_path / "r.csv"
    rows = tasks.compare(envs=["u_shape", "u_shape_unknown"], methods=["astar", "mcoa"], seeds=2, out=str(out),
                        progress=False)
    assert len(rows) == 2 * 2 * 2
    with open(out, newline="") as fh:
        rd = list(csv.reader(fh))
    assert rd[0] == p003.CSV_COLUMNS
    assert len(rd) == 1 + 8
    assert {(r[0], r[1]) for r in rd[1:]} == {(e, m) for e in ("u_shape", "u_shape_unknown") for m in ("astar", "mcoa")}
    for r in rows:
        assert not r["collided"]
        if r["success"]:
            assert r["time"] >= r["length"] / 0.3 - 1e-9
        else:
            assert math.isnan(r["time"])
    # A* is deterministic and succeeds on both maps.
    a = [r for r in rows if r["method"] == "astar"]
    assert all(r["success"] for r in a)
    assert a[0]["time"] == a[1]["time"]
    s = {(d["env"], d["method"]): d for d in p003.summarize(rows)}
    assert s[("u_shape", "astar")]["success_rate"] == 1.0
    assert s[("u_shape", "astar")]["time_sd"] == 0.0
    assert s[("u_shape_unknown", "astar")]["length_best"] == pytest.approx(a[-1]["length"])


def test_summarize_statistics():
    rows = [{"env": "e", "method": "m", "success": ok, "time": t, "length": 2 * t, "cpu_time": 0.5}
            for ok, t in [(True, 1.0), (True, 2.0), (True, 6.0), (False, math.nan)]]
    s = p003.summarize(rows)[0]
    assert s["runs"] == 4 and s["success_rate"] == 0.75
    assert s["time_mean"] == 3.0 and s["time_best"] == 1.0
    assert s["time_sd"] == pytest.approx(np.std([1, 2, 6], ddof=1))
    assert s["length_mean"] == 6.0


def test_run_once_plans_any_known_map():
    # Known maps other than u_shape are planned and driven the same way.
    row = p003.run_once("two_walls", "emcoa", 3, max_iterations=5)
    p = p003.plan_global("two_walls", "emcoa", 3, max_iterations=5)
    assert row["success"] == p.collision_free and row["cost"] == p.cost and row["evaluations"] == p.evaluations
    if p.collision_free:
        assert row["length"] == pytest.approx(ml.follow_path(p.path).length)


def test_compare_in_a_process_pool_gives_the_same_rows():
    kw = dict(envs=["u_shape", "u_shape_unknown"], methods=["emcoa", "astar"], seeds=2, progress=False)
    a = tasks.compare(**kw)
    b = tasks.compare(**kw, n_workers=2)
    strip = lambda rows: [{k: v for k, v in r.items() if k != "cpu_time"} for r in rows]  # noqa: E731
    assert [(r["env"], r["method"], r["seed"]) for r in b] == [(e, m, s) for e in kw["envs"] for m in kw["methods"]
                                                               for s in range(2)]
    assert str(strip(a)) == str(strip(b))  # NaN-aware exact equality


def test_command_line(tmp_path):
    out = tmp_path / "c.csv"
    res = subprocess.run([sys.executable, "-m", "motionlab.papers.p003", "compare", "--seeds", "2", "--envs", "u_shape",
                          "--methods", "astar", "--out", str(out), "--workers", "2"], capture_output=True, text=True,
                         timeout=120)
    assert res.returncode == 0, res.stderr
    assert "u_shape" in res.stdout and out.exists()
    with open(out, newline="") as fh:
        assert len(list(csv.reader(fh))) == 3


@pytest.mark.parametrize(
    "call, arg",
    [
        (lambda: p003.via_point_cost(None), "env"),  # was an AttributeError
        (lambda: p003.via_point_cost("zz"), "env"),
        (lambda: p003.optimizer(np.zeros(2), [0], [1]), "method"),  # was "unhashable type"
        (lambda: p003.optimizer("astar", [0], [1]), "method"),
        (lambda: p003.plan_global("two_walls", np.zeros(0)), "method"),  # was numpy's truth-value error
        (lambda: p003.run_once(np.zeros(0), "astar", 0), "env_name"),
        (lambda: p003.run_once("u_shape", "zz", 0), "method"),
        (lambda: tasks.compare(envs=["u_shape"], methods=["astar"], seeds="2"), "seeds"),
        (lambda: tasks.compare(envs=["u_shape"], methods=["astar"], seeds=2.5), "seeds"),
        (lambda: tasks.compare(envs=None, methods=["astar"], seeds=1), "envs"),
        (lambda: tasks.compare(envs=["u_shape"], methods="astar", seeds=1), "methods"),
        (lambda: tasks.compare(envs=["u_shape"], methods=["astar"], seeds=1, out=3), "out"),
        (lambda: p003.summarize(None), "rows"),
        (lambda: p003.summarize([{"env": "e"}]), "rows"),  # was a KeyError
        (lambda: p003.write_csv([], 1j), "path"),
        (lambda: p003.write_csv([], "a\0b.csv"), "path"),  # was "embedded null byte" from open()
        (lambda: tasks.main(5), "argv"),
    ],
)
def test_runner_names_the_bad_argument(call, arg):
    with pytest.raises(ValueError, match=f"^{arg}:"):
        call()


def test_compare_progress_must_be_a_bool():
    # found by fuzzing: an empty array raised numpy's truth-value error
    with pytest.raises(ValueError, match="^progress"):
        tasks.compare(envs=["u_shape"], methods=["astar"], seeds=1, progress=np.zeros(0))


def test_astar_variants_and_the_one_path_cost():
    # The costmap A* (p003 default) trades length for clearance: longer than
    # the textbook A*, cheaper on eq. 7; both scored by p003.path_cost, which
    # is the via-point cost of the path's vertices.
    e = ml.scenarios.p003.env("u_shape")
    c = p003.plan_global(e, "astar")
    t = p003.plan_global(e, "astar_length")
    assert c.collision_free and t.collision_free
    assert c.length > t.length and c.cost < t.cost
    for p in (c, t):
        k = len(p.path) - 2
        v = ml.ViaPointCost(e.map, p.path[0], p.path[-1], k=k, r_o=0.6, gamma=1.0, c_coll=1000.0, inflate=0.2)
        assert p.cost == pytest.approx(v.cost(p.path[1:-1].ravel()), rel=1e-12)
    # navigate's native adapter plans the same two paths
    for name, p in (("astar", c), ("astar_length", t)):
        n = ml.navigate(e.map, e.map, e.start, e.goal, planner=name)
        np.testing.assert_allclose(n.log[0].path, p.path, atol=1e-12)
    # a via-point plan's cost is the optimiser's best cost
    r = p003.plan_global("two_walls", "emcoa", seed=3, max_iterations=10)
    assert r.cost == pytest.approx(r.history[-1], rel=1e-12)
    with pytest.raises(ValueError, match="^path"):
        p003.path_cost(e.map, [[0.0, 0.0]])


def test_unknown_map_scenarios_run_and_replan():
    # Scenario B: object 2 stands on the known-map route, so the robot replans.
    rows = [p003.run_once("u_shape_unknown/B", "astar", 0), p003.run_once("u_shape_unknown/A", "astar", 0)]
    b, a = rows
    assert b["success"] and a["success"]
    assert b["replans"] >= 1 and a["replans"] == 0
    assert b["cost"] >= b["length"] and b["length"] > a["length"]
    with pytest.raises(ValueError, match="^env_name"):
        p003.run_once("u_shape_unknown/F", "astar", 0)
