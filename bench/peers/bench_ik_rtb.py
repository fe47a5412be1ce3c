"""Peer benchmark (optional): 7-link planar IK, ``ml.ik_jacobian`` against
roboticstoolbox-python's C++ solvers ``ETS.ik_LM`` (Levenberg-Marquardt,
Chan damping) and ``ETS.ik_NR`` (Newton-Raphson, pseudo-inverse) on the
same chain written as an ETS (base tx·ty·Rz, then Rz·tx(L_i) per link),
position-only mask, on 10 000 reachable targets (forward kinematics of
uniform random q in [-pi, pi]^7, as bench_ik.cpp does).

Stopping rule matched: the toolbox stops at E = 1/2 e'e <= tol, ours at
|e| <= sqrt(2 tol), the same |e|. Two accuracies: |e| <= 1e-10 (bench_ik's
tolerance, E <= 5e-21) and |e| <= 1.4e-8 (E <= 1e-16). One search each
(slimit = 1: no random restarts), 200 iterations at most, no joint limits,
start q0 = 0.3 rad per joint, or a random q0 per target. ik_NR runs with
pinv_damping = 1e-3: undamped, its pseudo-inverse of the 6 x 7 Jacobian
(three rows are zero for a planar chain) diverges on every target. Success
is judged by one rule for all three: |p(q) - target| <= 1.5 |e|-bound,
recomputed with our forward kinematics. A fourth case starts every solver
from the stretched (singular) q0 = 0, at the looser accuracy (the one where
ik_LM succeeds from q0 = 0.3). Skips when the toolbox is missing.

Second part (needs only numpy): the half-angle IK of a 2-link arm, both
elbow branches, for a batch of 10^6 targets, ``ml.ik_halfangle`` (allocating,
and with ``out=`` preallocated arrays) against the same formulas vectorised
with numpy; ns per target, median of interleaved rounds.

    python bench/peers/bench_ik_rtb.py [--quick]
"""
import sys
import time

import numpy as np

import _common as C
import motionlab as ml

MAX_ITER = 200


def chain(rtb, L, base, base_angle):
    et = [rtb.ET.tx(base[0]), rtb.ET.ty(base[1]), rtb.ET.Rz(base_angle)]
    for li in L:
        et += [rtb.ET.Rz(), rtb.ET.tx(li)]
    return rtb.ETS(et)


def numpy_halfangle(L1, L2, T, base):
    """Both branches of the half-angle IK with numpy (NaN where unreachable)."""
    d = T - base
    r2 = np.einsum("ij,ij->i", d, d)
    A, B = (L1 + L2) ** 2 - r2, r2 - (L1 - L2) ** 2
    ok = (A >= 0) & (B >= 0)
    q2 = 2.0 * np.arctan2(np.sqrt(np.maximum(A, 0.0)), np.sqrt(np.maximum(B, 0.0)))
    phi = np.arctan2(d[:, 1], d[:, 0])
    psi = np.arctan2(L2 * np.sin(q2), L1 + L2 * np.cos(q2))
    up = np.stack([np.remainder(phi + psi + np.pi, 2 * np.pi) - np.pi, -q2], axis=1)
    down = np.stack([np.remainder(phi - psi + np.pi, 2 * np.pi) - np.pi, q2], axis=1)
    up[~ok] = np.nan
    down[~ok] = np.nan
    return up, down, ok


def run_halfangle(res, quick=False):
    m = 100_000 if quick else 1_000_000
    rounds = 5 if quick else 9
    L1, L2, base = 60.0, 45.0, np.array([100.0, 0.0])
    rng = np.random.default_rng(20240602)
    r = rng.uniform(L1 - L2, L1 + L2, m)
    a = rng.uniform(-np.pi, np.pi, m)
    T = np.c_[base[0] + r * np.cos(a), base[1] + r * np.sin(a)]
    ours = ml.ik_halfangle(L1, L2, T, base=base)
    up, down, ok = numpy_halfangle(L1, L2, T, base)

    def wdiff(x, y):
        return float(np.max(np.abs(np.remainder(x - y + np.pi, 2 * np.pi) - np.pi)))
    C.agree(res, f"half-angle IK, both branches, numpy vs ours, {m} targets (max |dq|, rad)",
            max(wdiff(ours.elbow_up, up), wdiff(ours.elbow_down, down)), 1e-9)
    C.agree(res, "half-angle IK reachable flags, numpy vs ours", None, ok=bool(np.array_equal(ours.reachable, ok)))
    buf = (np.empty((m, 2)), np.empty((m, 2)), np.empty(m, dtype=bool))
    fns = {"motionlab ik_halfangle": lambda: ml.ik_halfangle(L1, L2, T, base=base),
           "motionlab ik_halfangle out=": lambda: ml.ik_halfangle(L1, L2, T, base=base, out=buf),
           "numpy (same formulas)": lambda: numpy_halfangle(L1, L2, T, base)}
    times = C.alternate(fns, repeats=rounds)
    case = f"half-angle IK, both branches, batch of {m}"
    for k, ts in times.items():
        C.row(res, case, k, [t / m for t in ts])
    C.note(res, "Half-angle rows: seconds per target of one batch call from Python, both elbow branches "
                f"and the reachable flags; median of {rounds} interleaved rounds (spread: IQR). out= writes "
                "into preallocated arrays; the allocating call returns fresh ones.")


