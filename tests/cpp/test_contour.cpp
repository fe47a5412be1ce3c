// Marching squares against closed forms: circles of a paraboloid and a cone,
// straight lines of a plane, the two saddle resolutions, skipped cells.
#include <gtest/gtest.h>

#include <cmath>

#include "motionlab/contour.hpp"
#include "support.hpp"

using motionlab::contour_lines;
using motionlab::ContourLine;
using motionlab::MatX;
using motionlab::VecX;
using motionlab_test::expect_invalid;

namespace {

template <class F>
MatX sample(const VecX& xs, const VecX& ys, F f) {
  MatX Z(ys.size(), xs.size());
  for (Eigen::Index i = 0; i < ys.size(); ++i)
    for (Eigen::Index j = 0; j < xs.size(); ++j) Z(i, j) = f(xs[j], ys[i]);
  return Z;
}

bool is_closed(const ContourLine& l) {
  return l.rows() > 2 && (l.row(0) - l.row(l.rows() - 1)).norm() == 0.0;
}

double shoelace(const ContourLine& l) {
  double a = 0;
  for (Eigen::Index k = 0; k + 1 < l.rows(); ++k) a += l(k, 0) * l(k + 1, 1) - l(k + 1, 0) * l(k, 1);
  return 0.5 * std::abs(a);
}

}  // namespace

TEST(Contour, ParaboloidLevelIsClosedCircle) {
  const VecX xs = VecX::LinSpaced(81, -2, 2), ys = VecX::LinSpaced(81, -2, 2);
  const double h = 0.05, r = 1.5;
  const MatX Z = sample(xs, ys, [](double x, double y) { return x * x + y * y; });
  const auto lines = contour_lines(xs, ys, Z, r * r);
  ASSERT_EQ(lines.size(), 1u);
  const ContourLine& c = lines[0];
  EXPECT_TRUE(is_closed(c));
  // One crossing per grid edge cut by the circle: roughly 4 * 2r / h of them.
  EXPECT_GT(c.rows(), 4 * 2 * r / h * 0.9);
  // Linear interpolation of x^2 on an edge of length h misplaces the crossing
  // by at most h^2 / (8 r) (value error h^2/4 over slope 2r).
  for (Eigen::Index k = 0; k < c.rows(); ++k)
    EXPECT_NEAR(c.row(k).norm(), r, h * h / (8 * r) + 1e-12) << "point " << k;
  EXPECT_NEAR(shoelace(c), M_PI * r * r, 0.01 * M_PI * r * r);
}

TEST(Contour, ConeLevelsAreConcentricCircles) {
  const VecX xs = VecX::LinSpaced(101, -1, 1), ys = VecX::LinSpaced(61, -0.6, 0.6);
  const MatX Z = sample(xs, ys, [](double x, double y) { return std::hypot(x, y); });
  for (double r : {0.2, 0.45}) {
    const auto lines = contour_lines(xs, ys, Z, r);
    ASSERT_EQ(lines.size(), 1u) << r;
    EXPECT_TRUE(is_closed(lines[0]));
    for (Eigen::Index k = 0; k < lines[0].rows(); ++k)
      EXPECT_NEAR(lines[0].row(k).norm(), r, 1.5e-3) << r;
  }
  // r = 0.8 leaves the grid through its top and bottom: two open arcs.
  const auto arcs = contour_lines(xs, ys, Z, 0.8);
  ASSERT_EQ(arcs.size(), 2u);
  for (const auto& a : arcs) {
    EXPECT_FALSE(is_closed(a));
    EXPECT_NEAR(std::abs(a(0, 1)), 0.6, 1e-12);  // both ends on the y boundary
    EXPECT_NEAR(std::abs(a(a.rows() - 1, 1)), 0.6, 1e-12);
  }
}

TEST(Contour, PlaneGivesExactStraightLine) {
  const VecX xs = VecX::LinSpaced(11, 0, 1), ys = VecX::LinSpaced(7, 0, 2);
  const MatX Z = sample(xs, ys, [](double x, double y) { return 2 * x - y + 0.3; });
  const auto lines = contour_lines(xs, ys, Z, 0.5);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_FALSE(is_closed(lines[0]));
  for (Eigen::Index k = 0; k < lines[0].rows(); ++k)
    EXPECT_NEAR(2 * lines[0](k, 0) - lines[0](k, 1) + 0.3, 0.5, 1e-12);
}

