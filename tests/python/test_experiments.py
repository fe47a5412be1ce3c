"""motionlab.experiments: grids expand in order, every executor (in-process,
a spawned process pool, a Dask LocalCluster) gives the same table, failed
runs are recorded, and bad input is refused naming the argument."""
import math
import time

import numpy as np
import pandas as pd
import pytest

import motionlab as ml
import motionlab.experiments as ex
from motionlab.papers.p003 import runner as p003


# Module-level tasks, so spawned workers can import them by reference.
def toy(x, seed, delay=0.0):
    """y = 10 x + seed; sleeps ``delay`` s so that runs finish out of order."""
    time.sleep(delay)
    if x == 13:
        raise RuntimeError("thirteen is unlucky")
    return {"y": 10 * x + seed, "half": np.float64(x / 2), "status": "done" if x % 2 else "even"}


def bad_output(x, seed):
    return [x, seed]


# ------------------------------------------------------------------ grids
def test_grid_is_the_ordered_product_first_axis_slowest():
    g = ex.grid(a=[1, 2], b=["u", "v", "w"], c="fixed")
    assert len(g) == 6 and g.axes == ["a", "b", "c"]
    assert [(p["a"], p["b"]) for p in g] == [(1, "u"), (1, "v"), (1, "w"), (2, "u"), (2, "v"), (2, "w")]
    assert all(p["c"] == "fixed" for p in g)  # a string is one value, not its characters
    assert ex.grid({"a": [1, 2]}, b=3).points == [{"a": 1, "b": 3}, {"a": 2, "b": 3}]
    assert ex.grid(a=range(3)).points == [{"a": 0}, {"a": 1}, {"a": 2}]


def test_grids_add_and_keep_missing_axes_missing():
    g = ex.grid(algorithm="emcoa", b=[0.5, 1.0]) + ex.grid(algorithm="astar")
    assert len(g) == 3 and g.axes == ["algorithm", "b"]
    assert g[2] == {"algorithm": "astar"}
    g[0]["b"] = 99  # points are copies
    assert g[0]["b"] == 0.5
    assert "3 points" in repr(g)


def test_bad_grids_are_refused():
    with pytest.raises(ValueError, match="^grid:"):
        ex.grid()
    with pytest.raises(ValueError, match="^b:"):
        ex.grid(a=[1], b=[])
    with pytest.raises(ValueError, match="^seed:"):
        ex.grid(seed=[1, 2])
    with pytest.raises(ValueError, match="^grid:"):
        ex.Grid([])
    with pytest.raises(ValueError, match="^grid:"):
        ex.Grid([{"a": 1}, 5])
    with pytest.raises(ValueError, match="^grid:"):
        ex.run(toy, 42, seeds=1, progress=False)


# ------------------------------------------------------------------- runs
def test_rows_hold_coordinates_outputs_and_status_in_grid_order():
    df = ex.run(toy, ex.grid(x=[3, 1, 2]), seeds=[7, 5], progress=False)
    assert list(df.columns) == ["x", "seed", "y", "half", "status", "error", "wall_time"]
    assert df[["x", "seed"]].values.tolist() == [[3, 7], [3, 5], [1, 7], [1, 5], [2, 7], [2, 5]]
    assert df["y"].tolist() == [37, 35, 17, 15, 27, 25]  # 10 x + seed
    assert df["half"].tolist() == [1.5, 1.5, 0.5, 0.5, 1.0, 1.0]
    assert df["status"].tolist() == ["done"] * 4 + ["even"] * 2
    assert (df["error"] == "").all() and (df["wall_time"] >= 0).all()
    assert df.attrs["executor"] == "in-process" and df.attrs["seeds"] == [7, 5]
    assert ex.run(toy, {"x": [1]}, seeds=3, progress=False)["seed"].tolist() == [0, 1, 2]


def test_csv_round_trip(tmp_path):
    df = ex.run(toy, ex.grid(x=[1, 2]), seeds=2, progress=False)
    path = tmp_path / "sweep.csv"
    df.to_csv(path, index=False)
    back = pd.read_csv(path, keep_default_na=False)
    assert list(back.columns) == list(df.columns)
    assert back["y"].tolist() == df["y"].tolist()


