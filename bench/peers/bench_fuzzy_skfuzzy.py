"""Peer benchmark (optional): the docs/models/p000.md correction unit
(``ml.fuzzy_correction_unit()``, data/p000/correction_unit.fll) in
scikit-fuzzy's ControlSystemSimulation beside ours, both in centroid mode,
per evaluation and batched (skfuzzy takes arrays as inputs).

Agreement: skfuzzy integrates on sampled universes (every 0.0005, so every
breakpoint of the unit's terms lies on a sample); ours integrates the piecewise-linear
aggregate exactly. On the output range [-1, 1] the two centroids must agree
to 1e-3 (absolute) wherever a rule fires. Skips cleanly when scikit-fuzzy
(or networkx, which its control module imports) is missing.

    python bench/peers/bench_fuzzy_skfuzzy.py [--quick]
"""
import sys
import warnings

import numpy as np

import _common as C
import motionlab as ml

RES = 0.0005  # skfuzzy universe sampling step
TOL = 1e-3


def skfuzzy_unit(fuzz, ctrl):
    """The same sets and rules; universes sampled every 0.0005 so that every
    breakpoint of the unit's terms lies on a sample."""
    side = ctrl.Antecedent(np.round(np.arange(-1, 1 + RES / 2, RES), 6), "side")
    apf = ctrl.Antecedent(np.round(np.arange(0, 1 + RES / 2, RES), 6), "apf")
    error = ctrl.Antecedent(np.round(np.arange(0, 1 + RES / 2, RES), 6), "error")
    corr = ctrl.Consequent(np.round(np.arange(-1, 1 + RES / 2, RES), 6), "correction", defuzzify_method="centroid")
    side["left"] = fuzz.trapmf(side.universe, [-1, -1, -1, 0])
    side["right"] = fuzz.trapmf(side.universe, [0, 1, 1, 1])
    apf["zero"] = fuzz.trapmf(apf.universe, [0, 0, 0, 0.05])
    apf["small"] = fuzz.trimf(apf.universe, [0, 0.2, 0.4])
    apf["med"] = fuzz.trimf(apf.universe, [0.2, 0.45, 0.7])
    apf["medbig"] = fuzz.trimf(apf.universe, [0.45, 0.7, 0.9])
    apf["big"] = fuzz.trapmf(apf.universe, [0.7, 1, 1, 1])
    error["zero"] = fuzz.trapmf(error.universe, [0, 0, 0, 0.02])
    error["nonzero"] = fuzz.trapmf(error.universe, [0, 0.02, 1, 1])
    names = ["BN", "MBN", "MN", "SN", "Z", "SP", "MP", "MBP", "BP"]
    for k, n in enumerate(names):
        c = -1 + 0.25 * k
        if n == "BN":
            corr[n] = fuzz.trapmf(corr.universe, [-1, -1, -1, -0.75])
        elif n == "BP":
            corr[n] = fuzz.trapmf(corr.universe, [0.75, 1, 1, 1])
        else:
            corr[n] = fuzz.trimf(corr.universe, [c - 0.25, c, c + 0.25])
    R = ctrl.Rule
    rules = [
        R(side["left"] & apf["small"], corr["SN"]), R(side["left"] & apf["med"], corr["MN"]),
        R(side["left"] & apf["medbig"], corr["MBN"]), R(side["left"] & apf["big"], corr["BN"]),
        R(side["right"] & apf["small"], corr["SP"]), R(side["right"] & apf["med"], corr["MP"]),
        R(side["right"] & apf["medbig"], corr["MBP"]), R(side["right"] & apf["big"], corr["BP"]),
        R(apf["zero"], corr["Z"]), R(error["zero"], corr["Z"]),
    ]
    return ctrl.ControlSystemSimulation(ctrl.ControlSystem(rules))


def _sk_eval(sim, X):
    """skfuzzy on the rows of X, one compute() per row; NaN where no rule fired."""
    y = np.full(len(X), np.nan)
    for i, x in enumerate(X):
        sim.input["side"], sim.input["apf"], sim.input["error"] = x
        try:
            sim.compute()
            y[i] = sim.output["correction"]
        except (ValueError, KeyError, AssertionError):  # no rule fired: no crisp output
            pass
    return y


