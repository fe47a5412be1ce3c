// Replanning loop on small hand-made maps, with a planner of the test's own
// (Dijkstra on the planning map), so the loop is tested independently of
// the library's planners; then the library's adapters on the same maps.
#include <gtest/gtest.h>

#include <cmath>
#include <queue>

#include "motionlab/navigate.hpp"
#include "support.hpp"

using namespace motionlab;
using motionlab_test::expect_invalid;
using motionlab_test::kNaN;

namespace {

// 10 m x 6 m room with 0.25 m thick outer walls, 0.05 m cells.
GridMap room() {
  GridMap m(200, 120, 0.05);
  m.add_rectangle(Vec2(0, 0), Vec2(10, 0.25));
  m.add_rectangle(Vec2(0, 5.75), Vec2(10, 6));
  m.add_rectangle(Vec2(0, 0), Vec2(0.25, 6));
  m.add_rectangle(Vec2(9.75, 0), Vec2(10, 6));
  return m;
}

// 8-connected Dijkstra over free cells of the planning map (no corner
// cutting), returning cell centres from the start cell to the goal cell.
bool dijkstra(const PlanRequest& rq, MatX& path) {
  const GridMap& m = rq.inflated;
  int sr, sc, gr, gc;
  m.to_cell(rq.start, sr, sc);
  m.to_cell(rq.goal, gr, gc);
  if (m.blocked(sr, sc) || m.blocked(gr, gc)) return false;
  const Eigen::Index N = m.cells();
  std::vector<double> d(static_cast<size_t>(N), std::numeric_limits<double>::infinity());
  std::vector<Eigen::Index> parent(static_cast<size_t>(N), -1);
  using Item = std::pair<double, Eigen::Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  d[static_cast<size_t>(m.index(sr, sc))] = 0;
  q.push({0.0, m.index(sr, sc)});
  while (!q.empty()) {
    auto [dist, i] = q.top();
    q.pop();
    if (dist > d[static_cast<size_t>(i)]) continue;
    const int r = static_cast<int>(i / m.width()), c = static_cast<int>(i % m.width());
    if (r == gr && c == gc) break;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if ((dr == 0 && dc == 0) || m.blocked(r + dr, c + dc)) continue;
        if (dr != 0 && dc != 0 && (m.blocked(r + dr, c) || m.blocked(r, c + dc))) continue;
        const Eigen::Index j = m.index(r + dr, c + dc);
        const double nd = dist + ((dr != 0 && dc != 0) ? std::sqrt(2.0) : 1.0);
        if (nd < d[static_cast<size_t>(j)]) {
          d[static_cast<size_t>(j)] = nd;
          parent[static_cast<size_t>(j)] = i;
          q.push({nd, j});
        }
      }
  }
  const Eigen::Index g = m.index(gr, gc);
  if (!std::isfinite(d[static_cast<size_t>(g)])) return false;
  std::vector<Eigen::Index> cells;
  for (Eigen::Index i = g; i != -1; i = parent[static_cast<size_t>(i)]) cells.push_back(i);
  path.resize(static_cast<Eigen::Index>(cells.size()), 2);
  for (size_t k = 0; k < cells.size(); ++k) {
    const Eigen::Index i = cells[cells.size() - 1 - k];
    path.row(static_cast<Eigen::Index>(k)) =
        m.to_world(static_cast<int>(i / m.width()), static_cast<int>(i % m.width())).transpose();
  }
  return true;
}

// Independent truth check: every trajectory sample keeps body_radius from
// every occupied world cell centre (brute force over the cells).
double min_clearance(const GridMap& world, const MatX& traj) {
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < world.height(); ++r)
    for (int c = 0; c < world.width(); ++c) {
      if (world.state(r, c) != CellState::occupied) continue;
      const Vec2 w = world.to_world(r, c);
      for (Eigen::Index k = 0; k < traj.rows(); k += 1)
        best = std::min(best, (Vec2(traj(k, 1), traj(k, 2)) - w).norm());
    }
  return best;
}

}  // namespace

