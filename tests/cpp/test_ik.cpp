// Jacobian (damped least squares) IK and half-angle analytic IK.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>

#include "motionlab/ik.hpp"

#include "support.hpp"

using namespace motionlab;

using namespace motionlab_test;

namespace {
double wrap(double a) { return std::remainder(a, 2 * kPi); }

}  // namespace

// ---------------------------------------------------------------------------
// Jacobian IK
// ---------------------------------------------------------------------------

class IKRoundTrip : public ::testing::TestWithParam<int> {};

TEST_P(IKRoundTrip, RandomReachableTargetsConverge) {
  const int n = GetParam();
  std::mt19937_64 rng(1000 + n);
  IKOptions opt;  // tol 1e-10, max_iter 200, adaptive damping
  int trials = 0, converged = 0;
  while (trials < 250) {
    const PlanarArm arm = random_arm(rng, n);
    // Target = FK of a random configuration, kept only if well inside the
    // annulus (5 % of its width away from both circles).
    const Vec2 target = arm.end_effector(random_q(rng, n));
    const double d = (target - arm.base()).norm();
    const double width = arm.reach() - arm.inner_reach();
    if (d > arm.reach() - 0.05 * width || d < arm.inner_reach() + 0.05 * width) continue;
    ++trials;
    const IKResult r = ik_jacobian(arm, target, random_q(rng, n), opt);
    const double err = (arm.end_effector(r.q) - target).norm();
    EXPECT_EQ(r.status, IKStatus::converged) << "n=" << n << " trial " << trials;
    EXPECT_LE(err, opt.tol);
    EXPECT_NEAR(r.error, err, 1e-15);
    EXPECT_FALSE(r.limited);
    EXPECT_GE(r.iterations, 1);
    EXPECT_LE(r.iterations, opt.max_iter);
    converged += r.status == IKStatus::converged;
  }
  EXPECT_EQ(converged, trials);
}

INSTANTIATE_TEST_SUITE_P(Links, IKRoundTrip, ::testing::Values(2, 3, 7));

TEST(IKJacobian, StartAtSolutionTakesNoStep) {
  const PlanarArm arm(vec({1.0, 0.7, 0.4}), Vec2(0.2, 0.1), 0.3);
  const VecX q = vec({0.3, -0.4, 1.0});
  const IKResult r = ik_jacobian(arm, arm.end_effector(q), q);
  EXPECT_EQ(r.status, IKStatus::converged);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ((r.q - q).norm(), 0.0);
}

TEST(IKJacobian, WorkspaceReuseGivesSameAnswer) {
  std::mt19937_64 rng(5);
  IKWorkspace ws;
  IKResult out;
  for (int trial = 0; trial < 20; ++trial) {
    const PlanarArm arm = random_arm(rng, 2 + trial % 5);
    const Vec2 t = arm.end_effector(random_q(rng, arm.n()));
    const VecX q0 = random_q(rng, arm.n());
    ik_jacobian(arm, t, q0, IKOptions(), ws, out);
    const IKResult fresh = ik_jacobian(arm, t, q0);
    EXPECT_EQ((out.q - fresh.q).norm(), 0.0);
    EXPECT_EQ(out.status, fresh.status);
    EXPECT_EQ(out.iterations, fresh.iterations);
  }
}

TEST(IKJacobian, BeyondReachIsUnreachableAndStretchedTowardTarget) {
  std::mt19937_64 rng(6);
  const PlanarArm arm(vec({1.0, 1.0, 1.0}), Vec2(0.5, -1.0), 0.4);
  for (int trial = 0; trial < 20; ++trial) {
    const double a = std::uniform_real_distribution<double>(-kPi, kPi)(rng);
    const Vec2 dir(std::cos(a), std::sin(a));
    const Vec2 target = arm.base() + 5.0 * dir;
    const IKResult r = ik_jacobian(arm, target, random_q(rng, 3));
    EXPECT_EQ(r.status, IKStatus::unreachable);
    // Closest configuration: fully stretched along the target direction.
    EXPECT_NEAR(r.error, 2.0, 1e-6);
    const Vec2 ee = arm.end_effector(r.q);
    EXPECT_NEAR((ee - (arm.base() + 3.0 * dir)).norm(), 0.0, 1e-3);
    EXPECT_NEAR(r.error, (ee - target).norm(), 1e-15);
  }
}

