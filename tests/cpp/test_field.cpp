// Potential field: closed-form values, continuity, F = -grad U by finite
// differences, grid vs pointwise, planner statuses and validation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "motionlab/field.hpp"
#include "support.hpp"

using namespace motionlab;
using motionlab_test::contains;
using motionlab_test::error_of;
using motionlab_test::starts_with;

namespace {

MatX paper_obstacles() {
  MatX o(3, 2);
  o << 30, 10, 30, 50, 50, 10;
  return o;
}

PotentialField paper_field() { return PotentialField(Vec2(100, 100), paper_obstacles(), 1.0, 20.0, 2e4, 15.0); }

// Central differences of U at x.
Vec2 numeric_gradient(const PotentialField& f, const Vec2& x, FieldPart part, double h) {
  Vec2 g;
  for (int c = 0; c < 2; ++c) {
    Vec2 a = x, b = x;
    a[c] += h;
    b[c] -= h;
    g[c] = (f.potential(a, part) - f.potential(b, part)) / (2 * h);
  }
  return g;
}


}  // namespace

TEST(Field, AttractiveClosedForm) {
  PotentialField f(Vec2(100, 100), MatX(0, 2), 1.0, 20.0, 2e4, 15.0);
  // rho_f = 5 (3-4-5): bowl.
  EXPECT_DOUBLE_EQ(f.potential(Vec2(103, 104)), 12.5);
  Vec2 F = f.force(Vec2(103, 104));
  EXPECT_DOUBLE_EQ(F.x(), -3.0);
  EXPECT_DOUBLE_EQ(F.y(), -4.0);
  // rho_f = 30: cone, U = d*zeta*30 - d^2*zeta/2 = 600 - 200.
  EXPECT_DOUBLE_EQ(f.potential(Vec2(118, 124)), 400.0);
  F = f.force(Vec2(118, 124));
  EXPECT_NEAR(F.x(), -12.0, 1e-12);
  EXPECT_NEAR(F.y(), -16.0, 1e-12);
  EXPECT_DOUBLE_EQ(f.potential(Vec2(100, 100)), 0.0);
  EXPECT_EQ(f.force(Vec2(100, 100)).norm(), 0.0);
  // Other gains: zeta = 2.5, d = 4; rho = 10 -> 4*2.5*10 - 0.5*2.5*16.
  PotentialField g(Vec2(0, 0), MatX(0, 2), 2.5, 4.0, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(g.potential(Vec2(6, -8)), 100.0 - 20.0);
  EXPECT_NEAR(g.force(Vec2(6, -8)).norm(), 10.0, 1e-12);
}

TEST(Field, RepulsiveClosedForm) {
  MatX pt(1, 2);
  pt << 0, 0;
  PotentialField f(Vec2(500, 500), pt, 1.0, 20.0, 2e4, 15.0);
  // rho = 5: U = 0.5*2e4*(1/5-1/15)^2 = 1e4*4/225; |F| = 2e4*(2/15)/25.
  EXPECT_NEAR(f.repulsive(Vec2(3, 4)), 1e4 * 4.0 / 225.0, 1e-10);
  Vec2 F = f.force(Vec2(3, 4), FieldPart::repulsive);
  const double mag = 2e4 * (2.0 / 15.0) / 25.0;
  EXPECT_NEAR(F.x(), mag * 0.6, 1e-10);
  EXPECT_NEAR(F.y(), mag * 0.8, 1e-10);
  // Circle of radius 2, point at distance 10: rho = 8.
  MatX c(1, 3);
  c << 0, 0, 2;
  PotentialField g(Vec2(500, 500), c, 1.0, 20.0, 2e4, 15.0);
  const double t = 1.0 / 8 - 1.0 / 15;
  EXPECT_NEAR(g.repulsive(Vec2(-6, 8)), 1e4 * t * t, 1e-10);
  F = g.force(Vec2(-6, 8), FieldPart::repulsive);
  EXPECT_NEAR(F.x(), 2e4 * t / 64 * -0.6, 1e-10);
  EXPECT_NEAR(F.y(), 2e4 * t / 64 * 0.8, 1e-10);
  // Total = attractive + repulsive.
  const Vec2 x(-6, 8);
  EXPECT_DOUBLE_EQ(g.potential(x), g.attractive(x) + g.repulsive(x));
  EXPECT_NEAR((g.force(x) - g.force(x, FieldPart::attractive) - g.force(x, FieldPart::repulsive)).norm(), 0.0,
              1e-12);
}

TEST(Field, RepulsionVanishesBeyondRho0) {
  MatX o(2, 3);
  o << 0, 0, 0, 40, 0, 5;
  PotentialField f(Vec2(500, 500), o, 1.0, 20.0, 2e4, 15.0);
  for (double r : {15.0 + 1e-9, 16.0, 30.0, 100.0}) {
    const Vec2 x(0, -r);  // beyond rho0 of the first, far from the second
    EXPECT_EQ(f.repulsive(x), 0.0) << r;
    EXPECT_EQ(f.force(x, FieldPart::repulsive).norm(), 0.0) << r;
  }
  // Circle: rho0 is measured from the rim.
  EXPECT_EQ(f.repulsive(Vec2(40, 20.0 + 1e-9)), 0.0);
  EXPECT_GT(f.repulsive(Vec2(40, 20.0 - 1e-3)), 0.0);
  // Continuous at rho0 from inside: U and F go to zero.
  EXPECT_LT(f.repulsive(Vec2(0, -15.0 + 1e-7)), 1e-10);
  EXPECT_LT(f.force(Vec2(0, -15.0 + 1e-7), FieldPart::repulsive).norm(), 1e-3);
}

TEST(Field, ContinuousAtD) {
  const double zeta = 1.7, d = 20.0;
  PotentialField f(Vec2(10, -5), MatX(0, 2), zeta, d, 1.0, 1.0);
  const Vec2 u = Vec2(3, -7).normalized();
  const double eps = 1e-9;
  const Vec2 in = Vec2(10, -5) + d * (1 - eps) * u, out = Vec2(10, -5) + d * (1 + eps) * u;
  const double Uat = 0.5 * zeta * d * d;  // both formulas agree at rho_f = d
  EXPECT_NEAR(f.potential(in), Uat, 1e-6);
  EXPECT_NEAR(f.potential(out), Uat, 1e-6);
  const Vec2 Fin = f.force(in), Fout = f.force(out);
  EXPECT_NEAR((Fin - Fout).norm(), 0.0, 1e-6);
  EXPECT_NEAR(Fin.norm(), zeta * d, 1e-6);
  EXPECT_NEAR(Fin.dot(u), -zeta * d, 1e-6);
}

TEST(Field, ForceIsMinusGradientFiniteDifferences) {
  MatX pts(3, 2);
  pts << 30, 10, 30, 50, 50, 10;
  MatX circ(3, 3);
  circ << 30, 10, 4, 60, 70, 8, 20, 80, 0;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-10, 110);
  for (const MatX* obs : {&pts, &circ}) {
    PotentialField f(Vec2(100, 100), *obs, 1.0, 20.0, 2e4, 15.0);
    int checked = 0, near_obstacle = 0;
    for (int trial = 0; trial < 3000 && checked < 400; ++trial) {
      const Vec2 x(U(rng), U(rng));
      const double rho = f.clearance(x);
      if (rho < 1.0) continue;  // keep away from the singularity
      if (std::abs((x - f.goal()).norm() - 20.0) < 1e-3) continue;
      bool near_rho0 = false;
      for (Eigen::Index k = 0; k < obs->rows(); ++k) {
        const double r = (x - obs->row(k).head<2>().transpose()).norm() - (obs->cols() == 3 ? (*obs)(k, 2) : 0.0);
        near_rho0 = near_rho0 || std::abs(r - 15.0) < 1e-3;
      }
      if (near_rho0) continue;
      if (rho < 15.0) ++near_obstacle;
      for (FieldPart part : {FieldPart::total, FieldPart::attractive, FieldPart::repulsive}) {
        const Vec2 g = numeric_gradient(f, x, part, 1e-5);
        const Vec2 F = f.force(x, part);
        EXPECT_NEAR((F + g).norm(), 0.0, 1e-5 * (1.0 + F.norm())) << x.transpose();
      }
      ++checked;
    }
    EXPECT_EQ(checked, 400);
    EXPECT_GT(near_obstacle, 20);  // the active repulsive region was sampled too
  }
}

