"""GridMap from Python: layout (row 0 = lowest y), conversions, ROS map
files, distance transform and inflation against brute force, collisions
against dense sampling, editing, and input validation."""
import os

import numpy as np
import pytest

import motionlab as ml


def random_map(rng, h, w, p, res=0.25, origin=(-1.0, 0.5)):
    return ml.GridMap(rng.random((h, w)) < p, res, origin=origin)


def test_layout_row0_is_lowest_y_and_conversions():
    occ = np.zeros((4, 6), bool)
    occ[0, 5] = True  # lowest row, last column
    m = ml.GridMap(occ, 0.5, origin=(-1.0, 2.0))
    assert (m.width, m.height, m.resolution) == (6, 4, 0.5)
    assert m.bounds == (-1.0, 2.0, 2.0, 4.0)
    assert m.is_occupied((1.75, 2.25)) and not m.is_occupied((1.75, 3.75))
    C = m.to_cell([[-1.0, 2.0], [1.99, 3.99], [-1.01, 2.0]])
    assert C.tolist() == [[0, 0], [3, 5], [0, -1]]
    W = m.to_world([[0, 0], [3, 5]])
    np.testing.assert_allclose(W, [[-0.75, 2.25], [1.75, 3.75]])
    rng = np.random.default_rng(1)
    P = rng.uniform((-1, 2), (2, 4), (100, 2))
    back = m.to_world(m.to_cell(P))
    assert np.abs(back - P).max() <= 0.25 + 1e-12
    assert m.is_occupied([[5.0, 5.0]]).tolist() == [True]   # outside is occupied


def test_save_load_round_trip_bytes_and_occupancy(tmp_path):
    rng = np.random.default_rng(2)
    m = random_map(rng, 13, 21, 0.3, res=0.05, origin=(-6.5, -4.6))
    m.save(tmp_path / "a.yaml")
    a = ml.GridMap.load(tmp_path / "a.yaml")
    assert (a.occupied == m.occupied).all()
    assert a.resolution == 0.05 and a.origin.tolist() == [-6.5, -4.6]
    a.save(str(tmp_path / "b.yaml"))
    assert (tmp_path / "a.pgm").read_bytes() == (tmp_path / "b.pgm").read_bytes()
    # The image is stored top row first: its first raster row is map row height-1.
    raw = (tmp_path / "a.pgm").read_bytes()
    top = np.frombuffer(raw[len(raw) - 13 * 21:len(raw) - 12 * 21], np.uint8)
    assert ((top == 0) == m.occupied[-1]).all()
    assert set(np.unique(np.frombuffer(raw[-13 * 21:], np.uint8))) <= {0, 254}


def test_shipped_maps_reload_to_the_same_bytes(tmp_path):
    d = ml.scenarios.data_dir() / "p003"
    m = ml.GridMap.load(d / "zigzag.yaml")
    m.save(tmp_path / "zigzag.yaml")
    assert (tmp_path / "zigzag.pgm").read_bytes() == (d / "zigzag.pgm").read_bytes()
    assert (tmp_path / "zigzag.yaml").read_text() == (d / "zigzag.yaml").read_text()


def test_thresholds_and_negate(tmp_path):
    (tmp_path / "t.pgm").write_bytes(b"P5\n5 1\n255\n" + bytes([0, 100, 200, 250, 255]))
    (tmp_path / "t.yaml").write_text("image: t.pgm\nresolution: 1\norigin: [0, 0, 0]\n")
    m = ml.GridMap.load(tmp_path / "t.yaml")
    # p = (255 - v) / 255 = 1, .61, .22, .02, 0 -> occupied, unknown, unknown, free, free
    assert m.occupied.tolist() == [[True, True, True, False, False]]
    assert m.unknown.tolist() == [[False, True, True, False, False]]
    (tmp_path / "n.yaml").write_text("image: t.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 1\n")
    n = ml.GridMap.load(tmp_path / "n.yaml")
    assert n.occupied.tolist() == [[False, True, True, True, True]]
    assert n.unknown.tolist() == [[False, True, False, False, False]]


@pytest.mark.parametrize("text, word", [
    ("resolution: 1\norigin: [0, 0, 0]\n", "path"),
    ("image: t.pgm\nresolution: 1\norigin: [0, 0, 0]\nfoo: 1\n", "path"),
    ("image: t.pgm\nresolution: x\norigin: [0, 0, 0]\n", "resolution"),
    ("image: t.pgm\nresolution: 1\norigin: [0, 0, 1.0]\n", "origin"),
    ("image: missing.pgm\nresolution: 1\norigin: [0, 0, 0]\n", "path"),
])
def test_malformed_yaml(tmp_path, text, word):
    (tmp_path / "t.pgm").write_bytes(b"P5\n1 1\n255\n\x00")
    (tmp_path / "m.yaml").write_text(text)
    with pytest.raises(ValueError, match=f"^{word}"):
        ml.GridMap.load(tmp_path / "m.yaml")


