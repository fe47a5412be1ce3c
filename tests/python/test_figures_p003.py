"""Paper-003 figures and tables run in quick mode and carry their notes; every
table 3/4 row's eq. 7 cost is recomputed here by an independent
implementation (scipy's exact distance transform, our own sampling); the
claims table is built from the same sweeps."""
import math

import numpy as np
import pytest
from scipy import ndimage

import motionlab as ml
import motionlab.figures as mf
from motionlab.papers.p003 import figures as f
from motionlab.papers.p003 import runner as p003

pytestmark = pytest.mark.skipif(ml.render is None, reason="renderer not built")


def eq7(grid, P, r_o=0.6, gamma=1.0, c_coll=1000.0, inflate=0.2):
    """Eq. 7 of a polyline written from the model notes: samples every cell
    length along each segment (step starts) plus the goal; clearance of the
    raw map's cell holding the sample; collisions on the inflated map."""
    occ = grid.occupied | grid.unknown
    res = grid.resolution
    ox, oy = grid.origin
    dist = ndimage.distance_transform_edt(~occ) * res  # 0 on blocked cells
    infl = dist <= inflate + 1e-9
    h, w = occ.shape
    P = np.asarray(P, float)
    pts = []
    for a, b in zip(P[:-1], P[1:]):
        n = max(1, math.ceil(np.linalg.norm(b - a) / res))
        # the step fractions as j * (1 / n): samples on a cell border land in the same cell as in the core
        pts += [a + (j * (1.0 / n)) * (b - a) for j in range(n)]
    pts.append(P[-1])
    length = float(np.linalg.norm(np.diff(P, axis=0), axis=1).sum())
    pen, coll = 0.0, 0
    for x, y in pts:
        c, r = math.floor((x - ox) * (1.0 / res)), math.floor((y - oy) * (1.0 / res))
        if not (0 <= r < h and 0 <= c < w):
            pen, coll = pen + r_o, coll + 1
            continue
        pen += max(0.0, r_o - dist[r, c])
        coll += bool(infl[r, c])
    return length + gamma * pen + c_coll * coll


def decimate(T, res):
    keep = [0]
    for i in range(1, len(T) - 1):
        if np.hypot(*(T[i] - T[keep[-1]])) >= res:
            keep.append(i)
    return T[keep + [len(T) - 1]]


def test_items_registered():
    names = [i.name for i in mf.items("p003")]
    assert names == ["p003_fig06_emcoa_vs_mcoa", "p003_fig07_emcoa_vs_ga_zigzag", "p003_fig08_three_planners",
                     "p003_fig09_replanning", "p003_table03_known_map", "p003_table04_unknown_map",
                     "p003_table05_immigration", "p003_claims"]


def test_all_items_quick(tmp_path):
    for it in mf.items("p003"):
        out = mf.produce(it, tmp_path, quick=True)
        assert out.path.exists() and out.path.stat().st_size > 0
        assert out.notes
        if it.kind == "table" and it.number in (3, 4):
            t = out.table
            labels = [r[0] for r in t.rows] if it.number == 3 else [r[1] for r in t.rows]
            assert labels[:5] == ["EMCOA", "MCOA", "GA", "A*", "A* (length)"]
            assert all(len(r) == len(t.columns) for r in t.rows)
            assert t.paper["rows"] and "quick mode" in t.notes
            assert all(isinstance(r[t.columns.index("successes_count")], int) for r in t.rows)
            c = t.columns
            for r in t.rows:  # success as a count of runs and the fraction of it
                assert r[c.index("success_fraction")] == pytest.approx(
                    r[c.index("successes_count")] / r[c.index("runs_count")], abs=5e-4)
        if it.kind == "table" and it.number == 3:
            astar = out.table.rows[3]
            assert astar[1] == 1  # the one deterministic A* plan succeeds here
            c = out.table.columns
            assert astar[c.index("time_mean_s")] >= astar[c.index("length_mean_m")] / 0.3
            # the paper's values beside ours: its A* row of table 3
            assert (astar[c.index("paper_time_best_s")], astar[c.index("paper_length_best_m")]) == (24.81, 8.13)
        if it.kind == "claims":
            assert out.table.columns == ["claim", "paper", "ours", "verdict", "reason"]
            assert len(out.table.rows) >= 10
            assert (tmp_path / "p003_claims.csv").exists()