TEST(Field, InsideObstacleInfiniteAndNanFree) {
  MatX c(2, 3);
  c << 0, 0, 5, 30, 0, 0;
  PotentialField f(Vec2(100, 100), c, 1.0, 20.0, 2e4, 15.0);
  for (const Vec2& x : {Vec2(1, 2), Vec2(0, 5), Vec2(-3, 0), Vec2(0, 0), Vec2(30, 0)}) {
    EXPECT_TRUE(std::isinf(f.potential(x))) << x.transpose();
    EXPECT_GT(f.potential(x), 0.0);
    const Vec2 F = f.force(x);
    EXPECT_TRUE(F.allFinite()) << x.transpose();
    EXPECT_GT(F.norm(), 1e20);  // huge: dominates any attraction
  }
  // Outward: along the direction from the centre.
  const Vec2 F = f.force(Vec2(1, 2), FieldPart::repulsive);
  EXPECT_NEAR(F.normalized().dot(Vec2(1, 2).normalized()), 1.0, 1e-12);
  // Exactly at a centre: +x by convention.
  const Vec2 Fc = f.force(Vec2(30, 0), FieldPart::repulsive);
  EXPECT_GT(Fc.x(), 0.0);
  EXPECT_EQ(Fc.y(), 0.0);
  // Batch and grid through the inside are NaN-free as well.
  VecX xs = VecX::LinSpaced(41, -10, 40), ys = VecX::LinSpaced(21, -10, 10);
  FieldGrid g = f.grid(xs, ys);
  EXPECT_FALSE(g.U.array().isNaN().any());
  EXPECT_TRUE(g.Fx.allFinite());
  EXPECT_TRUE(g.Fy.allFinite());
}

