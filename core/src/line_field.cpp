// Line-obstacle potential field (docs/models/p000.md).
#include "motionlab/line_field.hpp"

#include <cmath>
#include <string>

namespace motionlab {

const OptionTable<LineFieldParams>& line_field_option_table() {
  using P = LineFieldParams;
  static const OptionTable<P> t =
      OptionTable<P>("LineObstacleField")
          .add("s", &P::s, "distance of influence", positive())
          .add("r", &P::r, "distance of imminent contact (r < s)", positive())
          .add("beta", &P::beta, "slope of Po in the influence zone", positive())
          .add("m", &P::m, "slope of Po in the contact zone (m > beta)")
          .rule([](const P& p) {
            if (!(p.r < p.s)) invalid("r", "must be smaller than s (got r = " + fmt(p.r) + ", s = " + fmt(p.s) + ")");
            if (!(p.m > p.beta))
              invalid("m", "must be larger than beta (got m = " + fmt(p.m) + ", beta = " + fmt(p.beta) + ")");
          });
  return t;
}

void validate(const LineFieldParams& p) { line_field_option_table().validate(p); }

void require_goal_off_segments(const LineObstacleField& f) {
  for (std::size_t i = 0; i < f.segments().size(); ++i)
    if (point_segment_distance(f.goal(), f.segments()[i].a, f.segments()[i].b).distance == 0.0)
      invalid("goal", "lies on obstacle segment " + std::to_string(i));
}

LineObstacleField::LineObstacleField(const Eigen::Ref<const MatX>& segments, const Vec2& goal,
                                     const LineFieldParams& params)
    : goal_(goal), params_(params) {
  if (segments.size() != 0) {
    require_shape(segments, -1, 4, "segments");
    require_finite(segments, "segments");
    segments_.reserve(static_cast<size_t>(segments.rows()));
    for (Eigen::Index i = 0; i < segments.rows(); ++i)
      segments_.emplace_back(Vec2(segments(i, 0), segments(i, 1)), Vec2(segments(i, 2), segments(i, 3)));
  }
  init();
}

LineObstacleField::LineObstacleField(const std::vector<Segment>& segments, const Vec2& goal,
                                     const LineFieldParams& params)
    : segments_(segments), goal_(goal), params_(params) {
  for (const Segment& s : segments_)
    if (!s.a.allFinite() || !s.b.allFinite()) invalid("segments", "must contain only finite values (found NaN or inf)");
  init();
}

void LineObstacleField::init() {
  require_finite(goal_, "goal");
  validate(params_);
}

MatX LineObstacleField::segments_matrix() const {
  MatX m(num_segments(), 4);
  for (Eigen::Index i = 0; i < num_segments(); ++i) {
    const Segment& s = segments_[static_cast<size_t>(i)];
    m.row(i) << s.a.x(), s.a.y(), s.b.x(), s.b.y();
  }
  return m;
}

double LineObstacleField::repulsive_unchecked(double x, double y) const noexcept {
  const Vec2 p(x, y);
  const double s2 = params_.s * params_.s;
  double po = 0.0;
  for (const Segment& sg : segments_) {
    // Squared distance first: most segments are beyond s for most points.
    const double d2 = point_segment_distance2(p, sg.a, sg.b);
    if (d2 >= s2) continue;
    po += line_obstacle_potential(std::sqrt(d2), params_);
  }
  return po;
}

void LineObstacleField::evaluate(const double* px, const double* py, Eigen::Index n, double* value,
                                 double* gx, double* gy, FieldPart part) const noexcept {
  const bool att = part != FieldPart::repulsive, rep = part != FieldPart::attractive;
  const bool want_g = gx != nullptr && gy != nullptr;
  const double s2 = params_.s * params_.s;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec2 p(px[i], py[i]);
    double v = 0.0, g0 = 0.0, g1 = 0.0;
    if (att) {
      const Vec2 e = p - goal_;
      const double d = e.norm();
      v = d;
      if (d > 0.0) {  // grad |x - goal| is the unit vector from the goal; 0 at the goal
        g0 = e.x() / d;
        g1 = e.y() / d;
      }
    }
    if (rep) {
      for (const Segment& sg : segments_) {
        if (!want_g) {
          const double d2 = point_segment_distance2(p, sg.a, sg.b);
          if (d2 < s2) v += line_obstacle_potential(std::sqrt(d2), params_);
          continue;
        }
        const PointSegmentDistance d = point_segment_distance(p, sg.a, sg.b);
        if (d.distance >= params_.s) continue;
        v += line_obstacle_potential(d.distance, params_);
        const double k = line_obstacle_slope(d.distance, params_);
        g0 += k * d.direction.x();
        g1 += k * d.direction.y();
      }
    }
    value[i] = v;
    if (want_g) {
      gx[i] = g0;
      gy[i] = g1;
    }
  }
}