def run(quick=False):
    res = C.result("ik", "7-link planar IK: motionlab ik_jacobian vs roboticstoolbox ik_LM / ik_NR; "
                         "half-angle IK batch vs numpy")
    C.header(res)
    run_halfangle(res, quick)
    rtb = C.optional("roboticstoolbox")
    if rtb is None:
        C.ratios(res)
        return C.skip(res, "roboticstoolbox-python is not installed: bash tools/bench_setup.sh")
    res["versions"] = {"roboticstoolbox-python": C.version(rtb)}
    n = 1000 if quick else 10_000
    rng = np.random.default_rng(20240601)
    L = rng.uniform(0.5, 1.5, 7)
    base, base_angle = (0.1, -0.2), 0.3
    arm = ml.PlanarArm(L, base=base, base_angle=base_angle)
    ets = chain(rtb, L, base, base_angle)
    Q = rng.uniform(-np.pi, np.pi, (n, 7))
    targets = np.array([arm.end_effector(q) for q in Q])
    Ts = np.tile(np.eye(4), (n, 1, 1))
    Ts[:, 0, 3], Ts[:, 1, 3] = targets[:, 0], targets[:, 1]
    mask = np.array([1.0, 1.0, 0, 0, 0, 0])
    # The chain is the same one: compare the two forward kinematics first.
    fk_diff = max(float(np.max(np.abs(ets.fkine(q).A[:2, 3] - arm.end_effector(q)))) for q in Q[:200])
    C.agree(res, "forward kinematics, ETS vs ours, 200 poses (max |dp|)", fk_diff, 1e-12)

    def solver(name, e_tol):
        E = 0.5 * e_tol**2
        if name == "ours":
            def f(i, q0):
                r = ml.ik_jacobian(arm, targets[i], q0, tol=e_tol, max_iterations=MAX_ITER)
                return r.q, r.iterations
        elif name == "LM":
            def f(i, q0):
                s = ets.ik_LM(Ts[i], q0=q0, ilimit=MAX_ITER, slimit=1, tol=E, mask=mask,
                              joint_limits=False)
                return s.q, s.iterations
        else:
            def f(i, q0):
                s = ets.ik_NR(Ts[i], q0=q0, ilimit=MAX_ITER, slimit=1, tol=E, mask=mask,
                              joint_limits=False, pinv_damping=1e-3)
                return s.q, s.iterations
        return f

    labels = {"ours": "motionlab ik_jacobian", "LM": "rtb ik_LM (C++)", "NR": "rtb ik_NR (C++)"}
    fixed = np.full(7, 0.3)
    Q0 = rng.uniform(-np.pi, np.pi, (n, 7))
    cases = [("|e| <= 1e-10, q0 = 0.3", 1e-10, lambda i: fixed),
             ("|e| <= 1.4e-8, q0 = 0.3", np.sqrt(2e-16), lambda i: fixed),
             ("|e| <= 1.4e-8, random q0", np.sqrt(2e-16), lambda i: Q0[i]),
             ("|e| <= 1.4e-8, q0 = 0 (singular)", np.sqrt(2e-16), lambda i: zero)]
    zero = np.zeros(7)
    chunk = min(250, n // 8)  # >= 8 interleaved rounds (chunks) per case
    for case, e_tol, q0_of in cases:
        check = 1.5 * e_tol
        fs = {k: solver(k, e_tol) for k in labels}
        for k in fs:
            fs[k](0, q0_of(0))  # warm-up
        chunk_times = {k: [] for k in labels}
        ok = {k: 0 for k in labels}
        iters = {k: 0 for k in labels}
        names = list(labels)
        for c, lo in enumerate(range(0, n, chunk)):
            idx = range(lo, min(n, lo + chunk))
            rot = names[c % 3:] + names[:c % 3]  # alternate which solver goes first
            for k in rot:
                out = []
                t0 = time.perf_counter()
                for i in idx:
                    out.append(fs[k](i, q0_of(i)))
                chunk_times[k].append((time.perf_counter() - t0) / len(idx))
                for i, (q, it) in zip(idx, out):
                    ok[k] += np.linalg.norm(arm.end_effector(q) - targets[i]) <= check
                    iters[k] += it
        for k in labels:
            C.row(res, f"{case}, {n} targets", labels[k], chunk_times[k],
                  success=f"{100.0 * ok[k] / n:.1f} %", mean_iterations=f"{iters[k] / n:.1f}")
    C.ratios(res)
    C.note(res, "Times are per solve called from Python for all three (one call per target); median over "
                f"chunks of {chunk} targets, solvers alternating per chunk. Success: |p(q) - target| <= 1.5 x the |e| bound.")
    C.note(res, "rtb counts iterations of its one search; ours counts Jacobian updates.")
    return res


def main():
    return C.cli(run)


if __name__ == "__main__":
    sys.exit(main())