@pytest.mark.parametrize("data", [b"P6\n1 1\n255\n\x00\x00\x00", b"P5\n3 3\n255\n\x00", b"P5\n3"])
def test_malformed_pgm(tmp_path, data):
    (tmp_path / "t.pgm").write_bytes(data)
    (tmp_path / "m.yaml").write_text("image: t.pgm\nresolution: 1\norigin: [0, 0, 0]\n")
    with pytest.raises(ValueError, match="^path"):
        ml.GridMap.load(tmp_path / "m.yaml")
    with pytest.raises(ValueError, match="^path"):
        ml.GridMap.load(tmp_path / "nothing.yaml")


def test_clearance_and_inflation_equal_brute_force():
    rng = np.random.default_rng(3)
    for trial in range(15):
        h, w = rng.integers(1, 18, 2)
        m = random_map(rng, h, w, 0.15)
        occ = m.occupied
        rr, cc = np.nonzero(occ)
        R, C = np.mgrid[0:h, 0:w]
        if len(rr):
            d = np.sqrt((R[..., None] - rr) ** 2 + (C[..., None] - cc) ** 2).min(axis=-1) * 0.25
        else:
            d = np.full((h, w), np.inf)
        np.testing.assert_allclose(m.clearance(), d, atol=1e-12)
        for radius in (0.25, 0.4, 0.6):
            assert (m.inflate(radius).occupied == (d <= radius + 1e-9)).all()


def test_collision_checks_agree_with_dense_sampling():
    rng = np.random.default_rng(4)
    found = 0
    for trial in range(150):
        m = random_map(rng, 10, 12, 0.08)
        P = rng.uniform((-1 + 1e-6, 0.5 + 1e-6), (2 - 1e-6, 3 - 1e-6), (3, 2))
        t = np.linspace(0, 1, 3001)[:, None]
        dense = np.vstack([P[i] + t * (P[i + 1] - P[i]) for i in range(2)])
        if m.is_occupied(dense).any():
            assert m.polyline_collides(P)
            found += 1
    assert found > 20


def test_add_obstacle_and_clearance_queries():
    m = ml.GridMap(np.zeros((10, 10), bool), 0.1)
    assert m.add_obstacle(rectangle=(0.0, 0.0, 0.3, 0.2)) == 6
    assert m.add_obstacle(cells=[[9, 9], [20, 20]]) == 1
    assert m.add_obstacle(polygon=[(0.6, 0.6), (0.95, 0.6), (0.95, 0.95)]) > 0
    assert m.add_obstacle(rectangle=(0.0, 0.0, 1.0, 1.0), state="free") > 0
    assert not m.occupied.any()
    m.add_obstacle(circle=(0.05, 0.05, 0.0))
    assert m.clearance_at((0.75, 0.05)) == pytest.approx(0.7)
    np.testing.assert_allclose(m.polyline_clearance([(0.05, 0.05), (0.25, 0.05)]), [0, 0.1, 0.2], atol=1e-12)
    c = m.copy()
    m.add_obstacle(cells=[[0, 7]])
    assert c.clearance_at((0.75, 0.05)) == pytest.approx(0.7)
    assert m.clearance_at((0.75, 0.05)) == 0.0


def test_validation_errors_name_the_argument():
    with pytest.raises(ValueError, match="^resolution"):
        ml.GridMap(np.zeros((2, 2), bool), -1.0)
    with pytest.raises(ValueError, match="^origin"):
        ml.GridMap(np.zeros((2, 2), bool), 1.0, origin=(0, 0, 0.3))
    with pytest.raises(ValueError, match="^origin"):
        ml.GridMap(np.zeros((2, 2), bool), 1.0, origin=(np.nan, 0))
    with pytest.raises(ValueError, match="^occupied"):
        ml.GridMap(np.zeros(4, bool), 1.0)
    m = ml.GridMap(np.zeros((2, 2), bool), 1.0)
    with pytest.raises(ValueError, match="^P"):
        m.to_cell([[1, 2, 3]])
    with pytest.raises(ValueError, match="^P"):
        m.is_occupied([np.inf, 0])
    with pytest.raises(ValueError, match="^C"):
        m.to_world([0.5, 1])
    with pytest.raises(ValueError, match="^radius"):
        m.inflate(-0.1)
    with pytest.raises(ValueError, match="^state"):
        m.add_obstacle(circle=(0, 0, 1), state="maybe")
    with pytest.raises(ValueError, match="^polygon: give exactly one"):
        m.add_obstacle()
    with pytest.raises(ValueError, match="^vertices"):
        m.add_obstacle(polygon=[(0, 0), (1, 1)])
    with pytest.raises(ValueError, match="^path"):
        m.save(os.path.join("/nonexistent_dir_xyz", "m.yaml"))


def test_loading_a_binary_file_is_a_value_error(tmp_path):
    # found by fuzzing: the loader quotes the offending line, and bytes that are
    # not UTF-8 made Python raise UnicodeDecodeError instead of the ValueError
    p = tmp_path / "not_a_map.yaml"
    p.write_bytes(b"\x89PNG\r\n\x1a\n\xff\xfe")
    with pytest.raises(ValueError, match=r"^path: .*\\x89PNG"):
        ml.GridMap.load(str(p))