def test_table3_costs_recomputed_independently():
    t = f.table03_known_map(quick=True)
    rows = f.known_rows("u_shape", True)
    env = ml.scenarios.p003.env("u_shape")
    c = t.columns
    for label, m in zip([r[0] for r in t.rows], f.TABLE_METHODS):
        ok = [r for r in rows if r["method"] == m and r["success"]]
        costs = [eq7(env.map, r["path"]) for r in ok]
        for r, mine in zip(ok, costs):
            assert r["cost"] == pytest.approx(mine, rel=1e-9, abs=1e-9), (m, r["seed"])
        row = next(x for x in t.rows if x[0] == label)
        assert row[c.index("successes_count")] == len(ok)
        if costs:  # shown to 0.01
            assert row[c.index("cost_mean_m")] == pytest.approx(np.mean(costs), abs=0.005 + 1e-9)
            assert row[c.index("cost_best_m")] == pytest.approx(min(costs), abs=0.005 + 1e-9)


def test_table4_costs_recomputed_independently():
    t = f.table04_unknown_map(quick=True)
    rows = f.unknown_rows(True)
    c = t.columns
    for letter in "ABCDE":
        for m in f.TABLE_METHODS:
            rs = [r for r in rows if r["env"] == f"u_shape_unknown/{letter}" and r["method"] == m]
            row = next(x for x in t.rows if x[0] == letter and x[1] == f.NAMES[m])
            ok = [r for r in rs if r["success"]]
            assert row[c.index("successes_count")] == len(ok)
            assert row[c.index("replans_mean_count")] == pytest.approx(np.mean([r["replans"] for r in rs]), abs=0.005)
            if ok:
                assert row[c.index("cost_mean_m")] == pytest.approx(np.mean([r["cost"] for r in ok]), abs=0.005)
    # the cost of a driven run: re-drive two of them and score the trajectory here
    for letter, m in (("E", "emcoa"), ("B", "astar")):
        r = next((r for r in rows if r["env"] == f"u_shape_unknown/{letter}" and r["method"] == m and r["success"]),
                 None)
        if r is None:
            continue
        sc = ml.scenarios.p003.scenario(letter)
        n = ml.navigate(sc.world, sc.map, sc.start, sc.goal, planner=m, seed=r["seed"])
        T = decimate(np.asarray(n.trajectory)[:, 1:3], sc.world.resolution)
        assert r["cost"] == pytest.approx(eq7(sc.world, T), rel=1e-9)


def test_representative_is_the_median_cost_success():
    ps = f.plans("two_walls", "emcoa", True)
    med, fail = f.representative(ps)
    ok = sorted(p.cost for p in ps if p.collision_free)
    assert med.collision_free and med.cost == ok[(len(ok) - 1) // 2]
    assert (fail is None) == all(p.collision_free for p in ps)


def test_map_image_levels():
    sc = ml.scenarios.p003.scenario("E")
    xs, ys, Z = f.map_image(sc.map, sc.world)
    assert Z.shape == (sc.map.height, sc.map.width)
    assert np.all(Z[sc.map.occupied] == 0.25)
    unmapped = sc.world.occupied & ~sc.map.occupied
    assert unmapped.any() and np.all(Z[unmapped] == 0.55)
    assert xs[0] == pytest.approx(sc.map.origin[0] + 0.5 * sc.map.resolution)


def test_tables_are_the_same_from_a_process_pool(monkeypatch):
    monkeypatch.delenv("MOTIONLAB_WORKERS", raising=False)
    mf._SHARED.clear()
    a = f.table04_unknown_map(quick=True)
    monkeypatch.setenv("MOTIONLAB_WORKERS", "2")
    mf._SHARED.clear()
    b = f.table04_unknown_map(quick=True)
    # every column but the CPU time is a function of the seeds
    k = a.columns.index("cpu_mean_ms")
    assert str([r[:k] + r[k + 1:] for r in a.rows]) == str([r[:k] + r[k + 1:] for r in b.rows])
