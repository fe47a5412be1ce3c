# 04 - cuckoo optimisation: EMCOA (the motion coefficient that depends on
# where a coordinate lies in the best group's spread) against MCOA (a fixed
# coefficient) on the 5-D Rastrigin function, a bowl covered with local minima.
# Both take a seed; their random numbers come from the core's generator, so
# the C++, Python and Octave forms (04_cuckoo.cpp, .py, .m) print bit-identical
# runs. One seed decides little, so the last line compares 20 seeds.
# Lesson: lessons/04_mobile_evolutionary.ipynb; model: docs/models/p003.md
# ("Cuckoo optimisation").
import statistics

import motionlab as ml

lower, upper = [-5.12] * 5, [5.12] * 5
cost = ml.Rastrigin(5)  # a native objective: no Python call per candidate
methods = {"EMCOA": ml.EMCOA(lower, upper), "MCOA": ml.MCOA(lower, upper)}  # default options

for name, opt in methods.items():
    r = opt.run(cost, seed=1)
    print(f"{name} seed 1: status {r.status.name}, best cost {r.best_cost:.6f}, "
          f"evaluations {r.evaluations}, iterations {r.iterations}")

best = {name: [opt.run(cost, seed=s).best_cost for s in range(20)] for name, opt in methods.items()}
wins = sum(e < m for e, m in zip(best["EMCOA"], best["MCOA"]))
print(f"seeds 0-19: median best cost EMCOA {statistics.median(best['EMCOA']):.6f}, "
      f"MCOA {statistics.median(best['MCOA']):.6f}; EMCOA lower on {wins} of 20")
