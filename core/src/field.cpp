// Potential field evaluation (scalar, batch, grid) and the gradient-descent
// planner with oscillation / local-minimum detection and random-walk escape.
#include "motionlab/field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "motionlab/random.hpp"

namespace motionlab {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Points per block in the grid: a block's inputs and outputs stay in L1
// while every obstacle is streamed over it.
constexpr Eigen::Index kChunk = 256;
// Points per culling block inside the kernel (see below).
constexpr Eigen::Index kBlock = 32;
}  // namespace

const OptionTable<PotentialFieldParams>& potential_field_option_table() {
  using P = PotentialFieldParams;
  static const OptionTable<P> t = OptionTable<P>("PotentialField")
                                      .add("zeta", &P::zeta, "attractive gain", positive())
                                      .add("d", &P::d, "distance from the goal where the bowl becomes a cone", positive())
                                      .add("eta", &P::eta, "repulsive gain", positive())
                                      .add("rho0", &P::rho0, "distance of influence of an obstacle, from its rim",
                                           positive());
  return t;
}

void validate(const PotentialFieldParams& p) { potential_field_option_table().validate(p); }

const OptionTable<GradientOptions>& gradient_option_table() {
  using O = GradientOptions;
  // Every iteration stores a path point: 1e7 of them are 160 MB, 1e9 would
  // not fit. The other counts share that bound, which keeps them in an int.
  constexpr double kMaxSteps = 10000000;
  static const OptionTable<O> t =
      OptionTable<O>("plan_gradient")
          .add("step", &O::step, "length of every step", positive())
          .add("goal_tol", &O::goal_tol, "reached when |x - goal| < goal_tol", positive())
          .add("max_iterations", &O::max_iter, "descent plus random-walk steps", within(0, kMaxSteps))
          .add("escape", &O::escape, "random-walk escape from a stuck point")
          .add("seed", &O::seed, "seed of the random walks")
          .add("n_walk", &O::n_walk, "steps per random walk", within(1, kMaxSteps))
          .add("max_escapes", &O::max_escapes, "most random walks", within(0, kMaxSteps))
          .add("oscillation_lag", &O::oscillation_lag,
               "oscillation: back within step/2 of a point visited this many steps earlier", within(1, kMaxSteps))
          .add("progress_window", &O::progress_window,
               "local minimum: no step/2 of progress towards the goal in this many steps", within(1, kMaxSteps));
  return t;
}

void validate(const GradientOptions& o) { gradient_option_table().validate(o); }

PotentialField::PotentialField(const Vec2& goal, const Eigen::Ref<const MatX>& obstacles,
                               const PotentialFieldParams& params)
    : goal_(goal), zeta_(params.zeta), d_(params.d), eta_(params.eta), rho0_(params.rho0) {
  require_finite(goal, "goal");
  validate(params);
  if (obstacles.size() != 0) {
    if (obstacles.cols() != 2 && obstacles.cols() != 3)
      invalid("obstacles", "expected shape (k, 2) for points or (k, 3) for circles (x, y, R), got (" +
                               fmt(obstacles.rows()) + ", " +
                               fmt(obstacles.cols()) + ")");
    require_finite(obstacles, "obstacles");
    circles_ = obstacles.cols() == 3;
    const Eigen::Index k = obstacles.rows();
    ox_.resize(k);
    oy_.resize(k);
    orad_.assign(k, 0.0);
    for (Eigen::Index i = 0; i < k; ++i) {
      ox_[i] = obstacles(i, 0);
      oy_[i] = obstacles(i, 1);
      if (circles_) {
        if (obstacles(i, 2) < 0.0)
          invalid("obstacles", "radius of obstacle " + fmt(i) + " is negative");
        orad_[i] = obstacles(i, 2);
      }
    }
  } else if (obstacles.rows() == 0 && obstacles.cols() == 3) {
    circles_ = true;
  }
  if (clearance(goal_) <= 0.0) invalid("goal", "lies inside (or on) an obstacle");
}

