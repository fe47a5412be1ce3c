// PlanarArm: FK against hand-computed poses, Jacobian against central finite
// differences, batch/segments consistency, reach values, input validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "motionlab/kinematics.hpp"

#include "support.hpp"

using namespace motionlab;

using namespace motionlab_test;

TEST(PlanarArm, TwoLinkHandComputed) {
  const PlanarArm arm(vec({2.0, 1.0}));
  // Link 0 straight up, link 1 turned back to +x.
  const JointPoints p = arm.fk(vec({kPi / 2, -kPi / 2}));
  ASSERT_EQ(p.rows(), 3);
  EXPECT_NEAR(p(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(p(0, 1), 0.0, 1e-15);
  EXPECT_NEAR(p(1, 0), 0.0, 1e-15);
  EXPECT_NEAR(p(1, 1), 2.0, 1e-15);
  EXPECT_NEAR(p(2, 0), 1.0, 1e-15);
  EXPECT_NEAR(p(2, 1), 2.0, 1e-15);
  // docs/models/p001.md closed form x = L1 c1 + L2 c12, y = L1 s1 + L2 s12.
  const double q1 = 0.7, q2 = -1.9;
  const Vec2 ee = arm.end_effector(vec({q1, q2}));
  EXPECT_NEAR(ee[0], 2.0 * std::cos(q1) + std::cos(q1 + q2), 1e-14);
  EXPECT_NEAR(ee[1], 2.0 * std::sin(q1) + std::sin(q1 + q2), 1e-14);
}

TEST(PlanarArm, TwoLinkWithBaseOffset) {
  const PlanarArm arm(vec({60.0, 60.0}), Vec2(100.0, 0.0), 0.0);
  const JointPoints p = arm.fk(vec({0.0, 0.0}));
  EXPECT_DOUBLE_EQ(p(2, 0), 220.0);
  EXPECT_DOUBLE_EQ(p(2, 1), 0.0);
  const JointPoints r = arm.fk(vec({kPi / 2, kPi / 2}));  // up, then toward -x
  EXPECT_NEAR(r(1, 0), 100.0, 1e-12);
  EXPECT_NEAR(r(1, 1), 60.0, 1e-12);
  EXPECT_NEAR(r(2, 0), 40.0, 1e-12);
  EXPECT_NEAR(r(2, 1), 60.0, 1e-12);
}

TEST(PlanarArm, ThreeLinkMirroredBase) {
  // Base angle pi: the zero configuration points toward -x (docs/models/conventions.md mirrored arm).
  const PlanarArm arm(vec({1.0, 2.0, 3.0}), Vec2(1.0, 2.0), kPi);
  const JointPoints z = arm.fk(vec({0.0, 0.0, 0.0}));
  EXPECT_NEAR(z(3, 0), 1.0 - 6.0, 1e-14);
  EXPECT_NEAR(z(3, 1), 2.0, 1e-14);
  // Absolute link angles pi, 3pi/2, 2pi: directions -x, -y, +x.
  const JointPoints p = arm.fk(vec({0.0, kPi / 2, kPi / 2}));
  const double expect[4][2] = {{1.0, 2.0}, {0.0, 2.0}, {0.0, 0.0}, {3.0, 0.0}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(p(i, 0), expect[i][0], 1e-14) << "point " << i;
    EXPECT_NEAR(p(i, 1), expect[i][1], 1e-14) << "point " << i;
  }
  EXPECT_NEAR((arm.end_effector(vec({0.0, kPi / 2, kPi / 2})) - Vec2(3.0, 0.0)).norm(), 0.0, 1e-14);
}

TEST(PlanarArm, ReachAndInnerReach) {
  EXPECT_DOUBLE_EQ(PlanarArm(vec({3.0, 1.0})).reach(), 4.0);
  EXPECT_DOUBLE_EQ(PlanarArm(vec({3.0, 1.0})).inner_reach(), 2.0);
  EXPECT_DOUBLE_EQ(PlanarArm(vec({1.0, 1.0})).inner_reach(), 0.0);
  EXPECT_DOUBLE_EQ(PlanarArm(vec({1.0, 2.0, 4.0})).inner_reach(), 1.0);
  EXPECT_DOUBLE_EQ(PlanarArm(vec({1.0, 2.0, 2.5})).inner_reach(), 0.0);
  EXPECT_DOUBLE_EQ(PlanarArm(vec({5.0})).inner_reach(), 5.0);
}

TEST(PlanarArm, LinkLengthsArePreserved) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const PlanarArm arm = random_arm(rng, 1 + trial % 8);
    const JointPoints p = arm.fk(random_q(rng, arm.n()));
    EXPECT_NEAR((p.row(0).transpose() - arm.base()).norm(), 0.0, 1e-15);
    for (Eigen::Index i = 0; i < arm.n(); ++i)
      EXPECT_NEAR((p.row(i + 1) - p.row(i)).norm(), arm.lengths()[i], 1e-12);
  }
}

