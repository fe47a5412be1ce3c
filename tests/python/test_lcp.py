"""LCP solvers from Python: named problems with known answers, random
problems checked by the complementarity conditions, method agreement and
argument errors."""
import numpy as np
import pytest

import motionlab as ml


def check_solution(M, q, r, rel=1e-9):
    M, q = np.asarray(M, float), np.asarray(q, float)
    assert r.status == ml.LCPStatus.solved
    w = M @ r.z + q  # recomputed, not the solver's w
    scale = 1 + np.abs(M).sum(1).max() * np.abs(r.z).max() + np.abs(q).max()
    assert r.z.min() >= 0
    assert w.min() >= -rel * scale
    assert np.abs(np.minimum(r.z, w)).max() <= rel * scale
    assert abs(r.z @ w) <= rel * scale * (1 + np.abs(r.z).max())
    np.testing.assert_allclose(r.w, w, atol=1e-12 * scale)


def test_murty_2x2_all_methods():
    M, q = [[2, 1], [1, 2]], [-5, -6]
    for r in (ml.lcp_lemke(M, q), ml.lcp_pgs(M, q, tol=1e-13), ml.lcp_enum(M, q)):
        assert r.status.name == "solved"
        np.testing.assert_allclose(r.z, [4 / 3, 7 / 3], atol=1e-10)


def test_trivial_and_tie_problem():
    r = ml.lcp_lemke(np.eye(3), [1, 0, 2])
    assert r.pivots == 0 and r.z.tolist() == [0, 0, 0]
    r = ml.lcp_lemke([[1, 2, 0], [0, 1, 2], [2, 0, 1]], -np.ones(3))
    np.testing.assert_allclose(r.z, np.ones(3) / 3, atol=1e-12)


@pytest.mark.parametrize("n", range(2, 9))
def test_murty_exponential_family(n):
    # Upper triangular, 1 on the diagonal and 2 above, q_i = -(2^i + ... + 2^n):
    # 2^n - 1 complementary pivots after the one that brings z0 in.
    M = np.eye(n) + 2 * np.triu(np.ones((n, n)), 1)
    q = -np.array([sum(2.0**j for j in range(i, n + 1)) for i in range(1, n + 1)])
    r = ml.lcp_lemke(M, q)
    check_solution(M, q, r)
    assert r.pivots - 1 == 2**n - 1


def test_infeasible_is_ray_termination():
    M, q = [[1, -1], [-1, 1]], [-1, -1]
    assert ml.lcp_lemke(M, q).status == ml.LCPStatus.ray_termination
    assert ml.lcp_enum(M, q).status.name == "no_solution"


def test_random_pd_and_contact_like():
    rng = np.random.default_rng(0)
    for n in (1, 5, 20, 80, 200):
        B = rng.normal(size=(n, n))
        M = B @ B.T / n + 0.1 * np.eye(n)
        q = rng.normal(size=n)
        check_solution(M, q, ml.lcp_lemke(M, q))
    for _ in range(20):
        dof, nc = 2, 6
        W = rng.normal(size=(dof, nc))
        A = 0.01 * W.T @ np.linalg.solve(np.diag(rng.uniform(0.5, 2, dof)), W)
        zs = np.where(rng.random(nc) < 0.5, rng.random(nc), 0.0)
        ws = np.where(zs == 0, rng.random(nc), 0.0)
        b = ws - A @ zs
        r = ml.lcp_lemke(A, b)
        check_solution(A, b, r)


def test_methods_agree_on_symmetric_pd():
    rng = np.random.default_rng(1)
    for n in range(1, 9):
        B = rng.normal(size=(n, n))
        M = B @ B.T + 0.5 * np.eye(n)
        q = rng.normal(size=n)
        a, b, c = ml.lcp_lemke(M, q), ml.lcp_pgs(M, q, omega=1.2, tol=1e-13, max_iterations=200000), ml.lcp_enum(M, q)
        np.testing.assert_allclose(a.z, c.z, atol=1e-9)
        np.testing.assert_allclose(b.z, c.z, atol=1e-8)
        assert b.iterations == b.pivots


def test_result_is_read_only_and_printable():
    r = ml.lcp_lemke([[1.0]], [-1])
    with pytest.raises(AttributeError):
        r.status = ml.LCPStatus.max_iterations
    assert "solved" in repr(r)


def test_bad_input():
    M = [[2, 1], [1, 2]]
    with pytest.raises(ValueError, match="^M"):
        ml.lcp_lemke([[1, 2, 3], [4, 5, 6]], [1, 1])
    with pytest.raises(ValueError, match="^M"):
        ml.lcp_lemke([[1, np.nan], [0, 1]], [1, 1])
    with pytest.raises(ValueError, match="^q"):
        ml.lcp_lemke(M, [1, 2, 3])
    with pytest.raises(ValueError, match="^q"):
        ml.lcp_pgs(M, [1, np.inf])
    with pytest.raises(ValueError, match="^M"):
        ml.lcp_pgs([[0, 1], [1, 2]], [-1, -1])
    with pytest.raises(ValueError, match="^omega"):
        ml.lcp_pgs(M, [-1, -1], omega=2.5)
    with pytest.raises(ValueError, match="^M"):
        ml.lcp_enum(np.eye(13), np.ones(13))
    with pytest.raises(ValueError, match="^max_pivots"):
        ml.lcp_lemke(M, [-1, -1], max_pivots=0)


def test_pgs_that_diverges_reports_a_finite_unsolved_iterate():
    # found by fuzzing: a tiny positive diagonal makes the sweeps overflow, and
    # w and z.w came back NaN; now the last finite iterate, status max_iterations
    M = np.array([[4.2e-237, 1.0], [-1.0, 1.0]])
    r = ml.lcp_pgs(M, [-1.0, -1.0], max_iterations=5)
    assert r.status.name == "max_iterations"
    assert np.isfinite(r.z).all() and np.isfinite(r.w).all() and np.isfinite(r.complementarity)
    np.testing.assert_allclose(r.w, M @ r.z + [-1.0, -1.0])
