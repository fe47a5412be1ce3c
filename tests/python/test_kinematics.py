"""PlanarArm through the Python bindings: hand-computed poses, Jacobian vs
finite differences, batch layout, validation and repr."""
import math

import numpy as np
import pytest

import motionlab as ml


def test_attributes_and_repr():
    arm = ml.PlanarArm([60.0, 60.0], base=(100.0, 0.0), base_angle=0.0)
    assert arm.n == 2
    assert arm.lengths.tolist() == [60.0, 60.0]
    assert arm.base.tolist() == [100.0, 0.0]
    assert arm.base_angle == 0.0
    assert arm.reach == 120.0
    assert arm.inner_reach == 0.0
    assert ml.PlanarArm([3.0, 1.0]).inner_reach == 2.0
    assert repr(arm).startswith("PlanarArm(lengths=[60, 60]")
    assert "base=(100, 0)" in repr(arm)


def test_defaults():
    arm = ml.PlanarArm([1.0, 2.0])
    assert arm.base.tolist() == [0.0, 0.0]
    assert arm.base_angle == 0.0


def test_fk_hand_computed_two_and_three_links():
    arm = ml.PlanarArm([2.0, 1.0])
    p = arm.fk([math.pi / 2, -math.pi / 2])
    assert p.shape == (3, 2)
    np.testing.assert_allclose(p, [[0, 0], [0, 2], [1, 2]], atol=1e-15)
    # Mirrored 3-link arm (base angle pi) with an offset base.
    arm3 = ml.PlanarArm([1.0, 2.0, 3.0], base=(1.0, 2.0), base_angle=math.pi)
    p3 = arm3.fk([0.0, math.pi / 2, math.pi / 2])
    np.testing.assert_allclose(p3, [[1, 2], [0, 2], [0, 0], [3, 0]], atol=1e-14)
    np.testing.assert_allclose(arm3.end_effector([0.0, 0.0, 0.0]), [-5.0, 2.0], atol=1e-14)


def test_jacobian_matches_central_differences():
    rng = np.random.default_rng(3)
    for n in (1, 2, 3, 7):
        arm = ml.PlanarArm(rng.uniform(0.2, 2.0, n), base=rng.uniform(-1, 1, 2),
                           base_angle=rng.uniform(-3, 3))
        q = rng.uniform(-np.pi, np.pi, n)
        J = arm.jacobian(q)
        assert J.shape == (2, n)
        h = 1e-6
        for i in range(n):
            dq = np.zeros(n)
            dq[i] = h
            fd = (arm.end_effector(q + dq) - arm.end_effector(q - dq)) / (2 * h)
            np.testing.assert_allclose(J[:, i], fd, atol=1e-7)


def test_fk_batch_and_segments_consistent_with_fk():
    rng = np.random.default_rng(4)
    arm = ml.PlanarArm([1.0, 0.5, 0.25], base=(0.3, -0.2), base_angle=0.4)
    Q = rng.uniform(-np.pi, np.pi, (9, 3))
    B = arm.fk_batch(Q)
    assert B.shape == (9, 4, 2)
    for i in range(9):
        np.testing.assert_array_equal(B[i], arm.fk(Q[i]))
    s = arm.segments(Q[0])
    assert s.shape == (3, 2, 2)
    p = arm.fk(Q[0])
    np.testing.assert_array_equal(s[:, 0], p[:-1])
    np.testing.assert_array_equal(s[:, 1], p[1:])
    np.testing.assert_allclose(np.linalg.norm(s[:, 1] - s[:, 0], axis=1), arm.lengths, rtol=1e-13)
    assert arm.fk_batch(np.zeros((0, 3))).shape == (0, 4, 2)


@pytest.mark.parametrize("lengths, fragment", [
    ([1.0, -1.0], "lengths"),
    ([1.0, 0.0], "lengths"),
    ([], "lengths"),
    ([1.0, float("nan")], "lengths"),
    ([[1.0, 1.0], [1.0, 1.0]], "lengths"),
])
def test_invalid_lengths(lengths, fragment):
    with pytest.raises(ValueError, match=fragment):
        ml.PlanarArm(lengths)


def test_invalid_base_and_q():
    with pytest.raises(ValueError, match="base"):
        ml.PlanarArm([1.0], base=(0.0, float("inf")))
    with pytest.raises(ValueError, match="base"):
        ml.PlanarArm([1.0], base=(0.0, 1.0, 2.0))
    with pytest.raises(ValueError, match="base_angle"):
        ml.PlanarArm([1.0], base_angle=float("nan"))
    arm = ml.PlanarArm([1.0, 1.0])
    for f in (arm.fk, arm.jacobian, arm.end_effector, arm.segments):
        with pytest.raises(ValueError, match="q"):
            f([1.0])
        with pytest.raises(ValueError, match="q"):
            f([1.0, float("nan")])
    with pytest.raises(ValueError, match="Q"):
        arm.fk_batch(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="Q"):
        arm.fk_batch([[0.0, float("nan")]])


@pytest.mark.parametrize(
    "q",
    [
        np.array([0.5 + 1j, 0.0]),  # used to be cast silently (imaginary part dropped, ComplexWarning)
        [0.5j, 0.0],
        np.array(["0.5", "0"]),  # strings are not numbers
        np.array([0.5, None], dtype=object),
    ],
)
def test_non_real_arrays_are_refused_naming_the_argument(q):
    with pytest.raises(ValueError, match="^q:"):
        ml.PlanarArm([1.0, 1.0]).fk(q)


def test_integer_and_bool_arrays_are_still_numbers():
    arm = ml.PlanarArm([1.0, 1.0])
    assert arm.fk(np.array([0, 0]))[-1].tolist() == [2.0, 0.0]
    assert arm.fk(np.array([False, False]))[-1].tolist() == [2.0, 0.0]


def test_astronomical_joint_angles_are_refused_not_nan():
    # found by the long Hypothesis profile: 1e300 + 1.8e308 overflows the
    # summed angle to inf and cos(inf) is NaN
    arm = ml.PlanarArm([1.0, 1.0])
    for call in (lambda: arm.segments([1e300, 1.7976931348623157e308]),
                 lambda: arm.fk([2e9, 0.0]), lambda: arm.jacobian([0.0, -2e9])):
        with pytest.raises(ValueError, match="^q: joint angles must lie within"):
            call()
    with pytest.raises(ValueError, match="^Q:"):
        arm.fk_batch(np.array([[0.0, 1e300]]))
    # a large but meaningful angle still works: 1e6 rad = 159154.94 turns
    x = arm.fk([1e6, 0.0])[-1]
    assert np.allclose(x, 2.0 * np.array([np.cos(1e6), np.sin(1e6)]), atol=1e-9)
