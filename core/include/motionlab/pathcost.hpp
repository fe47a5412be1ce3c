// The via-point path cost of docs/models/p003.md (paper eq. 7 with the sign
// corrected so that it is minimised).
//
// A candidate is the decision vector x = (x1, y1, x2, y2, ..., xk, yk) of k
// via points; the path is the polyline start, via 1, ..., via k, goal. Its
// cost is
//
//   f_c = sum_i |p_{i+1} - p_i|  +  gamma * sum_j max(0, r_o - d_j)  +  C_coll * n_coll
//
// Samples j: every segment of length L is cut into n = max(1, ceil(L / res))
// equal steps; the samples are the step starts of every segment plus the
// goal (so consecutive segments do not count their shared vertex twice):
// 1 + sum_i n_i samples. d_j is the clearance (GridMap::clearance, exact
// distance transform of the RAW map, nearest-cell lookup) of the cell
// holding sample j; n_coll counts the samples whose cell is blocked on the
// map INFLATED by the robot radius, or lies outside the map (d_j = 0 there).
//
// Sampling every cell length keeps the cost cheap but can step over a
// blocked cell that a segment only clips at a corner; the planners confirm
// a final path with GridMap::polyline_collides on the inflated map.
#pragma once

#include <vector>

#include "motionlab/objective.hpp"
#include "motionlab/grid.hpp"

namespace motionlab {

struct PathCostTerms {
  double length = 0.0;      // sum of segment lengths (metres)
  double clearance = 0.0;   // sum_j max(0, r_o - d_j) (before gamma)
  int collisions = 0;       // n_coll
  int samples = 0;          // number of samples j
  double cost = 0.0;        // length + gamma * clearance + c_coll * collisions
};

class ViaPointCost : public Objective {
 public:
  // start and goal must lie inside the map's bounds (they may be in an
  // obstacle: the cost then simply counts those samples as collisions, which
  // the core's replanning relies on when the robot stands near a new wall).
  // The user-facing constructors (Python, Octave) call require_free_endpoints
  // first, since for a user a start or goal in an obstacle is invalid input.
  static void require_free_endpoints(const GridMap& map, const Vec2& start, const Vec2& goal);
  ViaPointCost(const GridMap& map, const Vec2& start, const Vec2& goal, int k = 6, double r_o = 0.6,
               double gamma = 1.0, double c_coll = 1000.0, double inflate = 0.2);

  Eigen::Index dim() const override { return 2 * k_; }
  // X is 2k x m (one candidate per column), cost has m entries. Allocation
  // free. A column holding NaN or inf gets cost +inf.
  void evaluate(const Eigen::Ref<const MatX>& X, Eigen::Ref<VecX> cost) const override;
  double evaluate_one(const Eigen::Ref<const VecX>& x) const;
  PathCostTerms terms(const Eigen::Ref<const VecX>& x) const;

  // (k + 2) x 2 polyline: start, the via points, goal.
  MatX path(const Eigen::Ref<const VecX>& x) const;
  double length(const Eigen::Ref<const VecX>& x) const;
  // Decision bounds: the map's bounding box repeated k times (x then y).
  VecX lower() const;
  VecX upper() const;

  int k() const { return k_; }
  double r_o() const { return r_o_; }
  double gamma() const { return gamma_; }
  double c_coll() const { return c_coll_; }
  double inflate() const { return inflate_; }
  const Vec2& start() const { return start_; }
  const Vec2& goal() const { return goal_; }
  const GridMap& map() const { return map_; }
  const GridMap& inflated() const { return inflated_; }

 private:
  void check_x(const Eigen::Ref<const VecX>& x) const;
  // The three terms of one candidate given as a pointer to 2k doubles.
  void accumulate(const double* x, PathCostTerms& t) const;
  void add_segment(const Vec2& a, const Vec2& b, PathCostTerms& t) const;
  void add_sample(const Vec2& p, PathCostTerms& t) const;

  GridMap map_, inflated_;
  Vec2 start_, goal_;
  int k_;
  double r_o_, gamma_, c_coll_, inflate_;
  // Flat row-major copies for the hot loop.
  std::vector<double> clearance_;
  std::vector<std::uint8_t> blocked_;
  int width_, height_;
  double res_, inv_res_;
  Vec2 origin_;
};

// The same cost terms for any polyline P (m x 2, m >= 2, rows start ...
// goal): the via-point cost with k = m - 2 via points. The one place the
// tables score every planner's path (A* cell paths included) on one
// objective. Throws naming `path` for fewer than 2 rows, non-finite entries
// or a first/last vertex outside the map.
PathCostTerms polyline_cost(const GridMap& map, const Eigen::Ref<const MatX>& P, double r_o = 0.6,
                            double gamma = 1.0, double c_coll = 1000.0, double inflate = 0.2);

}  // namespace motionlab
