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

namespace {

// Every level's lines from the one-pass form must be exactly those of the
// single-level form: same count, same order, same points bit for bit.
void expect_same_as_single(const VecX& xs, const VecX& ys, const MatX& Z, const std::vector<double>& levels) {
  const auto multi = motionlab::contour_lines(xs, ys, Z, levels);
  ASSERT_EQ(multi.size(), levels.size());
  for (size_t k = 0; k < levels.size(); ++k) {
    SCOPED_TRACE("level " + std::to_string(levels[k]));
    const auto single = contour_lines(xs, ys, Z, levels[k]);
    ASSERT_EQ(multi[k].size(), single.size());
    for (size_t n = 0; n < single.size(); ++n) {
      ASSERT_EQ(multi[k][n].rows(), single[n].rows());
      EXPECT_TRUE((multi[k][n].array() == single[n].array()).all()) << "line " << n;
    }
  }
}

}  // namespace

TEST(ContourLevels, WavyFieldWithSaddlesMatchesSingleLevels) {
  // Non-uniform grid; cos/sin products have saddles between their bumps.
  VecX xs(37), ys(29);
  for (Eigen::Index j = 0; j < xs.size(); ++j) xs[j] = -2.0 + 4.0 * std::pow(j / 36.0, 1.3);
  for (Eigen::Index i = 0; i < ys.size(); ++i) ys[i] = -1.5 + 3.0 * i / 28.0 + 0.01 * std::sin(double(i));
  const MatX Z = sample(xs, ys, [](double x, double y) { return std::sin(3 * x) * std::cos(2 * y) + 0.1 * x; });
  std::vector<double> levels;
  for (int k = 0; k < 30; ++k) levels.push_back(-1.2 + 2.4 * k / 29.0);
  expect_same_as_single(xs, ys, Z, levels);
  // Each level's count of lines is non-trivial somewhere (the test is not vacuous).
  size_t total = 0;
  for (const auto& l : motionlab::contour_lines(xs, ys, Z, levels)) total += l.size();
  EXPECT_GT(total, 30u);
}

TEST(ContourLevels, LevelsOnSampleValuesUnsortedRepeatedAndOutOfRange) {
  // Integer samples with levels exactly on them: the cell selection must
  // treat level == min corner (not crossed) and level == max corner
  // (crossed) as the single-level marching squares does.
  const VecX xs = VecX::LinSpaced(12, 0, 11), ys = VecX::LinSpaced(9, 0, 8);
  const MatX Z = sample(xs, ys, [](double x, double y) { return std::fmod(3 * x + 5 * y, 7.0); });
  expect_same_as_single(xs, ys, Z, {3.0, 0.0, 6.0, 3.0, -1.0, 2.5, 7.0, 1.0, 3.0, 100.0});
  EXPECT_TRUE(motionlab::contour_lines(xs, ys, Z, std::vector<double>{-1.0})[0].empty());
  EXPECT_TRUE(motionlab::contour_lines(xs, ys, Z, std::vector<double>{0.0})[0].empty());  // the minimum
}

TEST(ContourLevels, HolesAndClosedCirclesMatchSingleLevels) {
  const VecX xs = VecX::LinSpaced(41, -2, 2), ys = VecX::LinSpaced(41, -2, 2);
  MatX Z = sample(xs, ys, [](double x, double y) { return x * x + y * y; });
  Z(20, 30) = std::nan("");
  Z(5, 5) = INFINITY;
  expect_same_as_single(xs, ys, Z, {0.25, 1.0, 2.0, 4.0, 7.5});
  const auto multi = motionlab::contour_lines(xs, ys, Z, std::vector<double>{0.25, 1.0});
  ASSERT_EQ(multi[0].size(), 1u);
  EXPECT_TRUE(is_closed(multi[0][0]));   // r = 0.5 avoids both holes
  ASSERT_EQ(multi[1].size(), 1u);
  EXPECT_FALSE(is_closed(multi[1][0]));  // r = 1 runs through the NaN node
}

TEST(ContourLevels, RejectsBadInput) {
  const VecX xs = VecX::LinSpaced(5, 0, 1), ys = VecX::LinSpaced(4, 0, 1);
  const MatX Z = MatX::Zero(4, 5);
  using V = std::vector<double>;
  expect_invalid([&] { motionlab::contour_lines(xs, ys, Z, V{}); }, "levels");
  expect_invalid([&] { motionlab::contour_lines(xs, ys, Z, V{0.1, std::nan("")}); }, "levels");
  expect_invalid([&] { motionlab::contour_lines(xs, ys, MatX::Zero(5, 4), V{0.1}); }, "Z");
  expect_invalid([&] { motionlab::contour_lines(xs.reverse().eval(), ys, Z, V{0.1}); }, "xs");
}
