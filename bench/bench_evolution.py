"""Benchmark (printed, never asserted): what a Python cost costs.

The same GA run (docs/models/p000.md size, population 30 x 25 generations, 7 variables)
and the same EMCOA run (table 2 parameters, 10-D) with the cost given as
  - a native ml.Objective (C++ loop, GIL released),
  - a vectorised Python callable (one numpy call per batch),
  - a per-candidate Python callable (vectorized=False, one call per point).
All three give bit-identical results (the sums are done in the same order);
only the time differs.

    PYTHONPATH=bindings/python python bench/bench_evolution.py
"""
import time

import numpy as np

import motionlab as ml


def sphere_vec(X):
    s = np.zeros(len(X))
    for i in range(X.shape[1]):
        s = s + X[:, i] * X[:, i]
    return s


def sphere_one(x):
    s = 0.0
    for v in x:
        s += v * v
    return s


def timed(fn, repeats):
    best = []
    for r in range(repeats):
        t0 = time.process_time()
        res = fn(r)
        best.append(time.process_time() - t0)
    return float(np.median(best)), res


def report(title, make, repeats):
    print(title)
    base = None
    for label, run in make():
        t, res = timed(run, repeats)
        base = base or t
        print(f"  {label:<34} {t * 1e3:9.3f} ms CPU/run  {res.evaluations / t / 1e6:8.3f} M evals/s"
              f"  ({t / base:6.1f} x native)  best {res.best_cost:.6g}")


def ga_cases():
    ga = ml.GA.binary(7, 5, 1.0 / 15.0)
    f = ml.Sphere(7)
    return [("native ml.Sphere", lambda s: ga.run(f, seed=s)),
            ("Python, vectorised (numpy)", lambda s: ga.run(sphere_vec, seed=s)),
            ("Python, one call per candidate", lambda s: ga.run(sphere_one, seed=s, vectorized=False))]


def emcoa_cases():
    opt = ml.EMCOA([-5.12] * 10, [5.12] * 10)
    f = ml.Sphere(10)
    return [("native ml.Sphere", lambda s: opt.run(f, seed=s)),
            ("Python, vectorised (numpy)", lambda s: opt.run(sphere_vec, seed=s)),
            ("Python, one call per candidate", lambda s: opt.run(sphere_one, seed=s, vectorized=False))]


if __name__ == "__main__":
    report("GA binary 7 x 5 bits, population 30 x 25 generations (755 evaluations), sphere 7-D", ga_cases, 101)
    report("EMCOA table 2, 100 iterations (11 072 evaluations), sphere 10-D", emcoa_cases, 11)
