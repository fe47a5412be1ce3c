// Mecanum kinematics and the speed-limited holonomic path follower (docs/models/p003.md).
#include "motionlab/mobile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "motionlab/evolution.hpp"  // rnd:: portable draws

namespace motionlab {

// ---- mecanum ---------------------------------------------------------------

const OptionTable<MecanumParams>& mecanum_option_table() {
  using O = MecanumParams;
  static const OptionTable<O> t = OptionTable<O>("Mecanum")
                                      .add("r", &O::r, "wheel radius, m", positive())
                                      .add("half_wheelbase", &O::half_wheelbase, "half the front-rear wheel distance, m", positive())
                                      .add("half_track", &O::half_track, "half the left-right wheel distance, m", positive());
  return t;
}

Mecanum::Mecanum(const MecanumParams& p) : r_(p.r), lx_(p.half_wheelbase), ly_(p.half_track) {
  mecanum_option_table().validate(p);
}

Mecanum::Mecanum(double r, double half_wheelbase, double half_track)
    : Mecanum(MecanumParams{r, half_wheelbase, half_track}) {}

Eigen::Matrix<double, 4, 3> Mecanum::inverse_matrix() const {
  const double k = lx_ + ly_;
  Eigen::Matrix<double, 4, 3> J;
  J << 1, -1, -k,  //
      1, 1, k,     //
      1, 1, -k,    //
      1, -1, k;
  return J / r_;
}

Eigen::Matrix<double, 3, 4> Mecanum::forward_matrix() const {
  // (J^T J)^-1 J^T in closed form: the columns of J are orthogonal.
  const double k = lx_ + ly_;
  Eigen::Matrix<double, 3, 4> F;
  F << 1, 1, 1, 1,  //
      -1, 1, 1, -1,  //
      -1 / k, 1 / k, -1 / k, 1 / k;
  return F * (r_ / 4.0);
}

Vec4 Mecanum::inverse(const Vec3& twist) const {
  require_finite(twist, "twist");
  return inverse_matrix() * twist;
}

Vec3 Mecanum::forward(const Vec4& wheels) const {
  require_finite(wheels, "wheels");
  return forward_matrix() * wheels;
}

MatX Mecanum::inverse_batch(const Eigen::Ref<const MatX>& twists) const {
  require_shape(twists, -1, 3, "twists");
  require_finite(twists, "twists");
  return twists * inverse_matrix().transpose();
}

MatX Mecanum::forward_batch(const Eigen::Ref<const MatX>& wheels) const {
  require_shape(wheels, -1, 4, "wheels");
  require_finite(wheels, "wheels");
  return wheels * forward_matrix().transpose();
}

// ---- speed profile -----------------------------------------------------------

SpeedProfile::SpeedProfile(const Eigen::Ref<const MatX>& path, double v_max, double a_max, double v0)
    : v_max_(v_max), a_max_(a_max) {
  require_shape(path, -1, 2, "path");
  require_nonempty(path, "path");
  require_finite(path, "path");
  require_positive(v_max, "v_max");
  require_positive(a_max, "a_max");
  require_nonnegative(v0, "v0");

  // Drop repeated points: a zero-length segment has no direction.
  std::vector<Eigen::Index> keep{0};
  for (Eigen::Index i = 1; i < path.rows(); ++i)
    if ((path.row(i) - path.row(keep.back())).squaredNorm() > 0.0) keep.push_back(i);
  const std::size_t n = keep.size();
  P_.resize(static_cast<Eigen::Index>(n), 2);
  for (std::size_t i = 0; i < n; ++i) P_.row(static_cast<Eigen::Index>(i)) = path.row(keep[i]);

  s_.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i)
    s_[i] = s_[i - 1] + (P_.row(static_cast<Eigen::Index>(i)) - P_.row(static_cast<Eigen::Index>(i - 1))).norm();

  // Vertex caps: v0 at the start, the corner rule inside, rest at the end.
  v_.assign(n, 0.0);
  v_[0] = std::min(v0, v_max);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec2 d0 = (P_.row(static_cast<Eigen::Index>(i)) - P_.row(static_cast<Eigen::Index>(i - 1))).transpose();
    const Vec2 d1 = (P_.row(static_cast<Eigen::Index>(i + 1)) - P_.row(static_cast<Eigen::Index>(i))).transpose();
    const double c = std::clamp(d0.dot(d1) / (d0.norm() * d1.norm()), -1.0, 1.0);
    v_[i] = v_max * 0.5 * (1.0 + c);
  }
  // Backward pass: every vertex must be able to brake to the next cap;
  // forward pass: no vertex faster than the previous one can accelerate to.
  for (std::size_t i = n - 1; i-- > 0;)
    v_[i] = std::min(v_[i], std::sqrt(v_[i + 1] * v_[i + 1] + 2.0 * a_max * (s_[i + 1] - s_[i])));
  for (std::size_t i = 0; i + 1 < n; ++i)
    v_[i + 1] = std::min(v_[i + 1], std::sqrt(v_[i] * v_[i] + 2.0 * a_max * (s_[i + 1] - s_[i])));

  t_.assign(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) t_[i + 1] = t_[i] + segment_time(i);
}

