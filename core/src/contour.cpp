// Marching squares with edge-keyed joining.
//
// Every crossing lives on a grid edge, and a grid edge is shared by at most
// two cells, so each crossing has at most two segments attached. Keying
// segments by edge index turns joining into walking a graph whose nodes all
// have degree <= 2: open chains start at degree-1 nodes, the rest are loops.
//
// Many levels at once: a cell is crossed by exactly the levels in
// (min corner, max corner], so one pass over the grid with a binary search
// in the sorted levels finds every level's segments; each level is then
// joined on its own, touching only the edges its segments use.
#include "motionlab/contour.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace motionlab {
namespace {

void require_increasing(const VecX& v, const char* name) {
  require(v.size() >= 2, name, "needs at least 2 grid values, got " + fmt(v.size()));
  require_finite(v, name);
  for (Eigen::Index i = 1; i < v.size(); ++i)
    require(v[i] > v[i - 1], name, "must be strictly increasing");
}

void require_grid(const VecX& xs, const VecX& ys, const MatX& Z) {
  require_increasing(xs, "xs");
  require_increasing(ys, "ys");
  require_shape(Z, ys.size(), xs.size(), "Z");
}

// Two grid edges joined by one segment inside a cell.
using Segment = std::array<std::int64_t, 2>;

// Edge numbering: horizontal edge (i, j) joins nodes (i, j)-(i, j+1);
// vertical edge (i, j) joins (i, j)-(i+1, j).
struct Grid {
  const VecX& xs;
  const VecX& ys;
  const MatX& Z;
  Eigen::Index nx = xs.size(), ny = ys.size();
  std::int64_t n_h = static_cast<std::int64_t>(ny) * (nx - 1);
  std::int64_t n_edges = n_h + static_cast<std::int64_t>(ny - 1) * nx;

  std::int64_t h_edge(Eigen::Index i, Eigen::Index j) const { return std::int64_t(i) * (nx - 1) + j; }
  std::int64_t v_edge(Eigen::Index i, Eigen::Index j) const { return n_h + std::int64_t(i) * nx + j; }

  // Where `level` crosses edge e, by linear interpolation along it.
  Eigen::Vector2d edge_point(std::int64_t e, double level) const {
    auto crossing = [level](double za, double zb, double a, double b) {
      return a + (level - za) / (zb - za) * (b - a);
    };
    if (e < n_h) {
      const Eigen::Index i = e / (nx - 1), j = e % (nx - 1);
      return {crossing(Z(i, j), Z(i, j + 1), xs[j], xs[j + 1]), ys[i]};
    }
    const std::int64_t k = e - n_h;
    const Eigen::Index i = k / nx, j = k % nx;
    return {xs[j], crossing(Z(i, j), Z(i + 1, j), ys[i], ys[i + 1])};
  }

  // Corners of cell (i, j) counter-clockwise from (x_j, y_i); false when
  // one of them is not finite (the cell is skipped).
  bool corners(Eigen::Index i, Eigen::Index j, double z[4]) const {
    z[0] = Z(i, j);
    z[1] = Z(i, j + 1);
    z[2] = Z(i + 1, j + 1);
    z[3] = Z(i + 1, j);
    return std::isfinite(z[0]) && std::isfinite(z[1]) && std::isfinite(z[2]) && std::isfinite(z[3]);
  }

  // Appends the segments `level` draws through cell (i, j).
  void cell_segments(Eigen::Index i, Eigen::Index j, const double z[4], double level,
                     std::vector<Segment>& out) const {
    const int code = (z[0] >= level ? 1 : 0) | (z[1] >= level ? 2 : 0) | (z[2] >= level ? 4 : 0) |
                     (z[3] >= level ? 8 : 0);
    const std::int64_t bottom = h_edge(i, j), top = h_edge(i + 1, j);
    const std::int64_t left = v_edge(i, j), right = v_edge(i, j + 1);
    switch (code) {
      case 1: case 14: out.push_back({left, bottom}); break;
      case 2: case 13: out.push_back({bottom, right}); break;
      case 3: case 12: out.push_back({left, right}); break;
      case 4: case 11: out.push_back({right, top}); break;
      case 6: case 9: out.push_back({bottom, top}); break;
      case 7: case 8: out.push_back({left, top}); break;
      case 5: case 10: {
        // Saddle: when the centre is on the same side as corners 0 and 2,
        // those corners are joined through the centre and the lines cut
        // off corners 1 and 3; otherwise they cut off corners 0 and 2.
        const bool centre_high = 0.25 * (z[0] + z[1] + z[2] + z[3]) >= level;
        if ((code == 5) == centre_high) {
          out.push_back({bottom, right});  // around corner 1
          out.push_back({top, left});      // around corner 3
        } else {
          out.push_back({left, bottom});   // around corner 0
          out.push_back({right, top});     // around corner 2
        }
        break;
      }
      default: break;  // 0 and 15: not crossed
    }
  }
};

// Joins one level's segments into polylines. The per-edge tables span the
// whole grid but are reset only where a level touched them, so joining many
// sparse levels costs their segments, not the grid size, each.
class Joiner {
 public:
  explicit Joiner(const Grid& g)
      : g_(g), link_(static_cast<size_t>(g.n_edges), {-1, -1}), used_(static_cast<size_t>(g.n_edges), 0) {}

