// Line-obstacle field: closed-form values of the piecewise Po, continuity at
// r and zero beyond s, the slope, the gradient of P against central
// differences, the paper's vector form, grid == pointwise, validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "motionlab/line_field.hpp"
#include "support.hpp"

using namespace motionlab;
using motionlab_test::contains;
using motionlab_test::error_of;
using motionlab_test::starts_with;

namespace {

const LineFieldParams kP{2.0, 0.3, 2.0, 10.0};


MatX one_segment(double x0, double y0, double x1, double y1) {
  MatX s(1, 4);
  s << x0, y0, x1, y1;
  return s;
}

}  // namespace

TEST(LineField, PiecewiseClosedForm) {
  // beta (s - DO) in the influence zone, beta (s - r) + m (r - DO) in contact.
  EXPECT_DOUBLE_EQ(line_obstacle_potential(0.0, kP), 2.0 * 1.7 + 10.0 * 0.3);
  EXPECT_DOUBLE_EQ(line_obstacle_potential(0.1, kP), 2.0 * 1.7 + 10.0 * 0.2);
  EXPECT_DOUBLE_EQ(line_obstacle_potential(1.0, kP), 2.0);
  EXPECT_DOUBLE_EQ(line_obstacle_potential(2.0, kP), 0.0);
  EXPECT_DOUBLE_EQ(line_obstacle_potential(5.0, kP), 0.0);
  EXPECT_DOUBLE_EQ(line_obstacle_contact_value(kP), 6.4);
}

TEST(LineField, ContinuousAtRAndZeroBeyondS) {
  const double eps = 1e-9;
  for (const LineFieldParams& p : {kP, LineFieldParams{0.5, 0.1, 4.0, 40.0}, LineFieldParams{3.0, 2.9, 1.0, 1.5}}) {
    EXPECT_NEAR(line_obstacle_potential(p.r - eps, p), line_obstacle_potential(p.r + eps, p), 1e-6);
    EXPECT_NEAR(line_obstacle_potential(p.r, p), p.beta * (p.s - p.r), 1e-15);
    // Continuous at s too, and exactly zero from s on.
    EXPECT_NEAR(line_obstacle_potential(p.s - eps, p), 0.0, 1e-6);
    EXPECT_EQ(line_obstacle_potential(p.s, p), 0.0);
    EXPECT_EQ(line_obstacle_potential(p.s * 1.5 + 1.0, p), 0.0);
    // Monotone decreasing in DO.
    double prev = line_obstacle_potential(0.0, p);
    for (int i = 1; i <= 400; ++i) {
      const double v = line_obstacle_potential(p.s * i / 300.0, p);
      EXPECT_LE(v, prev);
      prev = v;
    }
  }
}

TEST(LineField, SlopeMatchesFiniteDifferences) {
  const double h = 1e-6;
  for (double d : {0.05, 0.2, 0.5, 1.3, 1.9, 2.5}) {
    const double fd = (line_obstacle_potential(d + h, kP) - line_obstacle_potential(d - h, kP)) / (2 * h);
    EXPECT_NEAR(line_obstacle_slope(d, kP), fd, 1e-6) << d;
  }
}

TEST(LineField, FieldValuesMatchGeometry) {
  // Segment on the y axis from (0, 0) to (0, 4); goal at (3, 0).
  const LineObstacleField f(one_segment(0, 0, 0, 4), Vec2(3, 0), kP);
  EXPECT_DOUBLE_EQ(f.repulsive(Vec2(1, 2)), 2.0);          // DO = 1
  EXPECT_DOUBLE_EQ(f.repulsive(Vec2(0.1, 2)), 3.4 + 2.0);  // DO = 0.1
  EXPECT_DOUBLE_EQ(f.repulsive(Vec2(0, 5)), 2.0);          // beyond the end: DO = 1 to (0, 4)
  EXPECT_DOUBLE_EQ(f.repulsive(Vec2(2.5, 2)), 0.0);
  EXPECT_DOUBLE_EQ(f.attractive(Vec2(3, 4)), 4.0);
  EXPECT_DOUBLE_EQ(f.potential(Vec2(1, 2)), std::sqrt(8.0) + 2.0);
  // Two segments add up.
  MatX two(2, 4);
  two << 0, 0, 0, 4, 2, 0, 2, 4;
  const LineObstacleField g(two, Vec2(9, 9), kP);
  EXPECT_DOUBLE_EQ(g.repulsive(Vec2(1, 2)), 4.0);
  EXPECT_EQ(g.num_segments(), 2);
  EXPECT_EQ(g.segments_matrix(), two);
}

