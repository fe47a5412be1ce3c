# 05 - A* on a small occupancy grid: a wall with a gap at the top. The
# textbook variant (moves cost their length) hugs the wall's end; the costmap
# variant also pays for passing closer than r_o to an obstacle and keeps away
# from it; inflating the map by a robot radius does the same by forbidding
# cells. A closed wall gives the status no_path.
# The same program in C++ and Octave (05_astar.cpp, .m) prints the same lines.
# Lesson: lessons/04_mobile_evolutionary.ipynb; model: docs/models/p003.md
# ("Maps", "A*").
import numpy as np

import motionlab as ml

occ = np.zeros((12, 12), dtype=bool)  # 12 x 12 cells of 0.5 m; row 0 is the lowest y
occ[0:8, 5] = True                    # a wall in column 5, rows 0-7: a 2 m gap above it
grid = ml.GridMap(occ, 0.5)
start, goal = [0.75, 0.75], [5.25, 0.75]
clearance = grid.clearance()          # metres from each cell centre to the nearest obstacle


def report(name, r):
    near = min(clearance[row, col] for row, col in r.cells)  # closest approach along the path
    print(f"{name}: status {r.status.name}, cells {len(r.cells)}, length {r.length:.4f} m, "
          f"cost {r.cost:.4f}, expanded {r.expanded}, min clearance {near:.4f} m")


report("length", ml.astar(grid, start, goal))
report("costmap", ml.astar(grid, start, goal, variant="costmap", r_o=1.0))
report("inflated 0.5 m", ml.astar(grid, start, goal, inflate=0.5))

occ[:, 5] = True                      # close the gap
closed = ml.astar(ml.GridMap(occ, 0.5), start, goal)
print(f"closed wall: status {closed.status.name}, expanded {closed.expanded}")