def test_progress_bar_goes_to_stderr(capsys):
    ex.run(toy, ex.grid(x=[1, 2]), seeds=2, progress=True, desc="toy sweep")
    err = capsys.readouterr().err
    assert "toy sweep" in err and "4/4" in err


def test_a_failing_run_is_recorded_and_the_others_kept():
    df = ex.run(toy, ex.grid(x=[1, 13, 2]), seeds=2, progress=False)
    bad = df[df["x"] == 13]
    assert bad["status"].tolist() == ["error", "error"]
    assert bad["error"].str.contains("RuntimeError: thirteen is unlucky").all()
    assert bad["y"].isna().all()
    good = df[df["x"] != 13]
    assert good["y"].tolist() == [10, 11, 20, 21] and (good["error"] == "").all()
    with pytest.raises(RuntimeError, match="thirteen"):
        ex.run(toy, ex.grid(x=[1, 13]), seeds=1, progress=False, raise_errors=True)
    out = ex.run(bad_output, ex.grid(x=[1]), seeds=1, progress=False)
    assert out["status"].tolist() == ["error"] and "expected a dict" in out["error"][0]


def test_bad_run_arguments_name_the_argument():
    g = ex.grid(x=[1])
    for seeds in (0, [], [-1], [1.5], "3", True):
        with pytest.raises(ValueError, match="^seeds:"):
            ex.run(toy, g, seeds=seeds, progress=False)
    with pytest.raises(ValueError, match="^task:"):
        ex.run(42, g, progress=False)
    with pytest.raises(ValueError, match="^task:"):
        ex.run(lambda x: {}, g, progress=False)  # no seed parameter
    with pytest.raises(ValueError, match="^grid:.*'xx'"):
        ex.run(toy, ex.grid(xx=[1]), progress=False)  # a typo in an axis name
    for n in (0, -2, 1.5, True):
        with pytest.raises(ValueError, match="^n_workers:"):
            ex.run(toy, g, n_workers=n, progress=False)
    with pytest.raises(ValueError, match="^client:"):
        ex.run(toy, g, n_workers=2, client="tcp://127.0.0.1:1", progress=False)
    with pytest.raises(ValueError, match="^client:"):
        ex.run(toy, g, client=object(), progress=False)
    with pytest.raises(ValueError, match="^raise_errors:"):
        ex.run(toy, g, raise_errors="yes", progress=False)


def test_a_task_that_cannot_be_pickled_is_refused_for_a_pool():
    def local_task(x, seed):
        return {"y": x}

    assert ex.run(local_task, ex.grid(x=[1]), progress=False)["y"].tolist() == [1]  # fine in-process
    with pytest.raises(ValueError, match="^task:.*local_task.*pickled"):
        ex.run(local_task, ex.grid(x=[1]), n_workers=2, progress=False)
    with pytest.raises(ValueError, match="^task:"):
        ex.run(lambda x, seed: {}, ex.grid(x=[1]), n_workers=2, progress=False)
    with pytest.raises(ValueError, match="^grid:.*pickled"):
        ex.run(toy, ex.grid(x=[1], delay=[lambda: 0]), n_workers=2, progress=False)


def test_default_workers_reads_the_environment(monkeypatch):
    monkeypatch.delenv("MOTIONLAB_WORKERS", raising=False)
    assert ex.default_workers() is None
    monkeypatch.setenv("MOTIONLAB_WORKERS", "3")
    assert ex.default_workers() == 3
    monkeypatch.setenv("MOTIONLAB_WORKERS", "1")
    assert ex.default_workers() is None
    monkeypatch.setenv("MOTIONLAB_WORKERS", "two")
    with pytest.raises(ValueError, match="^MOTIONLAB_WORKERS:"):
        ex.default_workers()


