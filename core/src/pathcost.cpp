// Via-point path cost (docs/models/p003.md eq. 7, sign corrected); see pathcost.hpp.
#include "motionlab/pathcost.hpp"

#include <cmath>
#include <limits>

namespace motionlab {

namespace {
bool inside_box(const GridMap& m, const Vec2& p) {
  return p.x() >= m.lower().x() && p.y() >= m.lower().y() && p.x() <= m.upper().x() && p.y() <= m.upper().y();
}
}  // namespace

void ViaPointCost::require_free_endpoints(const GridMap& map, const Vec2& start, const Vec2& goal) {
  // bounds are the constructor's check; here only cells marked occupied count
  auto in_obstacle = [&map](const Vec2& p) {
    int r = 0, c = 0;
    map.to_cell(p, r, c);
    return map.in_bounds(r, c) && map.state(r, c) == CellState::occupied;
  };
  if (in_obstacle(start)) invalid("start", "lies in an occupied cell of the map");
  if (in_obstacle(goal)) invalid("goal", "lies in an occupied cell of the map");
}

ViaPointCost::ViaPointCost(const GridMap& map, const Vec2& start, const Vec2& goal, int k, double r_o, double gamma,
                           double c_coll, double inflate)
    : start_(start), goal_(goal), k_(k), r_o_(r_o), gamma_(gamma), c_coll_(c_coll), inflate_(inflate) {
  if (map.width() == 0 || map.height() == 0) invalid("map", "must not be empty");
  require_finite(start, "start");
  require_finite(goal, "goal");
  if (!inside_box(map, start)) invalid("start", "lies outside the map");
  if (!inside_box(map, goal)) invalid("goal", "lies outside the map");
  if (k < 0 || k > 10000) invalid("k", "must lie in 0..10000 (got " + fmt(k) + ")");
  require_nonnegative(r_o, "r_o");
  require_nonnegative(gamma, "gamma");
  require_nonnegative(c_coll, "c_coll");
  require_nonnegative(inflate, "inflate");
  map_ = map;
  inflated_ = map.inflate(inflate);
  width_ = map.width();
  height_ = map.height();
  res_ = map.resolution();
  inv_res_ = 1.0 / res_;
  origin_ = map.origin();
  const MatX C = map.clearance();
  clearance_.resize(static_cast<size_t>(width_) * height_);
  blocked_.resize(clearance_.size());
  for (int r = 0; r < height_; ++r)
    for (int c = 0; c < width_; ++c) {
      clearance_[map.index(r, c)] = C(r, c);
      blocked_[map.index(r, c)] = inflated_.blocked(r, c) ? 1 : 0;
    }
}

inline void ViaPointCost::add_sample(const Vec2& p, PathCostTerms& t) const {
  ++t.samples;
  const double fc = std::floor((p.x() - origin_.x()) * inv_res_);
  const double fr = std::floor((p.y() - origin_.y()) * inv_res_);
  // Bounds on the doubles first: a huge coordinate must not overflow the int cast.
  if (!(fc >= 0 && fr >= 0 && fc < width_ && fr < height_)) {
    // Outside the map: a collision with zero clearance.
    ++t.collisions;
    t.clearance += r_o_;
    return;
  }
  const size_t i = static_cast<size_t>(fr) * width_ + static_cast<size_t>(fc);
  t.collisions += blocked_[i];
  const double d = clearance_[i];
  if (d < r_o_) t.clearance += r_o_ - d;
}

inline void ViaPointCost::add_segment(const Vec2& a, const Vec2& b, PathCostTerms& t) const {
  const Vec2 d = b - a;
  const double L = d.norm();
  t.length += L;
  // Step count capped: a path far outside the map is already hopeless.
  const double steps = std::min(std::max(1.0, std::ceil(L * inv_res_)), 1e6);
  const int n = static_cast<int>(steps);
  const double inv = 1.0 / n;
  for (int j = 0; j < n; ++j) add_sample(a + (j * inv) * d, t);
}

void ViaPointCost::accumulate(const double* x, PathCostTerms& t) const {
  Vec2 prev = start_;
  for (int i = 0; i < k_; ++i) {
    const Vec2 p(x[2 * i], x[2 * i + 1]);
    add_segment(prev, p, t);
    prev = p;
  }
  add_segment(prev, goal_, t);
  add_sample(goal_, t);
  t.cost = t.length + gamma_ * t.clearance + c_coll_ * t.collisions;
}

void ViaPointCost::evaluate(const Eigen::Ref<const MatX>& X, Eigen::Ref<VecX> cost) const {
  if (X.rows() != dim()) invalid("X", "expected " + fmt(dim()) + " rows (2k), got " + fmt(X.rows()));
  if (cost.size() != X.cols()) invalid("cost", "expected " + fmt(X.cols()) + " entries, got " + fmt(cost.size()));
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    if (!X.col(j).allFinite()) {
      cost[j] = std::numeric_limits<double>::infinity();
      continue;
    }
    PathCostTerms t;
    accumulate(X.col(j).data(), t);
    cost[j] = t.cost;
  }
}