MatX PotentialField::obstacles() const {
  const Eigen::Index k = num_obstacles();
  MatX o(k, circles_ ? 3 : 2);
  for (Eigen::Index i = 0; i < k; ++i) {
    o(i, 0) = ox_[i];
    o(i, 1) = oy_[i];
    if (circles_) o(i, 2) = orad_[i];
  }
  return o;
}

// The one evaluation routine; every public form funnels into it, so the grid,
// the batch and the single-point results agree to the last bit.
// Written with selects rather than branches so the compiler can vectorise
// the point loop.
template <bool Att, bool Rep, bool WantF>
void PotentialField::kernel(const double* px, const double* py, Eigen::Index n, double* U,
                            double* Fx, double* Fy) const {
  const double gx = goal_.x(), gy = goal_.y();
  const double z = zeta_, d = d_;
  const double cone_offset = 0.5 * z * d * d;
  for (Eigen::Index i = 0; i < n; ++i) {
    double u = 0.0, fx = 0.0, fy = 0.0;
    if (Att) {
      const double dx = px[i] - gx, dy = py[i] - gy;
      const double r = std::sqrt(dx * dx + dy * dy);
      const bool bowl = r <= d;
      u = bowl ? 0.5 * z * r * r : d * z * r - cone_offset;
      // In the cone the pull has constant magnitude zeta*d along the unit vector to the goal.
      const double s = bowl ? -z : -d * z / (bowl ? 1.0 : r);
      fx = s * dx;
      fy = s * dy;
    }
    U[i] = u;
    if (WantF) {
      Fx[i] = fx;
      Fy[i] = fy;
    }
  }
  if (!Rep) return;
  const double inv0 = 1.0 / rho0_;
  const double floor = kRhoFloor * rho0_;
  const double half_eta = 0.5 * eta_, eta = eta_;
  const size_t k = ox_.size();
  // Blocks of points: an obstacle whose zone of influence misses the block's
  // bounding box is skipped (it would add exact zeros), which removes most
  // of the work on a grid where each obstacle touches a small area.
  for (Eigen::Index b0 = 0; b0 < n; b0 += kBlock) {
    const Eigen::Index b1 = std::min(n, b0 + kBlock);
    double xlo = px[b0], xhi = px[b0], ylo = py[b0], yhi = py[b0];
    for (Eigen::Index i = b0 + 1; i < b1; ++i) {
      xlo = std::min(xlo, px[i]);
      xhi = std::max(xhi, px[i]);
      ylo = std::min(ylo, py[i]);
      yhi = std::max(yhi, py[i]);
    }
    for (size_t o = 0; o < k; ++o) {
      const double cx = ox_[o], cy = oy_[o], R = orad_[o];
      const double gxb = std::max({xlo - cx, cx - xhi, 0.0});
      const double gyb = std::max({ylo - cy, cy - yhi, 0.0});
      // Small relative margin so rounding can never skip an active pair.
      const double reach = (R + rho0_) * (1.0 + 1e-9);
      if (gxb * gxb + gyb * gyb > reach * reach) continue;
      for (Eigen::Index i = b0; i < b1; ++i) {
        const double ddx = px[i] - cx, ddy = py[i] - cy;
        const double dist = std::sqrt(ddx * ddx + ddy * ddy);
        const double rho = dist - R;
        const bool active = rho <= rho0_;
        const bool inside = rho <= 0.0;
        const double tu = 1.0 / rho - inv0;
        const double u = inside ? kInf : half_eta * tu * tu;
        U[i] += active ? u : 0.0;
        if (WantF) {
          // grad(rho) is the unit vector from the centre; at the centre itself pick +x.
          const bool centre = !(dist > 0.0);
          const double invd = 1.0 / (centre ? 1.0 : dist);
          const double ux = centre ? 1.0 : ddx * invd;
          const double uy = centre ? 0.0 : ddy * invd;
          const double ic = 1.0 / std::max(rho, floor);
          const double mag = eta * (ic - inv0) * ic * ic;
          Fx[i] += active ? mag * ux : 0.0;
          Fy[i] += active ? mag * uy : 0.0;
        }
      }
    }
  }
}

