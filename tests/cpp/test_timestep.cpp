// Complementarity time stepping: free flight in closed form, exact
// non-penetration for a point among convex obstacles and on flat faces,
// O(h^2) non-penetration of the 2R arm with its h^2 scaling, energy, the
// recorded impulses re-satisfying the equations of motion, blocked / stuck /
// infeasible_input, Euler propagation with collision rejection, validation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "motionlab/timestep.hpp"
#include "support.hpp"

using namespace motionlab;

#include "alloc_counter.hpp"
using motionlab_test::expect_invalid;
using motionlab_test::kNaN;
using motionlab_test::kPi;
using motionlab_test::vec;

namespace {

ConvexPolygon box(double x0, double y0, double x1, double y1) {
  MatX V(4, 2);
  V << x0, y0, x1, y0, x1, y1, x0, y1;
  return make_convex_polygon(V);
}

// Floor y <= 0 (a wide flat face).
PointRobot floor_robot(double mass = 1.0) {
  Obstacles o;
  o.polygons.push_back(box(-100, -10, 100, 0));
  return PointRobot(o, mass);
}

// Triangles, boxes and circles close together (all convex).
PointRobot cluttered_robot() {
  Obstacles o;
  MatX t(3, 2);
  t << 1, 0, 2, 0, 1.5, 1.2;
  o.polygons.push_back(make_convex_polygon(t));
  t << 2.5, 2, 3.5, 2, 3, 0.9;
  o.polygons.push_back(make_convex_polygon(t));
  o.polygons.push_back(box(-1, -1, 5, -0.5));
  o.polygons.push_back(box(-1, 2.5, 5, 3));
  o.circles.push_back({Vec2(0.3, 1.5), 0.4});
  o.circles.push_back({Vec2(4.2, 1.0), 0.5});
  return PointRobot(o);
}

TwoLinkDynamics three_circle_arm() {
  return TwoLinkDynamics({{Vec2(1.2, 0.9), 0.3}, {Vec2(-0.5, 1.0), 0.25}, {Vec2(0.4, -1.3), 0.35}});
}

MatX I2(double s) { return s * MatX::Identity(2, 2); }

// Largest penetration eps - psi over many PD runs of the 2R arm from
// random collision-free starts toward random goals.
double arm_worst_penetration(double h, int runs) {
  const TwoLinkDynamics arm = three_circle_arm();
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  StepOptions o;
  o.h = h;
  double worst = 0.0;
  int done = 0;
  while (done < runs) {
    const VecX q0 = Vec2(u(rng), u(rng)), qg = Vec2(u(rng), u(rng));
    if (arm.clearance(q0) < o.eps) continue;
    ++done;
    const Propagation p = propagate(arm, q0, VecX::Zero(2), InputLaw::pd(qg, I2(3), I2(4)), 3.0, o);
    EXPECT_NE(p.status, StepStatus::blocked);
    worst = std::max(worst, o.eps - p.min_clearance);
  }
  return worst;
}

}  // namespace

