// Contact geometry and the robots of the complementarity stepper. See contact.hpp.
#include "motionlab/contact.hpp"

#include <cmath>
#include <limits>

namespace motionlab {

ConvexPolygon make_convex_polygon(const Eigen::Ref<const MatX>& V, const std::string& name) {
  if (V.cols() != 2) require_shape(V, -1, 2, name);
  if (V.rows() < 3) invalid(name, "a polygon needs at least 3 vertices (got " + fmt(V.rows()) + ")");
  require_finite(V, name);
  const Eigen::Index k = V.rows();
  double area2 = 0.0;
  for (Eigen::Index i = 0; i < k; ++i) {
    const Eigen::Index j = (i + 1) % k;
    area2 += V(i, 0) * V(j, 1) - V(j, 0) * V(i, 1);
  }
  if (!(std::abs(area2) > 0.0)) invalid(name, "the polygon has zero area");
  ConvexPolygon p;
  p.vertices = V;
  if (area2 < 0.0) p.vertices = V.colwise().reverse().eval();  // store counter-clockwise
  // Strict convexity: every consecutive triple turns left.
  for (Eigen::Index i = 0; i < k; ++i) {
    const Vec2 a = p.vertices.row(i).transpose();
    const Vec2 b = p.vertices.row((i + 1) % k).transpose();
    const Vec2 c = p.vertices.row((i + 2) % k).transpose();
    if (!(orient2d(a, b, c) > 0.0))
      invalid(name, "the polygon must be strictly convex (vertex " + fmt((i + 1) % k) +
                        " is not a left turn, or repeats a vertex)");
  }
  // A star polygon can pass the local test (all left turns) while winding
  // twice; its signed area then exceeds the hull's. Total turning must be 2 pi.
  double turning = 0.0;
  for (Eigen::Index i = 0; i < k; ++i) {
    const Vec2 d0 = p.vertices.row((i + 1) % k) - p.vertices.row(i);
    const Vec2 d1 = p.vertices.row((i + 2) % k) - p.vertices.row((i + 1) % k);
    turning += std::atan2(d0.x() * d1.y() - d0.y() * d1.x(), d0.dot(d1));
  }
  if (std::abs(turning - 2.0 * M_PI) > 1e-6) invalid(name, "the polygon must be simple and convex (it winds more than once)");
  return p;
}

std::vector<Circle> make_circles(const Eigen::Ref<const MatX>& C, const std::string& name) {
  if (C.size() == 0) return {};
  require_shape(C, -1, 3, name);
  require_finite(C, name);
  std::vector<Circle> out;
  for (Eigen::Index i = 0; i < C.rows(); ++i) {
    if (!(C(i, 2) > 0.0)) invalid(name, "radius of circle " + fmt(i) + " must be positive (got " + fmt(C(i, 2)) + ")");
    out.push_back({Vec2(C(i, 0), C(i, 1)), C(i, 2)});
  }
  return out;
}

SignedDistance point_polygon_distance(const Vec2& p, const ConvexPolygon& poly) {
  const auto& V = poly.vertices;
  const Eigen::Index k = V.rows();
  SignedDistance r;
  r.witness_robot = p;
  // Largest signed distance to the edge lines: positive for some edge iff p
  // is outside; inside it is minus the depth below the nearest edge.
  double depth = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < k; ++i) {
    const Vec2 a = V.row(i).transpose(), b = V.row((i + 1) % k).transpose();
    const Vec2 nout = -left_normal(a, b);  // CCW polygon: the outward normal is on the right
    const double s = (p - a).dot(nout);
    if (s > depth) {
      depth = s;
      r.normal = nout;
      r.witness_obstacle = p - s * nout;
    }
  }
  if (depth <= 0.0) {  // inside or on the boundary
    r.distance = depth;
    return r;
  }
  // Outside a convex polygon the nearest boundary point lies on one edge.
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < k; ++i) {
    const Vec2 a = V.row(i).transpose(), b = V.row((i + 1) % k).transpose();
    const PointSegmentDistance d = point_segment_distance(p, a, b);
    if (d.distance < best) {
      best = d.distance;
      if (d.t > 0.0 && d.t < 1.0) {
        // Facing the edge's interior: the edge's own normal and line distance
        // are exact (the witness difference would carry rounding of the
        // edge's length into the normal).
        const Vec2 nout = -left_normal(a, b);
        r.normal = nout;
        r.distance = (p - a).dot(nout);
        r.witness_obstacle = p - r.distance * nout;
      } else {
        r.normal = d.direction;  // nearest a vertex; distance > 0 here
        r.distance = d.distance;
        r.witness_obstacle = d.closest;
      }
    }
  }
  return r;
}

SignedDistance point_circle_distance(const Vec2& p, const Circle& c) {
  SignedDistance r;
  const Vec2 d = p - c.c;
  const double n = d.norm();
  r.normal = n > 0.0 ? Vec2(d / n) : Vec2(1.0, 0.0);  // at the exact centre any direction will do
  r.distance = n - c.r;
  r.witness_robot = p;
  r.witness_obstacle = c.c + c.r * r.normal;
  return r;
}

