// Contact geometry and rigid-body dynamics for complementarity time stepping
// (docs/models/p004.md, section 2): signed distances with normals and witness points
// between a point and convex polygons / circles, and between a planar link
// and circles; the robots the stepper drives (a point mass and a gravity-free
// planar 2R arm, docs/models/p004.md eq. 10-11) with their contact Jacobians.
//
// Sign conventions: psi > 0 outside the obstacle, < 0 inside; the normal is
// a unit vector pointing from the obstacle into free space, so moving the
// robot's witness point along it increases psi.
#pragma once

#include <memory>
#include <vector>

#include "motionlab/common.hpp"
#include "motionlab/geometry.hpp"
#include "motionlab/option_table.hpp"

namespace motionlab {

struct Circle {
  Vec2 c = Vec2::Zero();
  double r = 0.0;
};

// Convex polygon, vertices stored counter-clockwise (make_convex_polygon
// reverses clockwise input and rejects non-convex or degenerate input).
struct ConvexPolygon {
  Eigen::Matrix<double, Eigen::Dynamic, 2> vertices;
};

// Validates (>= 3 finite vertices, strictly convex, non-zero area) and
// returns the polygon counter-clockwise. Errors name `name`.
ConvexPolygon make_convex_polygon(const Eigen::Ref<const MatX>& vertices, const std::string& name = "vertices");
// Circles from a k x 3 matrix (x, y, r), r > 0. Errors name `name`.
std::vector<Circle> make_circles(const Eigen::Ref<const MatX>& xyr, const std::string& name = "circles");

struct Obstacles {
  std::vector<ConvexPolygon> polygons;
  std::vector<Circle> circles;
  int size() const { return static_cast<int>(polygons.size() + circles.size()); }
};

struct SignedDistance {
  double distance = 0.0;           // psi: negative inside the obstacle
  Vec2 normal = Vec2(0.0, 1.0);    // unit, from the obstacle into free space
  Vec2 witness_robot = Vec2::Zero();
  Vec2 witness_obstacle = Vec2::Zero();  // nearest point of the obstacle boundary
};

// Exact signed distance from p to a convex polygon (CCW). Inside, the
// nearest edge decides: distance = -(depth below it), normal its outward normal.
SignedDistance point_polygon_distance(const Vec2& p, const ConvexPolygon& poly);
SignedDistance point_circle_distance(const Vec2& p, const Circle& c);
// Link segment [a, b] vs circle: witness_robot is the point of the segment
// nearest the centre (geometry.hpp segment_circle_distance).
SignedDistance segment_circle_signed_distance(const Vec2& a, const Vec2& b, const Circle& c);

struct ContactPoint {
  double psi = 0.0;                 // signed distance
  Vec2 normal = Vec2(0.0, 1.0);     // unit, obstacle -> free space
  Vec2 witness_robot = Vec2::Zero();
  Vec2 witness_obstacle = Vec2::Zero();
  int obstacle = 0;                 // index: polygons first, then circles
  int link = 0;                     // robot part (0 for a point robot; 0/1 for the 2R links)
};

// What the time stepper needs from a robot. Implementations are immutable
// after construction, so one robot may be shared by threads.
class Robot {
 public:
  virtual ~Robot() = default;
  virtual int dof() const = 0;
  // Upper bound of contacts() (one per obstacle and robot part).
  virtual int max_contacts() const = 0;
  // M(q), dof x dof symmetric positive definite (resized if needed).
  virtual void mass(const VecX& q, MatX& M) const = 0;
  // The Coriolis/centrifugal matrix C(q, v); C(q, v) v is the term of the
  // equations of motion.
  virtual void coriolis_matrix(const VecX& q, const VecX& v, MatX& C) const = 0;
  // C(q, v) v (resized if needed).
  virtual void coriolis(const VecX& q, const VecX& v, VecX& Cv) const = 0;
  // Contacts with psi < activation, in obstacle-major order. `out` is
  // cleared and refilled; W is resized to dof x max_contacts() when its
  // shape differs, and its first nc columns receive J_k^T n_k. Returns nc.
  virtual int contacts(const VecX& q, double activation, std::vector<ContactPoint>& out, MatX& W) const = 0;
  // Smallest signed distance over all obstacle/part pairs (+inf when there
  // are no obstacles).
  virtual double clearance(const VecX& q) const = 0;
  bool in_collision(const VecX& q, double margin = 0.0) const { return clearance(q) < margin; }
  // Kinetic energy 0.5 v^T M(q) v.
  double kinetic_energy(const VecX& q, const VecX& v) const;
  // Validation helpers for public entry points (sizes and finiteness).
  void check_state(const VecX& q, const VecX& v, const char* qname = "q", const char* vname = "v") const;
};

// Point mass in the plane (docs/models/p004.md example 1): q = (x, y), M = m I, no
// Coriolis term, contact Jacobian = identity, one contact per obstacle.
class PointRobot : public Robot {
 public:
  explicit PointRobot(Obstacles obstacles, double mass = 1.0);
  int dof() const override { return 2; }
  int max_contacts() const override { return obstacles_.size(); }
  void mass(const VecX& q, MatX& M) const override;
  void coriolis_matrix(const VecX& q, const VecX& v, MatX& C) const override;
  void coriolis(const VecX& q, const VecX& v, VecX& Cv) const override;
  int contacts(const VecX& q, double activation, std::vector<ContactPoint>& out, MatX& W) const override;
  double clearance(const VecX& q) const override;
  const Obstacles& obstacles() const { return obstacles_; }
  double mass_value() const { return m_; }