TEST(Field, GridMatchesPointwise) {
  MatX c(3, 3);
  c << 30, 10, 3, 30, 50, 0, 50, 10, 2;
  PotentialField f(Vec2(100, 100), c, 1.0, 20.0, 2e4, 15.0);
  VecX xs = VecX::LinSpaced(300, -10, 110);  // > one block, so the chunking is exercised
  VecX ys(5);
  ys << -10, 9.5, 10.25, 50, 110;
  FieldGrid g = f.grid(xs, ys);
  ASSERT_EQ(g.U.rows(), 5);
  ASSERT_EQ(g.U.cols(), 300);
  for (int i = 0; i < ys.size(); ++i)
    for (int j = 0; j < xs.size(); ++j) {
      const Vec2 x(xs[j], ys[i]);
      const Vec2 F = f.force(x);
      EXPECT_EQ(g.U(i, j), f.potential(x));
      EXPECT_EQ(g.Fx(i, j), F.x());
      EXPECT_EQ(g.Fy(i, j), F.y());
    }
  // Row-major raw layout holds the same numbers.
  std::vector<double> U(5 * 300), Fx(5 * 300), Fy(5 * 300);
  f.grid(xs.data(), 300, ys.data(), 5, U.data(), Fx.data(), Fy.data(), true);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 300; ++j) {
      EXPECT_EQ(U[i * 300 + j], g.U(i, j));
      EXPECT_EQ(Fx[i * 300 + j], g.Fx(i, j));
      EXPECT_EQ(Fy[i * 300 + j], g.Fy(i, j));
    }
}

TEST(Field, BatchMatchesPointwise) {
  PotentialField f = paper_field();
  MatX P(4, 2);
  P << 0, 0, 31, 12, 101, 99, 45, 15;
  VecX U = f.potential_batch(P);
  MatX F = f.force_batch(P);
  VecX Ua = f.potential_batch(P, FieldPart::attractive);
  VecX Ur = f.potential_batch(P, FieldPart::repulsive);
  for (int i = 0; i < 4; ++i) {
    const Vec2 x = P.row(i).transpose();
    EXPECT_EQ(U[i], f.potential(x));
    EXPECT_EQ(Ua[i], f.attractive(x));
    EXPECT_EQ(Ur[i], f.repulsive(x));
    EXPECT_EQ(F(i, 0), f.force(x).x());
    EXPECT_EQ(F(i, 1), f.force(x).y());
  }
  EXPECT_EQ(f.potential_batch(MatX(0, 2)).size(), 0);
}