def _sk_batch(sim, X):
    sim.input["side"], sim.input["apf"], sim.input["error"] = X[:, 0], X[:, 1], X[:, 2]
    sim.compute()
    return np.asarray(sim.output["correction"], float)


def run(quick=False):
    res = C.result("fuzzy", "docs/models/p000.md correction unit: motionlab vs scikit-fuzzy (centroid)")
    C.header(res)
    fuzz, ctrl = C.optional("skfuzzy"), C.optional("skfuzzy.control")
    if fuzz is None or ctrl is None:
        return C.skip(res, "scikit-fuzzy (with networkx) is not installed: bash tools/bench_setup.sh")
    res["versions"] = {"scikit-fuzzy": C.version(fuzz), "networkx": C.version(C.optional("networkx"))}
    n_sk = 40 if quick else 400      # skfuzzy costs milliseconds per evaluation
    n_ours = 2000 if quick else 10_000
    rng = np.random.default_rng(0)
    X = np.column_stack([rng.uniform(-1, 1, n_ours), rng.uniform(0, 1, n_ours), rng.uniform(0, 1, n_ours)])
    Xs = X[:n_sk]
    f = ml.fuzzy_correction_unit()
    single_sim, batch_sim = skfuzzy_unit(fuzz, ctrl), skfuzzy_unit(fuzz, ctrl)

    # Agreement on the skfuzzy sample, single and batched.
    ours = f.evaluate(Xs, defuzzifier="centroid")[:, 0]
    y1 = _sk_eval(single_sim, Xs)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        yb = _sk_batch(batch_sim, Xs)
    ok = np.isfinite(y1) & np.isfinite(ours)
    C.agree(res, f"max |ours - skfuzzy| per evaluation ({ok.sum()}/{n_sk} inputs with a crisp output, "
                 f"universe step {RES})", float(np.max(np.abs(ours[ok] - y1[ok]))), TOL)
    okb = np.isfinite(yb) & np.isfinite(ours)
    C.agree(res, "max |ours - skfuzzy| batched (array inputs)", float(np.max(np.abs(ours[okb] - yb[okb]))), TOL)

    # Inputs change on every call: skfuzzy caches the result of a repeated input.
    # Start past the agreement inputs (already cached in single_sim); the two
    # tools take turns, so each sees fresh inputs.
    it = {"k": n_sk}

    def nxt():
        it["k"] = (it["k"] + 1) % n_ours  # each input used once per tool
        return X[it["k"]]

    def ours_single():
        x = nxt()
        f.evaluate({"side": x[0], "apf": x[1], "error": x[2]}, defuzzifier="centroid")

    def sk_single():
        single_sim.input["side"], single_sim.input["apf"], single_sim.input["error"] = nxt()
        try:
            single_sim.compute()
        except (ValueError, KeyError, AssertionError):
            pass

    reps = 5 if quick else 15
    t = C.alternate({"ours": ours_single, "sk": sk_single}, reps, inner=10)
    C.row(res, "one evaluation", "motionlab (dict in/out)", t["ours"])
    C.row(res, "one evaluation", "scikit-fuzzy", t["sk"])

    def ours_batch():
        f.evaluate(X, defuzzifier="centroid")

    def sk_batch():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            _sk_batch(batch_sim, Xs)

    t = C.alternate({"ours": ours_batch, "sk": sk_batch}, 3 if quick else 7)
    C.row(res, "batch, per evaluation", f"motionlab (batch of {n_ours})", np.asarray(t["ours"]) / n_ours)
    C.row(res, "batch, per evaluation", f"scikit-fuzzy (array of {n_sk})", np.asarray(t["sk"]) / n_sk)
    C.ratios(res)
    C.note(res, "ratio = peer time / our time for the same case (> 1: the peer is slower).")
    C.note(res, f"skfuzzy is timed on {n_sk} inputs, ours on {n_ours}; both are per evaluation. "
                "skfuzzy's cost grows with the universe resolution (4001 samples per variable here).")
    return res


def main():
    return C.cli(run)


if __name__ == "__main__":
    sys.exit(main())
