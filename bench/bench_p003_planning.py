"""Benchmark (printed, never asserted): CPU time of one global plan on the
u_shape map for A*, GA, MCOA and EMCOA through the Python API
(motionlab.papers.p003.runner.plan_global), beside the paper's times on a 1.66 GHz Atom
(EMCOA 2.5 s, GA 2.4 s, A* 6 s). Targets on this machine: EMCOA <= 50 ms,
A* <= 5 ms. Also the same cuckoo run with the cost as a Python callable, to
show what crossing the binding for every population costs.

    PYTHONPATH=bindings/python python bench/bench_p003_planning.py [seeds]
"""
import sys
import time

import numpy as np

import motionlab as ml
from motionlab.papers.p003 import runner as p003


def main(seeds: int = 10) -> None:
    env = ml.scenarios.p003.env("u_shape")
    print(f"u_shape {env.map.width} x {env.map.height} cells at {env.map.resolution} m; "
          f"one global plan, {seeds} seeds (CPU time of this thread)")
    print(f"{'method':7s} {'median ms':>10s} {'max ms':>8s} {'success':>8s} {'evaluations':>12s} {'paper s':>8s} "
          f"{'target':>8s}")
    targets = {"astar": "5 ms", "emcoa": "50 ms"}
    for m in ["astar", "ga", "mcoa", "emcoa"]:
        runs = [p003.plan_global(env, m, s) for s in range(1 if m == "astar" else seeds)]
        if m == "astar":  # deterministic: time repeats of the same plan
            runs += [p003.plan_global(env, m, 0) for _ in range(seeds - 1)]
        cpu = np.array([r.cpu_time for r in runs]) * 1000
        ok = np.mean([r.collision_free for r in runs])
        print(f"{m:7s} {np.median(cpu):10.2f} {cpu.max():8.2f} {100 * ok:7.0f}% {runs[0].evaluations:12d} "
              f"{p003.PAPER_CPU.get(m, float('nan')):8.1f} {targets.get(m, ''):>8s}")

    cost = p003.via_point_cost(env)
    opt = p003.optimizer("emcoa", cost.lower, cost.upper)
    t0 = time.thread_time()
    a = opt.run(cost, seed=0)
    native = time.thread_time() - t0
    t0 = time.thread_time()
    b = opt.run(lambda X: cost(X), seed=0)
    wrapped = time.thread_time() - t0
    print(f"\nEMCOA on u_shape, seed 0: native cost {1000 * native:.1f} ms, Python-callable cost "
          f"{1000 * wrapped:.1f} ms ({wrapped / native:.1f}x), same best cost: {a.best_cost == b.best_cost}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 10)
