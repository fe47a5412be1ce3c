// Kinodynamic RRTs and level expansion (docs/models/p004.md) on the paper's two
// examples: reaching the goal, collision-free re-simulated segments, success
// rates of the basic and the complementarity RRT, determinism, validation.
//
// The example geometry mirrors data/p004/examples.yaml (the Python scenario
// test checks that file against the same numbers).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "motionlab/rrt.hpp"
#include "support.hpp"

using namespace motionlab;
using motionlab_test::contains;
using motionlab_test::error_of;
using motionlab_test::starts_with;

namespace {

VecX vec(std::initializer_list<double> v) {
  VecX out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

// The examples as data (data/p004/examples.yaml has the same numbers).
const P004Example kEx1 = p004_example(1), kEx2 = p004_example(2);
const VecX kStart1 = vec({0.4, 0.9, 0.0, 0.0}), kGoal1 = vec({5.0, 0.5, 0.0, 0.0});
const VecX kStart2 = vec({0.227, 1.947, 0.0, 0.0}), kGoal2 = vec({0.57, 0.17, 0.0, 0.0});
RRTOptions example1_options() { return kEx1.options; }
RRTOptions example2_options() { return kEx2.options; }


bool in_region(const MatX& path, int row, const VecX& goal, double tq, double tv) {
  const int d = static_cast<int>(goal.size() / 2);
  return (path.row(row).head(d) - goal.head(d).transpose()).norm() <= tq &&
         (path.row(row).tail(d) - goal.tail(d).transpose()).norm() <= tv;
}

// The structural facts every solution must satisfy.
void check_solution(const Robot& robot, const RRTResult& r, const VecX& start, const VecX& goal,
                    const RRTOptions& o, double min_clearance) {
  ASSERT_EQ(r.status, PlanStatus::reached);
  ASSERT_GE(r.goal_node, 0);
  const int d = robot.dof();
  ASSERT_GT(r.path.rows(), 1);
  EXPECT_EQ(r.path.cols(), 2 * d);
  EXPECT_EQ((r.path.row(0).transpose() - start).norm(), 0.0);
  EXPECT_TRUE(in_region(r.path, static_cast<int>(r.path.rows()) - 1, goal, o.goal_tol, o.goal_vel_tol));
  // Only the last state is in the goal region (segments are cut at entry).
  for (int k = 0; k + 1 < r.path.rows(); ++k) EXPECT_FALSE(in_region(r.path, k, goal, o.goal_tol, o.goal_vel_tol));
  const Eigen::Index steps = r.path.rows() - 1;
  EXPECT_EQ(r.inputs.applied.rows(), steps);
  EXPECT_EQ(r.inputs.contact.rows(), steps);
  EXPECT_EQ(r.path_t.size(), steps + 1);
  EXPECT_NEAR(r.path_t[steps], steps * o.step.h, 1e-12);
  EXPECT_LE((r.inputs.final - r.inputs.applied - r.inputs.contact).cwiseAbs().maxCoeff(), 1e-15);
  // q+ = q + h v+ on every step (the time stepping's position update).
  for (Eigen::Index k = 0; k < steps; ++k) {
    const VecX dq = (r.path.row(k + 1).head(d) - r.path.row(k).head(d)).transpose();
    EXPECT_LE((dq - o.step.h * r.path.row(k + 1).tail(d).transpose()).norm(), 1e-12);
  }
  // Path rows of the tree nodes hold their states; parents chain up to the root.
  ASSERT_EQ(r.path_nodes.size(), r.path_node_rows.size());
  EXPECT_EQ(r.path_nodes.front(), 0);
  EXPECT_EQ(r.path_nodes.back(), r.goal_node);
  for (size_t k = 0; k < r.path_nodes.size(); ++k) {
    EXPECT_EQ((r.path.row(r.path_node_rows[k]) - r.nodes.row(r.path_nodes[k])).norm(), 0.0);
    if (k > 0) EXPECT_EQ(r.parents[static_cast<size_t>(r.path_nodes[k])], r.path_nodes[k - 1]);
  }
  for (Eigen::Index k = 0; k <= steps; ++k) {
    EXPECT_GE(robot.clearance(r.path.row(k).head(d).transpose()), min_clearance) << "row " << k;
  }
}

}  // namespace

TEST(RRT, ExamplesAreThePapers) {
  // Paper values: start, goal, h, eps, gains, dt (example 2).
  EXPECT_EQ(kEx1.start, kStart1);
  EXPECT_EQ(kEx1.goal, kGoal1);
  EXPECT_EQ(kEx2.start, kStart2);
  EXPECT_EQ(kEx2.goal, kGoal2);
  EXPECT_EQ(kEx1.options.step.h, 0.01);
  EXPECT_EQ(kEx1.options.step.eps, 0.01);
  EXPECT_TRUE(kEx1.options.Kp.isIdentity() && kEx1.options.Kd.isIdentity());
  EXPECT_TRUE(kEx2.options.Kp.isApprox(3.0 * MatX::Identity(2, 2)));
  EXPECT_TRUE(kEx2.options.Kd.isApprox(4.0 * MatX::Identity(2, 2)));
  EXPECT_EQ(kEx2.options.dt, 2.0);
  // Our choices are checked for what they must do: start and goal free,
  // the straight start-goal line blocked.
  for (const P004Example* ex : {&kEx1, &kEx2}) {
    EXPECT_GT(ex->robot->clearance(ex->start.head(2)), ex->options.step.eps);
    EXPECT_GT(ex->robot->clearance(ex->goal.head(2)), ex->options.step.eps);
    double worst = 1e300;
    for (int k = 0; k <= 200; ++k) {
      const VecX q = ex->start.head(2) + (ex->goal.head(2) - ex->start.head(2)) * (k / 200.0);
      worst = std::min(worst, ex->robot->clearance(q));
    }
    EXPECT_LT(worst, 0.0);
  }
  // The open variant: every circle is out of link 1's reach (|c| - R > l1 = 1);
  // the passages scene has one circle within it (its C-obstacle is a wall in q1).
  const P004Example open = p004_example(2, "open");
  const auto& arm_open = dynamic_cast<const TwoLinkDynamics&>(*open.robot);
  for (const Circle& c : arm_open.circles()) EXPECT_GT(c.c.norm() - c.r, 1.0);
  const auto& arm = dynamic_cast<const TwoLinkDynamics&>(*kEx2.robot);
  int within = 0;
  for (const Circle& c : arm.circles()) within += c.c.norm() - c.r < 1.0;
  EXPECT_EQ(within, 1);
  // The paper's input set and stuck rule are the examples' settings.
  for (const P004Example* ex : {&kEx1, &kEx2, &open}) {
    EXPECT_EQ(ex->options.input_set, RRTInputSet::one_sign);
    EXPECT_EQ(ex->options.stuck_rule, RRTStuckRule::reject);
  }
  EXPECT_TRUE(starts_with(error_of([] { p004_example(3); }), "number:"));
  EXPECT_TRUE(starts_with(error_of([] { p004_example(2, "closed"); }), "variant:"));
  EXPECT_TRUE(starts_with(error_of([] { p004_example(1, "open"); }), "variant:"));
}

TEST(RRT, MetricAndGoalRegion) {
  const Robot& robot = *kEx2.robot;
  RRTOptions o = example2_options();
  o.weights = vec({1.0, 2.0, 0.5, 0.25});
  KinoRRT p(robot, kStart2, kGoal2, o);
  const VecX a = vec({1.0, 2.0, 3.0, 4.0}), b = vec({0.0, 0.0, 1.0, 0.0});
  EXPECT_DOUBLE_EQ(p.distance2(a.data(), b.data()), 1.0 + 2.0 * 4.0 + 0.5 * 4.0 + 0.25 * 16.0);
  VecX x = kGoal2;
  x[0] += 0.03;
  x[1] -= 0.039;  // |dq| = 0.0492 < goal_tol = 0.05
  EXPECT_TRUE(p.in_goal(x.data()));
  x[1] -= 0.002;  // |dq| = 0.0504
  EXPECT_FALSE(p.in_goal(x.data()));
  x = kGoal2;
  x[3] = 0.11;  // too fast
  EXPECT_FALSE(p.in_goal(x.data()));
  // The paper's input set: PD, then s1 u_max e1, s2 u_max e2 with the example's signs (-1, -1).
  auto laws = p.input_set();
  ASSERT_EQ(laws.size(), 3u);
  EXPECT_EQ(laws[0].kind, InputLaw::Kind::pd);
  EXPECT_EQ((laws[1].u - vec({-2.0, 0.0})).norm(), 0.0);
  EXPECT_EQ((laws[2].u - vec({0.0, -2.0})).norm(), 0.0);
  // Default signs: toward the goal in each coordinate (goal - start = (+0.343, -1.777)).
  o.input_signs = VecX();
  KinoRRT d(robot, kStart2, kGoal2, o);
  EXPECT_EQ(d.input_signs(), vec({1.0, -1.0}));
  EXPECT_EQ((d.input_set()[2].u - vec({0.0, -2.0})).norm(), 0.0);
  // The 5-input option: PD, then +u1, -u1, +u2, -u2.
  o.input_set = RRTInputSet::both_signs;
  laws = KinoRRT(robot, kStart2, kGoal2, o).input_set();
  ASSERT_EQ(laws.size(), 5u);
  EXPECT_EQ((laws[3].u - vec({0.0, 2.0})).norm(), 0.0);
  EXPECT_EQ((laws[2].u - vec({-2.0, 0.0})).norm(), 0.0);
}

TEST(RRT, StuckRuleOnAHandMadeTrap) {
  // A point robot at rest in front of two walls (x >= 1 and y >= 1). The
  // constant inputs +u_max e_x and +u_max e_y push it straight into a wall:
  // it stops there (the normal velocity is removed, nothing drives it
  // sideways) and the state stays unchanged, i.e. it is stuck. The PD pull
  // goes away from the walls, to a goal it reaches in 0.5 s.
  Obstacles ob;
  ob.polygons.push_back(make_convex_polygon((MatX(4, 2) << 1, -2, 2, -2, 2, 2, 1, 2).finished()));
  ob.polygons.push_back(make_convex_polygon((MatX(4, 2) << -2, 1, 0.9, 1, 0.9, 2, -2, 2).finished()));
  PointRobot robot(ob);
  const VecX start = vec({0.5, 0.5, 0.0, 0.0}), goal = vec({-3.0, -3.0, 0.0, 0.0});
  RRTOptions o;
  o.input_signs = vec({1.0, 1.0});
  o.max_levels = 1;
  o.dt = 2.0;
  // Each pushing input on its own: the propagation ends stuck, having moved.
  StepOptions so;
  for (int i = 0; i < 2; ++i) {
    VecX u = VecX::Zero(2);
    u[i] = o.u_max;
    Propagation p = propagate(robot, start.head(2), start.tail(2), InputLaw::constant(u), o.dt, so);
    EXPECT_EQ(p.status, StepStatus::stuck) << i;
    EXPECT_TRUE(p.stopped_early) << i;
    // It stopped at the safety distance eps from the wall (at 1 - eps, up to rounding).
    EXPECT_NEAR(p.q(p.steps, i), 1.0 - so.eps, 1e-9) << i;
  }
  // The paper's rule throws both stuck segments away ...
  RRTResult r = level_expansion(robot, start, goal, o);
  EXPECT_EQ(r.n_nodes, 2);
  EXPECT_EQ(r.rejected, 2);
  EXPECT_EQ(r.input_index[1], 0);
  // ... the truncate option keeps them, cut where they stopped.
  o.stuck_rule = RRTStuckRule::truncate;
  r = level_expansion(robot, start, goal, o);
  ASSERT_EQ(r.n_nodes, 4);
  EXPECT_EQ(r.rejected, 0);
  EXPECT_NEAR(r.nodes(2, 0), 1.0 - so.eps, 1e-9);
  EXPECT_NEAR(r.nodes(3, 1), 1.0 - so.eps, 1e-9);
  EXPECT_LT(r.edge_steps[2], 200);
}

// Shortest free chord through q over 180 directions, sampled every 1e-3 rad
// (the chord ends at the first sample in collision): the free width there.
double free_width(const Robot& robot, const VecX& q) {
  double best = 1e300;
  for (int k = 0; k < 180; ++k) {
    const double th = 3.14159265358979323846 * k / 180.0;
    const VecX d = vec({std::cos(th), std::sin(th)});
    double len = 0.0;
    for (double sgn : {1.0, -1.0}) {
      double t = 1e-3;
      while (t < 3.0 && robot.clearance(q + sgn * t * d) >= 0.0) t += 1e-3;
      len += t;
    }
    best = std::min(best, len);
  }
  return best;
}

TEST(RRT, Example2NarrowPassagesAtStartAndGoal) {
  // The paper's scene: the free C-space is narrow at the start and at the
  // goal (free width below 0.3 rad, i.e. 17 degrees) and they are joined by
  // a large free region (width above 1 rad at q = (-1.5, 0.5)).
  const Robot& robot = *kEx2.robot;
  const double ws = free_width(robot, kStart2.head(2)), wg = free_width(robot, kGoal2.head(2));
  std::printf("[ example 2 free width: start %.3f rad, goal %.3f rad ]\n", ws, wg);
  EXPECT_LT(ws, 0.3);
  EXPECT_LT(wg, 0.3);
  EXPECT_GT(std::min(ws, wg), 2.0 * kEx2.options.step.eps);  // passable with the safety distance
  EXPECT_GT(free_width(robot, vec({-1.5, 0.5})), 1.0);
  // The open variant has no passage at the start.
  EXPECT_GT(free_width(*p004_example(2, "open").robot, kStart2.head(2)), 1.0);
}

TEST(RRT, Example1SinglePDInputReachesGoal) {
  const Robot& robot = *kEx1.robot;
  // The straight PD pull collides under plain Euler (the first tooth is in the way) ...
  StepOptions so;
  Propagation e = propagate_euler(robot, kStart1.head(2), kStart1.tail(2),
                                  InputLaw::pd(kGoal1.head(2), MatX::Identity(2, 2), MatX::Identity(2, 2)), 30.0, so);
  EXPECT_TRUE(e.collision);
  // ... while one level with a long input duration reaches the goal with the PD input alone.
  RRTOptions o = example1_options();
  o.dt = 30.0;
  o.max_levels = 1;
  RRTResult r = level_expansion(robot, kStart1, kGoal1, o);
  check_solution(robot, r, kStart1, kGoal1, o, o.step.eps - 1e-9);
  EXPECT_EQ(r.levels, 1);
  EXPECT_EQ(r.path_nodes.size(), 2u);
  EXPECT_EQ(r.input_index[static_cast<size_t>(r.goal_node)], 0);  // the PD input
  // The robot was pushed by the teeth: contact impulses are non-zero somewhere,
  // and the final input differs from the PD impulse there.
  EXPECT_GT(r.inputs.contact.cwiseAbs().maxCoeff(), 1e-4);
  // Sliding over the first tooth: the path rises above its tip height (1.3 - its apex).
  EXPECT_GT(r.path.col(1).maxCoeff(), 1.3);
}

TEST(RRT, Example2LevelExpansion) {
  const Robot& robot = *kEx2.robot;
  RRTOptions o = example2_options();
  // The PD pull alone does not get there (it runs into the C-obstacle).
  Propagation pd = propagate(robot, kStart2.head(2), kStart2.tail(2), InputLaw::pd(kGoal2.head(2), o.Kp, o.Kd), 10.0,
                             o.step);
  EXPECT_GT((pd.q.row(pd.steps) - kGoal2.head(2).transpose()).norm(), 1.0);
  RRTResult r = level_expansion(robot, kStart2, kGoal2, o);
  // Curved obstacles: the safety distance holds to O(h^2) (here 10 h^2).
  check_solution(robot, r, kStart2, kGoal2, o, o.step.eps - 10.0 * o.step.h * o.step.h);
  std::printf("[ example 2 level expansion, paper's input set: %d levels, %d nodes (paper: 3 levels, 27 nodes) ]\n",
              r.levels, r.n_nodes);
  // The paper's result: three levels; with 3 inputs a full tree of three
  // levels has 1 + 3 + 9 + 27 nodes, and the paper's count is 27.
  EXPECT_EQ(r.levels, 3);
  EXPECT_LE(r.n_nodes, 27);
  std::vector<int> children(static_cast<size_t>(r.n_nodes), 0);
  for (int i = 1; i < r.n_nodes; ++i) {
    const int p = r.parents[static_cast<size_t>(i)];
    EXPECT_EQ(r.depth[static_cast<size_t>(i)], r.depth[static_cast<size_t>(p)] + 1);
    ++children[static_cast<size_t>(p)];
    EXPECT_LE(r.input_index[static_cast<size_t>(i)], 2);
  }
  for (int c : children) EXPECT_LE(c, 3);
  EXPECT_EQ(r.propagations, r.n_nodes - 1 + r.rejected);
  // Every input at the root, re-run by hand: it is a child exactly when its
  // propagation covered the whole duration (the paper's stuck rule).
  KinoRRT planner(robot, kStart2, kGoal2, o);
  const auto laws = planner.input_set();
  int kept = 0;
  for (size_t k = 0; k < laws.size(); ++k) {
    Propagation p = propagate(robot, kStart2.head(2), kStart2.tail(2), laws[k], o.dt, o.step);
    bool child = false;
    for (int i = 1; i < r.n_nodes; ++i)
      child |= r.parents[static_cast<size_t>(i)] == 0 && r.input_index[static_cast<size_t>(i)] == static_cast<int>(k);
    EXPECT_EQ(child, p.status == StepStatus::ok) << "input " << k << " " << to_string(p.status);
    kept += child;
  }
  EXPECT_EQ(children[0], kept);
  // The 5-input set with the old truncating rule builds a bigger tree.
  o.input_set = RRTInputSet::both_signs;
  o.stuck_rule = RRTStuckRule::truncate;
  RRTResult big = level_expansion(robot, kStart2, kGoal2, o);
  EXPECT_GT(big.n_nodes, r.n_nodes);
}

TEST(RRT, StoredSegmentsAreCollisionFreeWhenResimulated) {
  const Robot& robot = *kEx2.robot;
  for (auto prop : {RRTPropagation::complementarity, RRTPropagation::euler}) {
    RRTOptions o = example2_options();
    o.propagation = prop;
    o.dt = 0.5;
    o.max_nodes = 60;
    o.seed = 3;
    RRTResult r = KinoRRT(robot, kStart2, kGoal2, o).plan();
    ASSERT_GT(r.n_nodes, 10);
    const double floor = prop == RRTPropagation::euler ? 0.0 : o.step.eps - 10.0 * o.step.h * o.step.h;
    for (int i = 1; i < r.n_nodes; ++i) {
      Propagation p = resimulate_edge(robot, r, i, kGoal2, o);
      ASSERT_EQ(p.steps, r.edge_steps[static_cast<size_t>(i)]) << "node " << i;
      EXPECT_FALSE(p.collision);
      VecX end(4);
      end << p.q.row(p.steps).transpose(), p.v.row(p.steps).transpose();
      EXPECT_LE((end - r.nodes.row(i).transpose()).norm(), 1e-12) << "node " << i;
      for (int k = 0; k <= p.steps; ++k) EXPECT_GE(robot.clearance(p.q.row(k).transpose()), floor);
      // The stored dense segment is the re-simulated one.
      EXPECT_LE((r.segments[static_cast<size_t>(i)].leftCols(2) - p.q).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

int successes(RRTPropagation prop, double dt, int budget, int seeds) {
  int ok = 0;
  for (int seed = 0; seed < seeds; ++seed) {
    RRTOptions o = example2_options();
    o.propagation = prop;
    o.dt = dt;
    o.max_nodes = budget;
    o.seed = static_cast<std::uint64_t>(seed);
    ok += KinoRRT(*kEx2.robot, kStart2, kGoal2, o).plan().status == PlanStatus::reached;
  }
  return ok;
}

TEST(RRT, SuccessRatesAtEqualNodesAndEqualTime) {
  // Example 2 (narrow passages). With 100 nodes of 2 s the complementarity
  // RRT succeeds far more often than the basic one (its segments slide along
  // the C-obstacle instead of being thrown away). With 100 nodes of 0.1 s
  // neither gets anywhere (the paper's "no solution"), but with the same
  // simulated time (2000 nodes of 0.1 s) the basic RRT solves most runs:
  // its failure at 0.1 s is the budget's.
  const int basic2 = successes(RRTPropagation::euler, 2.0, 100, 100);
  const int compl2 = successes(RRTPropagation::complementarity, 2.0, 100, 100);
  const int basic01 = successes(RRTPropagation::euler, 0.1, 100, 100);
  const int compl01 = successes(RRTPropagation::complementarity, 0.1, 100, 100);
  const int basic01t = successes(RRTPropagation::euler, 0.1, 2000, 30);
  std::printf("[ example 2: dt 2 s x 100 nodes: basic %d/100, complementarity %d/100; dt 0.1 s x 100 nodes: basic "
              "%d/100, complementarity %d/100; dt 0.1 s x 2000 nodes: basic %d/30 ]\n",
              basic2, compl2, basic01, compl01, basic01t);
  EXPECT_GE(compl2, basic2 + 30);
  EXPECT_LE(basic01, 5);
  EXPECT_LE(compl01, 5);
  EXPECT_GE(basic01t, 20);
}

TEST(RRT, ActuatorBoundsHoldOnEveryStoredStep) {
  // With |u| <= 3 the PD pull (3 * 1.78 N m at the start) is infeasible at
  // once and is rejected; every stored step keeps (P_app + W p) / h in bounds.
  const Robot& robot = *kEx2.robot;
  RRTOptions o = example2_options();
  o.step.u_max = VecX::Constant(2, 3.0);
  o.step.u_min = VecX::Constant(2, -3.0);
  o.max_levels = 2;
  RRTResult r = level_expansion(robot, kStart2, kGoal2, o);
  ASSERT_GT(r.n_nodes, 1);
  for (int i = 1; i < r.n_nodes; ++i) {
    if (r.parents[static_cast<size_t>(i)] == 0) EXPECT_NE(r.input_index[static_cast<size_t>(i)], 0);
    Propagation p = resimulate_edge(robot, r, i, kGoal2, o);
    for (int k = 0; k < p.steps; ++k) {
      const VecX u = (p.P_app.row(k) + p.Wp.row(k)).transpose() / o.step.h;
      EXPECT_LE(u.cwiseAbs().maxCoeff(), 3.0 + 1e-9) << "node " << i << " step " << k;
    }
  }
  EXPECT_GE(r.rejected, 1);
}

TEST(RRT, SeededRunsAreBitIdentical) {
  const Robot& robot = *kEx2.robot;
  RRTOptions o = example2_options();
  o.dt = 0.5;
  o.max_nodes = 40;
  o.seed = 11;
  const RRTResult a = KinoRRT(robot, kStart2, kGoal2, o).plan();
  const RRTResult b = KinoRRT(robot, kStart2, kGoal2, o).plan();
  ASSERT_EQ(a.n_nodes, b.n_nodes);
  EXPECT_TRUE(a.nodes == b.nodes);
  EXPECT_EQ(a.parents, b.parents);
  EXPECT_EQ(a.input_index, b.input_index);
  EXPECT_TRUE(a.path == b.path);
  o.seed = 12;
  const RRTResult c = KinoRRT(robot, kStart2, kGoal2, o).plan();
  EXPECT_FALSE(c.nodes.rows() == a.nodes.rows() && c.nodes == a.nodes);
}

TEST(RRT, BudgetAndStatuses) {
  const Robot& robot = *kEx2.robot;
  RRTOptions o = example2_options();
  o.max_nodes = 5;
  o.dt = 0.1;
  RRTResult r = KinoRRT(robot, kStart2, kGoal2, o).plan();
  EXPECT_EQ(r.status, PlanStatus::max_iterations);
  EXPECT_EQ(r.n_nodes, 5);
  EXPECT_EQ(r.path.rows(), 0);
  EXPECT_EQ(r.goal_node, -1);
  // Iteration budget.
  o.max_nodes = 1000;
  o.max_iterations = 3;
  r = KinoRRT(robot, kStart2, kGoal2, o).plan();
  EXPECT_EQ(r.status, PlanStatus::max_iterations);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_LE(r.n_nodes, 4);
  // Level budget: one level of 0.1 s cannot reach the goal.
  o.max_levels = 1;
  r = level_expansion(robot, kStart2, kGoal2, o);
  EXPECT_EQ(r.status, PlanStatus::max_iterations);
  EXPECT_EQ(r.levels, 1);
  EXPECT_LE(r.n_nodes, 4);
  // Every input rejected (a segment must move further than any can): no path.
  o.move_tol = 100.0;
  o.max_levels = 3;
  r = level_expansion(robot, kStart2, kGoal2, o);
  EXPECT_EQ(r.status, PlanStatus::no_path);
  EXPECT_EQ(r.n_nodes, 1);
  EXPECT_EQ(r.rejected, 3);
  // Start already in the goal region.
  r = KinoRRT(robot, kGoal2, kGoal2, example2_options()).plan();
  EXPECT_EQ(r.status, PlanStatus::reached);
  EXPECT_EQ(r.n_nodes, 1);
  EXPECT_EQ(r.path.rows(), 1);
}

TEST(RRT, Validation) {
  const Robot& robot = *kEx2.robot;
  const RRTOptions o = example2_options();
  // Start in collision: link 1 through the circle within its reach.
  VecX bad = kStart2;
  bad.head(2) << 0.78, 0.3;
  ASSERT_LT(robot.clearance(bad.head(2)), 0.0);
  EXPECT_TRUE(starts_with(error_of([&] { KinoRRT(robot, bad, kGoal2, o); }), "start:"));
  EXPECT_TRUE(starts_with(error_of([&] { level_expansion(robot, kStart2, bad, o); }), "goal:"));
  VecX nan = kStart2;
  nan[2] = std::nan("");
  EXPECT_TRUE(starts_with(error_of([&] { KinoRRT(robot, nan, kGoal2, o); }), "start:"));
  EXPECT_TRUE(starts_with(error_of([&] { KinoRRT(robot, kStart2.head(3), kGoal2, o); }), "start:"));
  auto with = [&](auto edit) {
    RRTOptions p = o;
    edit(p);
    return error_of([&] { KinoRRT(robot, kStart2, kGoal2, p); });
  };
  EXPECT_TRUE(starts_with(with([](RRTOptions& p) { p.dt = 0.0; }), "dt:"));
  EXPECT_TRUE(starts_with(with([](RRTOptions& p) { p.dt = -1.0; }), "dt:"));
  EXPECT_TRUE(starts_with(with([](RRTOptions& p) { p.step.h = 0.0; }), "h:"));
  EXPECT_TRUE(starts_with(with([](RRTOptions& p) { p.u_max = std::nan(""); }), "u_max:"));
  EXPECT_TRUE(starts_with(with([](RRTOptions& p) { p.Kp = MatX::Identity(3, 3); }), "Kp:"));
  EXPECT_TRUE(starts_with(with([](RRTOptions& p) { p.goal_tol = 0.0; }), "goal_tol:"));
  EXPECT_TRUE(starts_with(with([](RRTOptions& p) { p.max_nodes = 0; }), "max_nodes:"));
  EXPECT_TRUE(starts_with(with([](RRTOptions& p) { p.goal_bias = 1.5; }), "goal_bias:"));
  EXPECT_TRUE(starts_with(with([](RRTOptions& p) { p.weights = vec({1.0, 1.0}); }), "weights:"));
  EXPECT_TRUE(starts_with(with([](RRTOptions& p) { p.lower[1] = 5.0; }), "lower:"));
  EXPECT_TRUE(starts_with(with([](RRTOptions& p) { p.upper = vec({1.0}); }), "upper:"));
  EXPECT_TRUE(starts_with(with([](RRTOptions& p) { p.input_signs = vec({1.0, 0.0}); }), "input_signs:"));
  EXPECT_TRUE(starts_with(with([](RRTOptions& p) { p.input_signs = vec({1.0}); }), "input_signs:"));
  EXPECT_TRUE(starts_with(error_of([] { rrt_propagation_from_string("rk4"); }), "propagation:"));
  EXPECT_TRUE(starts_with(error_of([] { rrt_input_set_from_string("all"); }), "input_set:"));
  EXPECT_TRUE(starts_with(error_of([] { rrt_stuck_rule_from_string("keep"); }), "stuck_rule:"));
  EXPECT_TRUE(starts_with(error_of([&] { resimulate_edge(robot, KinoRRT(robot, kStart2, kGoal2, o).plan(), 0, kGoal2, o); }), "i:"));
  EXPECT_EQ(rrt_propagation_from_string("euler"), RRTPropagation::euler);
}

// The two planners' option tables: each refuses the other's options with a
// reason, and unset budgets resolve per planner (no sentinel values).
TEST(RRTOptionTable, PlannersDifferWhereTheAlgorithmsDo) {
  RRTOptions o;
  const auto& rrt = rrt_option_table(RRTPlanner::rrt);
  const auto& level = rrt_option_table(RRTPlanner::level_expansion);
  EXPECT_TRUE(starts_with(error_of([&] { rrt.set(o, "max_levels", OptionValue{3.0}); }), "max_levels: only the level"));
  EXPECT_TRUE(starts_with(error_of([&] { level.set(o, "seed", OptionValue{3.0}); }), "seed: the level expansion does not sample"));
  EXPECT_EQ(error_of([&] { rrt.set(o, "max_nodes", OptionValue{std::int64_t{0}}); }),
            "max_nodes: must lie in [1, 10000000] (got 0)");
  EXPECT_EQ(*resolved(o, RRTPlanner::rrt).max_nodes, kRRTMaxNodes);
  EXPECT_EQ(*resolved(o, RRTPlanner::rrt).max_iterations, 20 * kRRTMaxNodes);
  EXPECT_EQ(*resolved(o, RRTPlanner::level_expansion).max_nodes, kLevelMaxNodes);
  o.max_nodes = 7;
  EXPECT_EQ(*resolved(o, RRTPlanner::rrt).max_iterations, 140);
  // h and eps come from the time stepping's table: its ranges, RRTOptions' defaults.
  const auto* h = rrt.find("h");
  ASSERT_NE(h, nullptr);
  EXPECT_EQ(h->spec.doc, step_option_table().find("h")->spec.doc);
  EXPECT_EQ(h->spec.default_text, "0.01");
}
