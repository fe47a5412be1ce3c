// Marching squares with edge-keyed joining.
//
// Every crossing lives on a grid edge, and a grid edge is shared by at most
// two cells, so each crossing has at most two segments attached. Keying
// segments by edge index turns joining into walking a graph whose nodes all
// have degree <= 2: open chains start at degree-1 nodes, the rest are loops.
#include "motionlab/contour.hpp"

#include <array>
#include <cmath>
#include <cstdint>

namespace motionlab {
namespace {

void require_increasing(const VecX& v, const char* name) {
  require(v.size() >= 2, name, "needs at least 2 grid values, got " + fmt(v.size()));
  require_finite(v, name);
  for (Eigen::Index i = 1; i < v.size(); ++i)
    require(v[i] > v[i - 1], name, "must be strictly increasing");
}

}  // namespace

std::vector<ContourLine> contour_lines(const VecX& xs, const VecX& ys, const MatX& Z,
                                       double level) {
  require_increasing(xs, "xs");
  require_increasing(ys, "ys");
  require_shape(Z, ys.size(), xs.size(), "Z");
  require_finite(level, "level");

  const Eigen::Index nx = xs.size(), ny = ys.size();
  // Edge numbering: horizontal edge (i, j) joins nodes (i, j)-(i, j+1);
  // vertical edge (i, j) joins (i, j)-(i+1, j).
  const std::int64_t n_h = static_cast<std::int64_t>(ny) * (nx - 1);
  auto h_edge = [&](Eigen::Index i, Eigen::Index j) { return std::int64_t(i) * (nx - 1) + j; };
  auto v_edge = [&](Eigen::Index i, Eigen::Index j) { return n_h + std::int64_t(i) * nx + j; };
  const std::int64_t n_edges = n_h + static_cast<std::int64_t>(ny - 1) * nx;

  // Up to two neighbours (other edge of a segment) per edge; -1 = none.
  std::vector<std::array<std::int64_t, 2>> link(static_cast<size_t>(n_edges), {-1, -1});

  auto crossing = [&](double za, double zb, double a, double b) {
    const double t = (level - za) / (zb - za);
    return a + t * (b - a);
  };
  auto edge_point = [&](std::int64_t e) -> Eigen::Vector2d {
    if (e < n_h) {
      const Eigen::Index i = e / (nx - 1), j = e % (nx - 1);
      return {crossing(Z(i, j), Z(i, j + 1), xs[j], xs[j + 1]), ys[i]};
    }
    const std::int64_t k = e - n_h;
    const Eigen::Index i = k / nx, j = k % nx;
    return {xs[j], crossing(Z(i, j), Z(i + 1, j), ys[i], ys[i + 1])};
  };
  auto connect = [&](std::int64_t a, std::int64_t b) {
    auto attach = [&](std::int64_t from, std::int64_t to) {
      auto& l = link[static_cast<size_t>(from)];
      if (l[0] < 0) l[0] = to; else l[1] = to;
    };
    attach(a, b);
    attach(b, a);
  };

  for (Eigen::Index i = 0; i + 1 < ny; ++i) {
    for (Eigen::Index j = 0; j + 1 < nx; ++j) {
      // Corners counter-clockwise from (x_j, y_i).
      const double z0 = Z(i, j), z1 = Z(i, j + 1), z2 = Z(i + 1, j + 1), z3 = Z(i + 1, j);
      if (!(std::isfinite(z0) && std::isfinite(z1) && std::isfinite(z2) && std::isfinite(z3)))
        continue;
      const int code = (z0 >= level ? 1 : 0) | (z1 >= level ? 2 : 0) | (z2 >= level ? 4 : 0) |
                       (z3 >= level ? 8 : 0);
      if (code == 0 || code == 15) continue;
      const std::int64_t bottom = h_edge(i, j), top = h_edge(i + 1, j);
      const std::int64_t left = v_edge(i, j), right = v_edge(i, j + 1);
      switch (code) {
        case 1: case 14: connect(left, bottom); break;
        case 2: case 13: connect(bottom, right); break;
        case 3: case 12: connect(left, right); break;
        case 4: case 11: connect(right, top); break;
        case 6: case 9: connect(bottom, top); break;
        case 7: case 8: connect(left, top); break;
        case 5: case 10: {
          // Saddle: when the centre is on the same side as corners 0 and 2,
          // those corners are joined through the centre and the lines cut
          // off corners 1 and 3; otherwise they cut off corners 0 and 2.
          const bool centre_high = 0.25 * (z0 + z1 + z2 + z3) >= level;
          const bool join_02 = (code == 5) == centre_high;
          if (join_02) {
            connect(bottom, right);  // around corner 1
            connect(top, left);      // around corner 3
          } else {
            connect(left, bottom);   // around corner 0
            connect(right, top);     // around corner 2
          }
          break;
        }
        default: break;
      }
    }
  }

  std::vector<ContourLine> lines;
  std::vector<char> used(static_cast<size_t>(n_edges), 0);
  std::vector<Eigen::Vector2d> chain;
  auto walk = [&](std::int64_t start) {
    chain.clear();
    std::int64_t prev = -1, cur = start;
    while (cur >= 0 && !used[static_cast<size_t>(cur)]) {
      used[static_cast<size_t>(cur)] = 1;
      chain.push_back(edge_point(cur));
      const auto& l = link[static_cast<size_t>(cur)];
      std::int64_t next = (l[0] != prev) ? l[0] : l[1];
      prev = cur;
      cur = next;
    }
    const bool closed = cur == start && chain.size() > 2;
    if (closed) chain.push_back(chain.front());
    if (chain.size() < 2) return;
    ContourLine line(static_cast<Eigen::Index>(chain.size()), 2);
    for (size_t k = 0; k < chain.size(); ++k) line.row(static_cast<Eigen::Index>(k)) = chain[k];
    lines.push_back(std::move(line));
  };
  // Open chains first (they start at a node with a single neighbour) ...
  for (std::int64_t e = 0; e < n_edges; ++e) {
    const auto& l = link[static_cast<size_t>(e)];
    if (!used[static_cast<size_t>(e)] && l[0] >= 0 && l[1] < 0) walk(e);
  }
  // ... then whatever remains are closed loops.
  for (std::int64_t e = 0; e < n_edges; ++e)
    if (!used[static_cast<size_t>(e)] && link[static_cast<size_t>(e)][0] >= 0) walk(e);
  return lines;
}

}  // namespace motionlab