void PotentialField::evaluate(const double* px, const double* py, Eigen::Index n, double* U,
                              double* Fx, double* Fy, FieldPart part) const {
  const bool wantF = Fx != nullptr && Fy != nullptr;
  switch (part) {
    case FieldPart::total:
      wantF ? kernel<true, true, true>(px, py, n, U, Fx, Fy)
            : kernel<true, true, false>(px, py, n, U, Fx, Fy);
      break;
    case FieldPart::attractive:
      wantF ? kernel<true, false, true>(px, py, n, U, Fx, Fy)
            : kernel<true, false, false>(px, py, n, U, Fx, Fy);
      break;
    case FieldPart::repulsive:
      wantF ? kernel<false, true, true>(px, py, n, U, Fx, Fy)
            : kernel<false, true, false>(px, py, n, U, Fx, Fy);
      break;
  }
}

double PotentialField::evaluate(const Vec2& x, Vec2& F, FieldPart part) const {
  require_finite(x, "x");
  double u, fx, fy;
  evaluate(&x.x(), &x.y(), 1, &u, &fx, &fy, part);
  F = Vec2(fx, fy);
  return u;
}

double PotentialField::potential(const Vec2& x, FieldPart part) const {
  require_finite(x, "x");
  double u;
  evaluate(&x.x(), &x.y(), 1, &u, nullptr, nullptr, part);
  return u;
}

Vec2 PotentialField::force(const Vec2& x, FieldPart part) const {
  Vec2 F;
  evaluate(x, F, part);
  return F;
}

VecX PotentialField::potential_batch(const Eigen::Ref<const MatX>& P, FieldPart part) const {
  require_shape(P, -1, 2, "P");
  require_finite(P, "P");
  VecX U(P.rows());
  if (P.rows() > 0) evaluate(P.col(0).data(), P.col(1).data(), P.rows(), U.data(), nullptr, nullptr, part);
  return U;
}

MatX PotentialField::force_batch(const Eigen::Ref<const MatX>& P, FieldPart part) const {
  require_shape(P, -1, 2, "P");
  require_finite(P, "P");
  const Eigen::Index m = P.rows();
  MatX F(m, 2);
  VecX U(m);
  if (m > 0) evaluate(P.col(0).data(), P.col(1).data(), m, U.data(), F.col(0).data(), F.col(1).data(), part);
  return F;
}

void PotentialField::grid(const double* xs, Eigen::Index nx, const double* ys, Eigen::Index ny,
                          double* U, double* Fx, double* Fy, bool row_major) const {
  // The contiguous output direction is the one the inner loop runs along;
  // the other coordinate is constant over a block.
  const Eigen::Index outer = row_major ? ny : nx, inner = row_major ? nx : ny;
  const double* vary = row_major ? xs : ys;
  const double* fixed = row_major ? ys : xs;
  double cbuf[kChunk];
  for (Eigen::Index a = 0; a < outer; ++a) {
    const double c = fixed[a];
    for (Eigen::Index b0 = 0; b0 < inner; b0 += kChunk) {
      const Eigen::Index len = std::min(kChunk, inner - b0);
      std::fill(cbuf, cbuf + len, c);
      const double* vptr = vary + b0;
      const double* px = row_major ? vptr : cbuf;
      const double* py = row_major ? cbuf : vptr;
      const Eigen::Index off = a * inner + b0;
      kernel<true, true, true>(px, py, len, U + off, Fx + off, Fy + off);
    }
  }
}

