// 01 - potential field: a gradient path round two circular obstacles, then a
// trap where the obstacle sits on the straight line to the goal.
// The same program in Python and Octave (01_potential_field.py, .m) prints the
// same lines. Lesson: lessons/01_two_link_arm.ipynb; model: docs/models/p001.md
// (section 1, the field and the planner's stopping rules).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "motionlab/field.hpp"

using namespace motionlab;

static void report(const char* name, const PotentialField& field, const GradientPath& path) {
  // Path length (each step is 1 long, so it equals the steps) and the
  // smallest clearance to any obstacle rim, by hand.
  const MatX& P = path.path;
  const MatX O = field.obstacles();
  double length = 0.0, clear = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i + 1 < P.rows(); ++i) length += (P.row(i + 1) - P.row(i)).norm();
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    for (Eigen::Index k = 0; k < O.rows(); ++k)
      clear = std::min(clear, (P.row(i) - O.block(k, 0, 1, 2)).norm() - O(k, 2));
  std::printf("%s: status %s, steps %d, escapes %d\n", name, to_string(path.status),
              path.iterations, path.escapes);
  std::printf("%s: length %.3f, final distance %.4f, min clearance %.3f\n", name, length,
              path.final_distance, clear);
}

int main() {
  // Goal (100, 100), obstacles as rows (x, y, R); eta and rho0 set the repulsion
  // (the constructor takes zeta, d, eta, rho0; zeta and d keep their defaults).
  MatX two(2, 3);
  two << 35, 30, 8, 70, 60, 10;
  PotentialField field(Vec2(100, 100), two, 1.0, 20.0, 2e5, 30.0);
  report("two circles", field, plan_gradient(field, Vec2(0, 0)));

  // On the symmetry line the repulsion pushes straight back: the path stalls.
  MatX one(1, 3);
  one << 50, 50, 10;
  PotentialField trap(Vec2(100, 100), one, 1.0, 20.0, 2e5, 30.0);
  report("trap", trap, plan_gradient(trap, Vec2(0, 0)));
  // Random-walk escapes leave the stall; the walk is seeded, so every run (and
  // every language) takes the same walk.
  GradientOptions opt;
  opt.escape = true;
  opt.seed = 1;
  report("trap + escape", trap, plan_gradient(trap, Vec2(0, 0), opt));
  return 0;
}