void ViaPointCost::check_x(const Eigen::Ref<const VecX>& x) const {
  require_size(x, dim(), "x");
  require_finite(x, "x");
}

PathCostTerms ViaPointCost::terms(const Eigen::Ref<const VecX>& x) const {
  check_x(x);
  PathCostTerms t;
  accumulate(x.data(), t);
  return t;
}

double ViaPointCost::evaluate_one(const Eigen::Ref<const VecX>& x) const { return terms(x).cost; }

MatX ViaPointCost::path(const Eigen::Ref<const VecX>& x) const {
  check_x(x);
  MatX P(k_ + 2, 2);
  P.row(0) = start_.transpose();
  for (int i = 0; i < k_; ++i) P.row(i + 1) << x[2 * i], x[2 * i + 1];
  P.row(k_ + 1) = goal_.transpose();
  return P;
}

double ViaPointCost::length(const Eigen::Ref<const VecX>& x) const {
  const MatX P = path(x);
  double L = 0;
  for (Eigen::Index i = 0; i + 1 < P.rows(); ++i) L += (P.row(i + 1) - P.row(i)).norm();
  return L;
}

VecX ViaPointCost::lower() const {
  VecX v(dim());
  for (int i = 0; i < k_; ++i) v.segment<2>(2 * i) = map_.lower();
  return v;
}

VecX ViaPointCost::upper() const {
  VecX v(dim());
  for (int i = 0; i < k_; ++i) v.segment<2>(2 * i) = map_.upper();
  return v;
}

PathCostTerms polyline_cost(const GridMap& map, const Eigen::Ref<const MatX>& P, double r_o, double gamma,
                            double c_coll, double inflate) {
  require(P.cols() == 2, "path", "must have 2 columns (got " + fmt(P.cols()) + ")");
  require(P.rows() >= 2, "path", "needs at least 2 rows, start and goal (got " + fmt(P.rows()) + ")");
  require_finite(P, "path");
  const Eigen::Index k = P.rows() - 2;
  require(k <= 10000, "path", "has too many vertices (at most 10002)");
  require(map.width() > 0 && map.height() > 0, "map", "must not be empty");
  require(inside_box(map, P.row(0).transpose()), "path", "starts outside the map");
  require(inside_box(map, P.row(P.rows() - 1).transpose()), "path", "ends outside the map");
  const ViaPointCost c(map, P.row(0).transpose(), P.row(P.rows() - 1).transpose(), static_cast<int>(k), r_o, gamma,
                       c_coll, inflate);
  VecX x(2 * k);
  for (Eigen::Index i = 0; i < k; ++i) x.segment<2>(2 * i) = P.row(i + 1).transpose();
  return c.terms(x);
}

}  // namespace motionlab
