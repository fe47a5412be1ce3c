"""A* from Python: optimal cost equals a Dijkstra written here (same
8-connectivity, no corner cutting) for both variants (the costmap one with
the same per-cell clearance cost, clearance by brute force), paths are
collision-free on the inflated map by dense sampling, no_path, and
start/goal/variant/r_o validation."""
import heapq
import math

import numpy as np
import pytest

import motionlab as ml


def dijkstra(occ, s, g, enter=None):
    """Cost in cells; ``enter`` (h, w) is added for every cell a move enters."""
    h, w = occ.shape
    dist = np.full((h, w), np.inf)
    dist[s] = 0.0
    q = [(0.0, s)]
    while q:
        d, (r, c) = heapq.heappop(q)
        if d > dist[r, c]:
            continue
        for a in (-1, 0, 1):
            for b in (-1, 0, 1):
                r2, c2 = r + a, c + b
                if (a, b) == (0, 0) or not (0 <= r2 < h and 0 <= c2 < w) or occ[r2, c2]:
                    continue
                if a and b and (occ[r + a, c] or occ[r, c + b]):
                    continue
                nd = d + (math.sqrt(2) if a and b else 1.0) + (enter[r2, c2] if enter is not None else 0.0)
                if nd < dist[r2, c2]:
                    dist[r2, c2] = nd
                    heapq.heappush(q, (nd, (r2, c2)))
    return dist[g]


def brute_clearance(occ, res):
    """Distance (m) from every cell centre to the nearest blocked cell centre."""
    h, w = occ.shape
    rr, cc = np.nonzero(occ)
    R, C = np.mgrid[0:h, 0:w]
    if not len(rr):
        return np.full((h, w), np.inf)
    d = np.hypot(R[..., None] - rr, C[..., None] - cc).min(axis=-1)
    return d * res


def test_costmap_variant_equals_dijkstra_with_the_same_cell_cost():
    rng = np.random.default_rng(11)
    reached = differs = 0
    for trial in range(40):
        h, w = rng.integers(4, 22, 2)
        occ = rng.random((h, w)) < [0.05, 0.15, 0.3][trial % 3]
        s = tuple(int(v) for v in rng.integers(0, (h, w)))
        g = tuple(int(v) for v in rng.integers(0, (h, w)))
        occ[s] = occ[g] = False
        res, r_o, gamma = 0.1, [0.15, 0.3, 0.45][trial % 3], [1.0, 2.5][trial % 2]
        m = ml.GridMap(occ, res)
        enter = gamma * np.maximum(0.0, r_o - brute_clearance(occ, res)) / res
        ref = dijkstra(occ, s, g, enter)
        at = lambda rc: ((rc[1] + 0.5) * res, (rc[0] + 0.5) * res)  # noqa: E731
        a = ml.astar(m, at(s), at(g), variant="costmap", r_o=r_o, gamma=gamma)
        if math.isinf(ref):
            assert a.status == ml.PlanStatus.no_path
            continue
        reached += 1
        assert a.status == ml.PlanStatus.reached
        assert a.cost == pytest.approx(ref * res, abs=1e-9)
        # cost = length + gamma * clearance, recomputed from the returned cells
        cl = brute_clearance(occ, res)
        pen = sum(max(0.0, r_o - cl[r, c]) for r, c in a.cells[1:])
        assert a.clearance == pytest.approx(pen, abs=1e-9)
        assert a.cost == pytest.approx(a.length + gamma * pen, abs=1e-9)
        t = ml.astar(m, at(s), at(g))  # textbook: never longer
        assert t.length <= a.length + 1e-9
        differs += a.length > t.length + 1e-9
    assert reached >= 20 and differs >= 3