TEST(Timestep, FreeFlightIsSemiImplicitEuler) {
  const PointRobot robot = floor_robot(2.0);
  StepOptions o;
  const VecX q = vec({0, 5}), v = vec({1, -0.5}), u = vec({0.4, 0.2});
  const StepResult r = complementarity_step(robot, q, v, InputLaw::constant(u), o);
  ASSERT_EQ(r.status, StepStatus::ok);
  EXPECT_EQ(r.contacts, 0);
  const VecX v1 = v + o.h * u / 2.0;
  EXPECT_LT((r.v - v1).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((r.q - (q + o.h * v1)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((r.P_app - o.h * u).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(r.Wp, VecX::Zero(2));
}

TEST(Timestep, FlatFaceStopsExactlyAtTheSafetyDistance) {
  // Falling onto the floor: the step that would cross y = eps lands on it
  // exactly (psi is linear on a flat face), with the impulse the LCP predicts.
  const PointRobot robot = floor_robot();
  StepOptions o;
  const VecX q = vec({0.3, 0.015}), v = vec({0.2, -1.0});
  const StepResult r = complementarity_step(robot, q, v, InputLaw::constant(VecX()), o);
  ASSERT_EQ(r.status, StepStatus::ok);
  ASSERT_EQ(r.contacts, 1);
  EXPECT_NEAR(r.q[1], o.eps, 1e-15);
  EXPECT_NEAR(r.v[1], (o.eps - q[1]) / o.h, 1e-13);
  EXPECT_NEAR(r.v[0], 0.2, 1e-15);  // frictionless: the tangential velocity stays
  EXPECT_NEAR(r.p[0], (o.eps - q[1]) / o.h - v[1], 1e-13);
  EXPECT_LT((r.Wp - Vec2(0, r.p[0])).norm(), 1e-15);
  // A long PD pull through the floor with sideways motion: psi never drops below eps.
  const Propagation p = propagate(robot, vec({0, 1}), vec({1, 0}), InputLaw::pd(vec({4, -3}), I2(1), I2(1)), 20.0, o);
  EXPECT_GE(p.min_clearance, o.eps - 1e-12);
  EXPECT_NEAR(p.q(p.steps, 1), o.eps, 1e-9);  // resting on the margin in the end
}

TEST(Timestep, PointAmongConvexObstaclesNeverPenetrates) {
  // psi_k of a point is convex (distance to a convex set), so the linearized
  // constraint is conservative: no O(h^2) error at all.
  const PointRobot robot = cluttered_robot();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(-0.8, 4.8), y(-0.4, 2.4), g(-1, 1);
  StepOptions o;
  int runs = 0, touching = 0;
  while (runs < 100) {
    const VecX q0 = vec({x(rng), y(rng)}), qg = vec({x(rng), y(rng)});
    if (robot.clearance(q0) < o.eps) continue;
    ++runs;
    const Propagation p =
        propagate(robot, q0, vec({g(rng), g(rng)}), InputLaw::pd(qg, I2(4), I2(0.5)), 4.0, o);
    ASSERT_NE(p.status, StepStatus::blocked);
    EXPECT_GE(p.min_clearance, o.eps - 1e-12);
    if (p.max_contacts > 0 && p.Wp.cwiseAbs().maxCoeff() > 0) ++touching;
  }
  EXPECT_GT(touching, 50);  // the runs do press against obstacles
}

TEST(Timestep, TwoLinkPenetrationIsSecondOrderInH) {
  const double w1 = arm_worst_penetration(0.01, 40), w2 = arm_worst_penetration(0.005, 40);
  EXPECT_GT(w1, 0.0);  // the arm's psi(q) is not convex: there is an h^2 error
  EXPECT_LT(w1, 10 * 0.01 * 0.01);
  EXPECT_LT(w2, 10 * 0.005 * 0.005);
  const double ratio = w1 / w2;  // 4 for an h^2 law
  EXPECT_GT(ratio, 2.8);
  EXPECT_LT(ratio, 5.7);
}

TEST(Timestep, ContactImpulsesDoNoPositiveWork) {
  // Point robot, no input, every step starting outside the margin: the
  // kinetic energy never grows. For the arm M changes with q, so the
  // statement is per step: 0.5 v+^T M(q) v+ <= 0.5 vf^T M(q) vf (vf = the
  // step's velocity without contact impulses).
  const PointRobot robot = cluttered_robot();
  StepOptions o;
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> x(-0.8, 4.8), y(-0.4, 2.4), g(-2, 2);
  const InputLaw none = InputLaw::constant(VecX());
  int contact_steps = 0;
  for (int run = 0; run < 40; ++run) {
    VecX q = vec({x(rng), y(rng)}), v = vec({g(rng), g(rng)});
    if (robot.clearance(q) < o.eps) continue;
    for (int k = 0; k < 400; ++k) {
      const StepResult r = complementarity_step(robot, q, v, none, o);
      ASSERT_EQ(r.status == StepStatus::ok || r.status == StepStatus::stuck, true);
      if (robot.clearance(q) >= o.eps - 1e-12) EXPECT_LE(r.v.squaredNorm(), v.squaredNorm() * (1 + 1e-12) + 1e-24);
      if (r.p.size() && r.p.maxCoeff() > 0) ++contact_steps;
      q = r.q;
      v = r.v;
    }
  }
  EXPECT_GT(contact_steps, 50);

  const TwoLinkDynamics arm = three_circle_arm();
  std::uniform_real_distribution<double> a(-kPi, kPi);
  int arm_contacts = 0;
  for (int run = 0; run < 40; ++run) {
    VecX q = Vec2(a(rng), a(rng)), v = Vec2(g(rng), g(rng));
    if (arm.clearance(q) < o.eps) continue;
    for (int k = 0; k < 200; ++k) {
      const StepResult r = complementarity_step(arm, q, v, none, o);
      ASSERT_NE(r.status, StepStatus::blocked);
      const bool outside = arm.clearance(q) >= o.eps;  // below it by O(h^2), the push back may add energy
      MatX M;
      arm.mass(q, M);
      VecX Cv;
      arm.coriolis(q, v, Cv);
      const VecX vf = v - o.h * M.llt().solve(Cv);
      if (outside) EXPECT_LE(r.v.dot(M * r.v), vf.dot(M * vf) * (1 + 1e-12) + 1e-20);
      q = r.q;
      v = r.v;
      if (r.p.size() && r.p.maxCoeff() > 0) ++arm_contacts;
    }
  }
  EXPECT_GT(arm_contacts, 50);
}

TEST(Timestep, RecordedImpulsesSatisfyTheEquationsOfMotion) {
  // M (v[k+1] - v[k]) = -h C v[k] + Wp[k] + P_app[k] and q[k+1] = q[k] + h v[k+1],
  // recomputed from the recorded rows; P_app is the PD law of the recorded state.
  const TwoLinkDynamics arm = three_circle_arm();
  StepOptions o;
  const VecX qg = vec({2.5, -0.5});
  const Propagation p = propagate(arm, vec({0.2, 0.3}), VecX::Zero(2), InputLaw::pd(qg, I2(3), I2(4)), 3.0, o);
  ASSERT_GT(p.steps, 10);
  EXPECT_EQ(p.q.rows(), p.steps + 1);
  EXPECT_EQ(p.Wp.rows(), p.steps);
  EXPECT_NEAR(p.t[p.steps], p.steps * o.h, 1e-12);
  int pushed = 0;
  for (int k = 0; k < p.steps; ++k) {
    const VecX q = p.q.row(k).transpose(), v = p.v.row(k).transpose(), v1 = p.v.row(k + 1).transpose();
    MatX M;
    VecX Cv;
    arm.mass(q, M);
    arm.coriolis(q, v, Cv);
    const VecX lhs = M * (v1 - v), rhs = -o.h * Cv + p.Wp.row(k).transpose() + p.P_app.row(k).transpose();
    EXPECT_LT((lhs - rhs).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((p.q.row(k + 1) - p.q.row(k) - o.h * p.v.row(k + 1)).cwiseAbs().maxCoeff(), 1e-14);
    const VecX Papp = -o.h * (3 * (q - qg) + 4 * v);
    EXPECT_LT((p.P_app.row(k).transpose() - Papp).cwiseAbs().maxCoeff(), 1e-14);
    if (p.Wp.row(k).norm() > 0) ++pushed;
  }
  EXPECT_GT(pushed, 0);  // the goal lies behind an obstacle
}

TEST(Timestep, NarrowGapIsBlocked) {
  // Two walls 0.015 apart (< 2 eps): the LCP has no solution.
  Obstacles o;
  o.polygons.push_back(box(-1, -1, 0, 1));
  o.polygons.push_back(box(0.015, -1, 1, 1));
  const PointRobot robot(o);
  StepOptions opt;
  const VecX q = vec({0.0075, 0}), v = vec({0, 0.3});
  const StepResult r = complementarity_step(robot, q, v, InputLaw::constant(VecX()), opt);
  EXPECT_EQ(r.status, StepStatus::blocked);
  EXPECT_EQ(r.lcp_status, LCPStatus::ray_termination);
  EXPECT_EQ(r.contacts, 2);
  EXPECT_EQ(r.q, q);
  EXPECT_EQ(r.v, v);
  const Propagation p = propagate(robot, q, v, InputLaw::constant(VecX()), 1.0, opt);
  EXPECT_EQ(p.status, StepStatus::blocked);
  EXPECT_EQ(p.steps, 0);
  EXPECT_TRUE(p.stopped_early);
  // A gap wider than 2 eps lets the point slide through it.
  Obstacles wide;
  wide.polygons.push_back(box(-1, -1, 0, 1));
  wide.polygons.push_back(box(0.03, -1, 1, 1));
  const Propagation w = propagate(PointRobot(wide), vec({0.015, 0}), v, InputLaw::constant(VecX()), 1.0, opt);
  EXPECT_EQ(w.status, StepStatus::ok);
  EXPECT_NEAR(w.q(w.steps, 1), 0.3 * w.steps * opt.h, 1e-12);
}

TEST(Timestep, StuckAgainstAWall) {
  // At rest on the margin, pulled straight into the floor: nothing moves.
  const PointRobot robot = floor_robot();
  StepOptions o;
  const InputLaw pull = InputLaw::pd(vec({0.5, -2}), I2(1), I2(1));
  const StepResult r = complementarity_step(robot, vec({0.5, o.eps}), VecX::Zero(2), pull, o);
  EXPECT_EQ(r.status, StepStatus::stuck);
  EXPECT_NEAR(r.Wp[1], -r.P_app[1], 1e-15);  // the contact cancels the push
  const Propagation p = propagate(robot, vec({0.5, o.eps}), VecX::Zero(2), pull, 1.0, o);
  EXPECT_EQ(p.status, StepStatus::stuck);
  EXPECT_EQ(p.steps, 2);
  EXPECT_TRUE(p.stopped_early);
  // The same pull with a sideways goal slides instead.
  const Propagation s =
      propagate(robot, vec({0.5, o.eps}), VecX::Zero(2), InputLaw::pd(vec({3, -2}), I2(1), I2(1)), 1.0, o);
  EXPECT_EQ(s.status, StepStatus::ok);
  EXPECT_EQ(s.steps, 100);
}

TEST(Timestep, ActuatorBounds) {
  const PointRobot robot = floor_robot();
  StepOptions o;
  o.u_min = vec({-2, -2});
  o.u_max = vec({2, 2});
  // Inside the bounds in free space.
  StepResult r = complementarity_step(robot, vec({0, 1}), VecX::Zero(2), InputLaw::constant(vec({1.5, -2})), o);
  EXPECT_EQ(r.status, StepStatus::ok);
  // A constant force beyond the bound.
  r = complementarity_step(robot, vec({0, 1}), VecX::Zero(2), InputLaw::constant(vec({2.5, 0})), o);
  EXPECT_EQ(r.status, StepStatus::infeasible_input);
  // Stopping at 1 m/s within one step needs a contact force of about 1/h = 100 N.
  r = complementarity_step(robot, vec({0, o.eps + 0.002}), vec({0, -1}), InputLaw::constant(VecX()), o);
  EXPECT_EQ(r.status, StepStatus::infeasible_input);
  EXPECT_GT(r.Wp[1] / o.h, 2.0);
  const Propagation p = propagate(robot, vec({0, 0.5}), vec({0, -1}), InputLaw::constant(VecX()), 2.0, o);
  EXPECT_EQ(p.status, StepStatus::infeasible_input);
  EXPECT_TRUE(p.stopped_early);
  EXPECT_GT(p.steps, 40);  // free fall until the floor is reached
  EXPECT_GE(p.min_clearance, o.eps);
}

TEST(Timestep, EulerStopsBeforeTheFirstCollision) {
  const PointRobot robot = floor_robot();
  StepOptions o;
  const Propagation p = propagate_euler(robot, vec({0, 0.505}), vec({0.1, -1}), InputLaw::constant(VecX()), 2.0, o);
  EXPECT_EQ(p.status, StepStatus::blocked);
  EXPECT_TRUE(p.collision);
  EXPECT_TRUE(p.stopped_early);
  // Falling at 1 m/s from 0.505: y_k = 0.505 - 0.01 k >= 0 exactly for k <= 50.
  EXPECT_EQ(p.steps, 50);
  EXPECT_GE(p.min_clearance, 0.0);
  EXPECT_NEAR(p.q(p.steps, 0), 0.1 * 50 * o.h, 1e-12);
  // Away from obstacles Euler and the complementarity step agree.
  const InputLaw pd = InputLaw::pd(vec({1, 3}), I2(1), I2(1));
  const Propagation a = propagate_euler(robot, vec({0, 2}), VecX::Zero(2), pd, 1.0, o);
  const Propagation b = propagate(robot, vec({0, 2}), VecX::Zero(2), pd, 1.0, o);
  EXPECT_EQ(a.status, StepStatus::ok);
  EXPECT_FALSE(a.collision);
  EXPECT_LT((a.q - b.q).cwiseAbs().maxCoeff(), 1e-14);
  // The 2R arm: the Euler states are those of the complementarity run up to the first contact.
  const TwoLinkDynamics arm = three_circle_arm();
  const Propagation e = propagate_euler(arm, vec({0.2, 0.3}), VecX::Zero(2), InputLaw::pd(vec({2.5, -0.5}), I2(3), I2(4)), 3.0, o);
  EXPECT_EQ(e.status, StepStatus::blocked);
  for (int k = 0; k <= e.steps; ++k) EXPECT_GE(arm.clearance(e.q.row(k).transpose()), 0.0);
}

TEST(Timestep, PgsMethodMatchesLemke) {
  const TwoLinkDynamics arm = three_circle_arm();
  StepOptions a, b;
  b.method = LcpMethod::pgs;
  const InputLaw in = InputLaw::pd(vec({2.5, -0.5}), I2(3), I2(4));
  const Propagation pa = propagate(arm, vec({0.2, 0.3}), VecX::Zero(2), in, 2.0, a);
  const Propagation pb = propagate(arm, vec({0.2, 0.3}), VecX::Zero(2), in, 2.0, b);
  ASSERT_EQ(pa.steps, pb.steps);
  EXPECT_LT((pa.q - pb.q).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(Timestep, Validation) {
  const PointRobot robot = floor_robot();
  const InputLaw none = InputLaw::constant(VecX());
  StepOptions o;
  expect_invalid([&] { complementarity_step(robot, vec({1}), VecX::Zero(2), none, o); }, "q");
  expect_invalid([&] { complementarity_step(robot, vec({1, 1}), vec({0, kNaN}), none, o); }, "v");
  expect_invalid([&] { complementarity_step(robot, vec({1, 1}), VecX::Zero(2), InputLaw::constant(vec({1, 2, 3})), o); }, "u");
  expect_invalid([&] { complementarity_step(robot, vec({1, 1}), VecX::Zero(2), InputLaw::pd(vec({1, 1}), I2(1), MatX::Identity(3, 3)), o); }, "Kd");
  expect_invalid([&] { complementarity_step(robot, vec({1, 1}), VecX::Zero(2), InputLaw::pd(vec({1, kNaN}), I2(1), I2(1)), o); }, "q_goal");
  StepOptions bad = o;
  bad.h = 0;
  expect_invalid([&] { complementarity_step(robot, vec({1, 1}), VecX::Zero(2), none, bad); }, "h");
  bad = o;
  bad.eps = -1;
  expect_invalid([&] { complementarity_step(robot, vec({1, 1}), VecX::Zero(2), none, bad); }, "eps");
  bad = o;
  bad.u_min = vec({1, 1});
  bad.u_max = vec({0, 2});
  expect_invalid([&] { complementarity_step(robot, vec({1, 1}), VecX::Zero(2), none, bad); }, "u_min");
  bad = o;
  bad.u_max = vec({1});
  expect_invalid([&] { propagate(robot, vec({1, 1}), VecX::Zero(2), none, 1.0, bad); }, "u_max");
  expect_invalid([&] { propagate(robot, vec({1, 1}), VecX::Zero(2), none, 0.0, o); }, "duration");
  expect_invalid([&] { propagate(robot, vec({1, 1}), VecX::Zero(2), none, 1e5, o); }, "duration");
  expect_invalid([&] { propagate_euler(robot, vec({1, kNaN}), VecX::Zero(2), none, 1.0, o); }, "q0");
  expect_invalid([&] { propagate_euler(robot, vec({1, 1}), VecX::Zero(3), none, 1.0, o); }, "v0");
}

#ifdef MOTIONLAB_COUNTS_ALLOCATIONS
TEST(Timestep, StepperAllocatesNothingOnceWarm) {
  const TwoLinkDynamics arm = three_circle_arm();
  const InputLaw pd = InputLaw::pd(vec({2.5, -0.5}), I2(3), I2(4));
  StepOptions o;
  Stepper st(arm);
  StepResult r;
  VecX q = vec({0.2, 0.3}), v = VecX::Zero(2);
  int pressed = 0;
  for (int k = 0; k < 300; ++k) {
    st.step(q, v, pd, o, r);  // warm-up: result vectors take this step's contact count
    // the same step again: every buffer already has its size
    EXPECT_EQ(motionlab_test::allocations_in([&] { st.step(q, v, pd, o, r); }), 0) << "step " << k;
    if (r.contacts > 0) ++pressed;
    q = r.q;
    v = r.v;
  }
  EXPECT_GT(pressed, 10);
}
#endif

// complementarity_step's table refuses the Euler-only margin; propagate's
// carries the method and duration beside the step options.
TEST(StepOptionTable, RefusalsAndTheMethod) {
  StepOptions s;
  expect_invalid([&] { complementarity_step_option_table().set(s, "collision_margin", OptionValue{0.1}); },
                 "collision_margin");
  PropagateOptions p;
  propagate_option_table().set(p, "method", OptionValue{std::string("euler")});
  propagate_option_table().set(p, "h", OptionValue{0.02});
  EXPECT_EQ(p.method, PropagationMethod::euler);
  EXPECT_EQ(p.step.h, 0.02);
  expect_invalid([&] { propagate_option_table().set(p, "method", OptionValue{std::string("rk4")}); }, "method");
  // Euler through the options stops before the wall as propagate_euler does.
  Obstacles obs;
  obs.polygons.push_back(box(1, -5, 2, 5));
  const PointRobot wall(obs);
  p.duration = 3.0;
  const InputLaw u = InputLaw::constant(vec({1.0, 0.0}));
  const Propagation a = propagate(wall, vec({0.0, 0.0}), vec({0.0, 0.0}), u, p);
  const Propagation b = propagate_euler(wall, vec({0.0, 0.0}), vec({0.0, 0.0}), u, 3.0, p.step);
  EXPECT_TRUE(a.collision);
  EXPECT_EQ(a.steps, b.steps);
}
