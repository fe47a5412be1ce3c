// 02 - inverse kinematics of a two-link arm: the iterative Jacobian
// (damped least squares) solver and the closed-form half-angle solution reach
// the same joint angles; a target out of reach is reported as `unreachable`,
// and bad input is an error that names the argument.
// The same program in Python and Octave (02_ik.py, .m) prints the same lines.
// Lesson: lessons/01_two_link_arm.ipynb; model: docs/models/p001.md (section 2).
#include <cstdio>
#include <stdexcept>

#include "motionlab/ik.hpp"

using namespace motionlab;

int main() {
  // Links of 60 and 60, base at (100, 0), base angle 0.
  PlanarArm arm(Eigen::Vector2d(60.0, 60.0), Vec2(100.0, 0.0));
  const Vec2 target(150.0, 60.0);
  const Eigen::Vector2d q0(0.5, 0.5);

  IKOptions opt;
  opt.tol = 1e-10;
  IKResult r = ik_jacobian(arm, target, q0, opt);
  std::printf("jacobian: status %s, iterations %d, q (%.6f, %.6f), error below 1e-10: %s\n",
              to_string(r.status), r.iterations, r.q[0], r.q[1], r.error < 1e-10 ? "yes" : "no");

  // Both elbow branches at once (the arm's lengths, base and base angle).
  HalfAngleIK s = ik_halfangle(60.0, 60.0, target, arm.base(), arm.base_angle());
  std::printf("half-angle elbow up:   q (%.6f, %.6f)\n", s.elbow_up[0], s.elbow_up[1]);
  std::printf("half-angle elbow down: q (%.6f, %.6f)\n", s.elbow_down[0], s.elbow_down[1]);
  // From q0 = (0.5, 0.5) the iteration lands on the elbow-down branch.
  const double gap = (r.q - s.elbow_down).norm();
  std::printf("jacobian equals elbow down: %s\n", gap < 1e-8 ? "yes" : "no");

  // 400 is beyond the reach 120 of the base: a status, not an error.
  IKResult far = ik_jacobian(arm, Vec2(400.0, 0.0), q0);
  std::printf("far target: jacobian status %s, error %.4f\n", to_string(far.status), far.error);
  const bool reach = ik_halfangle(60.0, 60.0, Vec2(400.0, 0.0), arm.base(), arm.base_angle()).reachable;
  std::printf("far target: half-angle reachable %s\n", reach ? "yes" : "no");

  // Bad input throws std::invalid_argument; the message starts with the argument's name.
  try {
    ik_halfangle(-1.0, 60.0, Vec2(1.0, 1.0));
  } catch (const std::invalid_argument& e) {
    std::printf("bad input: %s\n", e.what());
  }
  try {
    IKOptions bad;
    bad.tol = -1.0;
    ik_jacobian(arm, target, q0, bad);
  } catch (const std::invalid_argument& e) {
    std::printf("bad input: %s\n", e.what());
  }
  return 0;
}
