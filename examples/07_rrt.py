# 07 - kinodynamic RRT: a point mass must get round a wall from rest at (0, 0)
# to rest at (2, 0). Each tree edge applies one input for dt seconds. The
# complementarity RRT propagates through contact time steps, so an edge that
# meets the wall slides along it instead of being lost; the basic RRT
# (plain Euler) throws colliding edges away. Both are seeded; the tree comes
# from the core's generator, so the C++, Python and Octave forms
# (07_rrt.cpp, .py, .m) grow the same trees. One seed is an anecdote, hence
# the count over seeds 0-9.
# Lesson: lessons/05_complementarity_kinodynamic.ipynb; model:
# docs/models/p004.md (section 3).
import statistics

import motionlab as ml

wall = [[1.0, -0.5], [1.2, -0.5], [1.2, 2.0], [1.0, 2.0]]
robot = ml.PointRobot([wall], None)
start, goal = [0.0, 0.0, 0.0, 0.0], [2.0, 0.0, 0.0, 0.0]   # states (x, y, vx, vy)


def plan(propagation, seed):
    return ml.KinoRRT(robot, start, goal, propagation=propagation, dt=1.0, u_max=2.0,
                      max_nodes=300, seed=seed,
                      lower=[-1.0, -1.0, -2.0, -2.0], upper=[3.0, 3.0, 2.0, 2.0]).plan()


for propagation in ("complementarity", "euler"):
    r = plan(propagation, 1)
    t_end = r.path_t[-1] if len(r.path_t) else 0.0  # no path: 0
    print(f"{propagation} seed 1: status {r.status.name}, nodes {r.n_nodes}, "
          f"rejected {r.rejected}, path time {t_end:.2f} s")
    nodes = [r.n_nodes for r in (plan(propagation, seed) for seed in range(10))
             if r.status.name == "reached"]
    print(f"{propagation} seeds 0-9: reached {len(nodes)} of 10, "
          f"median nodes when reached {statistics.median(nodes):.1f}")
