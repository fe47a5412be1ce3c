"""Paper 000 planner figures 12-14 and tables 3, 5 run quickly and show what they claim."""
import numpy as np
import pytest

import motionlab as ml
import motionlab.figures as mf
from motionlab.papers.p000 import figures_planner as fp

NAMES = ["p000_fig12_planner_step", "p000_fig13_static_case_III", "p000_fig14_dynamic_case_I",
         "p000_table03_static", "p000_table05_dynamic", "p000_claims"]


def test_items_are_registered():
    names = [i.name for i in mf.items("p000")]
    for n in NAMES:
        assert n in names


def test_every_item_produces_its_file(tmp_path):
    for it in mf.items("p000"):
        if it.name not in NAMES:
            continue
        out = mf.produce(it, tmp_path, quick=True)
        assert out.path.is_file(), it.name
        if it.kind == "fig":
            assert out.path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_fig12_shows_a_correction_that_moves_away():
    fig, notes = fp.fig12_planner_step(quick=True)
    img = fig.render()
    assert img.shape == (384, 512, 3)
    assert "fuzzy correction" in notes
    # The chosen segment has a nonzero correction.
    assert "[0.0, 0.0, 0.0] deg, applied" not in notes


def test_tables_carry_the_papers_numbers_beside_ours():
    t3 = fp.table03_static(quick=True)
    names = ["3dof static I", "3dof static II", "3dof static III", "7dof static I",
             "7dof static II", "7dof static III", "7dof static IV", "7dof static V"]
    # Both variants side by side, paper first.
    assert [r[0] for r in t3.rows] == [n for n in names for _ in (0, 1)]
    assert [r[1] for r in t3.rows] == ["paper", "enhanced"] * len(names)
    col = {c: k for k, c in enumerate(t3.columns)}
    paper = {r[0]: [r[col["paper_segments_count"]], r[col["paper_time_total_s"]],
                    r[col["paper_time_per_segment_s"]]] for r in t3.rows}
    assert paper["3dof static II"] == [61, 17.0, 0.28]
    assert paper["7dof static IV"] == [199, 40.0, 0.20]
    for r in t3.rows:
        # time per segment; the contact distance is never crossed
        assert r[col["time_per_segment_median_ms"]] > 0 and r[col["link_distance_min_m"]] > 0.1
        assert r[col["reached_fraction"]] == r[col["reached_count"]] / r[col["runs_count"]]
        if r[col["reached_count"]] == 1:
            assert r[col["segments_median_count"]] > 0 and r[col["time_total_median_s"]] > 0
            assert r[col["segments_route_major_count"]] == r[col["segments_median_count"]]
        else:  # no median over failed runs
            assert r[col["segments_median_count"]] == "" and np.isnan(r[col["time_total_median_s"]])
    assert t3.paper is None  # the paper's values sit in the rows
    t5 = fp.table05_dynamic(quick=True)
    assert [r[col["paper_segments_count"]] for r in t5.rows[::2]] == [71, 128, 138]
    assert "MATLAB" in t5.notes and "this machine" in t5.notes
    assert "static vs" in t5.notes and "twice" not in t5.notes


def test_table_rows_are_the_planners_runs(monkeypatch):
    # quick mode: one seed per case, so each row is the planner's seed-0 run of that variant
    monkeypatch.delenv("MOTIONLAB_WORKERS", raising=False)
    mf._SHARED.clear()
    t5 = fp.table05_dynamic(quick=True)
    keys = [k for k in ml.scenarios.p000.cases() if k[1] == "dynamic"]
    for i, row in enumerate(t5.rows):
        case = ml.scenarios.p000.case(*keys[i // 2])
        r = ml.plan_fugatp(case.cell, case, seed=0, variant=row[1])
        assert row[0] == case.name
        assert (row[2], row[3]) == ((1 if r.status.name == "reached" else 0), 1)
        if r.status.name == "reached":
            assert row[5] == r.segments
        assert row[14] == pytest.approx(r.min_distance.min(), abs=5e-4)
    assert "Seeds 0..0" in t5.notes
    # the same table from a process pool (the figure command's --workers 2)
    mf._SHARED.clear()
    monkeypatch.setenv("MOTIONLAB_WORKERS", "2")
    pooled = fp.table05_dynamic(quick=True)
    assert [r[:4] for r in pooled.rows] == [r[:4] for r in t5.rows]


def test_route_modes_are_split_not_averaged():
    # 3-dof static I: A can turn either way round; a row with both routes gives each mode with its share.
    import pandas as pd

    df = pd.DataFrame({"dof": "3dof", "kind": "static", "case": "I", "config": "paper", "seed": range(4),
                       "reached": [True, True, True, False], "segments": [52, 52, 78, 3000],
                       "route": ["ccw", "ccw", "cw", "cw"], "s_per_segment": 1e-4, "seconds": 0.01,
                       "min_distance": 0.3, "max_correction_deg": 1.0})
    st = fp.case_stats(df, "3dof", "static", "I", "paper")
    assert st["reached"] == 3 and st["seeds"] == 4
    assert st["routes"] == [("ccw", 2 / 3, 52), ("cw", 1 / 3, 78)]  # the failed run is in no median
    assert fp._segments_text(st) == "52 (67% ccw) / 78 (33% cw)"


def test_claims_cover_segments_time_units_and_fitness(tmp_path):
    rows, notes = fp.claims_p000(quick=True)
    claims = [c.claim for c in rows]
    assert sum(c.endswith("trajectory segments") for c in claims) == 11
    assert "time per segment" in claims and "fuzzy units avoid the other arm" in claims
    assert any(c.startswith("fitness-space maxima") for c in claims)
    for c in rows:
        assert c.verdict in ("holds", "partly", "does not hold")
    # The ablation numbers in the claim are the sweep's: no run of the paper variant without units
    # reaches 3-dof static II.
    df = fp.sweep(quick=True)
    off = df[(df["config"] == "paper, no fuzzy") & (df["dof"] == "3dof") & (df["case"] == "II")]
    assert not off["reached"].any()
    unit = next(c for c in rows if c.claim == "fuzzy units avoid the other arm")
    assert "3dof static II 1/1 vs 0/1" in unit.ours
