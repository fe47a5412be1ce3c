"""Peer benchmark (optional): clamped cubic splines, ``ml.cubic_spline``
against ``scipy.interpolate.CubicSpline(bc_type=((1, v0), (1, vN)))`` on the
same knots (non-uniform times, 6 joints, non-zero end velocities).

Agreement: both solve the same tridiagonal system, so values and first and
second derivatives at 10 000 times must agree to 1e-10 (relative to the
largest |value| of each derivative) and the piecewise coefficients too.
Times: construction and evaluation at 10 000 times for N = 10, 100, 10 000
knots. Skips cleanly when scipy is missing.

    python bench/peers/bench_spline_scipy.py [--quick]
"""
import sys

import numpy as np

import _common as C
import motionlab as ml

TOL = 1e-10
JOINTS = 6


def problem(n, rng):
    t = np.concatenate([[0.0], np.cumsum(rng.uniform(0.5, 1.5, n - 1))])
    Q = np.cumsum(rng.normal(size=(n, JOINTS)), axis=0)
    v0, v1 = rng.normal(size=JOINTS), rng.normal(size=JOINTS)
    return t, Q, v0, v1


def run(quick=False):
    res = C.result("spline", "clamped cubic spline: motionlab vs scipy.interpolate.CubicSpline")
    C.header(res)
    interp = C.optional("scipy.interpolate")
    if interp is None:
        return C.skip(res, "scipy is not installed: bash tools/bench_setup.sh")
    res["versions"] = {"scipy": C.version(C.optional("scipy"))}
    rng = np.random.default_rng(7)
    sizes = (10, 100, 1000) if quick else (10, 100, 10_000)
    for n in sizes:
        t, Q, v0, v1 = problem(n, rng)
        te = np.linspace(t[0], t[-1], 10_000)
        ours = ml.cubic_spline(t, Q, v_start=v0, v_end=v1)
        theirs = interp.CubicSpline(t, Q, bc_type=((1, v0), (1, v1)))
        worst = 0.0
        for k in range(3):
            a, b = ours(te, derivative=k), theirs(te, k)
            worst = max(worst, float(np.max(np.abs(a - b)) / max(1.0, np.max(np.abs(b)))))
        # scipy's c[m, i, j] multiplies (t - t_i)^(3 - m); ours is ascending powers.
        cs = np.transpose(theirs.c[::-1], (1, 2, 0))
        worst = max(worst, float(np.max(np.abs(ours.coefficients - cs)) / max(1.0, np.max(np.abs(cs)))))
        C.agree(res, f"N = {n}: max relative difference of value, q', q'' at 10 000 times and of the coefficients",
                worst, TOL)
        build = {"ours": lambda: ml.cubic_spline(t, Q, v_start=v0, v_end=v1),
                 "scipy": lambda: interp.CubicSpline(t, Q, bc_type=((1, v0), (1, v1)))}
        reps = 5 if quick else (15 if n >= 10_000 else 51)
        inner = 1 if n >= 10_000 else 20
        tb = C.alternate(build, reps, inner=inner)
        C.row(res, f"build, N = {n}, {JOINTS} joints", "motionlab", tb["ours"])
        C.row(res, f"build, N = {n}, {JOINTS} joints", "scipy", tb["scipy"])
        ev = {"ours": lambda: ours(te), "scipy": lambda: theirs(te)}
        tv = C.alternate(ev, reps, inner=5)
        C.row(res, f"evaluate 10 000 times, N = {n}", "motionlab", tv["ours"])
        C.row(res, f"evaluate 10 000 times, N = {n}", "scipy", tv["scipy"])
    C.ratios(res)
    C.note(res, "Same knots, values and end velocities in both; both return all joints at once.")
    return res


def main():
    return C.cli(run)


if __name__ == "__main__":
    sys.exit(main())
