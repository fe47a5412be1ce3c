// 06 - complementarity: Lemke's method on two small LCPs (find z >= 0 with
// w = M z + q >= 0 and z_i w_i = 0), one with no solution; then a point mass
// dropped onto a floor. The complementarity time step solves a contact LCP at
// every step, so the mass lands and slides at the safety distance eps above
// the floor; plain Euler steps fall into the floor and are stopped there.
// The same program in Python and Octave (06_lcp_timestep.py, .m) prints the
// same lines. Lesson: lessons/05_complementarity_kinodynamic.ipynb; model:
// docs/models/p004.md (section 1).
#include <cstdio>

#include "motionlab/lcp.hpp"
#include "motionlab/timestep.hpp"

using namespace motionlab;

int main() {
  MatX M(2, 2);
  M << 2.0, 1.0, 1.0, 2.0;
  for (const Vec2& q : {Vec2(-5.0, -6.0), Vec2(1.0, -6.0)}) {
    const LcpResult r = lcp_lemke(M, q);
    std::printf("lemke q (%.0f, %.0f): status %s, pivots %d, z (%.4f, %.4f), residual below 1e-12: %s\n",
                q[0], q[1], to_string(r.status), r.pivots, r.z[0], r.z[1], r.residual < 1e-12 ? "yes" : "no");
  }
  // w_1 = -z_1 - 1 < 0 for every z_1 >= 0: no solution, Lemke ends on a ray.
  MatX B(2, 2);
  B << -1.0, 0.0, 0.0, 1.0;
  const LcpResult bad = lcp_lemke(B, Vec2(-1.0, 1.0));
  std::printf("lemke infeasible: status %s, pivots %d\n", to_string(bad.status), bad.pivots);

  MatX box(4, 2);  // a box whose top is y = 0
  box << -5.0, -1.0, 5.0, -1.0, 5.0, 0.0, -5.0, 0.0;
  Obstacles obstacles;
  obstacles.polygons.push_back(make_convex_polygon(box, "polygons[0]"));
  const PointRobot robot(obstacles, 1.0);
  // One step just above the floor, falling at 1 m/s: the impulse p stops it at eps = 0.01.
  StepOptions opt;  // h = 0.01, eps = 0.01
  const StepResult s = complementarity_step(robot, Vec2(0.0, 0.015), Vec2(0.0, -1.0), InputLaw(), opt);
  std::printf("one step: status %s, contacts %d, impulse %.4f, y %.4f, vy %.4f\n", to_string(s.status),
              s.contacts, s.p[0], s.q[1], s.v[1]);

  // Drop from y = 1 with vx = 0.5 under a constant force (0, -9.81) for 1 s.
  const InputLaw gravity = InputLaw::constant(Vec2(0.0, -9.81));
  const Vec2 q0(0.0, 1.0), v0(0.5, 0.0);
  for (int euler = 0; euler < 2; ++euler) {
    const Propagation p = euler ? propagate_euler(robot, q0, v0, gravity, 1.0, opt)
                                : propagate(robot, q0, v0, gravity, 1.0, opt);
    const Eigen::Index k = p.q.rows() - 1;
    std::printf("drop, %s: status %s, steps %d of %d, end q (%.4f, %.4f), min clearance %.4f\n",
                euler ? "euler" : "complementarity", to_string(p.status), p.steps, p.requested_steps,
                p.q(k, 0), p.q(k, 1), p.min_clearance);
  }
  return 0;
}