TEST(Planner, PaperScenarioReached) {
  PotentialField f = paper_field();
  GradientPath p = plan_gradient(f, Vec2(0, 0));
  ASSERT_EQ(p.status, PlanStatus::reached);
  EXPECT_LT(p.final_distance, 1.0);
  EXPECT_EQ(p.escapes, 0);
  EXPECT_TRUE(p.walk_segments.empty());
  ASSERT_EQ(p.path.rows(), p.iterations + 1);
  EXPECT_EQ(p.path.row(0).norm(), 0.0);
  EXPECT_NEAR((p.path.row(p.path.rows() - 1) - Eigen::RowVector2d(100, 100)).norm(), p.final_distance, 1e-12);
  // A straight line would be ~141 steps; the detour costs a little.
  EXPECT_GT(p.iterations, 139);
  EXPECT_LT(p.iterations, 200);
  for (Eigen::Index i = 0; i < p.path.rows(); ++i) {
    for (Eigen::Index k = 0; k < 3; ++k)
      EXPECT_GT((p.path.row(i) - paper_obstacles().row(k)).norm(), 0.0);
    if (i > 0) EXPECT_NEAR((p.path.row(i) - p.path.row(i - 1)).norm(), 1.0, 1e-12);
  }
  // Each step follows the normalised force at the previous point.
  for (Eigen::Index i = 0; i + 1 < p.path.rows(); ++i) {
    const Vec2 x = p.path.row(i).transpose();
    const Vec2 dir = f.force(x).normalized();
    EXPECT_NEAR((p.path.row(i + 1).transpose() - x - dir).norm(), 0.0, 1e-12);
  }
}

TEST(Planner, StepAndToleranceRespected) {
  PotentialField f = paper_field();
  GradientOptions o;
  o.step = 0.5;
  o.goal_tol = 0.3;
  GradientPath p = plan_gradient(f, Vec2(0, 0), o);
  ASSERT_EQ(p.status, PlanStatus::reached);
  EXPECT_LT(p.final_distance, 0.3);
  for (Eigen::Index i = 1; i < p.path.rows(); ++i)
    EXPECT_NEAR((p.path.row(i) - p.path.row(i - 1)).norm(), 0.5, 1e-12);
}

TEST(Planner, StartInsideGoalTolerance) {
  PotentialField f = paper_field();
  GradientPath p = plan_gradient(f, Vec2(99.5, 100.2));
  EXPECT_EQ(p.status, PlanStatus::reached);
  EXPECT_EQ(p.iterations, 0);
  EXPECT_EQ(p.path.rows(), 1);
}

TEST(Planner, MaxIterations) {
  PotentialField f = paper_field();
  GradientOptions o;
  o.max_iter = 5;
  GradientPath p = plan_gradient(f, Vec2(0, 0), o);
  EXPECT_EQ(p.status, PlanStatus::max_iterations);
  EXPECT_EQ(p.iterations, 5);
  EXPECT_EQ(p.path.rows(), 6);
  o.max_iter = 0;
  p = plan_gradient(f, Vec2(0, 0), o);
  EXPECT_EQ(p.status, PlanStatus::max_iterations);
  EXPECT_EQ(p.path.rows(), 1);
}

TEST(Planner, OvershootAroundGoalIsOscillationNotReached) {
  // goal_tol < step/2 and the goal 0.3 past a lattice point: the path hops
  // back and forth across the goal and can never get within 0.1.
  PotentialField f(Vec2(10.3, 0), MatX(0, 2), 1.0, 20.0, 2e4, 15.0);
  GradientOptions o;
  o.goal_tol = 0.1;
  GradientPath p = plan_gradient(f, Vec2(0, 0), o);
  EXPECT_EQ(p.status, PlanStatus::oscillation);
  EXPECT_GE(p.final_distance, 0.1);
  EXPECT_LT(p.iterations, 10 + 2 * kOscillationLag);
}

TEST(Planner, NoProgressWindowIsLocalMinimum) {
  // The overshoot case with the revisit test pushed out of reach: the
  // no-progress window must stop it after progress_window steps.
  PotentialField f(Vec2(10.3, 0), MatX(0, 2), 1.0, 20.0, 2e4, 15.0);
  GradientOptions o;
  o.goal_tol = 0.1;
  o.oscillation_lag = 100000;
  o.progress_window = 50;
  GradientPath p = plan_gradient(f, Vec2(0, 0), o);
  EXPECT_EQ(p.status, PlanStatus::local_minimum);
  // Best distance 0.3 is first met at step 10; 50 further steps without improvement.
  EXPECT_EQ(p.iterations, 10 + 50);
  EXPECT_GE(p.final_distance, 0.1);
}