TEST(Navigate, KnownMapNoReplan) {
  const GridMap w = room();
  const NavigationResult r = navigate(w, w, Vec2(1, 3), Vec2(9, 3), dijkstra);
  EXPECT_EQ(r.status, PlanStatus::reached);
  EXPECT_FALSE(r.collided);
  EXPECT_EQ(r.replans, 0);
  ASSERT_EQ(r.log.size(), 1u);
  EXPECT_EQ(r.log[0].reason, ReplanReason::initial);
  EXPECT_TRUE(r.log[0].success);
  EXPECT_GE(r.log[0].cpu_time, 0.0);
  EXPECT_GE(r.length, 8.0 - 1e-9);
  EXPECT_GE(r.time, r.length / 0.3);
  const MatX& T = r.trajectory;
  ASSERT_EQ(T.cols(), 4);
  EXPECT_EQ(T(0, 0), 0.0);
  EXPECT_EQ(T(0, 1), 1.0);
  EXPECT_NEAR(T(T.rows() - 1, 1), 9.0, 1e-12);
  EXPECT_NEAR(T(T.rows() - 1, 0), r.time, 1e-9);
  // Straight along y = 3 (the cell centres are at 3.025; start and goal are prefixed/appended).
  for (Eigen::Index k = 0; k < T.rows(); ++k) EXPECT_NEAR(T(k, 2), 3.0, 0.05);
}

TEST(Navigate, UnmappedBlockIsSeenAndAvoided) {
  const GridMap known = room();
  GridMap world = room();
  world.add_rectangle(Vec2(4.5, 1.8), Vec2(5.5, 4.2));  // across the straight line, unmapped
  const NavigationResult r = navigate(world, known, Vec2(1, 3), Vec2(9, 3), dijkstra);
  EXPECT_EQ(r.status, PlanStatus::reached);
  EXPECT_FALSE(r.collided);
  EXPECT_GE(r.replans, 1);
  ASSERT_EQ(r.log.size(), static_cast<size_t>(r.replans) + 1);
  const ReplanEvent& e = r.log[1];
  EXPECT_EQ(e.reason, ReplanReason::blocked);
  EXPECT_TRUE(e.success);
  EXPECT_GT(e.new_cells, 0);
  // The event's pose is a trajectory sample and the new plan starts there.
  bool found = false;
  for (Eigen::Index k = 0; k < r.trajectory.rows(); ++k)
    found = found || (r.trajectory(k, 0) == e.time && r.trajectory(k, 1) == e.pose.x() &&
                      r.trajectory(k, 2) == e.pose.y());
  EXPECT_TRUE(found);
  EXPECT_EQ(e.path(0, 0), e.pose.x());
  EXPECT_EQ(e.path(0, 1), e.pose.y());
  // It was seen long before the robot got there (LiDAR range 5.6 m).
  EXPECT_LT(e.pose.x(), 4.5 - 1.0);
  // Independent check against the truth, and the detour is longer than 8 m.
  EXPECT_GE(min_clearance(world, r.trajectory), 0.15 - 1e-9);
  EXPECT_GT(r.length, 8.5);
  // The block's left face is in the known map now.
  int row, col;
  r.known.to_cell(Vec2(4.52, 3.0), row, col);
  EXPECT_EQ(r.known.state(row, col), CellState::occupied);
  double cpu = 0;
  for (const auto& ev : r.log) cpu += ev.cpu_time;
  EXPECT_NEAR(r.planning_time, cpu, 1e-12);
}

