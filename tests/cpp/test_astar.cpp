// A*: optimal cost equals an independent Dijkstra (same 8-connectivity and
// corner rule) on random maps, the returned path is a valid chain of free
// cells whose segments do not collide, closed forms on open ground,
// no_path, and endpoint validation.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include "motionlab/astar.hpp"
#include "support.hpp"

using namespace motionlab;
using motionlab_test::contains;
using motionlab_test::error_of;
using motionlab_test::starts_with;

namespace {


// Textbook Dijkstra over (row, col) with a heap of (distance, index)
// pairs; costs in cells, +inf when unreachable. `enter` (cells, optional)
// is added for every cell a move enters.
double dijkstra(const GridMap& m, int sr, int sc, int gr, int gc, const std::vector<double>* enter = nullptr) {
  const int W = m.width(), H = m.height();
  std::vector<double> d(static_cast<size_t>(W) * H, INFINITY);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  d[sr * W + sc] = 0;
  q.push({0.0, sr * W + sc});
  while (!q.empty()) {
    auto [du, u] = q.top();
    q.pop();
    if (du > d[u]) continue;
    const int r = u / W, c = u % W;
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b) {
        if (a == 0 && b == 0) continue;
        const int r2 = r + a, c2 = c + b;
        if (m.blocked(r2, c2)) continue;
        if (a != 0 && b != 0 && (m.blocked(r + a, c) || m.blocked(r, c + b))) continue;
        const int v = r2 * W + c2;
        const double w = ((a != 0 && b != 0) ? std::sqrt(2.0) : 1.0) + (enter ? (*enter)[v] : 0.0);
        if (du + w < d[v]) {
          d[v] = du + w;
          q.push({d[v], v});
        }
      }
  }
  return d[gr * W + gc];
}

GridMap random_map(std::mt19937_64& rng, int w, int h, double p) {
  std::bernoulli_distribution occ(p);
  BoolArray b(h, w);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) b(r, c) = occ(rng);
  return GridMap(b, 0.1, Vec2(2.0, -1.0));
}

// Brute-force clearance: distance (m) from a cell centre to the nearest
// blocked cell centre (+inf without one); independent of GridMap::clearance.
double brute_clearance(const GridMap& m, int r, int c) {
  double best = INFINITY;
  for (int i = 0; i < m.height(); ++i)
    for (int j = 0; j < m.width(); ++j)
      if (m.blocked(i, j)) best = std::min(best, std::hypot(double(i - r), double(j - c)) * m.resolution());
  return best;
}

}  // namespace

