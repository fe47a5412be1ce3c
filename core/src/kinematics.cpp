#include "motionlab/kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace motionlab {

PlanarArm::PlanarArm(const VecX& lengths, const Vec2& base, double base_angle)
    : lengths_(lengths), base_(base), base_angle_(base_angle) {
  require_nonempty(lengths, "lengths");
  require_finite(lengths, "lengths");
  for (Eigen::Index i = 0; i < lengths.size(); ++i) {
    if (!(lengths[i] > 0.0))
      invalid("lengths", "every link length must be positive (lengths[" + fmt(i) +
                             "] = " + fmt(lengths[i]) + ")");
  }
  require_finite(base, "base");
  require_finite(base_angle, "base_angle");
  reach_ = lengths.sum();
  // Squared distances (IK errors, reachability) must not overflow.
  if (!std::isfinite(reach_ * reach_)) invalid("lengths", "too large: the squared reach overflows");
  if (!std::isfinite(base.squaredNorm())) invalid("base", "too large: its squared norm overflows");
  inner_reach_ = std::max(0.0, 2.0 * lengths.maxCoeff() - reach_);
}

void PlanarArm::check_angles(const double* q, Eigen::Index count, const char* name) {
  for (Eigen::Index i = 0; i < count; ++i)
    if (std::abs(q[i]) > max_joint_angle) invalid(name, "joint angles must lie within +-1e9 rad");
}

void PlanarArm::check_q(const Eigen::Ref<const VecX>& q, const char* name) const {
  require_size(q, n(), name);
  require_finite(q, name);
  check_angles(q.data(), q.size(), name);
}

void PlanarArm::fk_unchecked(const double* q, Eigen::Index q_stride, double* x, double* y,
                             Eigen::Index stride) const noexcept {
  // Accumulate the absolute angle rather than composing rotations: one
  // sin/cos per link and no drift from repeated products.
  double px = base_[0], py = base_[1], theta = base_angle_;
  x[0] = px;
  y[0] = py;
  const Eigen::Index nl = n();
  for (Eigen::Index i = 0; i < nl; ++i) {
    theta += q[i * q_stride];
    px += lengths_[i] * std::cos(theta);
    py += lengths_[i] * std::sin(theta);
    x[(i + 1) * stride] = px;
    y[(i + 1) * stride] = py;
  }
}

void PlanarArm::jacobian_unchecked(const double* q, double* J, Vec2& ee) const noexcept {
  // Pass 1 stores joint point i (the start of link i) in column i; pass 2
  // turns it into d(ee)/dq_i = perp(ee - p_i), the velocity of the end
  // effector when joint i spins at unit rate.
  double px = base_[0], py = base_[1], theta = base_angle_;
  const Eigen::Index nl = n();
  for (Eigen::Index i = 0; i < nl; ++i) {
    J[2 * i] = px;
    J[2 * i + 1] = py;
    theta += q[i];
    px += lengths_[i] * std::cos(theta);
    py += lengths_[i] * std::sin(theta);
  }
  for (Eigen::Index i = 0; i < nl; ++i) {
    const double dx = px - J[2 * i], dy = py - J[2 * i + 1];
    J[2 * i] = 0.0 - dy;  // +0 rather than -0 for a link along x
    J[2 * i + 1] = dx;
  }
  ee = Vec2(px, py);
}

void PlanarArm::fk_into(const Eigen::Ref<const VecX>& q, Eigen::Ref<JointPoints> points) const {
  check_q(q, "q");
  require_shape(points, n() + 1, 2, "points");
  fk_unchecked(q.data(), 1, points.col(0).data(), points.col(1).data(), 1);
}

JointPoints PlanarArm::fk(const Eigen::Ref<const VecX>& q) const {
  check_q(q, "q");
  JointPoints p(n() + 1, 2);
  fk_unchecked(q.data(), 1, p.col(0).data(), p.col(1).data(), 1);
  return p;
}

Vec2 PlanarArm::end_effector(const Eigen::Ref<const VecX>& q) const {
  check_q(q, "q");
  double px = base_[0], py = base_[1], theta = base_angle_;
  for (Eigen::Index i = 0; i < n(); ++i) {
    theta += q[i];
    px += lengths_[i] * std::cos(theta);
    py += lengths_[i] * std::sin(theta);
  }
  return Vec2(px, py);
}

void PlanarArm::jacobian_into(const Eigen::Ref<const VecX>& q, Eigen::Ref<Jacobian> J,
                              Vec2* end_effector) const {
  check_q(q, "q");
  require_shape(J, 2, n(), "J");
  // Ref<Jacobian> has 2 rows; the kernel needs the columns packed.
  if (J.outerStride() != 2) invalid("J", "must be a contiguous 2 x n buffer");
  Vec2 ee;
  jacobian_unchecked(q.data(), J.data(), ee);
  if (end_effector) *end_effector = ee;
}

Jacobian PlanarArm::jacobian(const Eigen::Ref<const VecX>& q) const {
  check_q(q, "q");
  Jacobian J(2, n());
  Vec2 ee;
  jacobian_unchecked(q.data(), J.data(), ee);
  return J;
}

void PlanarArm::fk_batch_into(const Eigen::Ref<const MatX>& Q, Eigen::Ref<MatX> out) const {
  require_shape(Q, -1, n(), "Q");
  require_finite(Q, "Q");
  if (Q.size() && Q.outerStride() == Q.rows()) check_angles(Q.data(), Q.size(), "Q");
  else for (Eigen::Index j = 0; j < Q.cols(); ++j) check_angles(Q.col(j).data(), Q.rows(), "Q");
  require_shape(out, Q.rows(), 2 * (n() + 1), "out");
  const Eigen::Index m = Q.rows();
  const Eigen::Index ys = (n() + 1) * out.outerStride();
  for (Eigen::Index i = 0; i < m; ++i) {
    double* x = out.data() + i;
    fk_unchecked(Q.data() + i, Q.outerStride(), x, x + ys, out.outerStride());
  }
}

MatX PlanarArm::fk_batch(const Eigen::Ref<const MatX>& Q) const {
  require_shape(Q, -1, n(), "Q");
  require_finite(Q, "Q");
  if (Q.size() && Q.outerStride() == Q.rows()) check_angles(Q.data(), Q.size(), "Q");
  else for (Eigen::Index j = 0; j < Q.cols(); ++j) check_angles(Q.col(j).data(), Q.rows(), "Q");
  MatX out(Q.rows(), 2 * (n() + 1));
  fk_batch_into(Q, out);
  return out;
}

void PlanarArm::segments_into(const Eigen::Ref<const VecX>& q, std::vector<Segment>& out) const {
  check_q(q, "q");
  out.resize(static_cast<size_t>(n()));
  double px = base_[0], py = base_[1], theta = base_angle_;
  for (Eigen::Index i = 0; i < n(); ++i) {
    Segment& s = out[static_cast<size_t>(i)];
    s.a = Vec2(px, py);
    theta += q[i];
    px += lengths_[i] * std::cos(theta);
    py += lengths_[i] * std::sin(theta);
    s.b = Vec2(px, py);
  }
}

std::vector<Segment> PlanarArm::segments(const Eigen::Ref<const VecX>& q) const {
  std::vector<Segment> out;
  segments_into(q, out);
  return out;
}

}  // namespace motionlab