TEST(Navigate, NoiseAndSeedsAreReproducible) {
  const GridMap known = room();
  GridMap world = room();
  world.add_rectangle(Vec2(4.5, 1.8), Vec2(5.5, 4.2));
  NavigateOptions o;
  o.lidar = Lidar(0.02, 5.6, 240.0 * Lidar::kPi / 180.0, 2 * Lidar::kPi / 1024, 10, 0.01, 0);
  o.seed = 5;
  std::vector<std::uint64_t> seeds;
  auto rec = [&](const PlanRequest& rq, MatX& P) {
    seeds.push_back(rq.seed);
    return dijkstra(rq, P);
  };
  const NavigationResult a = navigate(world, known, Vec2(1, 3), Vec2(9, 3), rec, o);
  const NavigationResult b = navigate(world, known, Vec2(1, 3), Vec2(9, 3), dijkstra, o);
  EXPECT_EQ(a.status, PlanStatus::reached);
  EXPECT_FALSE(a.collided);
  EXPECT_TRUE(a.trajectory == b.trajectory);
  ASSERT_GE(seeds.size(), 2u);
  EXPECT_EQ(seeds[0], 5u);
  EXPECT_EQ(seeds[1], 6u);
}

TEST(Navigate, EnclosedGoalGivesNoPath) {
  const GridMap known = room();
  GridMap world = room();
  // An unmapped box around the goal, 1.6 m wide, walls 0.1 m thick.
  world.add_rectangle(Vec2(7.2, 2.2), Vec2(8.8, 2.3));
  world.add_rectangle(Vec2(7.2, 3.7), Vec2(8.8, 3.8));
  world.add_rectangle(Vec2(7.2, 2.2), Vec2(7.3, 3.8));
  world.add_rectangle(Vec2(8.7, 2.2), Vec2(8.8, 3.8));
  const NavigationResult r = navigate(world, known, Vec2(1, 3), Vec2(8, 3), dijkstra);
  EXPECT_EQ(r.status, PlanStatus::no_path);
  EXPECT_FALSE(r.collided);
  EXPECT_FALSE(r.log.back().success);
  EXPECT_EQ(r.log.back().path.rows(), 0);
}

TEST(Navigate, BlindRobotCollides) {
  const GridMap known = room();
  GridMap world = room();
  world.add_rectangle(Vec2(4.5, 1.8), Vec2(5.5, 4.2));
  NavigateOptions o;
  o.lidar = Lidar(0.02, 0.03);  // sees nothing in time
  const NavigationResult r = navigate(world, known, Vec2(1, 3), Vec2(9, 3), dijkstra, o);
  EXPECT_EQ(r.status, PlanStatus::collision);
  EXPECT_TRUE(r.collided);
  // It stopped at the block, the body about to touch it.
  const double x = r.trajectory(r.trajectory.rows() - 1, 1);
  EXPECT_GT(x, 4.5 - 0.15 - 0.05);
  EXPECT_LT(x, 4.5);
}

TEST(Navigate, PlannerFailureAndBudget) {
  const GridMap w = room();
  const NavigationResult r =
      navigate(w, w, Vec2(1, 3), Vec2(9, 3), [](const PlanRequest&, MatX&) { return false; });
  EXPECT_EQ(r.status, PlanStatus::no_path);
  EXPECT_EQ(r.log.size(), 1u);
  EXPECT_EQ(r.trajectory.rows(), 1);
  NavigateOptions o;
  o.max_time = 5.0;
  const NavigationResult s = navigate(w, w, Vec2(1, 3), Vec2(9, 3), dijkstra, o);
  EXPECT_EQ(s.status, PlanStatus::max_iterations);
  EXPECT_LE(s.time, 5.0 + 1e-9);
  // A plan that stops short of the goal does not count as reaching it.
  const NavigationResult u = navigate(w, w, Vec2(1, 3), Vec2(9, 3), [](const PlanRequest& rq, MatX& P) {
    P.resize(2, 2);
    P << rq.start.x(), rq.start.y(), 3.0, 3.0;
    return true;
  });
  EXPECT_EQ(u.status, PlanStatus::no_path);
}