FieldGrid PotentialField::grid(const Eigen::Ref<const VecX>& xs, const Eigen::Ref<const VecX>& ys) const {
  require_nonempty(xs, "xs");
  require_nonempty(ys, "ys");
  require_finite(xs, "xs");
  require_finite(ys, "ys");
  FieldGrid g;
  g.U.resize(ys.size(), xs.size());
  g.Fx.resize(ys.size(), xs.size());
  g.Fy.resize(ys.size(), xs.size());
  // Ref of a vector may carry an inner stride; copy only in that case.
  VecX xc, yc;
  const double* xp = xs.data();
  const double* yp = ys.data();
  if (xs.innerStride() != 1) { xc = xs; xp = xc.data(); }
  if (ys.innerStride() != 1) { yc = ys; yp = yc.data(); }
  grid(xp, xs.size(), yp, ys.size(), g.U.data(), g.Fx.data(), g.Fy.data(), false);
  return g;
}

double PotentialField::clearance(const Vec2& x) const {
  double best = kInf;
  for (size_t o = 0; o < ox_.size(); ++o) {
    const double rho = std::hypot(x.x() - ox_[o], x.y() - oy_[o]) - orad_[o];
    best = std::min(best, rho);
  }
  return best;
}

bool PotentialField::segment_free(const Vec2& a, const Vec2& b) const {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  for (size_t o = 0; o < ox_.size(); ++o) {
    const Vec2 c(ox_[o], oy_[o]);
    // Closest point of the segment to the centre.
    double t = len2 > 0.0 ? (c - a).dot(ab) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    if ((a + t * ab - c).norm() - orad_[o] <= 0.0) return false;
  }
  return true;
}

// ---- planner ----------------------------------------------------------------


namespace {

// Spatial hash of path points with cells of size step/2: a revisit within
// step/2 can only be in the 3x3 block of cells around the query. Buckets are
// chained through `next` (one int per point); different cells sharing a
// bucket only cost an extra distance test.
class PointHash {
 public:
  PointHash(double cell, size_t expected) : inv_cell_(1.0 / cell) {
    size_t nb = 64;
    while (nb < 2 * expected && nb < (size_t(1) << 18)) nb <<= 1;
    head_.assign(nb, -1);
    mask_ = nb - 1;
  }
  void insert(int idx, double x, double y) {
    if (static_cast<size_t>(idx) >= next_.size()) next_.resize(idx + 1, -1);
    const size_t b = bucket(cell(x), cell(y));
    next_[idx] = head_[b];
    head_[b] = idx;
  }
  // True when some inserted point lies within sqrt(r2) of (x, y).
  bool any_within(double x, double y, double r2, const std::vector<double>& px,
                  const std::vector<double>& py) const {
    const long long cx = cell(x), cy = cell(y);
    for (long long ix = cx - 1; ix <= cx + 1; ++ix)
      for (long long iy = cy - 1; iy <= cy + 1; ++iy)
        for (int j = head_[bucket(ix, iy)]; j >= 0; j = next_[j]) {
          const double dx = px[j] - x, dy = py[j] - y;
          if (dx * dx + dy * dy < r2) return true;
        }
    return false;
  }

 private:
  long long cell(double v) const { return static_cast<long long>(std::floor(v * inv_cell_)); }
  size_t bucket(long long ix, long long iy) const {
    const unsigned long long h = static_cast<unsigned long long>(ix) * 0x9E3779B97F4A7C15ULL ^
                                 static_cast<unsigned long long>(iy) * 0xC2B2AE3D27D4EB4FULL;
    return static_cast<size_t>((h ^ (h >> 29)) & mask_);
  }
  double inv_cell_;
  size_t mask_;
  std::vector<int> head_, next_;
};

}  // namespace