double LineObstacleField::potential(const Vec2& x, FieldPart part) const {
  require_finite(x, "x");
  double v;
  evaluate(&x.x(), &x.y(), 1, &v, nullptr, nullptr, part);
  return v;
}

Vec2 LineObstacleField::gradient(const Vec2& x, FieldPart part) const {
  require_finite(x, "x");
  double v, g0, g1;
  evaluate(&x.x(), &x.y(), 1, &v, &g0, &g1, part);
  return Vec2(g0, g1);
}

Vec2 LineObstacleField::repulsive_vector(const Vec2& x) const {
  require_finite(x, "x");
  Vec2 out = Vec2::Zero();
  for (const Segment& sg : segments_) {
    const PointSegmentDistance d = point_segment_distance(x, sg.a, sg.b);
    out += line_obstacle_potential(d.distance, params_) * d.direction;
  }
  return out;
}

VecX LineObstacleField::potential_batch(const Eigen::Ref<const MatX>& P, FieldPart part) const {
  require_shape(P, -1, 2, "P");
  require_finite(P, "P");
  VecX v(P.rows());
  if (P.rows() > 0) evaluate(P.col(0).data(), P.col(1).data(), P.rows(), v.data(), nullptr, nullptr, part);
  return v;
}

MatX LineObstacleField::gradient_batch(const Eigen::Ref<const MatX>& P, FieldPart part) const {
  require_shape(P, -1, 2, "P");
  require_finite(P, "P");
  const Eigen::Index m = P.rows();
  MatX G(m, 2);
  VecX v(m);
  if (m > 0) evaluate(P.col(0).data(), P.col(1).data(), m, v.data(), G.col(0).data(), G.col(1).data(), part);
  return G;
}

MatX LineObstacleField::repulsive_vector_batch(const Eigen::Ref<const MatX>& P) const {
  require_shape(P, -1, 2, "P");
  require_finite(P, "P");
  MatX V(P.rows(), 2);
  for (Eigen::Index i = 0; i < P.rows(); ++i) V.row(i) = repulsive_vector(P.row(i).transpose()).transpose();
  return V;
}

void LineObstacleField::grid(const double* xs, Eigen::Index nx, const double* ys, Eigen::Index ny,
                             double* out, bool row_major, FieldPart part) const noexcept {
  for (Eigen::Index i = 0; i < ny; ++i) {
    for (Eigen::Index j = 0; j < nx; ++j) {
      double v;
      evaluate(xs + j, ys + i, 1, &v, nullptr, nullptr, part);
      out[row_major ? i * nx + j : j * ny + i] = v;
    }
  }
}

MatX LineObstacleField::grid(const Eigen::Ref<const VecX>& xs, const Eigen::Ref<const VecX>& ys,
                             FieldPart part) const {
  require_nonempty(xs, "xs");
  require_nonempty(ys, "ys");
  require_finite(xs, "xs");
  require_finite(ys, "ys");
  MatX out(ys.size(), xs.size());
  grid(xs.data(), xs.size(), ys.data(), ys.size(), out.data(), false, part);
  return out;
}

}  // namespace motionlab