// Peak speed of segment i: accelerate from v_i, brake to v_{i+1}, capped at v_max.
static inline double peak_speed(double va, double vb, double L, double a, double vmax) {
  return std::min(vmax, std::sqrt(std::max(0.0, (2.0 * a * L + va * va + vb * vb) * 0.5)));
}

double SpeedProfile::segment_time(std::size_t i) const {
  const double va = v_[i], vb = v_[i + 1], L = s_[i + 1] - s_[i], a = a_max_;
  const double vc = std::max({peak_speed(va, vb, L, a, v_max_), va, vb});
  const double d1 = (vc * vc - va * va) / (2 * a), d3 = (vc * vc - vb * vb) / (2 * a);
  const double d2 = std::max(0.0, L - d1 - d3);
  return (vc - va) / a + (vc - vb) / a + (vc > 0 ? d2 / vc : 0.0);
}

void SpeedProfile::segment_state(std::size_t i, double tau, double& ds, double& v) const {
  const double va = v_[i], vb = v_[i + 1], L = s_[i + 1] - s_[i], a = a_max_;
  const double vc = std::max({peak_speed(va, vb, L, a, v_max_), va, vb});
  const double t1 = (vc - va) / a, t3 = (vc - vb) / a;
  const double d1 = (vc * vc - va * va) / (2 * a), d3 = (vc * vc - vb * vb) / (2 * a);
  const double d2 = std::max(0.0, L - d1 - d3);
  const double t2 = vc > 0 ? d2 / vc : 0.0;
  if (tau <= t1) {
    v = va + a * tau;
    ds = va * tau + 0.5 * a * tau * tau;
  } else if (tau <= t1 + t2) {
    v = vc;
    ds = d1 + vc * (tau - t1);
  } else {
    const double u = std::min(tau - t1 - t2, t3);
    v = vc - a * u;
    ds = d1 + d2 + vc * u - 0.5 * a * u * u;
  }
  ds = std::clamp(ds, 0.0, L);
}

void SpeedProfile::state(double t, Vec2& position, Vec2& velocity, double* arc) const {
  const std::size_t n = t_.size();
  if (n == 0) {
    position.setZero();
    velocity.setZero();
    if (arc) *arc = 0.0;
    return;
  }
  if (n == 1 || t >= t_.back()) {
    position = P_.row(static_cast<Eigen::Index>(n - 1)).transpose();
    velocity.setZero();
    if (arc) *arc = s_.back();
    return;
  }
  t = std::max(t, 0.0);
  // Segment i holds t in [t_i, t_{i+1}).
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  double ds, v;
  segment_state(i, t - t_[i], ds, v);
  const Vec2 a = P_.row(static_cast<Eigen::Index>(i)).transpose();
  const Vec2 b = P_.row(static_cast<Eigen::Index>(i + 1)).transpose();
  const Vec2 u = (b - a) / (s_[i + 1] - s_[i]);
  position = a + ds * u;
  velocity = v * u;
  if (arc) *arc = s_[i] + ds;
}

const OptionTable<FollowOptions>& follow_option_table() {
  using O = FollowOptions;
  static const OptionTable<O> t = OptionTable<O>("follow_path")
                                      .add("v_max", &O::v_max, "speed limit along the path, m/s", positive())
                                      .add("a_max", &O::a_max, "acceleration limit, m/s^2", positive())
                                      .add("dt", &O::dt, "sampling period of the trajectory, s", positive())
                                      .add("v0", &O::v0, "speed at the start, m/s (capped by the profile)", non_negative());
  return t;
}

FollowResult follow_path(const Eigen::Ref<const MatX>& path, const FollowOptions& options) {
  follow_option_table().validate(options);
  const SpeedProfile prof(path, options.v_max, options.a_max, options.v0);
  FollowResult r;
  r.time = prof.duration();
  r.length = prof.length();
  const double steps = std::ceil(r.time / options.dt - 1e-9);
  require(steps < 1e8, "dt", "too small for a path that takes " + fmt(r.time) + " s");
  const Eigen::Index m = static_cast<Eigen::Index>(steps) + 1;
  r.trajectory.resize(m, 3);
  r.velocity.resize(m, 2);
  Vec2 p, v;
  for (Eigen::Index k = 0; k < m; ++k) {
    const double t = k + 1 == m ? r.time : static_cast<double>(k) * options.dt;
    prof.state(t, p, v);
    r.trajectory.row(k) << t, p.x(), p.y();
    r.velocity.row(k) = v.transpose();
  }
  return r;
}

}  // namespace motionlab

