// 03 - a joint-space trajectory through via points: a clamped cubic spline per
// joint on shared knots (zero velocity at both ends, velocity and acceleration
// continuous at the via points). Prints positions and velocities at a few
// times and the exact largest speed and acceleration of each joint.
// The same program in Python and Octave (03_cubic_spline.py, .m) prints the
// same lines. Lesson: lessons/01_two_link_arm.ipynb; model: docs/models/p001.md
// (section 3).
#include <cstdio>

#include "motionlab/spline.hpp"

using namespace motionlab;

int main() {
  Eigen::VectorXd t(4);
  t << 0.0, 1.0, 2.5, 4.0;  // knots, s
  Eigen::MatrixXd Q(4, 2);  // a row per knot: (q1, q2), rad
  Q << 0.0, 0.5, 0.8, 1.2, 1.5, 0.4, 1.0, -0.3;
  CubicSpline s(t, Q);      // end velocities default to 0

  for (double tt : {0.5, 1.0, 1.75, 3.0}) {
    const Eigen::VectorXd q = s.evaluate(tt), v = s.evaluate(tt, 1);  // position and its first derivative
    std::printf("t %.2f s: q (%.4f, %.4f) rad, v (%.4f, %.4f) rad/s\n", tt, q[0], q[1], v[0], v[1]);
  }
  const Eigen::VectorXd q = s.evaluate(4.0);
  std::printf("t 4.00 s: q (%.4f, %.4f) rad (the last knot)\n", q[0], q[1]);
  const Eigen::VectorXd vm = s.max_velocity(), am = s.max_acceleration();
  std::printf("max |v|: (%.4f, %.4f) rad/s, max |a|: (%.4f, %.4f) rad/s^2\n", vm[0], vm[1], am[0], am[1]);
  return 0;
}
