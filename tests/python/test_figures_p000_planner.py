"""Paper 000 planner figures 12-14 and tables 3, 5 run quickly and show what they claim."""
import numpy as np
import pytest

import motionlab as ml
import motionlab.figures as mf
from motionlab.figures import p000_planner as fp

NAMES = ["p000_fig12_planner_step", "p000_fig13_static_case_III", "p000_fig14_dynamic_case_I",
         "p000_table03_static", "p000_table05_dynamic"]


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
    assert [r[0] for r in t3.rows] == ["3dof static I", "3dof static II", "3dof static III", "7dof static I",
                                       "7dof static II", "7dof static III", "7dof static IV", "7dof static V"]
    paper = {r[0]: r[2:] for r in t3.paper["rows"]}
    assert paper["3dof static II"] == [61, 17.0, 0.28]
    assert paper["7dof static IV"] == [199, 40.0, 0.20]
    for r in t3.rows:
        assert r[2] > 0 and r[3] > 0 and r[4] == pytest.approx(r[3] / r[2], rel=0.5)
    t5 = fp.table05_dynamic(quick=True)
    assert [r[2] for r in t5.paper["rows"]] == [71, 128, 138]
    assert "MATLAB" in t5.notes and "this machine" in t5.notes


def test_table_rows_are_the_planners_runs(monkeypatch):
    # quick mode: one seed per case, so each row is the planner's seed-0 run
    monkeypatch.delenv("MOTIONLAB_WORKERS", raising=False)
    t5 = fp.table05_dynamic(quick=True)
    for row, key in zip(t5.rows, [k for k in ml.scenarios.p000.cases() if k[1] == "dynamic"]):
        case = ml.scenarios.p000.case(*key)
        r = ml.plan_fugatp(case.cell, case, seed=0)
        assert row[0] == case.name and row[2] == r.segments
        assert row[1] == ("1/1" if r.status.name == "reached" else "0/1")
    assert "seeds 0..0" in t5.notes
    # the same table from a process pool (the figure command's --workers 2)
    monkeypatch.setenv("MOTIONLAB_WORKERS", "2")
    pooled = fp.table05_dynamic(quick=True)
    assert [r[:3] for r in pooled.rows] == [r[:3] for r in t5.rows]