# ------------------------------------------------------------ paper tasks
def test_p003_task_is_run_once_of_the_comparison():
    r = ex.p003_global_plan("u_shape", "A*", seed=0)
    row = p003.run_once("u_shape", "astar", 0)
    for k in ("success", "time", "length", "cost", "evaluations", "replans", "collided", "status"):
        assert r[k] == row[k]
    # A*'s path is its polyline; the reported length is its Euclidean length.
    plan = p003.plan_global("u_shape", "astar")
    assert r["length"] == pytest.approx(np.linalg.norm(np.diff(plan.path, axis=0), axis=1).sum(), rel=1e-9)
    e = ex.p003_global_plan("two_walls", "emcoa", seed=2, b=0.5, max_iterations=5)
    direct = p003.plan_global("two_walls", "emcoa", 2, b=0.5, max_iterations=5)
    assert e["cost"] == direct.cost and e["evaluations"] == direct.evaluations


def test_p003_task_refuses_unknown_names_before_running():
    with pytest.raises(ValueError, match="^algorithm:"):
        ex.run(ex.p003_global_plan, ex.grid(scenario="u_shape", algorithm=["emcoa", "pso"]), progress=False)
    with pytest.raises(ValueError, match="^scenario:"):
        ex.run(ex.p003_global_plan, ex.grid(scenario="kitchen", algorithm="astar"), progress=False)
    with pytest.raises(ValueError, match="^b:"):
        ex.run(ex.p003_global_plan, ex.grid(algorithm=["emcoa", "astar"], b=[0.5]), progress=False)
    with pytest.raises(ValueError, match="^b:"):
        ex.run(ex.p003_global_plan, ex.grid(algorithm="ga", b=[0.5]), progress=False)
    with pytest.raises(ValueError, match="^b:"):
        ex.run(ex.p003_global_plan, ex.grid(scenario="u_shape_unknown", algorithm="emcoa", b=[0.5]),
               progress=False)
    with pytest.raises(ValueError, match="^population:"):
        ex.run(ex.p003_global_plan, ex.grid(algorithm="emcoa", population=[-3]), progress=False)


def test_p000_task_matches_the_planner():
    r = ex.p000_fugatp_case("3dof", "static", "II", seed=1)
    c = ml.scenarios.p000.case("3dof", "static", "II")
    d = ml.plan_fugatp(c.cell, c, seed=1)
    assert r["segments"] == d.segments and r["reached"] == (d.status.name == "reached")
    assert r["min_distance"] == float(d.min_distance.min())
    assert r["s_per_segment"] == pytest.approx(r["seconds"] / r["segments"])
    with pytest.raises(ValueError, match="^kind:"):
        ex.run(ex.p000_fugatp_case, ex.grid(dof="3dof", kind="moving", case="I"), progress=False)
    with pytest.raises(ValueError, match="^case:"):
        ex.run(ex.p000_fugatp_case, ex.grid(dof="3dof", kind="static", case="IX"), progress=False)
    with pytest.raises(ValueError, match="^dof:"):
        ex.run(ex.p000_fugatp_case, ex.grid(dof="5dof", kind="static", case="I"), progress=False)


def test_p004_task_matches_the_rrt_and_refuses_bad_settings():
    r = ex.p004_rrt(2, "euler", dt=0.5, budget=25, seed=4)
    e = ml.scenarios.p004.example(2)
    d = ml.KinoRRT(e["robot"], e["start"], e["goal"], propagation="euler", seed=4, max_nodes=25,
                   **ml.scenarios.p004.rrt_options(e, dt=0.5)).plan()
    assert r["nodes"] == d.n_nodes <= 25 and r["success"] == (d.status == ml.PlanStatus.reached)
    for axis, bad in (("example", 3), ("variant", "basic"), ("dt", -1.0), ("dt", math.nan), ("budget", 0)):
        with pytest.raises(ValueError, match=f"^{axis}:"):
            ex.run(ex.p004_rrt, ex.grid(**{axis: bad}), progress=False)


# ----------------------------------------------------- executors agree
P003_GRID = (ex.grid(scenario="two_walls", algorithm=["emcoa", "mcoa"], max_iterations=8)
             + ex.grid(scenario="two_walls", algorithm="ga", population=40, generations=4)
             + ex.grid(scenario="u_shape", algorithm="astar"))