TEST(IKJacobian, NeverConvergedBeyondReachEvenWithLooseTolerance) {
  const PlanarArm arm(vec({1.0, 1.0, 1.0}));
  IKOptions opt;
  opt.tol = 0.1;  // the closest point is only 1e-3 away, inside the tolerance
  const IKResult r = ik_jacobian(arm, Vec2(3.001, 0.0), vec({0.3, 0.2, 0.1}), opt);
  EXPECT_EQ(r.status, IKStatus::unreachable);
  EXPECT_LT(r.error, opt.tol);
}

TEST(IKJacobian, InsideInnerReachIsUnreachableAndPointsTowardTarget) {
  std::mt19937_64 rng(7);
  const PlanarArm arm(vec({3.0, 1.0}), Vec2(1.0, 2.0), 0.0);  // hole of radius 2
  for (int trial = 0; trial < 20; ++trial) {
    const double a = std::uniform_real_distribution<double>(-kPi, kPi)(rng);
    const Vec2 dir(std::cos(a), std::sin(a));
    const Vec2 target = arm.base() + 0.5 * dir;
    const IKResult r = ik_jacobian(arm, target, random_q(rng, 2));
    EXPECT_EQ(r.status, IKStatus::unreachable);
    // Closest configuration: folded (q2 = pi), end effector at 2 * dir.
    EXPECT_NEAR(r.error, 1.5, 1e-6);
    EXPECT_NEAR((arm.end_effector(r.q) - (arm.base() + 2.0 * dir)).norm(), 0.0, 1e-3);
    EXPECT_NEAR(std::abs(wrap(r.q[1])), kPi, 1e-3);
  }
}

TEST(IKJacobian, StretchedStartWithErrorAlongArmIsSingularWithoutReshape) {
  // q0 = 0: all links on the x axis, J = [[0, 0], [2, 1]]; the error (-0.5, 0)
  // lies in the left null space of J, so J^T e = 0 and no update exists.
  const PlanarArm arm(vec({1.0, 1.0}));
  const Vec2 target(1.5, 0.0);
  IKOptions local;
  local.reshape_singular_start = false;
  const IKResult r = ik_jacobian(arm, target, vec({0.0, 0.0}), local);
  EXPECT_EQ(r.status, IKStatus::singular);
  EXPECT_EQ(r.q.norm(), 0.0);
  EXPECT_NEAR(r.error, 0.5, 1e-15);
  EXPECT_LT(r.iterations, 200);
  // Same with the plain pseudo-inverse step (fixed damping never reshapes).
  IKOptions plain;
  plain.damping = 0.0;
  EXPECT_EQ(ik_jacobian(arm, target, vec({0.0, 0.0}), plain).status, IKStatus::singular);
  // The target itself is reachable: from a bent start the solver gets there.
  EXPECT_EQ(ik_jacobian(arm, target, vec({0.3, -0.5}), local).status, IKStatus::converged);
}

TEST(IKJacobian, StretchedStartIsReshapedIntoTheTwoLinkSolution) {
  // Default: the singular start becomes the curl (theta, delta) with the end
  // effector at distance 1.5 on the target's bearing, i.e. the closed-form
  // solution: cos(delta) = (1.5^2 - 2) / 2, theta = -delta / 2 (or mirrored).
  const PlanarArm arm(vec({1.0, 1.0}));
  const Vec2 target(1.5, 0.0);
  const IKResult r = ik_jacobian(arm, target, vec({0.0, 0.0}));
  EXPECT_EQ(r.status, IKStatus::converged);
  EXPECT_LE(r.error, 1e-10);
  const double delta = std::acos((1.5 * 1.5 - 2.0) / 2.0);
  EXPECT_NEAR(std::abs(r.q[1]), delta, 1e-9);
  EXPECT_NEAR(r.q[0], -r.q[1] / 2.0, 1e-9);
  EXPECT_LE((arm.end_effector(r.q) - target).norm(), 1e-10);
}

