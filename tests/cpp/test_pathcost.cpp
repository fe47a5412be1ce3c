// Via-point path cost: hand-computed length, clearance penalty and
// collision count on tiny maps, batch == single, a wall crossing pays the
// collision term, bounds and path layout, the Objective interface, and
// validation. Paths the exact traversal calls collision-free are
// collision-free under dense sampling of the inflated map.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <random>
#include <string>

#include "motionlab/pathcost.hpp"
#include "alloc_counter.hpp"
#include "support.hpp"

using namespace motionlab;
using motionlab_test::contains;
using motionlab_test::error_of;
using motionlab_test::starts_with;


namespace {


// The checkout's data folder, found from this file's path (tests/cpp/...).
std::string data_path(const std::string& rel) {
  std::string f = __FILE__;
  return f.substr(0, f.rfind("/tests/cpp/")) + "/data/" + rel;
}

}  // namespace

TEST(PathCost, HandComputedTermsOnATinyMap) {
  // 10 x 4 cells of 1 m; one blocked cell at (row 3, col 3).
  GridMap m(10, 4, 1.0);
  m.set_state(3, 3, CellState::occupied);
  // Path along row 0: (0.5, 0.5) -> (3.5, 0.5) -> (6.5, 0.5); 3 + 3 steps + goal = 7
  // samples at the centres of cells (0, 0..6).
  const ViaPointCost c(m, Vec2(0.5, 0.5), Vec2(6.5, 0.5), 1, /*r_o=*/3.5, /*gamma=*/2.0, /*c_coll=*/1000.0,
                       /*inflate=*/0.0);
  VecX x(2);
  x << 3.5, 0.5;
  const PathCostTerms t = c.terms(x);
  EXPECT_EQ(t.samples, 7);
  EXPECT_DOUBLE_EQ(t.length, 6.0);
  EXPECT_EQ(t.collisions, 0);
  // Clearance of cell (0, col) = sqrt(9 + (col - 3)^2): only cols 3 (3.0) and
  // 2, 4 (sqrt(10) = 3.1623) are within r_o = 3.5.
  const double pen = (3.5 - 3.0) + 2 * (3.5 - std::sqrt(10.0));
  EXPECT_NEAR(t.clearance, pen, 1e-12);
  EXPECT_NEAR(t.cost, 6.0 + 2.0 * pen, 1e-12);
  EXPECT_NEAR(c.evaluate_one(x), t.cost, 0.0);
  // Through the blocked cell: (0.5, 3.5) -> (3.5, 3.5) -> (6.5, 3.5) samples
  // cells (3, 0..6); cell (3, 3) collides, with clearance |col - 3|.
  const ViaPointCost top(m, Vec2(0.5, 3.5), Vec2(6.5, 3.5), 1, 1.5, 1.0, 1000.0, 0.0);
  x << 3.5, 3.5;
  const PathCostTerms u = top.terms(x);
  EXPECT_EQ(u.collisions, 1);
  EXPECT_NEAR(u.clearance, 1.5 + 2 * 0.5, 1e-12);  // d = 0, 1, 1
  EXPECT_NEAR(u.cost, 6.0 + 2.5 + 1000.0, 1e-12);
  // Inflated by 1 m the neighbours (3, 2) and (3, 4) are blocked as well.
  const ViaPointCost fat(m, Vec2(0.5, 3.5), Vec2(6.5, 3.5), 1, 1.5, 1.0, 1000.0, 1.0);
  EXPECT_EQ(fat.terms(x).collisions, 3);
}

TEST(PathCost, SamplingSplitsEachSegmentIntoCellSteps) {
  GridMap m(40, 40, 0.25);
  // k = 2: segments of length 1.0 (4 steps), 1.25 (5 steps), 2.5 (10 steps) + goal.
  const ViaPointCost c(m, Vec2(1, 1), Vec2(2.75, 4.5), 2, 0.6, 1.0, 1000.0, 0.2);
  VecX x(4);
  x << 2.0, 1.0, 2.75, 2.0;
  const PathCostTerms t = c.terms(x);
  EXPECT_EQ(t.samples, 4 + 5 + 10 + 1);
  EXPECT_NEAR(t.length, 1.0 + 1.25 + 2.5, 1e-12);
  EXPECT_EQ(t.collisions, 0);
  EXPECT_EQ(t.clearance, 0.0);  // nothing blocked: infinite clearance
  EXPECT_NEAR(c.length(x), t.length, 1e-12);
}