TEST(PlanarArm, JacobianMatchesCentralDifferences) {
  std::mt19937_64 rng(12);
  const double h = 1e-6;
  for (int trial = 0; trial < 100; ++trial) {
    const PlanarArm arm = random_arm(rng, 1 + trial % 9);
    const VecX q = random_q(rng, arm.n());
    const Jacobian J = arm.jacobian(q);
    ASSERT_EQ(J.rows(), 2);
    ASSERT_EQ(J.cols(), arm.n());
    for (Eigen::Index i = 0; i < arm.n(); ++i) {
      VecX qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Vec2 fd = (arm.end_effector(qp) - arm.end_effector(qm)) / (2 * h);
      EXPECT_NEAR((J.col(i) - fd).norm(), 0.0, 1e-7 * (1.0 + arm.reach())) << "column " << i;
    }
  }
}

TEST(PlanarArm, TwoLinkJacobianClosedForm) {
  const double L1 = 1.3, L2 = 0.8, q1 = 0.4, q2 = 1.1;
  const Jacobian J = PlanarArm(vec({L1, L2})).jacobian(vec({q1, q2}));
  const double s1 = std::sin(q1), c1 = std::cos(q1), s12 = std::sin(q1 + q2), c12 = std::cos(q1 + q2);
  EXPECT_NEAR(J(0, 0), -L1 * s1 - L2 * s12, 1e-14);
  EXPECT_NEAR(J(0, 1), -L2 * s12, 1e-14);
  EXPECT_NEAR(J(1, 0), L1 * c1 + L2 * c12, 1e-14);
  EXPECT_NEAR(J(1, 1), L2 * c12, 1e-14);
}

TEST(PlanarArm, BatchMatchesSingleAndLayout) {
  std::mt19937_64 rng(13);
  const PlanarArm arm = random_arm(rng, 4);
  const Eigen::Index m = 17, n = arm.n();
  MatX Q(m, n);
  for (Eigen::Index i = 0; i < m; ++i) Q.row(i) = random_q(rng, n).transpose();
  const MatX B = arm.fk_batch(Q);
  ASSERT_EQ(B.rows(), m);
  ASSERT_EQ(B.cols(), 2 * (n + 1));
  for (Eigen::Index i = 0; i < m; ++i) {
    const JointPoints p = arm.fk(Q.row(i).transpose());
    for (Eigen::Index j = 0; j <= n; ++j) {
      EXPECT_EQ(B(i, j), p(j, 0));
      EXPECT_EQ(B(i, n + 1 + j), p(j, 1));
    }
  }
  EXPECT_EQ(arm.fk_batch(MatX(0, n)).rows(), 0);
}

TEST(PlanarArm, IntoVersionsMatch) {
  std::mt19937_64 rng(14);
  const PlanarArm arm = random_arm(rng, 5);
  const VecX q = random_q(rng, 5);
  JointPoints p(6, 2);
  arm.fk_into(q, p);
  EXPECT_EQ((p - arm.fk(q)).norm(), 0.0);
  Jacobian J(2, 5);
  Vec2 ee;
  arm.jacobian_into(q, J, &ee);
  EXPECT_EQ((J - arm.jacobian(q)).norm(), 0.0);
  EXPECT_EQ((ee - arm.end_effector(q)).norm(), 0.0);
  std::vector<Segment> segs;
  arm.segments_into(q, segs);
  ASSERT_EQ(segs.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ((segs[i].a - p.row(i).transpose()).norm(), 0.0);
    EXPECT_EQ((segs[i].b - p.row(i + 1).transpose()).norm(), 0.0);
  }
  EXPECT_EQ(arm.segments(q).size(), 5u);
  JointPoints wrong_p(5, 2);
  Jacobian wrong_J(2, 4);
  EXPECT_THROW(arm.fk_into(q, wrong_p), std::invalid_argument);
  EXPECT_THROW(arm.jacobian_into(q, wrong_J), std::invalid_argument);
  MatX out(3, 12);
  EXPECT_THROW(arm.fk_batch_into(MatX::Zero(4, 5), out), std::invalid_argument);
}

TEST(PlanarArm, InvalidInput) {
  expect_invalid([] { PlanarArm(VecX(0)); }, "lengths");
  expect_invalid([] { PlanarArm(vec({1.0, -1.0})); }, "lengths");
  expect_invalid([] { PlanarArm(vec({1.0, 0.0})); }, "lengths");
  expect_invalid([] { PlanarArm(vec({1.0, kNaN})); }, "lengths");
  expect_invalid([] { PlanarArm(vec({1.0, kInf})); }, "lengths");
  expect_invalid([] { PlanarArm(vec({1.0}), Vec2(kNaN, 0.0)); }, "base");
  expect_invalid([] { PlanarArm(vec({1.0}), Vec2::Zero(), kInf); }, "base_angle");
  const PlanarArm arm(vec({1.0, 1.0}));
  expect_invalid([&] { arm.fk(vec({1.0})); }, "q");
  expect_invalid([&] { arm.fk(vec({1.0, kNaN})); }, "q");
  expect_invalid([&] { arm.jacobian(vec({1.0, 2.0, 3.0})); }, "q");
  expect_invalid([&] { arm.end_effector(vec({kInf, 0.0})); }, "q");
  expect_invalid([&] { arm.segments(vec({0.0})); }, "q");
  expect_invalid([&] { arm.fk_batch(MatX::Zero(3, 3)); }, "Q");
  MatX Q = MatX::Zero(3, 2);
  Q(1, 1) = kNaN;
  expect_invalid([&] { arm.fk_batch(Q); }, "Q");
}