TEST(IKJacobian, FoldedStartWithErrorAlongArmIsSingularWithoutReshape) {
  const PlanarArm arm(vec({2.0, 1.0}));
  // Folded: end effector at (1, 0); the target (1.5, 0) is along the arm.
  IKOptions local;
  local.reshape_singular_start = false;
  const IKResult r = ik_jacobian(arm, Vec2(1.5, 0.0), vec({0.0, kPi}), local);
  EXPECT_EQ(r.status, IKStatus::singular);
  EXPECT_NEAR(r.error, 0.5, 1e-12);
  // Reshaped (the default), the same start reaches the target.
  const IKResult d = ik_jacobian(arm, Vec2(1.5, 0.0), vec({0.0, kPi}));
  EXPECT_EQ(d.status, IKStatus::converged);
  EXPECT_LE((arm.end_effector(d.q) - Vec2(1.5, 0.0)).norm(), 1e-10);
}

TEST(IKJacobian, SingularStartConvergesAsOftenAsAGenericStart) {
  // 7 links, 200 seeded reachable targets (FK of random q): from the
  // stretched start q0 = 0 the solver converges on (nearly) the same targets
  // as from q0 = 0.3 per joint; without the reshape too (the plain local
  // iteration, which joint limits fall back to).
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> len(0.5, 1.5);
  VecX L(7);
  for (int i = 0; i < 7; ++i) L[i] = len(rng);
  const PlanarArm arm(L, Vec2(0.1, -0.2), 0.3);
  int ok_zero = 0, ok_generic = 0, ok_zero_local = 0;
  IKOptions local;
  local.reshape_singular_start = false;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 t = arm.end_effector(random_q(rng, 7));
    const IKResult z = ik_jacobian(arm, t, VecX::Zero(7));
    const IKResult g = ik_jacobian(arm, t, VecX::Constant(7, 0.3));
    const IKResult zl = ik_jacobian(arm, t, VecX::Zero(7), local);
    // converged means the end effector is really there
    if (z.status == IKStatus::converged) EXPECT_LE((arm.end_effector(z.q) - t).norm(), 1e-10);
    ok_zero += z.status == IKStatus::converged;
    ok_generic += g.status == IKStatus::converged;
    ok_zero_local += zl.status == IKStatus::converged;
  }
  EXPECT_GE(ok_zero, 190);  // >= 95 %
  EXPECT_GE(ok_generic, 190);
  EXPECT_LE(std::abs(ok_zero - ok_generic), 3);
  EXPECT_GE(ok_zero_local, 190);
}

TEST(IKJacobian, JointLimitsRespected) {
  std::mt19937_64 rng(8);
  const PlanarArm arm(vec({1.0, 0.8, 0.6}), Vec2(0.0, 0.0), 0.0);
  IKOptions opt;
  opt.lower = vec({-1.0, -1.5, -1.5});
  opt.upper = vec({1.5, 1.5, 1.0});
  int converged = 0;
  const int trials = 300;
  for (int trial = 0; trial < trials; ++trial) {
    // A solution inside the limits exists (q_true); half the starts lie
    // outside the box and get clamped onto it first.
    VecX q_true(3), q0(3);
    for (int j = 0; j < 3; ++j) {
      q_true[j] = std::uniform_real_distribution<double>(opt.lower[j], opt.upper[j])(rng);
      const double spread = trial % 2 ? 0.0 : 1.0;
      q0[j] = std::uniform_real_distribution<double>(opt.lower[j] - spread, opt.upper[j] + spread)(rng);
    }
    const Vec2 target = arm.end_effector(q_true);
    const IKResult r = ik_jacobian(arm, target, q0, opt);
    bool on_limit = false;
    for (int j = 0; j < 3; ++j) {
      EXPECT_GE(r.q[j], opt.lower[j]);
      EXPECT_LE(r.q[j], opt.upper[j]);
      on_limit = on_limit || r.q[j] == opt.lower[j] || r.q[j] == opt.upper[j];
    }
    EXPECT_EQ(r.limited, on_limit);
    if (r.status == IKStatus::converged) {
      ++converged;
      EXPECT_LE((arm.end_effector(r.q) - target).norm(), opt.tol);
      continue;
    }
    // Otherwise the solver stopped at a local minimum of the box-constrained
    // problem: first-order (KKT) conditions hold for g = J^T e, the descent
    // direction of |e|^2: g_i ~ 0 for a free joint, g_i pushes outward for a
    // joint on its limit. It never claims "unreachable" for this target; a
    // stall against a limit is joint_limit (an iteration budget too small to
    // stall, max_iterations).
    EXPECT_TRUE(r.status == IKStatus::joint_limit || r.status == IKStatus::max_iterations) << to_string(r.status);
    EXPECT_TRUE(r.limited);
    const Vec2 e = target - arm.end_effector(r.q);
    const Eigen::VectorXd g = arm.jacobian(r.q).transpose() * e;
    for (int j = 0; j < 3; ++j) {
      if (r.q[j] == opt.upper[j]) {
        EXPECT_GE(g[j], -1e-9);
      } else if (r.q[j] == opt.lower[j]) {
        EXPECT_LE(g[j], 1e-9);
      } else {
        EXPECT_NEAR(g[j], 0.0, 1e-6 * e.norm()) << "free joint " << j;
      }
    }
  }
  EXPECT_GE(converged, 0.85 * trials);
}

