// A* on the 8-connected grid; see astar.hpp for the graph, the two move
// costs, the corner rule and the tie-breaking.
#include "motionlab/astar.hpp"

#include <cmath>
#include <limits>
#include <queue>
#include <vector>

namespace motionlab {

namespace {

struct Node {
  double f, g;
  std::int32_t index;
};

// priority_queue pops the "largest": define "larger" = should pop first.
struct PopOrder {
  bool operator()(const Node& a, const Node& b) const {
    if (a.f != b.f) return a.f > b.f;   // smaller f first
    if (a.g != b.g) return a.g < b.g;   // then larger g
    return a.index > b.index;           // then smaller index
  }
};

void check_endpoint(const GridMap& m, int r, int c, const char* name) {
  if (!m.in_bounds(r, c)) invalid(name, "lies outside the map (cell (" + fmt(r) + ", " + fmt(c) + "))");
  if (m.blocked(r, c))
    invalid(name, "lies in an occupied (or unknown) cell (" + fmt(r) + ", " + fmt(c) +
                      ") of the searched map (inflated by the robot radius when one is given)");
}

}  // namespace

AStarVariant parse_astar_variant(const std::string& name) {
  if (name == "length") return AStarVariant::length;
  if (name == "costmap") return AStarVariant::costmap;
  invalid("variant", "unknown A* variant '" + name + "' (use 'costmap' or 'length')");
}

const char* to_string(AStarVariant v) { return v == AStarVariant::costmap ? "costmap" : "length"; }

const OptionTable<AStarOptions>& astar_option_table() {
  using O = AStarOptions;
  static const OptionTable<O> t =
      OptionTable<O>("astar")
          .choice("variant", &O::variant, {"length", "costmap"},
                  "move cost: its length, or also the clearance term (the paper's costmap)")
          .add("r_o", &O::r_o, "safety radius of the clearance term, m (costmap only)", non_negative())
          .add("gamma", &O::gamma, "weight of the clearance term (costmap only)", non_negative());
  return t;
}

void validate(const AStarOptions& o) { astar_option_table().validate(o); }

AStarResult astar_cells(const GridMap& m, int sr, int sc, int gr, int gc, const AStarOptions& opt) {
  validate(opt);
  if (opt.variant == AStarVariant::costmap) return astar_cells(m, m.clearance(), sr, sc, gr, gc, opt);
  return astar_cells(m, MatX(), sr, sc, gr, gc, opt);
}

AStarResult astar_cells(const GridMap& m, const MatX& clearance, int sr, int sc, int gr, int gc,
                        const AStarOptions& opt) {
  validate(opt);
  check_endpoint(m, sr, sc, "start");
  check_endpoint(m, gr, gc, "goal");
  const int W = m.width(), H = m.height();
  const bool costmap = opt.variant == AStarVariant::costmap;
  if (costmap && (clearance.rows() != H || clearance.cols() != W))
    invalid("clearance", "expected " + fmt(H) + " x " + fmt(W) + " (the map's cells), got " + fmt(clearance.rows()) +
                             " x " + fmt(clearance.cols()));
  // g is kept in cells (a straight move = 1) so that the length variant's
  // sums are exact as before; the clearance penalty (metres) is converted.
  const double pen_scale = costmap ? opt.gamma / m.resolution() : 0.0;
  auto penalty = [&](int r, int c) {  // max(0, r_o - d) in metres
    const double d = clearance(r, c);
    return d < opt.r_o ? opt.r_o - d : 0.0;
  };
  const Eigen::Index N = m.cells();
  if (N > std::numeric_limits<std::int32_t>::max()) invalid("map", "too many cells for A*");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double kDiag = std::sqrt(2.0);
  std::vector<double> g(static_cast<size_t>(N), kInf);
  std::vector<std::int32_t> parent(static_cast<size_t>(N), -1);
  std::vector<std::uint8_t> closed(static_cast<size_t>(N), 0);
  const auto& st = m.states();
  auto free_cell = [&](int r, int c) {
    return r >= 0 && c >= 0 && r < H && c < W && st[static_cast<size_t>(r) * W + c] == 0;
  };
  auto h = [&](int r, int c) { return std::hypot(static_cast<double>(r - gr), static_cast<double>(c - gc)); };
  std::vector<Node> storage;
  storage.reserve(1024);
  std::priority_queue<Node, std::vector<Node>, PopOrder> open(PopOrder(), std::move(storage));
  const std::int32_t s = static_cast<std::int32_t>(m.index(sr, sc)), goal = static_cast<std::int32_t>(m.index(gr, gc));
  g[s] = 0.0;
  open.push({h(sr, sc), 0.0, s});
  // E, N, W, S, NE, NW, SW, SE as (drow, dcol).
  static const int dr[8] = {0, 1, 0, -1, 1, 1, -1, -1};
  static const int dc[8] = {1, 0, -1, 0, 1, -1, -1, 1};
  AStarResult res;
  bool found = false;
  while (!open.empty()) {
    const Node n = open.top();
    open.pop();
    if (closed[n.index] || n.g > g[n.index]) continue;  // stale entry
    closed[n.index] = 1;
    ++res.expanded;
    if (n.index == goal) {
      found = true;
      break;
    }
    const int r = n.index / W, c = n.index % W;
    for (int k = 0; k < 8; ++k) {
      const int r2 = r + dr[k], c2 = c + dc[k];
      if (!free_cell(r2, c2)) continue;
      if (k >= 4 && !(free_cell(r, c2) && free_cell(r2, c))) continue;  // no corner cutting
      const std::int32_t j = static_cast<std::int32_t>(r2) * W + c2;
      if (closed[j]) continue;
      const double g2 = n.g + (k >= 4 ? kDiag : 1.0) + (costmap ? pen_scale * penalty(r2, c2) : 0.0);
      if (g2 < g[j]) {
        g[j] = g2;
        parent[j] = n.index;
        open.push({g2 + h(r2, c2), g2, j});
      }
    }
  }
  if (!found) {
    res.status = PlanStatus::no_path;
    res.cells.resize(0, 2);
    res.path.resize(0, 2);
    return res;
  }
  int k = 1;
  for (std::int32_t i = goal; i != s; i = parent[i]) ++k;
  res.cells.resize(k, 2);
  res.path.resize(k, 2);
  std::int32_t i = goal;
  double moves = 0.0;  // length in cells
  for (int row = k - 1; row >= 0; --row) {
    res.cells(row, 0) = i / W;
    res.cells(row, 1) = i % W;
    res.path.row(row) = m.to_world(i / W, i % W).transpose();
    if (row > 0) {
      const std::int32_t p = parent[i];
      moves += (p / W != i / W && p % W != i % W) ? kDiag : 1.0;
      if (costmap) res.clearance += penalty(i / W, i % W);
    }
    i = parent[i];
  }
  res.length = moves * m.resolution();
  // g counts the moves (cells) plus the converted penalty: the metric objective.
  res.cost = costmap ? g[goal] * m.resolution() : res.length;
  res.status = PlanStatus::reached;
  return res;
}

AStarResult astar(const GridMap& map, const Vec2& start, const Vec2& goal, double inflate,
                  const AStarOptions& opt) {
  validate(opt);
  require_finite(start, "start");
  require_finite(goal, "goal");
  require_nonnegative(inflate, "inflate");
  int sr, sc, gr, gc;
  map.to_cell(start, sr, sc);
  map.to_cell(goal, gr, gc);
  if (!map.in_bounds(sr, sc)) invalid("start", "lies outside the map");
  if (!map.in_bounds(gr, gc)) invalid("goal", "lies outside the map");
  const MatX clearance = opt.variant == AStarVariant::costmap ? map.clearance() : MatX();
  if (inflate > 0.0) return astar_cells(map.inflate(inflate), clearance, sr, sc, gr, gc, opt);
  return astar_cells(map, clearance, sr, sc, gr, gc, opt);
}

}  // namespace motionlab