  std::vector<ContourLine> join(const std::vector<Segment>& segments, double level) {
    touched_.clear();
    for (const Segment& s : segments) {
      attach(s[0], s[1]);
      attach(s[1], s[0]);
    }
    // Edges in increasing order, so the chains come out as a scan of the
    // whole grid would find them.
    std::sort(touched_.begin(), touched_.end());
    std::vector<ContourLine> lines;
    // Open chains first (they start at a node with a single neighbour) ...
    for (std::int64_t e : touched_) {
      const auto& l = link_[static_cast<size_t>(e)];
      if (!used_[static_cast<size_t>(e)] && l[1] < 0) walk(e, level, lines);
    }
    // ... then whatever remains are closed loops.
    for (std::int64_t e : touched_)
      if (!used_[static_cast<size_t>(e)]) walk(e, level, lines);
    for (std::int64_t e : touched_) {
      link_[static_cast<size_t>(e)] = {-1, -1};
      used_[static_cast<size_t>(e)] = 0;
    }
    return lines;
  }

 private:
  void attach(std::int64_t from, std::int64_t to) {
    auto& l = link_[static_cast<size_t>(from)];
    if (l[0] < 0) {
      l[0] = to;
      touched_.push_back(from);
    } else {
      l[1] = to;
    }
  }

  void walk(std::int64_t start, double level, std::vector<ContourLine>& lines) {
    chain_.clear();
    std::int64_t prev = -1, cur = start;
    while (cur >= 0 && !used_[static_cast<size_t>(cur)]) {
      used_[static_cast<size_t>(cur)] = 1;
      chain_.push_back(g_.edge_point(cur, level));
      const auto& l = link_[static_cast<size_t>(cur)];
      const std::int64_t next = (l[0] != prev) ? l[0] : l[1];
      prev = cur;
      cur = next;
    }
    const bool closed = cur == start && chain_.size() > 2;
    if (closed) chain_.push_back(chain_.front());
    if (chain_.size() < 2) return;
    ContourLine line(static_cast<Eigen::Index>(chain_.size()), 2);
    for (size_t k = 0; k < chain_.size(); ++k) line.row(static_cast<Eigen::Index>(k)) = chain_[k];
    lines.push_back(std::move(line));
  }

  const Grid& g_;
  std::vector<std::array<std::int64_t, 2>> link_;  // other edge of up to two segments; -1 = none
  std::vector<char> used_;
  std::vector<std::int64_t> touched_;
  std::vector<Eigen::Vector2d> chain_;
};

}  // namespace

std::vector<ContourLine> contour_lines(const VecX& xs, const VecX& ys, const MatX& Z,
                                       double level) {
  require_grid(xs, ys, Z);
  require_finite(level, "level");
  const Grid g{xs, ys, Z};
  std::vector<Segment> segments;
  double z[4];
  for (Eigen::Index i = 0; i + 1 < g.ny; ++i)
    for (Eigen::Index j = 0; j + 1 < g.nx; ++j)
      if (g.corners(i, j, z)) g.cell_segments(i, j, z, level, segments);
  return Joiner(g).join(segments, level);
}

std::vector<std::vector<ContourLine>> contour_lines(const VecX& xs, const VecX& ys, const MatX& Z,
                                                    const std::vector<double>& levels) {
  require_grid(xs, ys, Z);
  require(!levels.empty(), "levels", "must not be empty");
  for (double l : levels) require_finite(l, "levels");
  const Grid g{xs, ys, Z};
  // order[s] = index into `levels` of the s-th smallest level.
  std::vector<size_t> order(levels.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return levels[a] < levels[b]; });
  std::vector<double> sorted(levels.size());
  for (size_t s = 0; s < order.size(); ++s) sorted[s] = levels[order[s]];

  std::vector<std::vector<Segment>> segments(levels.size());
  double z[4];
  for (Eigen::Index i = 0; i + 1 < g.ny; ++i)
    for (Eigen::Index j = 0; j + 1 < g.nx; ++j) {
      if (!g.corners(i, j, z)) continue;
      const double lo = std::min({z[0], z[1], z[2], z[3]}), hi = std::max({z[0], z[1], z[2], z[3]});
      // A level crosses the cell iff some corner is below it and some is at
      // or above it: lo < level <= hi.
      const auto first = std::upper_bound(sorted.begin(), sorted.end(), lo);
      const auto last = std::upper_bound(first, sorted.end(), hi);
      for (auto it = first; it != last; ++it) {
        const size_t s = static_cast<size_t>(it - sorted.begin());
        g.cell_segments(i, j, z, *it, segments[order[s]]);
      }
    }
  Joiner joiner(g);
  std::vector<std::vector<ContourLine>> out(levels.size());
  for (size_t k = 0; k < levels.size(); ++k) out[k] = joiner.join(segments[k], levels[k]);
  return out;
}

}  // namespace motionlab
