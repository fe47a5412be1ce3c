# 01 - potential field: a gradient path round two circular obstacles, then a
# trap where the obstacle sits on the straight line to the goal.
# The same program in C++ and Octave (01_potential_field.cpp, .m) prints the
# same lines. Lesson: lessons/01_two_link_arm.ipynb; model: docs/models/p001.md
# (section 1, the field and the planner's stopping rules).
import math

import motionlab as ml


def report(name, field, path):
    # Path length (each step is 1 long, so it equals the steps) and the
    # smallest clearance to any obstacle rim, by hand.
    P = path.path
    length = sum(math.dist(P[i], P[i + 1]) for i in range(len(P) - 1))
    clear = min(math.dist(p, o[:2]) - o[2] for p in P for o in field.obstacles)
    print(f"{name}: status {path.status.name}, steps {path.iterations}, escapes {path.escapes}")
    print(f"{name}: length {length:.3f}, final distance {path.final_distance:.4f}, "
          f"min clearance {clear:.3f}")


# Goal (100, 100), obstacles as rows (x, y, R); eta and rho0 set the repulsion.
field = ml.PotentialField(goal=[100, 100], obstacles=[[35, 30, 8], [70, 60, 10]],
                          eta=2e5, rho0=30)
report("two circles", field, ml.plan_gradient(field, start=[0, 0]))

# On the symmetry line the repulsion pushes straight back: the path stalls.
trap = ml.PotentialField(goal=[100, 100], obstacles=[[50, 50, 10]], eta=2e5, rho0=30)
report("trap", trap, ml.plan_gradient(trap, start=[0, 0]))
# Random-walk escapes leave the stall; the walk is seeded, so every run (and
# every language) takes the same walk.
report("trap + escape", trap, ml.plan_gradient(trap, start=[0, 0], escape=True, seed=1))