TEST(IKJacobian, LimitBlockingTheSolution) {
  // Target needs |q2| = 1 but |q2| <= 0.5 is allowed: the best reachable
  // point is at |q2| = 0.5, r = sqrt(2 + 2 cos 0.5), aligned with the target.
  const PlanarArm arm(vec({1.0, 1.0}));
  const double r_target = std::sqrt(2.0 + 2.0 * std::cos(1.0));
  const double r_best = std::sqrt(2.0 + 2.0 * std::cos(0.5));
  IKOptions opt;
  opt.lower = vec({-kInf, -0.5});
  opt.upper = vec({kInf, 0.5});
  const IKResult r = ik_jacobian(arm, Vec2(r_target, 0.0), vec({0.2, 0.3}), opt);
  EXPECT_EQ(r.status, IKStatus::joint_limit);
  EXPECT_LT(r.iterations, opt.max_iter);  // it stopped on the stall, not on the budget
  EXPECT_TRUE(r.limited);
  EXPECT_EQ(std::abs(r.q[1]), 0.5);
  EXPECT_NEAR(r.error, r_best - r_target, 1e-6);
}

TEST(IKJacobian, OneUndampedStepIsTheTextbookUpdate) {
  IKOptions opt;
  opt.damping = 0.0;
  opt.max_iter = 1;
  // 2 links: J is square, J^+ = J^-1 (Cramer's rule).
  const double L1 = 1.2, L2 = 0.9;
  const PlanarArm arm(vec({L1, L2}));
  const VecX q0 = vec({0.4, 0.9});
  const Vec2 target(0.6, 1.4);
  const double s1 = std::sin(q0[0]), c1 = std::cos(q0[0]);
  const double s12 = std::sin(q0[0] + q0[1]), c12 = std::cos(q0[0] + q0[1]);
  const double a = -L1 * s1 - L2 * s12, b = -L2 * s12, c = L1 * c1 + L2 * c12, d = L2 * c12;
  const double ex = target[0] - (L1 * c1 + L2 * c12), ey = target[1] - (L1 * s1 + L2 * s12);
  const double det = a * d - b * c;
  const Vec2 dq((d * ex - b * ey) / det, (-c * ex + a * ey) / det);
  const IKResult r = ik_jacobian(arm, target, q0, opt);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_EQ(r.status, IKStatus::max_iterations);
  EXPECT_NEAR(r.q[0], q0[0] + dq[0], 1e-12);
  EXPECT_NEAR(r.q[1], q0[1] + dq[1], 1e-12);

  // 3 links: right pseudo-inverse J^T (J J^T)^-1 via Eigen's general inverse,
  // and a fixed damping lambda: J^T (J J^T + lambda^2 I)^-1.
  const PlanarArm arm3(vec({1.0, 0.7, 0.5}), Vec2(0.3, -0.2), 0.5);
  const VecX p0 = vec({0.2, -0.7, 1.1});
  const Vec2 t3(0.9, 1.0);
  const Eigen::MatrixXd J = arm3.jacobian(p0);
  const Eigen::Vector2d e = t3 - arm3.end_effector(p0);
  const Eigen::Matrix2d JJt = J * J.transpose();
  const VecX expect_plain = p0 + J.transpose() * (JJt.inverse() * e);
  EXPECT_NEAR((ik_jacobian(arm3, t3, p0, opt).q - expect_plain).norm(), 0.0, 1e-12);
  opt.damping = 0.3;
  const VecX expect_damped =
      p0 + J.transpose() * ((JJt + 0.09 * Eigen::Matrix2d::Identity()).inverse() * e);
  EXPECT_NEAR((ik_jacobian(arm3, t3, p0, opt).q - expect_damped).norm(), 0.0, 1e-12);
}