 private:
  Obstacles obstacles_;
  double m_;
};

// Parameters of the 2R arm of docs/models/p004.md eq. 10-11 (uniform rods by default):
// masses, link lengths, centre-of-mass distances from the proximal joint,
// inertias about the centre of mass.
struct TwoLinkParams {
  double m1 = 1.0, m2 = 1.0, l1 = 1.0, l2 = 1.0, r1 = 0.5, r2 = 0.5;
  double I1 = 1.0 / 12.0, I2 = 1.0 / 12.0;
};

// The parameters' one contract (ranges, docs, defaults from the struct),
// with the rule that the mass matrix is not singular (an error naming I1).
const OptionTable<TwoLinkParams>& two_link_option_table();

// Gravity-free planar 2R arm, base at the origin, q = (q1, q2) (q2 relative
// to link 1). Links are segments; contacts are every (circle, link) pair,
// circle-major: contact 2k is link 1 vs circle k, 2k+1 link 2 vs circle k.
class TwoLinkDynamics : public Robot {
 public:
  explicit TwoLinkDynamics(std::vector<Circle> obstacles, TwoLinkParams params = {});
  int dof() const override { return 2; }
  int max_contacts() const override { return 2 * static_cast<int>(circles_.size()); }
  void mass(const VecX& q, MatX& M) const override;
  void coriolis_matrix(const VecX& q, const VecX& v, MatX& C) const override;
  void coriolis(const VecX& q, const VecX& v, VecX& Cv) const override;
  int contacts(const VecX& q, double activation, std::vector<ContactPoint>& out, MatX& W) const override;
  double clearance(const VecX& q) const override;
  const std::vector<Circle>& circles() const { return circles_; }
  const TwoLinkParams& params() const { return p_; }
  // alpha, beta, delta of eq. 10.
  double alpha() const { return alpha_; }
  double beta() const { return beta_; }
  double delta() const { return delta_; }
  // Elbow and tip positions.
  Vec2 elbow(const VecX& q) const;
  Vec2 tip(const VecX& q) const;

 private:
  std::vector<Circle> circles_;
  TwoLinkParams p_;
  double alpha_, beta_, delta_;
};

}  // namespace motionlab