SignedDistance segment_circle_signed_distance(const Vec2& a, const Vec2& b, const Circle& c) {
  const SegmentCircleDistance d = segment_circle_distance(a, b, c.c, c.r);
  SignedDistance r;
  r.distance = d.distance;
  r.normal = d.direction;
  r.witness_robot = d.p;
  r.witness_obstacle = c.c + c.r * d.direction;
  return r;
}

double Robot::kinetic_energy(const VecX& q, const VecX& v) const {
  MatX M;
  mass(q, M);
  return 0.5 * v.dot(M * v);
}

void Robot::check_state(const VecX& q, const VecX& v, const char* qname, const char* vname) const {
  require_size(q, dof(), qname);
  require_finite(q, qname);
  require_size(v, dof(), vname);
  require_finite(v, vname);
}

namespace {
void ensure_W(MatX& W, int rows, int cols) {
  if (W.rows() != rows || W.cols() != cols) W.resize(rows, cols);
}
}  // namespace

// ---- PointRobot ------------------------------------------------------------

PointRobot::PointRobot(Obstacles obstacles, double mass) : obstacles_(std::move(obstacles)), m_(mass) {
  require_positive(mass, "mass");
  for (size_t i = 0; i < obstacles_.polygons.size(); ++i)
    obstacles_.polygons[i] = make_convex_polygon(obstacles_.polygons[i].vertices, "polygons[" + fmt(i) + "]");
  for (size_t i = 0; i < obstacles_.circles.size(); ++i) {
    const Circle& c = obstacles_.circles[i];
    require_finite(c.c, "circles");
    if (!(c.r > 0.0) || !std::isfinite(c.r)) invalid("circles", "radius of circle " + fmt(i) + " must be positive and finite");
  }
}

void PointRobot::mass(const VecX&, MatX& M) const {
  if (M.rows() != 2 || M.cols() != 2) M.resize(2, 2);
  M.setIdentity();
  M *= m_;
}

void PointRobot::coriolis_matrix(const VecX&, const VecX&, MatX& C) const {
  if (C.rows() != 2 || C.cols() != 2) C.resize(2, 2);
  C.setZero();
}

void PointRobot::coriolis(const VecX&, const VecX&, VecX& Cv) const {
  if (Cv.size() != 2) Cv.resize(2);
  Cv.setZero();
}

int PointRobot::contacts(const VecX& q, double activation, std::vector<ContactPoint>& out, MatX& W) const {
  out.clear();
  ensure_W(W, 2, max_contacts());
  const Vec2 p(q[0], q[1]);
  int obstacle = 0;
  auto add = [&](const SignedDistance& d) {
    if (d.distance < activation) {
      // J = I for a point, so the column J^T n is the normal itself.
      W.col(static_cast<Eigen::Index>(out.size())) = d.normal;
      out.push_back({d.distance, d.normal, d.witness_robot, d.witness_obstacle, obstacle, 0});
    }
    ++obstacle;
  };
  for (const auto& poly : obstacles_.polygons) add(point_polygon_distance(p, poly));
  for (const auto& c : obstacles_.circles) add(point_circle_distance(p, c));
  return static_cast<int>(out.size());
}

double PointRobot::clearance(const VecX& q) const {
  const Vec2 p(q[0], q[1]);
  double d = std::numeric_limits<double>::infinity();
  for (const auto& poly : obstacles_.polygons) d = std::min(d, point_polygon_distance(p, poly).distance);
  for (const auto& c : obstacles_.circles) d = std::min(d, (p - c.c).norm() - c.r);
  return d;
}

// ---- TwoLinkDynamics -------------------------------------------------------

namespace {
// alpha, beta, delta of eq. 10.
struct TwoLinkCoefficients {
  double alpha, beta, delta;
  explicit TwoLinkCoefficients(const TwoLinkParams& p)
      : alpha(p.I1 + p.I2 + p.m1 * p.r1 * p.r1 + p.m2 * (p.l1 * p.l1 + p.r2 * p.r2)),
        beta(p.m2 * p.l1 * p.r2),
        delta(p.I2 + p.m2 * p.r2 * p.r2) {}
};
}  // namespace