TEST(Contour, SaddleResolvedByCentreAverage) {
  VecX xs(2), ys(2);
  xs << 0, 1;
  ys << 0, 1;
  MatX Z(2, 2);
  Z << 1, 0,  // y = 0: (0,0) high, (1,0) low
      0, 1;   // y = 1: (0,1) low, (1,1) high ; centre average 0.5
  auto has_segment = [](const std::vector<ContourLine>& ls, Eigen::Vector2d a, Eigen::Vector2d b) {
    for (const auto& l : ls) {
      if (l.rows() != 2) continue;
      const Eigen::Vector2d p = l.row(0).transpose(), q = l.row(1).transpose();
      if (((p - a).norm() < 1e-12 && (q - b).norm() < 1e-12) ||
          ((p - b).norm() < 1e-12 && (q - a).norm() < 1e-12))
        return true;
    }
    return false;
  };
  // Level 0.4 < centre: the high corners connect, the lines cut off the low corners.
  auto low = contour_lines(xs, ys, Z, 0.4);
  ASSERT_EQ(low.size(), 2u);
  EXPECT_TRUE(has_segment(low, {0.6, 0.0}, {1.0, 0.4}));
  EXPECT_TRUE(has_segment(low, {0.4, 1.0}, {0.0, 0.6}));
  // Level 0.6 > centre: the lines cut off the high corners instead.
  auto high = contour_lines(xs, ys, Z, 0.6);
  ASSERT_EQ(high.size(), 2u);
  EXPECT_TRUE(has_segment(high, {0.4, 0.0}, {0.0, 0.4}));
  EXPECT_TRUE(has_segment(high, {0.6, 1.0}, {1.0, 0.6}));
}

TEST(Contour, LevelOutsideRangeIsEmpty) {
  const VecX xs = VecX::LinSpaced(20, -1, 1), ys = VecX::LinSpaced(15, -1, 1);
  const MatX Z = sample(xs, ys, [](double x, double y) { return x * x + y * y; });
  EXPECT_TRUE(contour_lines(xs, ys, Z, 5.0).empty());
  EXPECT_TRUE(contour_lines(xs, ys, Z, -0.1).empty());
}

TEST(Contour, NonFiniteCellsAreSkipped) {
  const VecX xs = VecX::LinSpaced(41, -2, 2), ys = VecX::LinSpaced(41, -2, 2);
  MatX Z = sample(xs, ys, [](double x, double y) { return x * x + y * y; });
  // A hole on the ring of radius 1: node (x = 1, y = 0) is index (20, 30).
  for (double bad : {std::nan(""), double(INFINITY)}) {
    MatX Zb = Z;
    Zb(20, 30) = bad;
    const auto lines = contour_lines(xs, ys, Zb, 1.0);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_FALSE(is_closed(lines[0])) << "the hole must break the loop";
    for (Eigen::Index k = 0; k < lines[0].rows(); ++k) {
      const double dx = std::abs(lines[0](k, 0) - 1.0), dy = std::abs(lines[0](k, 1));
      EXPECT_GE(std::max(dx, dy), 0.1 - 1e-12) << "no point inside the four skipped cells";
      EXPECT_NEAR(lines[0].row(k).norm(), 1.0, 0.1 * 0.1 / 8 + 1e-12);
    }
  }
}

TEST(Contour, RejectsBadInput) {
  const VecX xs = VecX::LinSpaced(5, 0, 1), ys = VecX::LinSpaced(4, 0, 1);
  const MatX Z = MatX::Zero(4, 5);
  VecX bad = xs;
  bad[2] = bad[1];
  expect_invalid([&] { contour_lines(bad, ys, Z, 0.0); }, "xs");
  VecX nan_y = ys;
  nan_y[0] = std::nan("");
  expect_invalid([&] { contour_lines(xs, nan_y, Z, 0.0); }, "ys");
  expect_invalid([&] { contour_lines(xs, ys, MatX::Zero(5, 4), 0.0); }, "Z");
  expect_invalid([&] { contour_lines(xs, ys, Z, std::nan("")); }, "level");
  expect_invalid([&] { contour_lines(VecX::Zero(1), ys, MatX::Zero(4, 1), 0.0); }, "xs");
}
