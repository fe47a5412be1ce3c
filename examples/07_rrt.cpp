// 07 - kinodynamic RRT: a point mass must get round a wall from rest at (0, 0)
// to rest at (2, 0). Each tree edge applies one input for dt seconds. The
// complementarity RRT propagates through contact time steps, so an edge that
// meets the wall slides along it instead of being lost; the basic RRT
// (plain Euler) throws colliding edges away. Both are seeded; the tree comes
// from the core's generator, so the C++, Python and Octave forms
// (07_rrt.cpp, .py, .m) grow the same trees. One seed is an anecdote, hence
// the count over seeds 0-9.
// Lesson: lessons/05_complementarity_kinodynamic.ipynb; model:
// docs/models/p004.md (section 3).
#include <algorithm>
#include <cstdio>
#include <vector>

#include "motionlab/rrt.hpp"

using namespace motionlab;

static RRTResult plan(const Robot& robot, RRTPropagation propagation, int seed) {
  VecX start(4), goal(4);  // states (x, y, vx, vy)
  start << 0.0, 0.0, 0.0, 0.0;
  goal << 2.0, 0.0, 0.0, 0.0;
  RRTOptions opt;
  opt.propagation = propagation;
  opt.dt = 1.0;
  opt.u_max = 2.0;
  opt.max_nodes = 300;
  opt.seed = seed;
  opt.lower.resize(4);
  opt.upper.resize(4);
  opt.lower << -1.0, -1.0, -2.0, -2.0;
  opt.upper << 3.0, 3.0, 2.0, 2.0;
  return KinoRRT(robot, start, goal, opt).plan();
}

int main() {
  MatX wall(4, 2);
  wall << 1.0, -0.5, 1.2, -0.5, 1.2, 2.0, 1.0, 2.0;
  Obstacles obstacles;
  obstacles.polygons.push_back(make_convex_polygon(wall, "polygons[0]"));
  const PointRobot robot(obstacles);

  for (RRTPropagation propagation : {RRTPropagation::complementarity, RRTPropagation::euler}) {
    const char* name = to_string(propagation);
    const RRTResult r = plan(robot, propagation, 1);
    std::printf("%s seed 1: status %s, nodes %d, rejected %d, path time %.2f s\n", name,
                to_string(r.status), r.n_nodes, r.rejected,
                r.path_t.size() ? r.path_t[r.path_t.size() - 1] : 0.0);  // no path: 0
    std::vector<double> nodes;  // tree sizes of the runs that reached the goal
    for (int seed = 0; seed < 10; ++seed) {
      const RRTResult s = plan(robot, propagation, seed);
      if (s.status == PlanStatus::reached) nodes.push_back(s.n_nodes);
    }
    std::sort(nodes.begin(), nodes.end());
    const size_t n = nodes.size();
    const double median = n % 2 ? nodes[n / 2] : 0.5 * (nodes[n / 2 - 1] + nodes[n / 2]);
    std::printf("%s seeds 0-9: reached %d of 10, median nodes when reached %.1f\n", name,
                static_cast<int>(n), median);
  }
  return 0;
}