TEST(Navigate, Validation) {
  const GridMap w = room();
  expect_invalid([&] { navigate(w, GridMap(10, 10, 0.05), Vec2(1, 3), Vec2(9, 3), dijkstra); }, "known_map");
  expect_invalid([&] { navigate(GridMap(), w, Vec2(1, 3), Vec2(9, 3), dijkstra); }, "world_map");
  expect_invalid([&] { navigate(w, w, Vec2(0.1, 3), Vec2(9, 3), dijkstra); }, "start");
  expect_invalid([&] { navigate(w, w, Vec2(1, 3), Vec2(kNaN, 3), dijkstra); }, "goal");
  expect_invalid([&] { navigate(w, w, Vec2(1, 3), Vec2(9, 3), GlobalPlanner()); }, "planner");
  NavigateOptions o;
  o.dt = -1;
  expect_invalid([&] { navigate(w, w, Vec2(1, 3), Vec2(9, 3), dijkstra, o); }, "dt");
  o = NavigateOptions();
  o.robot_radius = kNaN;
  expect_invalid([&] { navigate(w, w, Vec2(1, 3), Vec2(9, 3), dijkstra, o); }, "robot_radius");
  // The table's rule: more than 1e8 steps of dt in max_time is an error naming dt.
  o = NavigateOptions();
  o.dt = 1e-7;
  expect_invalid([&] { validate(o); }, "dt");
  o.max_time = 5.0;
  validate(o);
  expect_invalid([&] { navigate_option_table().set(o, "max_replans", OptionValue{-1.0}); }, "max_replans");
  expect_invalid([&] {
    navigate(w, w, Vec2(1, 3), Vec2(9, 3), [](const PlanRequest&, MatX& P) {
      P = MatX::Zero(3, 3);
      return true;
    });
  }, "planner");
}

// ---- the library's planners through the adapter ------------------------------

namespace {
std::string data_file(const std::string& name) {
  const std::string f = __FILE__;  // <checkout>/tests/cpp/test_navigate.cpp
  return f.substr(0, f.rfind("/tests/cpp/")) + "/data/p003/" + name;
}

// Independent check of a path on the inflated map: samples every tenth of a cell.
bool densely_free(const GridMap& inflated, const MatX& P) {
  const double h = 0.1 * inflated.resolution();
  for (Eigen::Index i = 0; i + 1 < P.rows(); ++i) {
    const Vec2 a = P.row(i).transpose(), b = P.row(i + 1).transpose();
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / h)));
    for (int j = 0; j <= n; ++j)
      if (inflated.is_occupied(a + (static_cast<double>(j) / n) * (b - a))) return false;
  }
  return true;
}
}  // namespace

TEST(GlobalPlanner, AStarOnUShape) {
  const GridMap m = GridMap::load(data_file("u_shape.yaml"));
  const Vec2 s(0, 0), g(1.67, -3.24);
  const GlobalPlan p = plan_global(m, s, g, "astar");
  ASSERT_EQ(p.status, PlanStatus::reached);
  EXPECT_EQ(p.path(0, 0), 0.0);
  EXPECT_EQ(p.path(p.path.rows() - 1, 1), -3.24);
  EXPECT_TRUE(densely_free(m.inflate(0.2), p.path));
  EXPECT_GE(p.length, (g - s).norm());
  EXPECT_GT(p.evaluations, 0);
  EXPECT_TRUE(p.history.empty());
  // The same through make_global_planner.
  const GridMap inf = m.inflate(0.2);
  MatX path;
  ASSERT_TRUE(make_global_planner("astar")(PlanRequest{m, inf, s, g, 0.2, 0}, path));
  EXPECT_TRUE(path == p.path);
}

TEST(GlobalPlanner, Validation) {
  const GridMap m = GridMap::load(data_file("u_shape.yaml"));
  expect_invalid([&] { plan_global(m, Vec2(0, 0), Vec2(1.67, -3.24), "dijkstra"); }, "planner");
  expect_invalid([&] { make_global_planner("rrt"); }, "planner");
  expect_invalid([&] { plan_global(m, Vec2(kNaN, 0), Vec2(1.67, -3.24), "astar"); }, "start");
  expect_invalid([&] { plan_global(m, Vec2(0, 0), Vec2(-1.45, 0), "astar"); }, "goal");
  GlobalPlannerSettings st;
  st.via_points = 0;
  expect_invalid([&] { plan_global(m, Vec2(0, 0), Vec2(1.67, -3.24), "astar", 0, 0.2, st); }, "via_points");
}

