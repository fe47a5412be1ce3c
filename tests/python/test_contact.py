"""Contact geometry and robot dynamics from Python: closed forms, the 2R
mass matrix against the rods' kinetic energy, contact columns against
finite differences of psi, argument errors."""
import numpy as np
import pytest

import motionlab as ml

SQUARE = [(0, 0), (1, 0), (1, 1), (0, 1)]


def test_point_polygon_distance():
    d = ml.point_polygon_distance((2, 0.5), SQUARE)
    assert d.distance == pytest.approx(1.0) and d.normal.tolist() == pytest.approx([1, 0])
    d = ml.point_polygon_distance((0.9, 0.5), SQUARE[::-1])  # clockwise input is fine
    assert d.distance == pytest.approx(-0.1) and d.normal.tolist() == pytest.approx([1, 0])
    with pytest.raises(ValueError, match="^vertices"):
        ml.point_polygon_distance((0, 0), [(0, 0), (2, 0), (1, 0.5), (1, 2)])


def test_point_robot():
    robot = ml.PointRobot(polygons=[SQUARE], circles=[(3, 0.5, 0.5)], mass=2.0)
    assert robot.dof == 2
    np.testing.assert_array_equal(robot.mass((0, 0)), 2 * np.eye(2))
    np.testing.assert_array_equal(robot.coriolis((0, 0), (1, 1)), np.zeros((2, 2)))
    cs = robot.contacts((1.5, 0.5))
    assert [c.obstacle for c in cs] == [0, 1]
    assert cs[0].psi == pytest.approx(0.5) and cs[1].psi == pytest.approx(1.0)
    np.testing.assert_allclose(cs[1].w, [-1, 0])  # J = I: the column is the normal
    assert len(robot.contacts((1.5, 0.5), 0.7)) == 1
    assert robot.in_collision((0.5, 0.5)) and not robot.in_collision((1.5, 0.5))
    assert robot.kinetic_energy((0, 0), (1, 2)) == pytest.approx(5.0)
    with pytest.raises(ValueError, match="^polygons\\[1\\]"):
        ml.PointRobot(polygons=[SQUARE, [(0, 0), (1, 1)]])
    with pytest.raises(ValueError, match="^circles"):
        ml.PointRobot(circles=[(0, 0, -1)])
    with pytest.raises(ValueError, match="^mass"):
        ml.PointRobot(mass=0)
    with pytest.raises(ValueError, match="^q"):
        robot.clearance((0, 0, 0))


def rods_kinetic_energy(p, q, v):
    """0.5 sum(m |v_c|^2 + I w^2) from the centres of mass, differentiated numerically."""
    def coms(q):
        a, b = q[0], q[0] + q[1]
        c1 = p["r1"] * np.array([np.cos(a), np.sin(a)])
        c2 = p["l1"] * np.array([np.cos(a), np.sin(a)]) + p["r2"] * np.array([np.cos(b), np.sin(b)])
        return c1, c2
    d = 1e-6
    (a1, a2), (b1, b2) = coms(q + d * v), coms(q - d * v)
    v1, v2 = (a1 - b1) / (2 * d), (a2 - b2) / (2 * d)
    return 0.5 * (p["m1"] * v1 @ v1 + p["m2"] * v2 @ v2 + p["I1"] * v[0] ** 2 + p["I2"] * (v[0] + v[1]) ** 2)


def test_two_link_mass_matrix():
    arm = ml.TwoLinkDynamics([], m1=1.5, m2=0.7, l1=1.2, l2=0.8, r1=0.6, r2=0.3, I1=0.2, I2=0.05)
    rng = np.random.default_rng(0)
    for _ in range(20):
        q = rng.uniform(-np.pi, np.pi, 2)
        M = arm.mass(q)
        assert np.all(np.linalg.eigvalsh(M) > 0) and np.array_equal(M, M.T)
        for i in range(2):
            for j in range(2):
                e = np.eye(2)
                ref = (rods_kinetic_energy(arm.params, q, e[i] + e[j]) - rods_kinetic_energy(arm.params, q, e[i] - e[j])) / 2
                assert M[i, j] == pytest.approx(ref, rel=1e-6, abs=1e-9)
    assert arm.alpha == pytest.approx(0.2 + 0.05 + 1.5 * 0.36 + 0.7 * (1.44 + 0.09))
    assert arm.beta == pytest.approx(0.7 * 1.2 * 0.3)


def test_two_link_contact_columns_are_psi_gradients():
    arm = ml.TwoLinkDynamics([(1.2, 0.9, 0.3), (-0.5, 1.0, 0.25)])
    q = np.array([0.4, 0.7])
    cs = arm.contacts(q)
    assert [(c.obstacle, c.link) for c in cs] == [(0, 0), (0, 1), (1, 0), (1, 1)]
    for k, c in enumerate(cs):
        g = np.zeros(2)
        for j in range(2):
            dq = np.eye(2)[j] * 1e-6
            g[j] = (arm.contacts(q + dq)[k].psi - arm.contacts(q - dq)[k].psi) / 2e-6
        np.testing.assert_allclose(c.w, g, atol=1e-6)
    assert arm.clearance(q) == pytest.approx(min(c.psi for c in cs))
    np.testing.assert_allclose(arm.tip((0, np.pi / 2)), [1, 1], atol=1e-15)


def test_two_link_errors():
    with pytest.raises(ValueError, match="^l2"):
        ml.TwoLinkDynamics([], l2=-1)
    with pytest.raises(ValueError, match="^circles"):
        ml.TwoLinkDynamics([(0, 0)])
    with pytest.raises(ValueError, match="^v"):
        ml.TwoLinkDynamics().coriolis((0, 0), (np.nan, 0))


@pytest.mark.parametrize("polygons", [5, 1j, "abc"])
def test_point_robot_polygons_must_be_a_list(polygons):
    # found by fuzzing: a non-iterable used to raise "'int' object is not iterable"
    with pytest.raises(ValueError, match="^polygons"):
        ml.PointRobot(polygons=polygons)