TEST(IKJacobian, FixedDampingIteratesToConvergence) {
  const PlanarArm arm(vec({1.0, 0.7, 0.5}));
  const VecX q_true = vec({0.5, 0.6, -0.4});
  IKOptions opt;
  opt.damping = 0.0;
  const IKResult r = ik_jacobian(arm, arm.end_effector(q_true), vec({0.3, 0.4, 0.1}), opt);
  EXPECT_EQ(r.status, IKStatus::converged);
  EXPECT_LE((arm.end_effector(r.q) - arm.end_effector(q_true)).norm(), 1e-10);
}

TEST(IKJacobian, InvalidInput) {
  const PlanarArm arm(vec({1.0, 1.0}));
  const VecX q0 = vec({0.1, 0.2});
  const Vec2 t(1.0, 0.5);
  auto with = [&](auto edit) {
    IKOptions o;
    edit(o);
    return o;
  };
  expect_invalid([&] { ik_jacobian(arm, Vec2(kNaN, 0.0), q0); }, "target");
  expect_invalid([&] { ik_jacobian(arm, t, vec({0.1})); }, "q0");
  expect_invalid([&] { ik_jacobian(arm, t, vec({0.1, kInf})); }, "q0");
  expect_invalid([&] { ik_jacobian(arm, t, q0, with([](IKOptions& o) { o.tol = 0.0; })); }, "tol");
  expect_invalid([&] { ik_jacobian(arm, t, q0, with([](IKOptions& o) { o.tol = -1.0; })); }, "tol");
  expect_invalid([&] { ik_jacobian(arm, t, q0, with([](IKOptions& o) { o.tol = kNaN; })); }, "tol");
  expect_invalid([&] { ik_jacobian(arm, t, q0, with([](IKOptions& o) { o.max_iter = 0; })); }, "max_iterations");
  expect_invalid([&] { ik_jacobian(arm, t, q0, with([](IKOptions& o) { o.damping = -0.1; })); }, "damping");
  expect_invalid([&] { ik_jacobian(arm, t, q0, with([](IKOptions& o) { o.damping = kNaN; })); }, "damping");
  expect_invalid([&] { ik_jacobian(arm, t, q0, with([](IKOptions& o) { o.lower = vec({0.0}); })); }, "lower");
  expect_invalid([&] { ik_jacobian(arm, t, q0, with([](IKOptions& o) { o.lower = vec({0.0, kNaN}); })); }, "lower");
  expect_invalid([&] { ik_jacobian(arm, t, q0, with([](IKOptions& o) { o.upper = vec({0.0, 1.0, 2.0}); })); }, "upper");
  expect_invalid(
      [&] {
        ik_jacobian(arm, t, q0, with([](IKOptions& o) {
                      o.lower = vec({0.0, 1.0});
                      o.upper = vec({1.0, 0.5});
                    }));
      },
      "lower");
}

// ---------------------------------------------------------------------------
// half-angle IK
// ---------------------------------------------------------------------------

namespace {
Vec2 fk2(double L1, double L2, const Vec2& q, const Vec2& base, double phi0) {
  const PlanarArm arm(vec({L1, L2}), base, phi0);
  return arm.end_effector(q);
}
}  // namespace