TEST(AStar, CostmapVariantEqualsDijkstraOnTheSameCellCost) {
  std::mt19937_64 rng(77);
  int reached = 0, longer = 0;
  for (int trial = 0; trial < 80; ++trial) {
    std::uniform_int_distribution<int> dim(3, 30);
    const int w = dim(rng), h = dim(rng);
    GridMap m = random_map(rng, w, h, 0.05 + 0.25 * (trial % 4) / 3.0);
    std::uniform_int_distribution<int> ur(0, h - 1), uc(0, w - 1);
    const int sr = ur(rng), sc = uc(rng), gr = ur(rng), gc = uc(rng);
    m.set_state(sr, sc, CellState::free);
    m.set_state(gr, gc, CellState::free);
    AStarOptions o;
    o.variant = AStarVariant::costmap;
    o.r_o = 0.05 + 0.05 * (trial % 5);  // 0.05 .. 0.25 m on a 0.1 m grid
    o.gamma = trial % 3 == 0 ? 3.0 : 1.0;
    std::vector<double> enter(static_cast<size_t>(w) * h, 0.0);  // in cells
    for (int r = 0; r < h; ++r)
      for (int c = 0; c < w; ++c)
        enter[r * w + c] = o.gamma * std::max(0.0, o.r_o - brute_clearance(m, r, c)) / m.resolution();
    const double ref = dijkstra(m, sr, sc, gr, gc, &enter);
    const AStarResult a = astar(m, m.to_world(sr, sc), m.to_world(gr, gc), 0.0, o);
    if (std::isinf(ref)) {
      EXPECT_EQ(a.status, PlanStatus::no_path) << trial;
      continue;
    }
    ++reached;
    ASSERT_EQ(a.status, PlanStatus::reached) << trial;
    EXPECT_NEAR(a.cost, ref * m.resolution(), 1e-9) << trial;
    // cost = length + gamma * clearance, each recomputed from the cells.
    double len = 0, pen = 0;
    for (Eigen::Index i = 1; i < a.cells.rows(); ++i) {
      len += (a.path.row(i) - a.path.row(i - 1)).norm();
      pen += std::max(0.0, o.r_o - brute_clearance(m, a.cells(i, 0), a.cells(i, 1)));
    }
    EXPECT_NEAR(a.length, len, 1e-9) << trial;
    EXPECT_NEAR(a.clearance, pen, 1e-9) << trial;
    EXPECT_NEAR(a.cost, len + o.gamma * pen, 1e-9) << trial;
    // The length variant is never longer, and never cheaper on the costmap objective.
    const AStarResult l = astar(m, m.to_world(sr, sc), m.to_world(gr, gc));
    ASSERT_EQ(l.status, PlanStatus::reached);
    EXPECT_LE(l.length, a.length + 1e-9) << trial;
    double lpen = 0;
    for (Eigen::Index i = 1; i < l.cells.rows(); ++i)
      lpen += std::max(0.0, o.r_o - brute_clearance(m, l.cells(i, 0), l.cells(i, 1)));
    EXPECT_GE(l.length + o.gamma * lpen, a.cost - 1e-9) << trial;
    longer += a.length > l.length + 1e-9;
  }
  EXPECT_GE(reached, 40);
  EXPECT_GE(longer, 5);  // the clearance term does change the route
}

TEST(AStar, CostmapUsesTheRawMapClearanceWhenInflating) {
  // A wall along column 0; the costmap A* on the map inflated by 0.1 m
  // keeps r_o = 0.6 m from the RAW wall where it can (5 m wide corridor).
  BoolArray b = BoolArray::Zero(40, 50);
  b.col(0).setConstant(true);
  const GridMap m(b, 0.1);
  AStarOptions o;
  o.variant = AStarVariant::costmap;
  const AStarResult a = astar(m, m.to_world(2, 2), m.to_world(37, 2), 0.1, o);
  ASSERT_EQ(a.status, PlanStatus::reached);
  double max_col = 0;
  for (Eigen::Index i = 0; i < a.cells.rows(); ++i) max_col = std::max<double>(max_col, a.cells(i, 1));
  // Column 6 has clearance 0.6 m: the middle of the path gets there.
  EXPECT_GE(max_col, 5);
  const AStarResult l = astar(m, m.to_world(2, 2), m.to_world(37, 2), 0.1);
  EXPECT_NEAR(l.length, 3.5, 1e-9);
  EXPECT_GT(a.length, l.length);
  EXPECT_EQ(l.clearance, 0.0);
  EXPECT_EQ(l.cost, l.length);
}

TEST(AStar, VariantAndParameterValidation) {
  EXPECT_EQ(parse_astar_variant("costmap"), AStarVariant::costmap);
  EXPECT_EQ(parse_astar_variant("length"), AStarVariant::length);
  EXPECT_TRUE(starts_with(error_of([] { parse_astar_variant("dijkstra"); }), "variant"));
  const GridMap m(10, 10, 0.1);
  AStarOptions o;
  o.variant = AStarVariant::costmap;
  o.r_o = -0.1;
  EXPECT_TRUE(starts_with(error_of([&] { astar(m, Vec2(0.05, 0.05), Vec2(0.95, 0.95), 0.0, o); }), "r_o"));
  o.r_o = 0.6;
  o.gamma = std::nan("");
  EXPECT_TRUE(starts_with(error_of([&] { astar(m, Vec2(0.05, 0.05), Vec2(0.95, 0.95), 0.0, o); }), "gamma"));
}