GradientPath plan_gradient(const PotentialField& field, const Vec2& start, const GradientOptions& opt) {
  require_finite(start, "start");
  validate(opt);
  if (field.clearance(start) <= 0.0) invalid("start", "lies inside (or on) an obstacle");

  const Vec2 goal = field.goal();
  const double step = opt.step;
  const double r2 = 0.25 * step * step;  // revisit radius step/2, squared
  const double ftol = kForceTol * field.zeta() * std::min(opt.goal_tol, field.d());

  GradientPath res;
  std::vector<double> px, py;
  std::vector<char> walk;  // 1 for random-walk points (kept out of the revisit test)
  const size_t expect = std::min<size_t>(static_cast<size_t>(opt.max_iter) + 1, 1u << 20);
  px.reserve(expect);
  py.reserve(expect);
  walk.reserve(expect);
  PointHash hash(0.5 * step, expect);
  int hashed = 0;  // points [0, hashed) have been offered to the hash

  auto push = [&](const Vec2& p, bool is_walk) {
    px.push_back(p.x());
    py.push_back(p.y());
    walk.push_back(is_walk ? 1 : 0);
  };

  std::mt19937_64 rng(opt.seed);  // walk directions: 2 pi * rnd::uniform01 (random.hpp)

  Vec2 x = start;
  push(x, false);
  double dist = (x - goal).norm();
  double best = dist;
  int last_improve = 0;
  bool done = dist < opt.goal_tol;
  if (done) res.status = PlanStatus::reached;

  // Handles a stuck point: either give up with `why`, or random-walk away
  // from it. Returns true when planning is over.
  auto stuck = [&](PlanStatus why) -> bool {
    if (!opt.escape || res.escapes >= opt.max_escapes) {
      res.status = why;
      return true;
    }
    ++res.escapes;
    const int begin = static_cast<int>(px.size()) - 1;
    bool over = false;
    for (int s = 0; s < opt.n_walk; ++s) {
      if (res.iterations >= opt.max_iter) {
        res.status = PlanStatus::max_iterations;
        over = true;
        break;
      }
      // Up to 64 tries to find a direction that does not run into an obstacle;
      // if none is found this walk step is skipped.
      for (int tries = 0; tries < 64; ++tries) {
        const double a = rnd::uniform(rng, 0.0, 6.283185307179586);
        const Vec2 cand = x + step * Vec2(std::cos(a), std::sin(a));
        if (field.segment_free(x, cand)) {
          x = cand;
          push(x, true);
          ++res.iterations;
          break;
        }
      }
      dist = (x - goal).norm();
      if (dist < opt.goal_tol) {
        res.status = PlanStatus::reached;
        over = true;
        break;
      }
    }
    const int end = static_cast<int>(px.size());
    if (end - begin >= 2) res.walk_segments.emplace_back(begin, end);
    best = dist;
    last_improve = res.iterations;
    return over;
  };

  while (!done) {
    if (res.iterations >= opt.max_iter) {
      res.status = PlanStatus::max_iterations;
      break;
    }
    const Vec2 F = field.force(x);
    const double fn = F.norm();
    if (!(fn >= ftol)) {  // forces balance: a stationary point of U
      done = stuck(PlanStatus::local_minimum);
      continue;
    }
    const Vec2 xn = x + (step / fn) * F;
    if (!field.segment_free(x, xn)) {  // the step would run into an obstacle
      done = stuck(PlanStatus::local_minimum);
      continue;
    }
    x = xn;
    push(x, false);
    ++res.iterations;
    dist = (x - goal).norm();
    if (dist < opt.goal_tol) {
      res.status = PlanStatus::reached;
      break;
    }
    // Offer every descent point at least oscillation_lag steps old to the hash.
    const int n = static_cast<int>(px.size()) - 1;  // index of x
    for (; hashed <= n - opt.oscillation_lag; ++hashed)
      if (!walk[hashed]) hash.insert(hashed, px[hashed], py[hashed]);
    if (hash.any_within(x.x(), x.y(), r2, px, py)) {
      done = stuck(PlanStatus::oscillation);
      continue;
    }
    if (dist < best - 0.5 * step) {
      best = dist;
      last_improve = res.iterations;
    } else if (res.iterations - last_improve >= opt.progress_window) {
      done = stuck(PlanStatus::local_minimum);
      continue;
    }
  }

  const Eigen::Index k = static_cast<Eigen::Index>(px.size());
  res.path.resize(k, 2);
  for (Eigen::Index i = 0; i < k; ++i) {
    res.path(i, 0) = px[i];
    res.path(i, 1) = py[i];
  }
  res.final_distance = (x - goal).norm();
  return res;
}

}  // namespace motionlab
