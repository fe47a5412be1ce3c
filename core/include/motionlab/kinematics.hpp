// Forward kinematics and the positional Jacobian of an n-link planar serial
// chain (docs/models/conventions.md "Units and frames", docs/models/p001.md).
//
// Geometry: the chain starts at `base` (x0, y0); link 0 leaves it at the
// absolute angle base_angle + q[0]; joint i turns link i relative to link
// i-1, so link i points along theta_i = base_angle + q[0] + ... + q[i].
// All angles are in radians, counter-clockwise positive.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "motionlab/common.hpp"
#include "motionlab/geometry.hpp"

namespace motionlab {

// (n+1) x 2 joint points: row 0 is the base, row n the end effector.
using JointPoints = Eigen::Matrix<double, Eigen::Dynamic, 2>;
// 2 x n positional Jacobian of the end effector.
using Jacobian = Eigen::Matrix<double, 2, Eigen::Dynamic>;

// A link is a geometry Segment from joint point a to joint point b.

class PlanarArm {
 public:
  // lengths: n > 0 link lengths, each finite and > 0; base and base_angle
  // finite. Throws std::invalid_argument naming the bad argument.
  explicit PlanarArm(const VecX& lengths, const Vec2& base = Vec2::Zero(), double base_angle = 0.0);

  Eigen::Index n() const { return lengths_.size(); }
  const VecX& lengths() const { return lengths_; }
  const Vec2& base() const { return base_; }
  double base_angle() const { return base_angle_; }
  // Largest distance from the base the end effector can reach: sum of lengths.
  double reach() const { return reach_; }
  // Radius of the hole around the base the end effector cannot enter:
  // max(0, 2 max L - sum L).
  double inner_reach() const { return inner_reach_; }

  // ---- checked API (validates q: length n, finite) ------------------------
  JointPoints fk(const Eigen::Ref<const VecX>& q) const;
  Vec2 end_effector(const Eigen::Ref<const VecX>& q) const;
  Jacobian jacobian(const Eigen::Ref<const VecX>& q) const;
  // Batch FK over the m rows of Q (m x n). Result m x 2(n+1), column-major:
  // column j (0..n) holds x of joint point j, column n+1+j holds its y.
  // This is exactly the memory layout of an Octave m x (n+1) x 2 array.
  MatX fk_batch(const Eigen::Ref<const MatX>& Q) const;
  // The n links as segments; link i runs from joint point i to i+1.
  std::vector<Segment> segments(const Eigen::Ref<const VecX>& q) const;

  // ---- allocation-free versions for hot loops -----------------------------
  // Same checks as above (sizes and finiteness), but they write into caller
  // buffers; nothing is allocated when the buffers already have the size.
  void fk_into(const Eigen::Ref<const VecX>& q, Eigen::Ref<JointPoints> points) const;
  void jacobian_into(const Eigen::Ref<const VecX>& q, Eigen::Ref<Jacobian> J,
                     Vec2* end_effector = nullptr) const;
  void fk_batch_into(const Eigen::Ref<const MatX>& Q, Eigen::Ref<MatX> out) const;
  void segments_into(const Eigen::Ref<const VecX>& q, std::vector<Segment>& out) const;

  // Beyond about 1e9 rad a double no longer holds an angle's fraction of a
  // turn to better than 1e-7 rad, and summed huge angles can overflow to inf
  // (then cos gives NaN), so larger joint angles are refused.
  static constexpr double max_joint_angle = 1e9;
  // Throws invalid_argument naming `name` if any of the `count` angles
  // exceeds max_joint_angle in magnitude (callers of the kernels below).
  static void check_angles(const double* q, Eigen::Index count, const char* name);

  // ---- unchecked kernels (no validation at all; caller guarantees sizes) --
  // Joint angles q[0], q[q_stride], ...; joint point j is written to
  // x[j * stride], y[j * stride], j = 0..n.
  void fk_unchecked(const double* q, Eigen::Index q_stride, double* x, double* y,
                    Eigen::Index stride) const noexcept;
  // End effector and Jacobian in one pass; J is a 2 x n column-major buffer.
  void jacobian_unchecked(const double* q, double* J, Vec2& end_effector) const noexcept;

 private:
  void check_q(const Eigen::Ref<const VecX>& q, const char* name) const;

  VecX lengths_;
  Vec2 base_;
  double base_angle_;
  double reach_;
  double inner_reach_;
};

}  // namespace motionlab