TEST(Planner, StepIntoObstacleStops) {
  // rho0 is so small that the descent walks straight at a circle; the step
  // from (49, 0) would cross it, so the planner stops outside.
  MatX c(1, 3);
  c << 50, 0, 0.3;
  PotentialField f(Vec2(100, 0), c, 1.0, 20.0, 2e4, 0.1);
  GradientPath p = plan_gradient(f, Vec2(0, 0));
  EXPECT_EQ(p.status, PlanStatus::local_minimum);
  EXPECT_EQ(p.iterations, 49);
  EXPECT_NEAR(p.path(p.path.rows() - 1, 0), 49.0, 1e-9);
  for (Eigen::Index i = 0; i < p.path.rows(); ++i) EXPECT_GT(f.clearance(p.path.row(i).transpose()), 0.0);
  // With escape the walk gets around it.
  GradientOptions o;
  o.escape = true;
  int reached = 0;
  for (int s = 0; s < 20; ++s) {
    o.seed = s;
    GradientPath q = plan_gradient(f, Vec2(0, 0), o);
    reached += q.status == PlanStatus::reached;
    for (Eigen::Index i = 1; i < q.path.rows(); ++i)
      EXPECT_TRUE(f.segment_free(q.path.row(i - 1).transpose(), q.path.row(i).transpose()));
  }
  EXPECT_GE(reached, 18);
}

TEST(Planner, ObstacleOnLineTrapped) {
  // A point obstacle on the start-goal diagonal: by symmetry the force stays
  // on the diagonal and the descent stalls in front of the obstacle.
  MatX o(1, 2);
  o << 50, 50;
  PotentialField f(Vec2(100, 100), o, 1.0, 20.0, 2e4, 15.0);
  GradientPath p = plan_gradient(f, Vec2(0, 0));
  EXPECT_TRUE(p.status == PlanStatus::oscillation || p.status == PlanStatus::local_minimum);
  EXPECT_NE(p.status, PlanStatus::reached);
  EXPECT_GT(p.final_distance, 50.0);
  EXPECT_LT(p.iterations, 200);
  // Where it stalls, attraction (zeta*d = 20, cone) balances repulsion:
  // eta (1/rho - 1/rho0)/rho^2 = 20 -> solve for rho by bisection.
  double lo = 1.0, hi = 15.0;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (lo + hi);
    ((2e4 * (1 / m - 1 / 15.0) / (m * m) > 20.0) ? lo : hi) = m;
  }
  const double rho_eq = 0.5 * (lo + hi);
  const Vec2 last = p.path.row(p.path.rows() - 1).transpose();
  EXPECT_NEAR((last - Vec2(50, 50)).norm(), rho_eq, 1.0);
}

TEST(Planner, ForceBalanceIsLocalMinimum) {
  // Start exactly at the equilibrium in front of a point obstacle: |F| ~ 0.
  MatX o(1, 2);
  o << 50, 0;
  PotentialField f(Vec2(100, 0), o, 1.0, 20.0, 2e4, 15.0);
  double lo = 1.0, hi = 15.0;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (lo + hi);
    ((2e4 * (1 / m - 1 / 15.0) / (m * m) > 20.0) ? lo : hi) = m;
  }
  const Vec2 start(50 - 0.5 * (lo + hi), 0);
  ASSERT_LT(f.force(start).norm(), 1e-9);
  GradientPath p = plan_gradient(f, start);
  EXPECT_EQ(p.status, PlanStatus::local_minimum);
  EXPECT_EQ(p.iterations, 0);
}

TEST(Planner, UShapedWallTrap) {
  // A U of touching circles open toward the start; the goal lies behind it.
  std::vector<Eigen::RowVector3d> c;
  for (double y = -20; y <= 20; y += 4) c.emplace_back(60, y, 2.5);
  for (double x = 40; x < 60; x += 4) {
    c.emplace_back(x, -20, 2.5);
    c.emplace_back(x, 20, 2.5);
  }
  MatX o(c.size(), 3);
  for (size_t i = 0; i < c.size(); ++i) o.row(i) = c[i];
  PotentialField f(Vec2(100, 0), o, 1.0, 20.0, 2e4, 15.0);
  for (double y0 : {0.0, 3.0, -4.0}) {
    GradientPath p = plan_gradient(f, Vec2(0, y0));
    EXPECT_TRUE(p.status == PlanStatus::oscillation || p.status == PlanStatus::local_minimum) << y0;
    EXPECT_GT(p.final_distance, 30.0);
    for (Eigen::Index i = 0; i < p.path.rows(); ++i) EXPECT_GT(f.clearance(p.path.row(i).transpose()), 0.0);
  }
}

