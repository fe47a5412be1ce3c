"""Peer benchmark (optional): global optimisers on paper 003's via-point
cost of the ``u_shape`` map (``motionlab.papers.p003.runner.via_point_cost``: k = 6 via
points, 12 variables, r_o = 0.6, C_coll = 1000, robot radius 0.2): NLopt's
ESCH, CRS2 (GN_CRS2_LM) and ISRES through the ``nlopt`` Python package
against our GA, COA, MCOA and EMCOA with the paper's settings
(``p003.optimizer``).

Equal budgets, as near as the algorithms allow: NLopt stops at exactly
10 000 evaluations (maxeval); our GA runs 600 + 15 x 599 = 9 585; the
cuckoo variants run 90 iterations (their evaluations per iteration vary
with the egg counts; the measured median is in the table, always <= 10 000).
30 seeds per method (nlopt.srand(seed), x0 drawn from the seed), methods
alternating within each seed. Reported: median best cost, IQR, how many
runs end collision-free (cost below C_coll), median time per run.

Agreement: the same cost function is seen by every optimiser (NLopt calls it
point by point from Python, ours in batches natively); checked on 200 random
points (single calls vs one batch) and by recomputing every returned best.
Skips when nlopt is missing.

    python bench/peers/bench_optim_nlopt.py [--quick]
"""
import sys
import time

import numpy as np

import _common as C
from motionlab.papers.p003 import runner as p003

BUDGET = 10_000
CUCKOO_ITERATIONS = 90
GA_GENERATIONS = 15


def run(quick=False):
    res = C.result("optimisers", "via-point cost of u_shape: NLopt ESCH / CRS2 / ISRES vs our GA, COA, MCOA, EMCOA")
    C.header(res)
    nlopt = C.optional("nlopt")
    if nlopt is None:
        return C.skip(res, "nlopt (Python) is not installed: bash tools/bench_setup.sh")
    res["versions"] = {"nlopt (python)": C.version(nlopt)}
    cost = p003.via_point_cost("u_shape")
    lo, hi, dim = np.asarray(cost.lower), np.asarray(cost.upper), cost.dim
    c_coll = p003.SETTINGS["collision_cost"]
    rng = np.random.default_rng(3)
    P = rng.uniform(lo, hi, (200, dim))
    single = np.array([cost(x) for x in P])
    C.agree(res, "cost of 200 random points, single calls vs one batch (max |diff|)",
            float(np.max(np.abs(single - np.asarray(cost(P))))), 0.0)

    seeds = range(5 if quick else 30)
    budget = 2000 if quick else BUDGET
    iters = 18 if quick else CUCKOO_ITERATIONS
    gens = 2 if quick else GA_GENERATIONS

    def ours(method):
        over = {"generations": gens} if method == "ga" else {"max_iterations": iters}
        opt = p003.optimizer(method, lo, hi, **over)

        def go(seed):
            r = opt.run(cost, seed=seed)
            return float(r.best_cost), np.asarray(r.best), int(r.evaluations)
        return go

    def peer(alg):
        def go(seed):
            nlopt.srand(seed)
            o = nlopt.opt(alg, dim)
            o.set_lower_bounds(lo)
            o.set_upper_bounds(hi)
            o.set_min_objective(lambda x, grad: float(cost(x)))
            o.set_maxeval(budget)
            x0 = np.random.default_rng(seed).uniform(lo, hi)
            x = o.optimize(x0)
            return float(o.last_optimum_value()), np.asarray(x), int(o.get_numevals())
        return go

    methods = {"motionlab GA": ours("ga"), "motionlab COA": ours("coa"), "motionlab MCOA": ours("mcoa"),
               "motionlab EMCOA": ours("emcoa"), "NLopt ESCH": peer(nlopt.GN_ESCH),
               "NLopt CRS2 (GN_CRS2_LM)": peer(nlopt.GN_CRS2_LM), "NLopt ISRES": peer(nlopt.GN_ISRES)}
    names = list(methods)
    out = {n: {"cost": [], "time": [], "evals": []} for n in names}
    worst_recompute = 0.0
    for s in seeds:
        k = s % len(names)
        for n in names[k:] + names[:k]:
            t0 = time.perf_counter()
            c, x, ev = methods[n](s)
            out[n]["time"].append(time.perf_counter() - t0)
            out[n]["cost"].append(c)
            out[n]["evals"].append(ev)
            worst_recompute = max(worst_recompute, abs(float(cost(x)) - c) / max(1.0, abs(c)))
    C.agree(res, "every returned best, its cost recomputed vs the cost reported (max relative |diff|)",
            worst_recompute, 1e-12)
    case = f"u_shape, {len(seeds)} seeds"
    for n in names:
        cs = out[n]["cost"]
        q1, q3 = C.iqr(cs)
        C.row(res, case, n, out[n]["time"], evaluations=f"{int(np.median(out[n]['evals']))}",
              median_cost=f"{C.median(cs):.3f}", IQR=f"{q1:.3f} – {q3:.3f}", best=f"{min(cs):.3f}",
              collision_free=f"{sum(c < c_coll for c in cs)}/{len(cs)}")
    C.ratios(res, baseline_tool_prefix="motionlab EMCOA")
    C.note(res, "ratio = time per run / EMCOA's. Ours evaluate the native cost in batches; NLopt calls "
                "the same cost once per point from Python (about 1 µs of call overhead on a ~10 µs cost).")
    C.note(res, "Costs >= 1000 mean the best path still collides (C_coll = 1000 per colliding sample).")
    return res


def main():
    return C.cli(run)


if __name__ == "__main__":
    sys.exit(main())