P000_GRID = ex.grid(dof="3dof", kind="static", case=["I", "III"])
CLOCKS = {"p003": ["wall_time", "cpu_time"], "p000": ["wall_time", "seconds", "s_per_segment"]}
SEEDS = [0, 1, 2]


def _sweeps(**executor):
    return {"p003": ex.run(ex.p003_global_plan, P003_GRID, seeds=SEEDS, progress=False, **executor),
            "p000": ex.run(ex.p000_fugatp_case, P000_GRID, seeds=SEEDS, progress=False, **executor)}


@pytest.fixture(scope="module")
def in_process():
    return _sweeps()


def _same_outputs(a, b, clocks):
    pd.testing.assert_frame_equal(a.drop(columns=clocks), b.drop(columns=clocks), check_exact=True)


def test_in_process_sweeps_are_deterministic(in_process):
    again = _sweeps()
    for k, df in in_process.items():
        assert len(df) == len(P003_GRID if k == "p003" else P000_GRID) * len(SEEDS)
        assert (df["error"] == "").all()
        _same_outputs(df, again[k], CLOCKS[k])
    # the GA rows carry their own settings, the others NaN there
    d = in_process["p003"]
    assert d.loc[d["algorithm"] == "ga", "population"].tolist() == [40.0] * 3
    assert d.loc[d["algorithm"] != "ga", "population"].isna().all()


def test_a_spawned_pool_gives_the_same_table(in_process):
    pooled = _sweeps(n_workers=2)
    for k, df in pooled.items():
        assert df.attrs["executor"].startswith("process pool (2 workers")
        _same_outputs(in_process[k], df, CLOCKS[k])


def test_a_pool_records_errors_and_keeps_order():
    # later grid points finish first (shorter sleeps); rows stay in grid order
    g = ex.Grid([{"x": 1, "delay": 0.3}, {"x": 13}, {"x": 2, "delay": 0.1}, {"x": 3}])
    df = ex.run(toy, g, seeds=1, n_workers=2, progress=False)
    assert df["x"].tolist() == [1, 13, 2, 3] and df["y"].tolist()[::2] == [10, 20]
    assert df["status"].tolist() == ["done", "error", "even", "done"]
    assert "thirteen" in df["error"][1]
    with pytest.raises(RuntimeError, match="thirteen"):
        ex.run(toy, g, seeds=1, n_workers=2, progress=False, raise_errors=True)


def test_a_dask_local_cluster_gives_the_same_table(in_process):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            on_dask = _sweeps(client=client)
            # the scheduler's address works too (run connects and disconnects itself)
            by_address = ex.run(ex.p003_global_plan, P003_GRID, seeds=SEEDS, client=cluster.scheduler_address,
                                progress=False)
            rrt = ex.run(ex.p004_rrt, ex.grid(example=2, budget=10, dt=[2.0, 0.5]), seeds=1,
                         client=client, progress=False)
            errs = ex.run(toy, ex.grid(x=[1, 13, 2]), seeds=1, client=client, progress=False)
            with pytest.raises(RuntimeError, match="thirteen"):
                ex.run(toy, ex.grid(x=[1, 13]), seeds=1, client=client, progress=False, raise_errors=True)
    for k, df in on_dask.items():
        assert df.attrs["executor"] == "dask"
        _same_outputs(in_process[k], df, CLOCKS[k])
    _same_outputs(in_process["p003"], by_address, CLOCKS["p003"])
    assert errs["status"].tolist() == ["done", "error", "even"] and errs["y"].tolist()[::2] == [10, 20]
    assert errs["error"][1] == "RuntimeError: thirteen is unlucky"
    assert rrt["nodes"].tolist() == [ex.p004_rrt(2, dt=dt, budget=10)["nodes"] for dt in (2.0, 0.5)]


def test_an_unreachable_scheduler_is_a_clear_error(monkeypatch):
    pytest.importorskip("distributed")
    monkeypatch.setattr(ex, "DASK_CONNECT_TIMEOUT", "1s")
    with pytest.raises(ValueError, match="^client:"):
        ex.run(toy, ex.grid(x=[1]), client="tcp://127.0.0.1:9", progress=False)