const OptionTable<TwoLinkParams>& two_link_option_table() {
  using O = TwoLinkParams;
  static const OptionTable<O> t =
      OptionTable<O>("TwoLinkDynamics")
          .add("m1", &O::m1, "mass of link 1", positive())
          .add("m2", &O::m2, "mass of link 2", positive())
          .add("l1", &O::l1, "length of link 1", positive())
          .add("l2", &O::l2, "length of link 2", positive())
          .add("r1", &O::r1, "centre of mass of link 1, from joint 1", non_negative())
          .add("r2", &O::r2, "centre of mass of link 2, from joint 2", non_negative())
          .add("I1", &O::I1, "inertia of link 1 about its centre of mass", non_negative())
          .add("I2", &O::I2, "inertia of link 2 about its centre of mass", non_negative())
          .rule([](const O& p) {
            // M is positive definite iff det = alpha delta - delta^2 - beta^2 cos^2 > 0
            // for every q2; with the parallel-axis form this holds unless an
            // inertia and its centre-of-mass distance vanish together.
            const TwoLinkCoefficients c(p);
            if (!(c.alpha * c.delta - c.delta * c.delta - c.beta * c.beta > 0.0))
              invalid("I1", "the parameters give a singular mass matrix (need I1 + m1 r1^2 > 0 and I2 + m2 r2^2 > 0)");
          });
  return t;
}

TwoLinkDynamics::TwoLinkDynamics(std::vector<Circle> obstacles, TwoLinkParams p)
    : circles_(std::move(obstacles)), p_(p) {
  two_link_option_table().validate(p);
  for (size_t i = 0; i < circles_.size(); ++i) {
    require_finite(circles_[i].c, "circles");
    if (!(circles_[i].r > 0.0) || !std::isfinite(circles_[i].r))
      invalid("circles", "radius of circle " + fmt(i) + " must be positive and finite");
  }
  const TwoLinkCoefficients c(p);
  alpha_ = c.alpha;
  beta_ = c.beta;
  delta_ = c.delta;
}

void TwoLinkDynamics::mass(const VecX& q, MatX& M) const {
  if (M.rows() != 2 || M.cols() != 2) M.resize(2, 2);
  const double c2 = std::cos(q[1]);
  M(0, 0) = alpha_ + 2.0 * beta_ * c2;
  M(0, 1) = M(1, 0) = delta_ + beta_ * c2;
  M(1, 1) = delta_;
}

void TwoLinkDynamics::coriolis_matrix(const VecX& q, const VecX& v, MatX& C) const {
  if (C.rows() != 2 || C.cols() != 2) C.resize(2, 2);
  const double bs = beta_ * std::sin(q[1]);
  C(0, 0) = -bs * v[1];
  C(0, 1) = -bs * (v[0] + v[1]);
  C(1, 0) = bs * v[0];
  C(1, 1) = 0.0;
}

void TwoLinkDynamics::coriolis(const VecX& q, const VecX& v, VecX& Cv) const {
  if (Cv.size() != 2) Cv.resize(2);
  const double bs = beta_ * std::sin(q[1]);
  Cv[0] = -bs * v[1] * v[0] - bs * (v[0] + v[1]) * v[1];
  Cv[1] = bs * v[0] * v[0];
}

Vec2 TwoLinkDynamics::elbow(const VecX& q) const { return p_.l1 * Vec2(std::cos(q[0]), std::sin(q[0])); }

Vec2 TwoLinkDynamics::tip(const VecX& q) const {
  return elbow(q) + p_.l2 * Vec2(std::cos(q[0] + q[1]), std::sin(q[0] + q[1]));
}

int TwoLinkDynamics::contacts(const VecX& q, double activation, std::vector<ContactPoint>& out, MatX& W) const {
  out.clear();
  ensure_W(W, 2, max_contacts());
  const Vec2 o = Vec2::Zero(), e = elbow(q), t = tip(q);
  for (size_t k = 0; k < circles_.size(); ++k) {
    for (int link = 0; link < 2; ++link) {
      const SignedDistance d =
          link == 0 ? segment_circle_signed_distance(o, e, circles_[k]) : segment_circle_signed_distance(e, t, circles_[k]);
      if (!(d.distance < activation)) continue;
      const double xc = d.witness_robot.x(), yc = d.witness_robot.y();
      const Eigen::Index j = static_cast<Eigen::Index>(out.size());
      // Column J^T n with the Jacobians of docs/models/p004.md
      if (link == 0) {
        W(0, j) = -yc * d.normal.x() + xc * d.normal.y();
        W(1, j) = 0.0;
      } else {
        W(0, j) = -yc * d.normal.x() + xc * d.normal.y();
        W(1, j) = -(yc - e.y()) * d.normal.x() + (xc - e.x()) * d.normal.y();
      }
      out.push_back({d.distance, d.normal, d.witness_robot, d.witness_obstacle, static_cast<int>(k), link});
    }
  }
  return static_cast<int>(out.size());
}

double TwoLinkDynamics::clearance(const VecX& q) const {
  const Vec2 o = Vec2::Zero(), e = elbow(q), t = tip(q);
  double d = std::numeric_limits<double>::infinity();
  for (const auto& c : circles_) {
    d = std::min(d, std::sqrt(point_segment_distance2(c.c, o, e)) - c.r);
    d = std::min(d, std::sqrt(point_segment_distance2(c.c, e, t)) - c.r);
  }
  return d;
}

}  // namespace motionlab