def test_costmap_keeps_off_a_wall_and_variants_are_named():
    occ = np.zeros((40, 50), bool)
    occ[:, 0] = True
    m = ml.GridMap(occ, 0.1)
    a = ml.astar(m, (0.25, 0.25), (0.25, 3.75), inflate=0.1)
    c = ml.astar(m, (0.25, 0.25), (0.25, 3.75), inflate=0.1, variant="costmap", r_o=0.6)
    assert a.length == pytest.approx(3.5) and a.cost == a.length and a.clearance == 0.0
    assert c.length > a.length and c.cells[:, 1].max() >= 5
    with pytest.raises(ValueError, match="^variant"):
        ml.astar(m, (0.25, 0.25), (0.25, 3.75), variant="dijkstra")
    with pytest.raises(ValueError, match="^variant"):
        ml.astar(m, (0.25, 0.25), (0.25, 3.75), variant=3)
    with pytest.raises(ValueError, match="^r_o"):
        ml.astar(m, (0.25, 0.25), (0.25, 3.75), variant="costmap", r_o=-0.1)
    with pytest.raises(ValueError, match="^gamma"):
        ml.astar(m, (0.25, 0.25), (0.25, 3.75), variant="costmap", gamma=-1)


def test_cost_equals_dijkstra_on_random_maps():
    rng = np.random.default_rng(7)
    reached = 0
    for trial in range(60):
        h, w = rng.integers(3, 25, 2)
        occ = rng.random((h, w)) < rng.uniform(0.05, 0.35)
        s = (int(rng.integers(h)), int(rng.integers(w)))
        g = (int(rng.integers(h)), int(rng.integers(w)))
        occ[s] = occ[g] = False
        m = ml.GridMap(occ, 0.2, origin=(1.0, -2.0))
        r = ml.astar(m, m.to_world(s), m.to_world(g))
        ref = dijkstra(occ, s, g)
        if math.isinf(ref):
            assert r.status == ml.PlanStatus.no_path and r.cells.shape == (0, 2)
            continue
        reached += 1
        assert r.status == ml.PlanStatus.reached
        assert r.length == pytest.approx(0.2 * ref, abs=1e-9)
        assert tuple(r.cells[0]) == s and tuple(r.cells[-1]) == g
        assert not occ[r.cells[:, 0], r.cells[:, 1]].any()
        assert np.abs(np.diff(r.cells, axis=0)).max(initial=0) <= 1
        assert np.linalg.norm(np.diff(r.path, axis=0), axis=1).sum() == pytest.approx(r.length)
    assert reached >= 40


@pytest.mark.parametrize("name", ["zigzag", "two_walls", "u_shape", "u_shape_unknown"])
def test_paths_on_the_shipped_maps_are_collision_free_when_inflated(name):
    e = ml.scenarios.p003.env(name)
    r = ml.astar(e.map, e.start, e.goal, inflate=e.inflate)
    assert r.status.name == "reached"
    assert r.length >= np.linalg.norm(e.goal - e.start) - 2 * e.map.resolution
    inflated = e.map.inflate(e.inflate)
    # Independent check: dense samples of every segment land in free cells.
    t = np.linspace(0, 1, 41)[:, None]
    P = r.path
    dense = np.vstack([P[i] + t * (P[i + 1] - P[i]) for i in range(len(P) - 1)])
    assert not inflated.is_occupied(dense).any()
    assert not inflated.polyline_collides(P)


def test_no_path_and_validation():
    occ = np.zeros((10, 10), bool)
    occ[:, 5] = True
    m = ml.GridMap(occ, 1.0)
    r = ml.astar(m, (0.5, 0.5), (9.5, 9.5))
    assert r.status == ml.PlanStatus.no_path and r.length == 0.0 and r.path.shape == (0, 2)
    assert "no_path" in repr(r)
    with pytest.raises(ValueError, match="^start"):
        ml.astar(m, (5.5, 0.5), (9.5, 9.5))
    with pytest.raises(ValueError, match="^goal"):
        ml.astar(m, (0.5, 0.5), (5.5, 3.0))
    with pytest.raises(ValueError, match="^goal"):
        ml.astar(m, (0.5, 0.5), (20, 3.0))
    with pytest.raises(ValueError, match="^start"):
        ml.astar(m, (np.nan, 0.5), (9.5, 9.5))
    with pytest.raises(ValueError, match="^start"):
        ml.astar(m, (4.5, 0.5), (9.5, 9.5), inflate=1.0)   # free, but not once inflated
    with pytest.raises(ValueError, match="^inflate"):
        ml.astar(m, (0.5, 0.5), (1.5, 1.5), inflate=-1)