TEST(Planner, EscapeByRandomWalkStatistics) {
  MatX o(1, 2);
  o << 50, 50;
  PotentialField f(Vec2(100, 100), o, 1.0, 20.0, 2e4, 15.0);
  GradientOptions opt;
  opt.escape = true;
  int reached = 0;
  const int runs = 30;
  for (int s = 0; s < runs; ++s) {
    opt.seed = 1000 + s;
    GradientPath p = plan_gradient(f, Vec2(0, 0), opt);
    if (p.status == PlanStatus::reached) {
      ++reached;
      EXPECT_LT(p.final_distance, opt.goal_tol);
    }
    EXPECT_GE(p.escapes, 1);
    EXPECT_LE(p.escapes, opt.max_escapes);
    ASSERT_FALSE(p.walk_segments.empty());
    EXPECT_LE(static_cast<int>(p.walk_segments.size()), p.escapes);
    EXPECT_EQ(p.path.rows(), p.iterations + 1);
    for (auto [b, e] : p.walk_segments) {
      ASSERT_GE(b, 0);
      ASSERT_LE(e, p.path.rows());
      EXPECT_LE(e - b, opt.n_walk + 1);
      for (int i = b + 1; i < e; ++i) EXPECT_NEAR((p.path.row(i) - p.path.row(i - 1)).norm(), 1.0, 1e-12);
    }
    for (Eigen::Index i = 0; i < p.path.rows(); ++i) EXPECT_GT(f.clearance(p.path.row(i).transpose()), 0.0);
  }
  EXPECT_GE(reached, 27) << reached << " of " << runs;
}

TEST(Planner, EscapeExhaustedKeepsStuckStatus) {
  MatX o(1, 2);
  o << 50, 50;
  PotentialField f(Vec2(100, 100), o, 1.0, 20.0, 2e4, 15.0);
  GradientOptions opt;
  opt.escape = true;
  opt.max_escapes = 0;
  GradientPath p = plan_gradient(f, Vec2(0, 0), opt);
  EXPECT_NE(p.status, PlanStatus::reached);
  EXPECT_EQ(p.escapes, 0);
}

TEST(Planner, SeededRunsBitIdentical) {
  MatX o(1, 2);
  o << 50, 50;
  PotentialField f(Vec2(100, 100), o, 1.0, 20.0, 2e4, 15.0);
  GradientOptions opt;
  opt.escape = true;
  opt.seed = 42;
  GradientPath a = plan_gradient(f, Vec2(0, 0), opt), b = plan_gradient(f, Vec2(0, 0), opt);
  ASSERT_EQ(a.path.rows(), b.path.rows());
  EXPECT_TRUE((a.path.array() == b.path.array()).all());
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.escapes, b.escapes);
  EXPECT_EQ(a.walk_segments, b.walk_segments);
  opt.seed = 43;
  GradientPath c = plan_gradient(f, Vec2(0, 0), opt);
  EXPECT_FALSE(c.path.rows() == a.path.rows() && (c.path.array() == a.path.array()).all());
}