TEST(PathCost, BatchEqualsSingleAndIsAnObjective) {
  const GridMap m = GridMap::load(data_path("p003/u_shape.yaml"));
  const ViaPointCost c(m, Vec2(0, 0), Vec2(1.67, -3.24));
  const Objective& obj = c;
  ASSERT_EQ(obj.dim(), 12);
  std::mt19937_64 rng(1);
  const VecX lo = c.lower(), hi = c.upper();
  MatX X(12, 600);
  for (Eigen::Index j = 0; j < X.cols(); ++j)
    for (int i = 0; i < 12; ++i) X(i, j) = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
  VecX cost(600);
  obj.evaluate(X, cost);
  for (Eigen::Index j = 0; j < X.cols(); ++j) EXPECT_EQ(cost[j], c.evaluate_one(X.col(j))) << j;
  // Every cost is at least the straight-line distance.
  EXPECT_GE(cost.minCoeff(), std::hypot(1.67, 3.24));
  // A NaN column is +inf, the others are unaffected.
  X(3, 5) = NAN;
  VecX c2(600);
  obj.evaluate(X, c2);
  EXPECT_TRUE(std::isinf(c2[5]));
  EXPECT_EQ(c2[6], cost[6]);
}

#if MOTIONLAB_COUNTS_ALLOCATIONS
TEST(PathCost, BatchEvaluationAllocatesNothing) {
  const GridMap m = GridMap::load(data_path("p003/u_shape.yaml"));
  const ViaPointCost c(m, Vec2(0, 0), Vec2(1.67, -3.24));
  std::mt19937_64 rng(2);
  MatX X(12, 600);
  for (Eigen::Index j = 0; j < X.cols(); ++j)
    for (int i = 0; i < 12; ++i) X(i, j) = std::uniform_real_distribution<double>(c.lower()[i], c.upper()[i])(rng);
  VecX cost(600);
  // the counter sees a direct malloc, so a zero below means something
  ASSERT_EQ(motionlab_test::allocations_in([] { std::free(std::malloc(16)); }), 1);
  EXPECT_EQ(motionlab_test::allocations_in([&] { c.evaluate(X, cost); }), 0);
  EXPECT_TRUE(cost.allFinite());
}
#endif

TEST(PathCost, AWallCrossingPaysTheCollisionTerm) {
  GridMap m(100, 60, 0.05);
  m.add_rectangle(Vec2(2.4, 0.0), Vec2(2.6, 2.5));  // wall with a gap above y = 2.5
  // Start, goal and via points at cell centres, segment lengths whole
  // multiples of the cell: each sample falls at a cell centre, once per cell.
  const ViaPointCost c(m, Vec2(1.025, 1.025), Vec2(4.025, 1.025), 2);
  VecX through(4), around(4);
  through << 1.525, 1.025, 3.525, 1.025;
  around << 2.2, 2.85, 2.8, 2.85;  // over the inflated wall end (y <= 2.7)
  const PathCostTerms a = c.terms(through), b = c.terms(around);
  // The wall is 4 cells thick and inflated by 0.2 m = 4 cells on each side:
  // 12 cells of the straight path are blocked, sampled once each.
  EXPECT_EQ(a.collisions, 12);
  EXPECT_GE(a.cost, 12 * 1000.0);
  EXPECT_EQ(b.collisions, 0);
  EXPECT_LT(b.cost, a.cost);
  EXPECT_LT(b.cost, 100.0);
}

TEST(PathCost, PathLayoutAndBounds) {
  const GridMap m(20, 10, 0.5, Vec2(-3, -1));
  const ViaPointCost c(m, Vec2(-2, 0), Vec2(6, 3), 3);
  VecX x(6);
  x << 0, 0, 1, 1, 2, 2;
  const MatX P = c.path(x);
  ASSERT_EQ(P.rows(), 5);
  EXPECT_EQ(P.row(0), Eigen::RowVector2d(-2, 0));
  EXPECT_EQ(P.row(2), Eigen::RowVector2d(1, 1));
  EXPECT_EQ(P.row(4), Eigen::RowVector2d(6, 3));
  const VecX lo = c.lower(), hi = c.upper();
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(lo[2 * i], -3.0);
    EXPECT_EQ(lo[2 * i + 1], -1.0);
    EXPECT_EQ(hi[2 * i], 7.0);
    EXPECT_EQ(hi[2 * i + 1], 4.0);
  }
  // A via point outside the map: its samples count as collisions.
  x << 0, 0, 1, 1, 50, 2;
  EXPECT_GT(c.terms(x).collisions, 0);
}