namespace motionlab {

// ---- LiDAR -------------------------------------------------------------------

const OptionTable<LidarOptions>& lidar_option_table() {
  using O = LidarOptions;
  static const OptionTable<O> t =
      OptionTable<O>("Lidar")
          .add("range_min", &O::range_min, "shorter returns are dropped, m", non_negative())
          .add("range_max", &O::range_max, "longer returns are dropped, m", positive())
          .add("fov", &O::fov, "field of view, rad (at most 2 pi)", positive())
          .add("step", &O::step, "angle between beams, rad", positive())
          .add("rate", &O::rate, "scans per second", positive())
          .add("noise_sigma", &O::noise_sigma, "Gaussian range noise, m", non_negative())
          .add("seed", &O::seed, "seed of the noise")
          .rule([](const O& o) {
            require(o.range_max > o.range_min, "range_max", "must be above range_min (got " + fmt(o.range_max) + ")");
            require(o.fov <= 2.0 * O::kPi + 1e-12, "fov", "must be at most 2 pi (got " + fmt(o.fov) + ")");
            require(o.fov / o.step < 1e6, "step", "too small: more than a million beams");
          });
  return t;
}

Lidar::Lidar(double range_min, double range_max, double fov, double step, double rate, double noise_sigma,
             std::uint64_t seed)
    : Lidar(LidarOptions{range_min, range_max, fov, step, rate, noise_sigma, seed}) {}

Lidar::Lidar(const LidarOptions& o)
    : range_min_(o.range_min), range_max_(o.range_max), fov_(o.fov), step_(o.step), rate_(o.rate),
      noise_sigma_(o.noise_sigma), seed_(o.seed), rng_(o.seed) {
  lidar_option_table().validate(o);
  // The small slack keeps 240 deg / (360/1024 deg) steps at 683 beams despite rounding.
  beams_ = static_cast<int>(std::floor(o.fov / o.step + 1e-9)) + 1;
}

VecX Lidar::beam_angles() const {
  VecX a(beams_);
  for (int k = 0; k < beams_; ++k) a[k] = -0.5 * fov_ + k * step_;
  return a;
}

void Lidar::reset(std::uint64_t seed) {
  seed_ = seed;
  rng_.seed(seed);
}

double Lidar::cast_ray(const GridMap& map, const Vec2& p, double angle, double max_range, int* row_out,
                       int* col_out) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double res = map.resolution();
  const double gx = (p.x() - map.origin().x()) / res, gy = (p.y() - map.origin().y()) / res;
  int col = static_cast<int>(std::floor(gx)), row = static_cast<int>(std::floor(gy));
  if (!map.in_bounds(row, col)) return inf;
  const double c = std::cos(angle), s = std::sin(angle);
  const int sx = c > 0 ? 1 : (c < 0 ? -1 : 0), sy = s > 0 ? 1 : (s < 0 ? -1 : 0);
  // Distance along the ray to the next vertical / horizontal cell boundary,
  // and the distance between successive ones.
  double tx = sx > 0 ? (col + 1 - gx) * res / c : (sx < 0 ? (gx - col) * res / -c : inf);
  double ty = sy > 0 ? (row + 1 - gy) * res / s : (sy < 0 ? (gy - row) * res / -s : inf);
  const double dx = sx != 0 ? res / std::abs(c) : inf, dy = sy != 0 ? res / std::abs(s) : inf;
  double t = 0.0;
  for (;;) {
    if (map.state(row, col) == CellState::occupied) {
      if (row_out) *row_out = row;
      if (col_out) *col_out = col;
      return t;
    }
    if (tx <= ty) {
      t = tx;
      tx += dx;
      col += sx;
    } else {
      t = ty;
      ty += dy;
      row += sy;
    }
    if (t > max_range || !map.in_bounds(row, col)) return inf;
  }
}

LidarScan Lidar::scan(const GridMap& map, const Vec3& pose) { return scan(map, pose, rng_); }

LidarScan Lidar::scan(const GridMap& map, const Vec3& pose, std::mt19937_64& rng) const {
  require_finite(pose, "pose");
  require(map.width() > 0 && map.height() > 0, "map", "is empty");
  LidarScan out;
  out.angles.resize(beams_);
  out.ranges.resize(beams_);
  out.hit.resize(beams_);
  MatX pts(beams_, 2);
  CellMat cells(beams_, 2);
  int h = 0;
  const Vec2 p(pose.x(), pose.y());
  for (int k = 0; k < beams_; ++k) {
    const double a = pose.z() - 0.5 * fov_ + k * step_;
    out.angles[k] = a;
    int row = -1, col = -1;
    double r = cast_ray(map, p, a, range_max_, &row, &col);
    const bool ok = std::isfinite(r) && r >= range_min_ && r <= range_max_;
    if (ok && noise_sigma_ > 0.0) r = std::clamp(r + noise_sigma_ * rnd::normal(rng), range_min_, range_max_);
    out.hit[k] = ok;
    out.ranges[k] = ok ? r : std::numeric_limits<double>::infinity();
    if (ok) {
      pts.row(h) << p.x() + r * std::cos(a), p.y() + r * std::sin(a);
      cells.row(h) << row, col;
      ++h;
    }
  }
  out.points = pts.topRows(h);
  out.cells = cells.topRows(h);
  return out;
}

}  // namespace motionlab
