"""Paper 004 figure and table scripts run at reduced size and show what they claim."""
import numpy as np
import pytest

import motionlab as ml
import motionlab.figures as mf
from motionlab.papers.p004 import figures as p004

EXPECTED = [
    "p004_fig02_point_robot_path.png", "p004_fig03_point_robot_velocity.png", "p004_fig05_arm_cspace_path.png",
    "p004_fig06_arm_joint_rates.png", "p004_fig07_joint1_inputs.png", "p004_fig08_joint2_inputs.png",
    "p004_fig09_arm_snapshots_first.png", "p004_fig10_arm_snapshots_last.png", "p004_table01_text_results.csv",
    "p004_table02_rrt_success.csv", "p004_claims.csv",
]


def _png_size(path):
    with open(path, "rb") as fh:
        head = fh.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n"
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def test_every_item_is_produced(tmp_path):
    names = sorted(i.filename for i in mf.items("p004"))
    assert names == sorted(EXPECTED)
    for it in mf.items("p004"):
        out = mf.produce(it, tmp_path, quick=True)
        assert out.path.is_file(), it.name
        if it.kind == "fig":
            # 512 wide; a figure whose content is wider than 4:3 may take a shorter canvas (fig 5)
            w, h = _png_size(out.path)
            assert w == 512 and 256 <= h <= 384, (it.name, w, h)
            assert out.notes, it.name


def test_text_results_table_beside_the_paper():
    t = p004.table01_text_results(quick=True)
    ex = ml.scenarios.p004.example(2)
    r = ml.level_expansion(ex["robot"], ex["start"], ex["goal"], **ml.scenarios.p004.planner_options(ex))
    ours = [row for row in t.rows if row[1].endswith("(our default)")]
    assert len(ours) == 1 and ours[0][0] == "passages" and ours[0][3:5] == [r.levels, r.n_nodes]
    assert ours[0][1].startswith("one_sign (-1, -1), reject")
    # every input set on both scenes, numbers as numbers
    assert len(t.rows) == 2 * 6 and all(isinstance(row[4], int) for row in t.rows)
    assert t.paper["rows"][:2] == [["levels", 3], ["tree nodes", 27]]
    # the paper's levels and nodes beside each run with its input set and stuck rule, and only there
    c = t.columns
    for row in t.rows:
        paper_like = row[1].startswith("one_sign") and "reject" in row[1]
        assert (row[c.index("paper_levels_count")], row[c.index("paper_tree_nodes_count")]) == \
            ((3, 27) if paper_like else ("", ""))


def test_rrt_table_from_the_experiments_sweep():
    t = p004.table02_rrt_success(quick=True)
    cols = t.columns
    assert cols[3] == "dt_s" and cols[-3:] == ["successes_count", "success_fraction", "paper_successes_count"]
    assert len(t.rows) == 2 * 2 * 2 * 3   # examples x budget kinds x planners x dt
    seeds, base = p004._sweep_sizes(True)
    df = p004.rrt_sweep(quick=True)
    assert set(df["seed"]) == set(range(seeds))
    for row in t.rows:
        example, _, planner, dt, kind, budget, _, m, k, frac, paper_k = row
        n = int(example.split()[-1])
        assert budget == (base if kind == "equal nodes" else round(base * 2.0 / dt))
        assert paper_k == (0 if (planner == "basic RRT" and dt == 0.1) else "")
        prop = "euler" if planner == "basic RRT" else "complementarity"
        sel = df[(df.example == n) & (df.variant == prop) & (df.dt == dt) & (df.budget == budget)]
        assert (m, k) == (len(sel), int(sel.success.sum())) and frac == pytest.approx(k / m, abs=5e-4)
    # at dt = 2 s the two budget kinds are one run
    same = [r for r in t.rows if r[3] == 2.0]
    assert all(r[5] == base for r in same)


def test_claims_read_the_same_sweep():
    import motionlab.figures as mf

    mf._SHARED.clear()
    t = p004.table02_rrt_success(quick=True)
    claims, notes = p004.claims_p004(quick=True)
    verdicts = {c.verdict for c in claims}
    assert verdicts <= {"holds", "partly", "does not hold"} and len(claims) >= 7
    row = {(int(r[0].split()[-1]), r[2], r[3], r[4]): r for r in t.rows}
    for n in (1, 2):
        for kind in ("equal nodes", "equal time"):
            c = next(c for c in claims if c.claim.startswith(f"example {n}: the basic RRT") and kind in c.claim)
            b, cm = row[(n, "basic RRT", 0.1, kind)], row[(n, "complementarity RRT", 0.1, kind)]
            assert c.ours == f"basic {b[8]}/{b[7]}, complementarity {cm[8]}/{cm[7]}"
    lev = next(c for c in claims if "three levels" in c.claim)
    assert lev.verdict == "holds"


def test_cspace_grid_matches_clearance_and_marks_start_goal_free():
    q1, q2, C = p004.cspace_grid(31)
    ex = ml.scenarios.p004.example(2)
    i, j = 7, 20
    assert C[i, j] == ex["robot"].clearance((q1[j], q2[i]))
    assert (C < 0).any() and (C > 0).any()


def test_inputs_figure_data_sum():
    # figures 7-8 plot (a) P_app / h, (b) W p, (c) P_app + W p: (c) = h (a) + (b)
    ex, r = p004._example2_run()
    np.testing.assert_allclose(r.inputs.final, ex["h"] * (r.inputs.applied / ex["h"]) + r.inputs.contact,
                               rtol=0, atol=1e-15)


def test_rrt_sweep_in_a_pool_gives_the_serial_table(monkeypatch):
    # the figure command runs the sweep on a pool by default: same rows as in this process
    monkeypatch.setenv("MOTIONLAB_WORKERS", "1")
    serial = p004.rrt_sweep(quick=True)
    monkeypatch.setenv("MOTIONLAB_WORKERS", "2")
    pooled = p004.rrt_sweep(quick=True)
    assert serial.attrs["executor"] == "in-process" and pooled.attrs["executor"].startswith("process pool (2")
    clocks = [c for c in serial.columns if c in ("wall_time", "cpu_time", "seconds")]
    assert serial.drop(columns=clocks).equals(pooled.drop(columns=clocks))
    assert len(serial) > 0 and serial["success"].any()