TEST(AStar, OptimalCostEqualsDijkstraOnRandomMaps) {
  std::mt19937_64 rng(2026);
  int reached = 0, none = 0;
  for (int trial = 0; trial < 120; ++trial) {
    std::uniform_int_distribution<int> dim(2, 40);
    const int w = dim(rng), h = dim(rng);
    GridMap m = random_map(rng, w, h, 0.1 + 0.3 * (trial % 4) / 3.0);
    std::uniform_int_distribution<int> ur(0, h - 1), uc(0, w - 1);
    const int sr = ur(rng), sc = uc(rng), gr = ur(rng), gc = uc(rng);
    m.set_state(sr, sc, CellState::free);
    m.set_state(gr, gc, CellState::free);
    const double ref = dijkstra(m, sr, sc, gr, gc);
    const AStarResult r = astar(m, m.to_world(sr, sc), m.to_world(gr, gc));
    if (std::isinf(ref)) {
      EXPECT_EQ(r.status, PlanStatus::no_path) << trial;
      EXPECT_EQ(r.cells.rows(), 0);
      ++none;
      continue;
    }
    ++reached;
    ASSERT_EQ(r.status, PlanStatus::reached) << trial;
    EXPECT_NEAR(r.length, ref * 0.1, 1e-9) << trial;
    // The path is a chain of legal moves from start to goal over free cells.
    ASSERT_GE(r.cells.rows(), 1);
    EXPECT_EQ(r.cells(0, 0), sr);
    EXPECT_EQ(r.cells(0, 1), sc);
    EXPECT_EQ(r.cells(r.cells.rows() - 1, 0), gr);
    EXPECT_EQ(r.cells(r.cells.rows() - 1, 1), gc);
    double len = 0;
    for (Eigen::Index i = 0; i < r.cells.rows(); ++i) {
      EXPECT_FALSE(m.blocked(r.cells(i, 0), r.cells(i, 1)));
      EXPECT_TRUE(r.path.row(i).transpose().isApprox(m.to_world(r.cells(i, 0), r.cells(i, 1))));
      if (i == 0) continue;
      const int a = r.cells(i, 0) - r.cells(i - 1, 0), b = r.cells(i, 1) - r.cells(i - 1, 1);
      EXPECT_TRUE(std::abs(a) <= 1 && std::abs(b) <= 1 && (a != 0 || b != 0));
      len += (r.path.row(i) - r.path.row(i - 1)).norm();
    }
    EXPECT_NEAR(len, r.length, 1e-9);
    EXPECT_FALSE(m.polyline_collides(r.path)) << trial;
    EXPECT_GE(r.expanded, r.cells.rows());
  }
  EXPECT_GE(reached, 50);
  EXPECT_GE(none, 5);
}

TEST(AStar, ClosedFormsOnOpenGround) {
  GridMap m(30, 20, 0.5, Vec2(-5, -5));
  // 7 columns and 3 rows apart: 3 diagonals + 4 straight moves.
  const AStarResult r = astar(m, m.to_world(2, 1), m.to_world(5, 8));
  ASSERT_EQ(r.status, PlanStatus::reached);
  EXPECT_NEAR(r.length, (3 * std::sqrt(2.0) + 4) * 0.5, 1e-12);
  EXPECT_EQ(r.cells.rows(), 8);
  // Start == goal: one cell, zero length.
  const AStarResult z = astar(m, Vec2(0.1, 0.1), Vec2(0.2, 0.2));
  EXPECT_EQ(z.status, PlanStatus::reached);
  EXPECT_EQ(z.cells.rows(), 1);
  EXPECT_EQ(z.length, 0.0);
  // Consistent heuristic on open ground: only the cells of one optimal path
  // (plus ties) are expanded, far fewer than the 600 cells.
  EXPECT_LT(r.expanded, 60);
}