TEST(IKHalfAngle, RoundTripRandomTargetsIncludingBoundaries) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> len(0.3, 3.0), u(0.0, 1.0), ang(-kPi, kPi), pos(-50, 50);
  int count = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double L1 = len(rng), L2 = trial % 7 == 0 ? L1 : len(rng);
    const Vec2 base(pos(rng), pos(rng));
    const double phi0 = ang(rng), a = ang(rng);
    const double lo = std::abs(L1 - L2), hi = L1 + L2;
    double r;
    switch (trial % 4) {
      case 0: r = hi; break;   // outer circle
      case 1: r = lo; break;   // inner circle (the base itself when L1 == L2)
      default: r = lo + (hi - lo) * u(rng);
    }
    const Vec2 target = base + r * Vec2(std::cos(a), std::sin(a));
    const HalfAngleIK s = ik_halfangle(L1, L2, target, base, phi0);
    ASSERT_TRUE(s.reachable) << "trial " << trial;
    const double scale = 1.0 + base.norm();
    EXPECT_NEAR((fk2(L1, L2, s.elbow_up, base, phi0) - target).norm(), 0.0, 1e-12 * scale);
    EXPECT_NEAR((fk2(L1, L2, s.elbow_down, base, phi0) - target).norm(), 0.0, 1e-12 * scale);
    EXPECT_LE(s.elbow_up[1], 0.0);
    EXPECT_GE(s.elbow_down[1], 0.0);
    for (double q1 : {s.elbow_up[0], s.elbow_down[0]}) {
      EXPECT_GT(q1, -kPi);
      EXPECT_LE(q1, kPi);
    }
    ++count;
  }
  EXPECT_EQ(count, 3000);
}

TEST(IKHalfAngle, BoundaryTargetsGiveExactElbowAngles) {
  const double L1 = 1.7, L2 = 0.6;
  for (double a : {0.0, 0.3, 1.0, 2.5, -2.0, kPi}) {
    const Vec2 dir(std::cos(a), std::sin(a));
    const HalfAngleIK out = ik_halfangle(L1, L2, (L1 + L2) * dir);
    ASSERT_TRUE(out.reachable);
    EXPECT_EQ(out.elbow_up[1], 0.0);
    EXPECT_EQ(out.elbow_down[1], 0.0);
    EXPECT_NEAR(wrap(out.elbow_up[0] - a), 0.0, 1e-14);
    const HalfAngleIK in = ik_halfangle(L1, L2, (L1 - L2) * dir);
    ASSERT_TRUE(in.reachable);
    EXPECT_EQ(in.elbow_up[1], -kPi);
    EXPECT_EQ(in.elbow_down[1], kPi);
    EXPECT_NEAR(wrap(in.elbow_down[0] - a), 0.0, 1e-14);
  }
  // Longer second link: on the inner circle link 1 points away from the target.
  const HalfAngleIK rev = ik_halfangle(0.5, 2.0, Vec2(0.0, 1.5));
  ASSERT_TRUE(rev.reachable);
  EXPECT_EQ(rev.elbow_down[1], kPi);
  EXPECT_NEAR(wrap(rev.elbow_down[0] + kPi / 2), 0.0, 1e-14);
}

TEST(IKHalfAngle, TargetAtBaseWithEqualLinks) {
  for (double phi0 : {0.0, 0.7, kPi, -2.0}) {
    const Vec2 base(3.0, -1.0);
    const HalfAngleIK s = ik_halfangle(1.5, 1.5, base, base, phi0);
    ASSERT_TRUE(s.reachable);
    EXPECT_EQ(s.elbow_up[0], 0.0);
    EXPECT_EQ(s.elbow_down[0], 0.0);
    EXPECT_EQ(s.elbow_up[1], -kPi);
    EXPECT_EQ(s.elbow_down[1], kPi);
  }
}

