"""Peer benchmark (optional): our Lemke (``ml.lcp_lemke``) against
QuantEcon's ``quantecon.optimize.lcp_lemke`` (numba) on the same problems:
the 6-contact 2R contact LCP, random symmetric positive definite n = 10, 50,
100, 200, and Murty's n = 8 exponential family. Medians (alternating), their
ratio, and agreement of z (max |dz| <= 1e-8; both are exact pivoting
methods, so only rounding separates them). Skips cleanly when quantecon is
not installed (it is not a project dependency).

    python bench/peers/bench_lcp_quantecon.py [--quick]
"""
import sys

import numpy as np

import _common as C
import motionlab as ml

TOL = 1e-8


def problems():
    arm = ml.TwoLinkDynamics([(1.2, 0.9, 0.3), (-0.5, 1.0, 0.25), (0.4, -1.3, 0.35)])
    q0 = np.array([0.5, 0.6])
    cs = [c for c in arm.contacts(q0) if np.linalg.norm(c.w) > 1e-9]
    W = np.array([c.w for c in cs]).T
    A = 0.01 * W.T @ np.linalg.solve(arm.mass(q0), W)
    b = np.array([min(c.psi, 0.02) - 0.01 for c in cs]) + 0.01 * W.T @ np.array([-3.0, 2.0])
    yield f"2R contact LCP, {len(cs)} contacts", A, b
    def pd(rng, n):
        B = rng.normal(size=(n, n))
        return f"random symmetric PD, n = {n}", B @ B.T / n + 0.1 * np.eye(n), rng.normal(size=n)

    # n = 10, 50, 200 from one stream as before (same problems as earlier
    # runs); n = 100 from its own stream
    rng = np.random.default_rng(1)
    p10, p50 = pd(rng, 10), pd(rng, 50)
    p200 = pd(rng, 200)
    yield from (p10, p50, pd(np.random.default_rng(100), 100), p200)
    n = 8
    M = np.eye(n) + 2 * np.triu(np.ones((n, n)), 1)
    q = -np.array([sum(2.0**j for j in range(i, n + 1)) for i in range(1, n + 1)])
    yield "Murty exponential, n = 8", M, q


def run(quick=False):
    res = C.result("lcp", "Lemke's method: motionlab vs quantecon.optimize.lcp_lemke")
    C.header(res)
    qe = C.optional("quantecon.optimize")
    if qe is None:
        return C.skip(res, "quantecon is not installed: bash tools/bench_setup.sh")
    res["versions"] = {"quantecon": C.version(C.optional("quantecon")), "numba": C.version(C.optional("numba"))}
    for label, M, q in problems():
        qe.lcp_lemke(M, q)  # compile (numba) before timing
        a, b = ml.lcp_lemke(M, q), qe.lcp_lemke(M, q)
        C.agree(res, f"{label}: max |z_ours - z_quantecon| (success {b.success})",
                float(np.abs(a.z - np.asarray(b.z)).max()), TOL)
        big = M.shape[0] >= 200
        reps = (5 if quick else 21) if big else (21 if quick else 101)
        t = C.alternate({"ours": lambda: ml.lcp_lemke(M, q), "qe": lambda: qe.lcp_lemke(M, q)}, reps,
                        inner=1 if big else 10)
        C.row(res, label, "motionlab", t["ours"], pivots=str(a.pivots))
        C.row(res, label, "quantecon (numba)", t["qe"], pivots=str(getattr(b, "num_iter", "?")))
    C.ratios(res)
    C.note(res, "Both called from Python on the same NumPy arrays; quantecon compiled before timing.")
    return res


def main():
    return C.cli(run)


if __name__ == "__main__":
    sys.exit(main())
