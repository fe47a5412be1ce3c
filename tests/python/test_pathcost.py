"""ViaPointCost from Python: hand-computed terms, batch == single, a wall
crossing pays the collision term, bounds, the Objective interface, paths
reported collision-free are free under dense sampling, validation."""
import numpy as np
import pytest

import motionlab as ml


def test_hand_computed_terms():
    occ = np.zeros((4, 10), bool)
    occ[3, 3] = True
    m = ml.GridMap(occ, 1.0)
    c = ml.ViaPointCost(m, (0.5, 0.5), (6.5, 0.5), k=1, r_o=3.5, gamma=2.0, inflate=0.0)
    t = c.terms([3.5, 0.5])
    pen = (3.5 - 3.0) + 2 * (3.5 - np.sqrt(10))        # cells (0, 2..4) lie within r_o of (3, 3)
    assert (t.samples, t.collisions) == (7, 0)
    assert t.length == 6.0
    assert t.clearance == pytest.approx(pen, abs=1e-12)
    assert c.cost([3.5, 0.5]) == pytest.approx(6 + 2 * pen, abs=1e-12)
    top = ml.ViaPointCost(m, (0.5, 3.5), (6.5, 3.5), k=1, r_o=1.5, inflate=0.0)
    u = top.terms([3.5, 3.5])
    assert u.collisions == 1 and u.cost == pytest.approx(6 + 2.5 + 1000)


def test_batch_equals_single_and_bounds():
    e = ml.scenarios.p003.env("u_shape")
    c = ml.ViaPointCost(e.map, e.start, e.goal)
    assert c.dim == 12 and c.k == 6
    x0, y0, x1, y1 = e.map.bounds
    assert c.lower.tolist() == [x0, y0] * 6 and c.upper.tolist() == [x1, y1] * 6
    rng = np.random.default_rng(0)
    X = rng.uniform(c.lower, c.upper, (200, 12))
    batch = c.cost(X)
    assert batch.shape == (200,)
    assert all(batch[i] == c.cost(X[i]) for i in range(200))
    P = c.path(X[0])
    assert P.shape == (8, 2) and (P[0] == e.start).all() and (P[-1] == e.goal).all()
    assert c.length(X[0]) == pytest.approx(np.linalg.norm(np.diff(P, axis=0), axis=1).sum())
    if hasattr(ml, "Objective"):
        assert isinstance(c, ml.Objective)
    # __call__ exists (the Objective interface or our own).
    assert callable(c)


def test_wall_crossing_pays_collision_term():
    occ = np.zeros((60, 100), bool)
    m = ml.GridMap(occ, 0.05)
    m.add_obstacle(rectangle=(2.4, 0.0, 2.6, 2.5))
    c = ml.ViaPointCost(m, (1.025, 1.025), (4.025, 1.025), k=2)
    through = c.terms([1.525, 1.025, 3.525, 1.025])
    around = c.terms([2.2, 2.85, 2.8, 2.85])
    assert through.collisions == 12 and through.cost >= 12000
    assert around.collisions == 0 and around.cost < through.cost
    assert not c.collision_free([1.525, 1.025, 3.525, 1.025])
    assert c.collision_free([2.2, 2.85, 2.8, 2.85])


def test_collision_free_paths_are_free_under_dense_sampling():
    rng = np.random.default_rng(5)
    m = ml.GridMap(np.zeros((120, 120), bool), 0.05)
    for _ in range(12):
        m.add_obstacle(circle=(*rng.uniform(1, 5, 2), rng.uniform(0.1, 0.4)))
    c = ml.ViaPointCost(m, (0.3, 0.3), (5.7, 5.7), k=2)
    inflated = c.inflated_map
    t = np.linspace(0, 1, 1001)[:, None]
    n_free = 0
    for _ in range(200):
        x = rng.uniform(c.lower, c.upper)
        if not c.collision_free(x):
            continue
        n_free += 1
        P = c.path(x)
        dense = np.vstack([P[i] + t * (P[i + 1] - P[i]) for i in range(len(P) - 1)])
        assert not inflated.is_occupied(dense).any()
        assert c.terms(x).collisions == 0
    assert n_free >= 5


def test_validation():
    m = ml.GridMap(np.zeros((10, 10), bool), 1.0)
    with pytest.raises(ValueError, match="^start"):
        ml.ViaPointCost(m, (-1, 0), (5, 5))
    with pytest.raises(ValueError, match="^goal"):
        ml.ViaPointCost(m, (1, 1), (5, np.nan))
    with pytest.raises(ValueError, match="^k"):
        ml.ViaPointCost(m, (1, 1), (5, 5), k=-2)
    with pytest.raises(ValueError, match="^r_o"):
        ml.ViaPointCost(m, (1, 1), (5, 5), r_o=-1)
    with pytest.raises(ValueError, match="^inflate"):
        ml.ViaPointCost(m, (1, 1), (5, 5), inflate=np.inf)
    c = ml.ViaPointCost(m, (1, 1), (5, 5), k=2)
    with pytest.raises(ValueError, match="^x"):
        c.cost([1, 2, 3])
    with pytest.raises(ValueError, match="^x"):
        c.cost(np.zeros((3, 5)))
    with pytest.raises(ValueError, match="^x"):
        c.path([1, 2, 3, np.inf])


@pytest.mark.parametrize("start, goal, arg", [((5.5, 3.5), (8.5, 1.5), "start"), ((1.5, 1.5), (5.2, 0.1), "goal")])
def test_start_or_goal_in_an_obstacle_is_an_error(start, goal, arg):
    # docs/models/conventions.md: invalid input; the wall occupies column 5 (x in [5, 6)) for y < 8
    occ = np.zeros((10, 10), bool)
    occ[:8, 5] = True
    with pytest.raises(ValueError, match=f"^{arg}: lies in an occupied cell"):
        ml.ViaPointCost(ml.GridMap(occ, 1.0), start, goal, k=1)
    ml.ViaPointCost(ml.GridMap(occ, 1.0), (4.9, 3.5), (6.1, 3.5), k=1)  # just beside the wall: fine