TEST(LineField, RepulsiveVectorIsPoAlongTheAwayDirection) {
  MatX two(2, 4);
  two << 0, 0, 0, 4, 3, -1, 5, 1;
  const LineObstacleField f(two, Vec2(9, 9), kP);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-2, 6);
  int checked = 0;
  for (int k = 0; k < 400 && checked < 200; ++k) {
    const Vec2 x(u(rng), u(rng));
    Vec2 expect = Vec2::Zero();
    bool too_close = false;  // the sampled direction is unreliable right at a segment
    for (const Segment& s : f.segments()) {
      // Independent construction: nearest point by dense sampling of the segment.
      double best = 1e300;
      Vec2 c;
      for (int i = 0; i <= 20000; ++i) {
        const Vec2 p = s.point(i / 20000.0);
        if ((x - p).norm() < best) {
          best = (x - p).norm();
          c = p;
        }
      }
      too_close = too_close || best < 0.5;
      expect += line_obstacle_potential(best, kP) * (x - c) / best;
    }
    if (too_close) continue;
    ++checked;
    const Vec2 v = f.repulsive_vector(x);
    EXPECT_NEAR(v.x(), expect.x(), 2e-3);
    EXPECT_NEAR(v.y(), expect.y(), 2e-3);
  }
  EXPECT_GE(checked, 100);
}

TEST(LineField, GradientMatchesFiniteDifferences) {
  MatX segs(3, 4);
  segs << 3, 7, 7, 3, 1, 1, 2, 1, 8, 2, 8, 5;
  const LineObstacleField f(segs, Vec2(10, 10), kP);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 12.0);
  const double h = 1e-6;
  int checked = 0;
  for (int k = 0; k < 2000 && checked < 500; ++k) {
    const Vec2 x(u(rng), u(rng));
    // Skip points near the kinks (DO = 0, r, s) and the goal, where P is not differentiable.
    bool near_kink = (x - f.goal()).norm() < 1e-3;
    for (const Segment& s : f.segments()) {
      const double d = point_segment_distance(x, s.a, s.b).distance;
      near_kink = near_kink || d < 1e-3 || std::abs(d - kP.r) < 1e-3 || std::abs(d - kP.s) < 1e-3;
    }
    if (near_kink) continue;
    ++checked;
    for (FieldPart part : {FieldPart::total, FieldPart::attractive, FieldPart::repulsive}) {
      const Vec2 g = f.gradient(x, part);
      for (int c = 0; c < 2; ++c) {
        Vec2 a = x, b = x;
        a[c] += h;
        b[c] -= h;
        const double fd = (f.potential(a, part) - f.potential(b, part)) / (2 * h);
        EXPECT_NEAR(g[c], fd, 1e-5) << "x = (" << x.x() << ", " << x.y() << ")";
      }
    }
  }
  EXPECT_GE(checked, 400);
  // At the goal, without obstacles nearby, the gradient is zero.
  EXPECT_EQ(f.gradient(Vec2(10, 10)), Vec2::Zero());
}

TEST(LineField, BatchAndGridEqualPointwise) {
  MatX segs(2, 4);
  segs << 3, 7, 7, 3, 1, 1, 2, 1;
  const LineObstacleField f(segs, Vec2(10, 10), kP);
  VecX xs = VecX::LinSpaced(37, 0.0, 12.0), ys = VecX::LinSpaced(23, -1.0, 12.0);
  for (FieldPart part : {FieldPart::total, FieldPart::attractive, FieldPart::repulsive}) {
    const MatX G = f.grid(xs, ys, part);
    ASSERT_EQ(G.rows(), ys.size());
    ASSERT_EQ(G.cols(), xs.size());
    std::vector<double> row_major(static_cast<size_t>(xs.size() * ys.size()));
    f.grid(xs.data(), xs.size(), ys.data(), ys.size(), row_major.data(), true, part);
    for (Eigen::Index i = 0; i < ys.size(); ++i)
      for (Eigen::Index j = 0; j < xs.size(); ++j) {
        const double v = f.potential(Vec2(xs[j], ys[i]), part);
        EXPECT_EQ(G(i, j), v);
        EXPECT_EQ(row_major[static_cast<size_t>(i * xs.size() + j)], v);
      }
  }
  MatX P(50, 2);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 12.0);
  for (Eigen::Index i = 0; i < P.rows(); ++i) P.row(i) << u(rng), u(rng);
  const VecX v = f.potential_batch(P);
  const MatX g = f.gradient_batch(P);
  const MatX w = f.repulsive_vector_batch(P);
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const Vec2 x = P.row(i).transpose();
    EXPECT_EQ(v[i], f.potential(x));
    EXPECT_EQ(Vec2(g.row(i).transpose()), f.gradient(x));
    EXPECT_EQ(Vec2(w.row(i).transpose()), f.repulsive_vector(x));
  }
}