TEST(PathCost, CollisionFreeVerdictsHoldUnderDenseSampling) {
  // Random discs on a 6 x 6 m map: many random paths are free, many are not.
  std::mt19937_64 rng(8);
  GridMap m(120, 120, 0.05);
  for (int i = 0; i < 12; ++i) {
    const Vec2 p(std::uniform_real_distribution<double>(1.0, 5.0)(rng),
                 std::uniform_real_distribution<double>(1.0, 5.0)(rng));
    m.add_circle(p, std::uniform_real_distribution<double>(0.1, 0.4)(rng));
  }
  const ViaPointCost c(m, Vec2(0.3, 0.3), Vec2(5.7, 5.7), 2);
  int free_paths = 0, sampled_free = 0;
  for (int trial = 0; trial < 400; ++trial) {
    VecX x(4);
    for (int i = 0; i < 4; ++i)
      x[i] = std::uniform_real_distribution<double>(c.lower()[i], c.upper()[i])(rng);
    const MatX P = c.path(x);
    const bool free = !c.inflated().polyline_collides(P);
    bool dense_hit = false;
    for (Eigen::Index s = 0; s + 1 < P.rows() && !dense_hit; ++s)
      for (int i = 0; i <= 2000 && !dense_hit; ++i)
        dense_hit = c.inflated().is_occupied(P.row(s) + (P.row(s + 1) - P.row(s)) * (i / 2000.0));
    if (free) {
      ++free_paths;
      EXPECT_FALSE(dense_hit) << trial;
      EXPECT_EQ(c.terms(x).collisions, 0) << trial;
    }
    sampled_free += c.terms(x).collisions == 0;
  }
  EXPECT_GT(free_paths, 10);
  EXPECT_GE(sampled_free, free_paths);
}

TEST(PathCost, Validation) {
  const GridMap m(10, 10, 1.0);
  EXPECT_TRUE(starts_with(error_of([&] { ViaPointCost(m, Vec2(-1, 1), Vec2(2, 2)); }), "start"));
  EXPECT_TRUE(starts_with(error_of([&] { ViaPointCost(m, Vec2(1, 1), Vec2(2, 20)); }), "goal"));
  EXPECT_TRUE(starts_with(error_of([&] { ViaPointCost(m, Vec2(NAN, 1), Vec2(2, 2)); }), "start"));
  EXPECT_TRUE(starts_with(error_of([&] { ViaPointCost(m, Vec2(1, 1), Vec2(2, 2), -1); }), "k"));
  EXPECT_TRUE(starts_with(error_of([&] { ViaPointCost(m, Vec2(1, 1), Vec2(2, 2), 2, -0.1); }), "r_o"));
  EXPECT_TRUE(starts_with(error_of([&] { ViaPointCost(m, Vec2(1, 1), Vec2(2, 2), 2, 0.6, NAN); }), "gamma"));
  EXPECT_TRUE(starts_with(error_of([&] { ViaPointCost(m, Vec2(1, 1), Vec2(2, 2), 2, 0.6, 1, -5); }), "c_coll"));
  EXPECT_TRUE(starts_with(error_of([&] { ViaPointCost(m, Vec2(1, 1), Vec2(2, 2), 2, 0.6, 1, 5, -1); }), "inflate"));
  EXPECT_TRUE(starts_with(error_of([&] { ViaPointCost(GridMap(), Vec2(1, 1), Vec2(2, 2)); }), "map"));
  const ViaPointCost c(m, Vec2(1, 1), Vec2(2, 2), 2);
  EXPECT_TRUE(starts_with(error_of([&] { c.evaluate_one(VecX::Zero(3)); }), "x"));
  EXPECT_TRUE(starts_with(error_of([&] { c.path(VecX::Constant(4, NAN)); }), "x"));
  VecX out(2);
  EXPECT_TRUE(starts_with(error_of([&] { c.evaluate(MatX::Zero(3, 2), out); }), "X"));
  EXPECT_TRUE(starts_with(error_of([&] { c.evaluate(MatX::Zero(4, 3), out); }), "cost"));
}

TEST(PathCost, PolylineCostIsTheViaPointCostOfItsVertices) {
  // The tiny map of the hand example: the same polyline scored both ways.
  GridMap m(10, 4, 1.0);
  m.set_state(3, 3, CellState::occupied);
  MatX P(3, 2);
  P << 0.5, 0.5, 3.5, 0.5, 6.5, 0.5;
  const PathCostTerms t = polyline_cost(m, P, 3.5, 2.0, 1000.0, 0.0);
  const double pen = (3.5 - 3.0) + 2 * (3.5 - std::sqrt(10.0));
  EXPECT_EQ(t.samples, 7);
  EXPECT_NEAR(t.cost, 6.0 + 2.0 * pen, 1e-12);
  // A two-vertex polyline is k = 0; a longer one is its own via points.
  MatX Q(2, 2);
  Q << 0.5, 0.5, 6.5, 0.5;
  EXPECT_NEAR(polyline_cost(m, Q, 3.5, 2.0, 1000.0, 0.0).cost, t.cost, 1e-12);  // same samples
  EXPECT_TRUE(starts_with(error_of([&] { polyline_cost(m, MatX(1, 2)); }), "path"));
  EXPECT_TRUE(starts_with(error_of([&] { polyline_cost(m, MatX(3, 3)); }), "path"));
  MatX out(2, 2);
  out << -1.0, 0.5, 3.5, 0.5;
  EXPECT_TRUE(starts_with(error_of([&] { polyline_cost(m, out); }), "path"));
}