TEST(Validation, FieldArguments) {
  const MatX none(0, 2);
  EXPECT_TRUE(starts_with(error_of([&] { PotentialField(Vec2(NAN, 0), none); }), "goal"));
  EXPECT_TRUE(starts_with(error_of([&] { PotentialField(Vec2(0, 0), none, 0.0); }), "zeta"));
  EXPECT_TRUE(starts_with(error_of([&] { PotentialField(Vec2(0, 0), none, 1.0, -1.0); }), "d"));
  EXPECT_TRUE(starts_with(error_of([&] { PotentialField(Vec2(0, 0), none, 1.0, 1.0, 0.0); }), "eta"));
  EXPECT_TRUE(starts_with(error_of([&] { PotentialField(Vec2(0, 0), none, 1.0, 1.0, 1.0, -2.0); }), "rho0"));
  EXPECT_TRUE(starts_with(error_of([&] { PotentialField(Vec2(0, 0), none, 1.0, 1.0, 1.0, NAN); }), "rho0"));
  MatX bad(2, 4);
  bad.setOnes();
  EXPECT_TRUE(starts_with(error_of([&] { PotentialField(Vec2(0, 0), bad); }), "obstacles"));
  MatX neg(1, 3);
  neg << 10, 10, -1;
  EXPECT_TRUE(starts_with(error_of([&] { PotentialField(Vec2(0, 0), neg); }), "obstacles"));
  MatX nan(1, 2);
  nan << 10, NAN;
  EXPECT_TRUE(starts_with(error_of([&] { PotentialField(Vec2(0, 0), nan); }), "obstacles"));
  MatX circ(1, 3);
  circ << 0, 0, 2;
  EXPECT_TRUE(starts_with(error_of([&] { PotentialField(Vec2(1, 1), circ); }), "goal"));
  MatX pt(1, 2);
  pt << 3, 4;
  EXPECT_TRUE(starts_with(error_of([&] { PotentialField(Vec2(3, 4), pt); }), "goal"));
  // Empty obstacle lists are fine.
  EXPECT_EQ(PotentialField(Vec2(0, 0), MatX(0, 0)).num_obstacles(), 0);
  EXPECT_EQ(PotentialField(Vec2(0, 0), MatX(0, 3)).num_obstacles(), 0);

  PotentialField f = paper_field();
  EXPECT_TRUE(starts_with(error_of([&] { f.potential(Vec2(NAN, 1)); }), "x"));
  MatX P(2, 3);
  P.setZero();
  EXPECT_TRUE(starts_with(error_of([&] { f.potential_batch(P); }), "P"));
  MatX Pn(2, 2);
  Pn << 1, 2, INFINITY, 3;
  EXPECT_TRUE(starts_with(error_of([&] { f.force_batch(Pn); }), "P"));
  EXPECT_TRUE(starts_with(error_of([&] { f.grid(VecX(0), VecX::Ones(3)); }), "xs"));
  VecX ys = VecX::Ones(3);
  ys[1] = NAN;
  EXPECT_TRUE(starts_with(error_of([&] { f.grid(VecX::Ones(3), ys); }), "ys"));
}

TEST(Validation, PlannerArguments) {
  PotentialField f = paper_field();
  GradientOptions o;
  EXPECT_TRUE(starts_with(error_of([&] { plan_gradient(f, Vec2(NAN, 0)); }), "start"));
  EXPECT_TRUE(starts_with(error_of([&] { plan_gradient(f, Vec2(30, 10)); }), "start"));  // on a point obstacle
  MatX c(1, 3);
  c << 0, 0, 3;
  PotentialField g(Vec2(100, 100), c);
  EXPECT_TRUE(starts_with(error_of([&] { plan_gradient(g, Vec2(1, 1)); }), "start"));
  for (double bad : {0.0, -1.0, double(NAN)}) {
    o = GradientOptions();
    o.step = bad;
    EXPECT_TRUE(starts_with(error_of([&] { plan_gradient(f, Vec2(0, 0), o); }), "step"));
    o = GradientOptions();
    o.goal_tol = bad;
    EXPECT_TRUE(starts_with(error_of([&] { plan_gradient(f, Vec2(0, 0), o); }), "goal_tol"));
  }
  o = GradientOptions();
  o.max_iter = -1;
  EXPECT_TRUE(starts_with(error_of([&] { plan_gradient(f, Vec2(0, 0), o); }), "max_iterations:"));
  o = GradientOptions();
  o.n_walk = 0;
  EXPECT_TRUE(starts_with(error_of([&] { plan_gradient(f, Vec2(0, 0), o); }), "n_walk"));
  o = GradientOptions();
  o.max_escapes = -1;
  EXPECT_TRUE(starts_with(error_of([&] { plan_gradient(f, Vec2(0, 0), o); }), "max_escapes"));
  o = GradientOptions();
  o.oscillation_lag = 0;
  EXPECT_TRUE(starts_with(error_of([&] { plan_gradient(f, Vec2(0, 0), o); }), "oscillation_lag"));
  o = GradientOptions();
  o.progress_window = 0;
  EXPECT_TRUE(starts_with(error_of([&] { plan_gradient(f, Vec2(0, 0), o); }), "progress_window"));
  EXPECT_STREQ(to_string(PlanStatus::local_minimum), "local_minimum");
}
