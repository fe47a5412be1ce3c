"""Paper-003 figures and tables run in quick mode and carry their notes."""
import numpy as np
import pytest

import motionlab as ml
import motionlab.figures as mf
from motionlab.figures import p003 as f

pytestmark = pytest.mark.skipif(ml.render is None, reason="renderer not built")


def test_items_registered():
    names = [i.name for i in mf.items("p003")]
    assert names == ["p003_fig06_emcoa_vs_mcoa", "p003_fig07_emcoa_vs_ga_zigzag", "p003_fig08_three_planners",
                     "p003_fig09_replanning", "p003_table03_known_map", "p003_table04_unknown_map"]


def test_all_items_quick(tmp_path):
    for it in mf.items("p003"):
        out = mf.produce(it, tmp_path, quick=True)
        assert out.path.exists() and out.path.stat().st_size > 0
        assert out.notes
        if it.kind == "table":
            t = out.table
            assert [r[0] for r in t.rows] == ["EMCOA", "MCOA", "GA", "A*"]
            assert len(t.rows[0]) == len(t.columns)
            assert t.paper["rows"] and "quick mode" in t.notes
            astar = t.rows[3]
            assert astar[1] == "100 %"  # A* always finds its path here
            assert astar[2] >= astar[5] / 0.3  # time >= length / v_max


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
    a = f.table04_unknown_map(quick=True)
    monkeypatch.setenv("MOTIONLAB_WORKERS", "2")
    b = f.table04_unknown_map(quick=True)
    # every column but the CPU times (the last two) is a function of the seeds
    assert str([r[:-2] for r in a.rows]) == str([r[:-2] for r in b.rows])