TEST(AStar, NoCornerCutting) {
  // Free cells (0,0) and (1,1) touch only diagonally between two blocked cells.
  BoolArray b(2, 2);
  b << false, true, true, false;
  const GridMap m(b, 1.0);
  EXPECT_EQ(astar(m, Vec2(0.5, 0.5), Vec2(1.5, 1.5)).status, PlanStatus::no_path);
  // One blocked orthogonal neighbour is enough to forbid the diagonal.
  BoolArray c(2, 2);
  c << false, true, false, false;
  const AStarResult r = astar(GridMap(c, 1.0), Vec2(0.5, 0.5), Vec2(1.5, 1.5));
  ASSERT_EQ(r.status, PlanStatus::reached);
  EXPECT_NEAR(r.length, 2.0, 1e-12);
}

TEST(AStar, WallWithoutGapGivesNoPath) {
  GridMap m(20, 10, 0.1);
  m.add_rectangle(Vec2(0.9, 0.0), Vec2(1.0, 1.0));
  const AStarResult r = astar(m, Vec2(0.25, 0.5), Vec2(1.75, 0.5));
  EXPECT_EQ(r.status, PlanStatus::no_path);
  EXPECT_EQ(r.length, 0.0);
  EXPECT_GT(r.expanded, 80);  // the whole left side was searched
}

TEST(AStar, InflationClosesANarrowGap) {
  GridMap m(40, 20, 0.1);
  m.add_rectangle(Vec2(1.92, 0.0), Vec2(2.08, 0.82));  // rows 0-7
  m.add_rectangle(Vec2(1.92, 1.18), Vec2(2.08, 2.0));  // rows 12-19: a 4-cell gap
  EXPECT_EQ(astar(m, Vec2(0.5, 1.0), Vec2(3.5, 1.0)).status, PlanStatus::reached);
  EXPECT_EQ(astar(m, Vec2(0.5, 1.0), Vec2(3.5, 1.0), 0.25).status, PlanStatus::no_path);
}

TEST(AStar, StartAndGoalValidation) {
  GridMap m(10, 10, 1.0);
  m.set_state(5, 5, CellState::occupied);
  EXPECT_TRUE(starts_with(error_of([&] { astar(m, Vec2(5.5, 5.5), Vec2(1, 1)); }), "start"));
  EXPECT_TRUE(starts_with(error_of([&] { astar(m, Vec2(1, 1), Vec2(5.5, 5.5)); }), "goal"));
  EXPECT_TRUE(starts_with(error_of([&] { astar(m, Vec2(-1, 1), Vec2(1, 1)); }), "start"));
  EXPECT_TRUE(starts_with(error_of([&] { astar(m, Vec2(1, 1), Vec2(1, 11)); }), "goal"));
  EXPECT_TRUE(starts_with(error_of([&] { astar(m, Vec2(NAN, 1), Vec2(1, 1)); }), "start"));
  EXPECT_TRUE(starts_with(error_of([&] { astar(m, Vec2(1, 1), Vec2(INFINITY, 1)); }), "goal"));
  EXPECT_TRUE(starts_with(error_of([&] { astar(m, Vec2(1, 1), Vec2(2, 2), -1.0); }), "inflate"));
  // Free on the raw map but inside the inflated obstacle.
  EXPECT_TRUE(starts_with(error_of([&] { astar(m, Vec2(6.5, 5.5), Vec2(1, 1), 1.0); }), "start"));
  m.set_state(1, 1, CellState::unknown);
  EXPECT_TRUE(starts_with(error_of([&] { astar(m, Vec2(2, 2), Vec2(1.5, 1.5)); }), "goal"));
}