TEST(Navigate, AStarScenariosAandE) {
  const GridMap known = GridMap::load(data_file("u_shape_unknown.yaml"));
  const GridMap world = GridMap::load(data_file("u_shape_unknown_world.yaml"));
  const Vec2 s(0, 0), g(1.67, -3.24);
  const GlobalPlanner astar = make_global_planner("astar");
  const NavigationResult a = navigate(known, known, s, g, astar);
  EXPECT_EQ(a.status, PlanStatus::reached);
  EXPECT_EQ(a.replans, 0);
  EXPECT_FALSE(a.collided);
  const NavigationResult e = navigate(world, known, s, g, astar);
  EXPECT_EQ(e.status, PlanStatus::reached);
  EXPECT_FALSE(e.collided);
  EXPECT_GE(e.replans, 1);  // the unmapped objects block the first plan
  EXPECT_GE(min_clearance(world, e.trajectory), 0.15 - 1e-9);
  // Driving around unseen objects costs time.
  EXPECT_GT(e.time, a.time);
}

TEST(GlobalPlanner, ViaPointPlannersReportOnlyFreePaths) {
  struct Case {
    const char* file;
    Vec2 s, g;
  };
  const Case cases[] = {{"two_walls.yaml", Vec2(1.0, 1.0), Vec2(6.4, 3.0)},
                        {"u_shape.yaml", Vec2(0, 0), Vec2(1.67, -3.24)}};
  int reached_two_walls = 0;
  for (const Case& c : cases) {
    const GridMap m = GridMap::load(data_file(c.file));
    const GridMap inf = m.inflate(0.2);
    for (const char* method : {"ga", "coa", "mcoa", "emcoa"})
      for (std::uint64_t seed = 0; seed < 3; ++seed) {
        const GlobalPlan p = plan_global(m, c.s, c.g, method, seed);
        ASSERT_EQ(p.path.rows(), 8) << method;  // start, 6 via points, goal
        EXPECT_EQ(p.path.row(0), c.s.transpose());
        EXPECT_EQ(p.path.row(7), c.g.transpose());
        double L = 0;
        for (Eigen::Index i = 1; i < p.path.rows(); ++i) L += (p.path.row(i) - p.path.row(i - 1)).norm();
        EXPECT_NEAR(p.length, L, 1e-9);
        EXPECT_GT(p.evaluations, 0);
        ASSERT_FALSE(p.history.empty());
        for (size_t i = 1; i < p.history.size(); ++i) EXPECT_LE(p.history[i], p.history[i - 1]);
        EXPECT_EQ(p.cost, p.history.back());
        if (p.status == PlanStatus::reached) {
          EXPECT_TRUE(densely_free(inf, p.path)) << c.file << " " << method << " seed " << seed;
          EXPECT_LT(p.cost, 1000.0);  // no collision penalty in the cost
          if (std::string(c.file) == "two_walls.yaml") ++reached_two_walls;
        } else {
          // A rejected path really collides (penalised samples, or a corner the exact traversal catches).
          EXPECT_TRUE(p.cost >= 1000.0 || !densely_free(inf, p.path));
        }
      }
  }
  EXPECT_GE(reached_two_walls, 1);  // the adapter does deliver paths where the optimisers find them
}

TEST(Navigate, ViaPointPlannerNeverHitsTheTruth) {
  const GridMap known = GridMap::load(data_file("u_shape_unknown.yaml"));
  const GridMap world = GridMap::load(data_file("u_shape_unknown_world.yaml"));
  for (std::uint64_t seed = 0; seed < 2; ++seed) {
    NavigateOptions o;
    o.seed = seed;
    const NavigationResult r = navigate(world, known, Vec2(0, 0), Vec2(1.67, -3.24), make_global_planner("emcoa"), o);
    EXPECT_FALSE(r.collided);
    EXPECT_TRUE(r.status == PlanStatus::reached || r.status == PlanStatus::no_path) << to_string(r.status);
    for (const ReplanEvent& e : r.log) EXPECT_EQ(e.success, e.path.rows() > 0);
  }
}
