"""The shipped paper-003 environments: start and goal free on the inflated
map, A* finds a path everywhere, the zigzag corridor is ~0.7 m wide with the
pocket where the model notes put it, a path with k = 6 via points fits with
margin, u_shape_unknown's known/true maps and scenarios A-E, and the map
files are up to date with their descriptions."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import motionlab as ml

p003 = ml.scenarios.p003
ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("name", p003.names())
def test_start_goal_free_and_reachable(name):
    e = p003.env(name)
    assert e.map.resolution == 0.05
    inf = e.world.inflate(e.inflate)
    assert not inf.is_occupied(e.start) and not inf.is_occupied(e.goal)
    assert ml.astar(e.world, e.start, e.goal, inflate=e.inflate).status.name == "reached"
    assert ml.astar(e.map, e.start, e.goal, inflate=e.inflate).status.name == "reached"


def test_spec_positions():
    z = p003.env("zigzag")
    assert z.start.tolist() == [0.0, 0.0] and z.goal.tolist() == [-5.76, -1.04]
    u = p003.env("u_shape")
    assert u.start.tolist() == [0.0, 0.0] and u.goal.tolist() == [1.67, -3.24]


def test_zigzag_corridor_width_and_pocket():
    e = p003.env("zigzag")
    d = e.description
    corridor = next(s for s in d["shapes"] if s["name"] == "narrow_corridor")
    assert np.mean(corridor["width"]) == pytest.approx(0.7)
    # Measured on the map: along the centre line (away from the corners) the
    # clearance is half the width, less half a cell (centre-to-centre distances).
    pts = np.array(corridor["path"])
    widths = []
    for a, b, w in zip(pts[:-1], pts[1:], corridor["width"]):
        for t in np.linspace(0.3, 0.7, 5):
            c = e.map.clearance_at(a + t * (b - a))
            widths.append(2 * c + e.map.resolution)
            assert abs(2 * c + e.map.resolution - w) <= 2 * e.map.resolution
    assert np.mean(widths) == pytest.approx(0.7, abs=0.06)
    # The pocket near (0.66, -3.06) is free but enclosed: a dead end.
    pocket = np.array(d["pocket"])
    assert np.linalg.norm(pocket - [0.66, -3.06]) < 0.1
    assert not e.map.inflate(e.inflate).is_occupied(pocket)
    assert e.map.clearance_at(pocket) < 0.5
    assert e.map.polyline_collides([pocket, e.goal])


def _min_clearance(grid, pts, step=0.01):
    pts = np.asarray(pts, float)
    out = np.inf
    for a, b in zip(pts[:-1], pts[1:]):
        for t in np.linspace(0.0, 1.0, int(np.ceil(np.linalg.norm(b - a) / step)) + 1):
            out = min(out, grid.clearance_at(a + t * (b - a)))
    return out


def _string_pulled(grid, pts):
    # Greedy: from each kept point jump to the furthest later point in plain sight.
    out, i = [pts[0]], 0
    while i < len(pts) - 1:
        j = len(pts) - 1
        while j > i + 1 and grid.polyline_collides(np.array([pts[i], pts[j]])):
            j -= 1
        out.append(pts[j])
        i = j
    return np.array(out)


@pytest.mark.parametrize("name,route,margin", [
    # Over object 2, through the door, down the corridor right of the U and
    # back to the goal: six via points.
    ("u_shape", [[0.0, 0.0], [0.2, 0.5], [1.0, 0.45], [1.75, -1.25], [3.1, -1.35], [3.1, -2.9], [2.45, -3.35],
                 [1.67, -3.24]], 0.3),
    # Down the wide corridor, then the narrow corridor's centre line: four via points.
    ("zigzag", None, 0.3),
])
def test_a_path_with_six_via_points_fits_with_margin(name, route, margin):
    # The via-point planners use k = 6 (docs/models/p003.md): the maps must leave
    # room for such a path, with clearance well above the 0.2 m robot radius.
    e = p003.env(name)
    if route is None:
        corridor = next(s for s in e.description["shapes"] if s["name"] == "narrow_corridor")
        route = [e.start.tolist()] + corridor["path"]
    route = np.array(route, float)
    assert len(route) - 2 <= 6
    assert route[0].tolist() == e.start.tolist() and route[-1].tolist() == e.goal.tolist()
    assert not e.map.inflate(e.inflate).polyline_collides(route)
    assert _min_clearance(e.map, route) >= margin - 1e-9


@pytest.mark.parametrize("name", ["zigzag", "two_walls", "u_shape"])
def test_string_pulled_astar_path_needs_few_turns(name):
    e = p003.env(name)
    inf = e.map.inflate(e.inflate)
    a = ml.astar(inf, e.start, e.goal)
    pulled = _string_pulled(inf, np.asarray(a.path))
    assert not inf.polyline_collides(pulled)
    # at most k = 6 turns (u_shape's greedy pull around objects 2, 5, 6 needs all six)
    assert len(pulled) - 2 <= (6 if name == "u_shape" else 5)


def test_u_shape_unknown_maps_and_scenarios():
    u = p003.env("u_shape")
    k = p003.env("u_shape_unknown")
    assert k.unmapped == [2, 4, 5, 6]
    assert (k.world.occupied == u.map.occupied).all()        # the true world is u_shape
    assert (k.world.occupied >= k.map.occupied).all()
    assert (k.world.occupied != k.map.occupied).any()
    sets = {}
    for letter in p003.SCENARIOS:
        s = p003.scenario(letter)
        sets[letter] = s.present
        assert (s.world.occupied >= s.map.occupied).all()
        assert ml.astar(s.world, s.start, s.goal, inflate=s.inflate).status.name == "reached"
    assert sets == {"A": [], "B": [2], "C": [2, 4], "D": [2, 4, 5], "E": [2, 4, 5, 6]}
    assert (p003.scenario("E").world.occupied == k.world.occupied).all()
    assert (p003.scenario("A").world.occupied == k.map.occupied).all()
    # The unmapped objects stand on the known-map route: the costmap A* plan on
    # the known map crosses every scenario B-E world (inflated by the robot radius).
    a = ml.astar(k.map, k.start, k.goal, inflate=k.inflate, variant="costmap")
    for letter in "BCDE":
        assert p003.scenario(letter).world.inflate(k.inflate).polyline_collides(np.asarray(a.path)), letter
    # ... and each scenario's best route (full knowledge) differs from the previous one.
    lengths = [ml.astar(p003.scenario(x).world, k.start, k.goal, inflate=k.inflate, variant="costmap").cost
               for x in "ABCDE"]
    assert all(b > a + 0.05 for a, b in zip(lengths, lengths[1:])), lengths
    # Each unmapped object adds cells.
    counts = [p003.scenario(x).world.occupied.sum() for x in p003.SCENARIOS]
    assert all(b > a for a, b in zip(counts, counts[1:]))
    with pytest.raises(ValueError, match="^letter"):
        p003.scenario("F")
    with pytest.raises(ValueError, match="^name"):
        p003.env("nowhere")


def test_map_files_match_their_descriptions():
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "make_maps.py"), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


def _grid():
    return ml.GridMap(np.zeros((20, 20), bool), 0.1)


@pytest.mark.parametrize(
    "call, arg",
    [
        (lambda: ml.scenarios.p003.description(np.zeros(0)), "name"),  # was numpy's truth-value error
        (lambda: ml.scenarios.p003.env(["u_shape"]), "name"),
        (lambda: ml.scenarios.p003.scenario(np.array(["A"])), "letter"),  # was "unhashable type"
        (lambda: ml.scenarios.p003.paint(None, {"rect": [0, 0, 1, 1]}), "grid"),  # was an AttributeError
        (lambda: ml.scenarios.p003.paint(_grid(), None), "shape"),
        (lambda: ml.scenarios.p003.paint(_grid(), {"rect": [0, 0, 1, 1]}, value=3), "value"),
        (lambda: ml.scenarios.p003.paint(_grid(), {"path": [[0, 0], [1, 1]]}), "width"),  # was a KeyError
        (lambda: ml.scenarios.p003.paint(_grid(), {"path": [[0, 0]], "width": 0.1}), "path"),
        (lambda: ml.scenarios.p003.paint(_grid(), {"path": "ab", "width": 0.1}), "path"),
        (lambda: ml.scenarios.p003.paint(_grid(), {"path": [[0, 0], [1, 1]], "width": -1}), "width"),
        (lambda: ml.scenarios.p003.render(None), "desc"),  # was a TypeError from subscripting
        (lambda: ml.scenarios.p003.render({"resolution": 0.1}), "desc"),
        (lambda: ml.scenarios.p003.render(ml.scenarios.p003.description("two_walls"), exclude_ids=None),
         "exclude_ids"),
        (lambda: ml.scenarios.p003.render({**ml.scenarios.p003.description("two_walls"), "resolution": -1}),
         "resolution"),
        (lambda: ml.scenarios.p003.render({**ml.scenarios.p003.description("two_walls"), "size": [1]}), "size"),
    ],
)
def test_helpers_name_the_bad_argument(call, arg):
    with pytest.raises(ValueError, match=f"^{arg}:"):
        call()


def test_paint_path_shape_still_paints():
    g = _grid()
    n = ml.scenarios.p003.paint(g, {"path": [[0.05, 1.02], [1.95, 1.02]], "width": 0.1})
    # band y in [0.97, 1.07] over the whole 2 m width: only the row of centres y = 1.05, 20 cells
    assert n == 20 and int(g.occupied.sum()) == 20