TEST(LineField, SegmentListConstructorMatchesMatrix) {
  const std::vector<Segment> segs = {Segment(Vec2(3, 7), Vec2(7, 3))};
  const LineObstacleField a(segs, Vec2(10, 10), kP), b(one_segment(3, 7, 7, 3), Vec2(10, 10), kP);
  EXPECT_EQ(a.potential(Vec2(4.2, 5.1)), b.potential(Vec2(4.2, 5.1)));
  const LineObstacleField none(MatX(0, 4), Vec2(1, 1), kP);
  EXPECT_EQ(none.repulsive(Vec2(1, 1)), 0.0);
  EXPECT_DOUBLE_EQ(none.potential(Vec2(4, 5)), 5.0);
}

TEST(LineField, Validation) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const MatX seg = one_segment(0, 0, 1, 1);
  EXPECT_TRUE(starts_with(error_of([&] { validate(LineFieldParams{1.0, 1.0, 2.0, 10.0}); }), "r:"));
  EXPECT_TRUE(starts_with(error_of([&] { validate(LineFieldParams{1.0, 2.0, 2.0, 10.0}); }), "r:"));
  EXPECT_TRUE(starts_with(error_of([&] { validate(LineFieldParams{1.0, -0.1, 2.0, 10.0}); }), "r:"));
  EXPECT_TRUE(starts_with(error_of([&] { validate(LineFieldParams{nan, 0.1, 2.0, 10.0}); }), "s:"));
  EXPECT_TRUE(starts_with(error_of([&] { validate(LineFieldParams{-1.0, 0.1, 2.0, 10.0}); }), "s:"));
  EXPECT_TRUE(starts_with(error_of([&] { validate(LineFieldParams{1.0, 0.1, 0.0, 10.0}); }), "beta:"));
  EXPECT_TRUE(starts_with(error_of([&] { validate(LineFieldParams{1.0, 0.1, 2.0, 2.0}); }), "m:"));
  EXPECT_TRUE(starts_with(error_of([&] { validate(LineFieldParams{1.0, 0.1, 2.0, nan}); }), "m:"));
  EXPECT_TRUE(starts_with(error_of([&] { LineObstacleField(seg, Vec2(nan, 0), kP); }), "goal:"));
  EXPECT_TRUE(starts_with(error_of([&] { LineObstacleField(MatX::Zero(2, 3), Vec2(0, 0), kP); }), "segments:"));
  MatX bad = seg;
  bad(0, 2) = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(starts_with(error_of([&] { LineObstacleField(bad, Vec2(0, 0), kP); }), "segments:"));
  EXPECT_TRUE(starts_with(error_of([&] {
                            LineObstacleField({Segment(Vec2(nan, 0), Vec2(1, 1))}, Vec2(0, 0), kP);
                          }),
                          "segments:"));
  EXPECT_TRUE(starts_with(error_of([&] { LineObstacleField(seg, Vec2(0, 0), LineFieldParams{1, 2, 2, 10}); }), "r:"));
  const LineObstacleField f(seg, Vec2(3, 3), kP);
  EXPECT_TRUE(starts_with(error_of([&] { f.potential(Vec2(nan, 0)); }), "x:"));
  EXPECT_TRUE(starts_with(error_of([&] { f.gradient(Vec2(0, nan)); }), "x:"));
  EXPECT_TRUE(starts_with(error_of([&] { f.potential_batch(MatX::Zero(3, 3)); }), "P:"));
  MatX P = MatX::Zero(2, 2);
  P(1, 1) = nan;
  EXPECT_TRUE(starts_with(error_of([&] { f.gradient_batch(P); }), "P:"));
  EXPECT_TRUE(starts_with(error_of([&] { f.grid(VecX(0), VecX::Zero(2)); }), "xs:"));
  EXPECT_TRUE(starts_with(error_of([&] { f.grid(VecX::Zero(2), VecX::Constant(2, nan)); }), "ys:"));
}

TEST(LineField, OptionTableRulesAndTheFrontEndsGoalRule) {
  // the table's rules name the option the user must change
  LineFieldParams p;
  line_field_option_table().set(p, "r", OptionValue{2.5});  // in range (> 0), but not below s = 2
  EXPECT_TRUE(starts_with(error_of([&] { validate(p); }), "r: must be smaller than s"));
  // a goal on the second segment (its midpoint) is refused by the front ends' rule
  MatX seg(2, 4);
  seg << 0, 0, 0, 1, 2, 0, 4, 0;
  EXPECT_EQ(error_of([&] { require_goal_off_segments(LineObstacleField(seg, Vec2(3, 0))); }),
            "goal: lies on obstacle segment 1");
  EXPECT_EQ(error_of([&] { require_goal_off_segments(LineObstacleField(seg, Vec2(3, 0.5))); }), "<no error>");
}
