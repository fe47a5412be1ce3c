// 05 - A* on a small occupancy grid: a wall with a gap at the top. The
// textbook variant (moves cost their length) hugs the wall's end; the costmap
// variant also pays for passing closer than r_o to an obstacle and keeps away
// from it; inflating the map by a robot radius does the same by forbidding
// cells. A closed wall gives the status no_path.
// The same program in Python and Octave (05_astar.py, .m) prints the same lines.
// Lesson: lessons/04_mobile_evolutionary.ipynb; model: docs/models/p003.md
// ("Maps", "A*").
#include <algorithm>
#include <cstdio>
#include <limits>

#include "motionlab/astar.hpp"

using namespace motionlab;

static void report(const char* name, const AStarResult& r, const MatX& clearance) {
  double near = std::numeric_limits<double>::infinity();  // closest approach along the path
  for (Eigen::Index i = 0; i < r.cells.rows(); ++i)
    near = std::min(near, clearance(r.cells(i, 0), r.cells(i, 1)));
  std::printf("%s: status %s, cells %d, length %.4f m, cost %.4f, expanded %lld, min clearance %.4f m\n",
              name, to_string(r.status), static_cast<int>(r.cells.rows()), r.length, r.cost, r.expanded,
              near);
}

int main() {
  BoolArray occ = BoolArray::Constant(12, 12, false);  // 12 x 12 cells of 0.5 m; row 0 is the lowest y
  occ.block(0, 5, 8, 1).setConstant(true);             // a wall in column 5, rows 0-7: a 2 m gap above it
  const GridMap grid(occ, 0.5);
  const Vec2 start(0.75, 0.75), goal(5.25, 0.75);
  const MatX clearance = grid.clearance();  // metres from each cell centre to the nearest obstacle

  report("length", astar(grid, start, goal), clearance);
  AStarOptions costmap;
  costmap.variant = AStarVariant::costmap;
  costmap.r_o = 1.0;
  report("costmap", astar(grid, start, goal, 0.0, costmap), clearance);
  report("inflated 0.5 m", astar(grid, start, goal, 0.5), clearance);

  occ.col(5).setConstant(true);  // close the gap
  const AStarResult closed = astar(GridMap(occ, 0.5), start, goal);
  std::printf("closed wall: status %s, expanded %lld\n", to_string(closed.status), closed.expanded);
  return 0;
}