TEST(IKHalfAngle, BranchesDistinctAndLabelled) {
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double L1 = 1.0, L2 = 0.8;
  for (int trial = 0; trial < 200; ++trial) {
    // Targets to the right of the base (x > 0), strictly inside the annulus.
    const double r = 0.25 + 1.5 * u(rng), a = (u(rng) - 0.5) * 0.9 * kPi;
    const Vec2 t(r * std::cos(a), r * std::sin(a));
    const HalfAngleIK s = ik_halfangle(L1, L2, t);
    ASSERT_TRUE(s.reachable);
    EXPECT_LT(s.elbow_up[1], 0.0);
    EXPECT_GT(s.elbow_down[1], 0.0);
    EXPECT_GT((s.elbow_up - s.elbow_down).norm(), 1e-6);
    // Elbow above the base-target line for elbow up (positive cross product).
    const Vec2 eu(L1 * std::cos(s.elbow_up[0]), L1 * std::sin(s.elbow_up[0]));
    const Vec2 ed(L1 * std::cos(s.elbow_down[0]), L1 * std::sin(s.elbow_down[0]));
    EXPECT_GT(t[0] * eu[1] - t[1] * eu[0], 0.0);
    EXPECT_LT(t[0] * ed[1] - t[1] * ed[0], 0.0);
  }
}

TEST(IKHalfAngle, MatchesTextbookFormulasWithStdAtan2) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> len(0.3, 3.0), u(0.0, 1.0), ang(-kPi, kPi);
  for (int trial = 0; trial < 500; ++trial) {
    const double L1 = len(rng), L2 = len(rng);
    const double lo = std::abs(L1 - L2), hi = L1 + L2;
    const double r = lo + (hi - lo) * (0.01 + 0.98 * u(rng)), a = ang(rng);
    const double x = r * std::cos(a), y = r * std::sin(a);
    // docs/models/p001.md formulas, computed directly.
    const double r2 = x * x + y * y;
    const double q2 = 2 * std::atan2(std::sqrt(hi * hi - r2), std::sqrt(r2 - lo * lo));
    const double psi = std::atan2(L2 * std::sin(q2), L1 + L2 * std::cos(q2));
    const double q1 = std::atan2(y, x) - psi;
    const HalfAngleIK s = ik_halfangle(L1, L2, Vec2(x, y));
    EXPECT_NEAR(s.elbow_down[1], q2, 1e-13);
    EXPECT_NEAR(wrap(s.elbow_down[0] - q1), 0.0, 1e-13);
    EXPECT_NEAR(s.elbow_up[1], -q2, 1e-13);
    EXPECT_NEAR(wrap(s.elbow_up[0] - (std::atan2(y, x) + psi)), 0.0, 1e-13);
  }
}

TEST(IKHalfAngle, UnreachableGivesNaN) {
  for (const Vec2& t : {Vec2(3.0, 0.1), Vec2(0.1, 0.2), Vec2(0.0, 0.0)}) {
    const HalfAngleIK s = ik_halfangle(1.5, 1.0, t);
    EXPECT_FALSE(s.reachable);
    EXPECT_TRUE(std::isnan(s.elbow_up[0]) && std::isnan(s.elbow_up[1]));
    EXPECT_TRUE(std::isnan(s.elbow_down[0]) && std::isnan(s.elbow_down[1]));
  }
  // Just outside the outer circle by far more than rounding.
  EXPECT_FALSE(ik_halfangle(1.0, 1.0, Vec2(2.0 + 1e-9, 0.0)).reachable);
  EXPECT_TRUE(ik_halfangle(1.0, 1.0, Vec2(2.0, 0.0)).reachable);
}

TEST(IKHalfAngle, BatchMatchesSingle) {
  std::mt19937_64 rng(24);
  std::uniform_real_distribution<double> p(-2.5, 2.5);
  const Vec2 base(0.3, -0.4);
  MatX T(300, 2);
  for (int i = 0; i < 300; ++i) T.row(i) = Vec2(p(rng), p(rng)).transpose();
  T.row(0) = (base + Vec2(2.0, 0.0)).transpose();  // outer boundary
  const HalfAngleBatch b = ik_halfangle_batch(1.2, 0.8, T, base, 0.9);
  ASSERT_EQ(b.elbow_up.rows(), 300);
  int reachable = 0;
  for (int i = 0; i < 300; ++i) {
    const HalfAngleIK s = ik_halfangle(1.2, 0.8, T.row(i).transpose(), base, 0.9);
    EXPECT_EQ(b.reachable[i], s.reachable);
    reachable += s.reachable;
    if (s.reachable) {
      EXPECT_EQ(b.elbow_up(i, 0), s.elbow_up[0]);
      EXPECT_EQ(b.elbow_up(i, 1), s.elbow_up[1]);
      EXPECT_EQ(b.elbow_down(i, 0), s.elbow_down[0]);
      EXPECT_EQ(b.elbow_down(i, 1), s.elbow_down[1]);
    } else {
      EXPECT_TRUE(std::isnan(b.elbow_up(i, 0)) && std::isnan(b.elbow_down(i, 1)));
    }
  }
  EXPECT_GT(reachable, 50);
  EXPECT_LT(reachable, 300);
  EXPECT_EQ(ik_halfangle_batch(1.0, 1.0, MatX(0, 2)).reachable.size(), 0);
}

TEST(IKHalfAngle, AgreesWithJacobianIK) {
  std::mt19937_64 rng(25);
  std::uniform_real_distribution<double> u(0.0, 1.0), ang(-kPi, kPi);
  const double L1 = 1.4, L2 = 0.9;
  const PlanarArm arm(vec({L1, L2}), Vec2(0.5, 0.5), 0.2);
  for (int trial = 0; trial < 100; ++trial) {
    const double r = 0.6 + 1.6 * u(rng), a = ang(rng);
    const Vec2 t = arm.base() + r * Vec2(std::cos(a), std::sin(a));
    const HalfAngleIK s = ik_halfangle(L1, L2, t, arm.base(), arm.base_angle());
    ASSERT_TRUE(s.reachable);
    // Started near one branch, the iterative solver lands on that branch.
    const Vec2 up0 = s.elbow_up + Vec2(0.2, 0.15), down0 = s.elbow_down - Vec2(0.15, 0.2);
    const IKResult ju = ik_jacobian(arm, t, up0);
    const IKResult jd = ik_jacobian(arm, t, down0);
    ASSERT_EQ(ju.status, IKStatus::converged);
    ASSERT_EQ(jd.status, IKStatus::converged);
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(wrap(ju.q[k] - s.elbow_up[k]), 0.0, 1e-8);
      EXPECT_NEAR(wrap(jd.q[k] - s.elbow_down[k]), 0.0, 1e-8);
    }
  }
}

TEST(IKHalfAngle, InvalidInput) {
  expect_invalid([] { ik_halfangle(0.0, 1.0, Vec2(1.0, 0.0)); }, "L1");
  expect_invalid([] { ik_halfangle(-1.0, 1.0, Vec2(1.0, 0.0)); }, "L1");
  expect_invalid([] { ik_halfangle(1.0, kNaN, Vec2(1.0, 0.0)); }, "L2");
  expect_invalid([] { ik_halfangle(1.0, 1.0, Vec2(kNaN, 0.0)); }, "target");
  expect_invalid([] { ik_halfangle(1.0, 1.0, Vec2(1.0, 0.0), Vec2(kInf, 0.0)); }, "base");
  expect_invalid([] { ik_halfangle(1.0, 1.0, Vec2(1.0, 0.0), Vec2::Zero(), kNaN); }, "base_angle");
  expect_invalid([] { ik_halfangle_batch(1.0, 1.0, MatX::Zero(3, 3)); }, "targets");
  MatX T = MatX::Zero(3, 2);
  T(2, 0) = kInf;
  expect_invalid([&] { ik_halfangle_batch(1.0, 1.0, T); }, "targets");
}

TEST(HalfAngle, OverflowingSizesAreArgumentErrors) {
  // Regression: an infinite (L1 + L2)^2 made the kernel index its arctangent
  // table with a NaN-derived integer.
  expect_invalid([] { ik_halfangle(1e308, 1.0, Vec2(1.0, 1.0)); }, "L1");
  expect_invalid([] { ik_halfangle(1.0, 1.0, Vec2(1.0, 1.0), Vec2(1e200, 0.0)); }, "base");
  expect_invalid([] { PlanarArm(vec({1e200, 1e200})); }, "lengths");
  const HalfAngleIK far = ik_halfangle(1.0, 1.0, Vec2(1e200, 1e200));
  EXPECT_FALSE(far.reachable);
  EXPECT_TRUE(std::isnan(far.elbow_up[0]));
}
