// Potential field of straight-segment ("line") obstacles (docs/models/p000.md,
// a reconstruction of paper 000 eq. 1-2).
//
// For a point x, DO is its distance to the nearest point c of a segment and
// phi the direction of x - c (away from the obstacle). The repulsive
// magnitude is piecewise linear in DO and continuous at DO = r:
//
//   Po(DO) = 0                              DO >= s        (outside influence)
//          = beta (s - DO)                  r <= DO < s    (influence zone)
//          = beta (s - r) + m (r - DO)      DO < r         (contact zone, m > beta)
//
// and its vector form is Po (cos phi, sin phi). With several segments the
// magnitudes add up. The attractive part is the Euclidean distance to the
// goal, Pa = |x - goal|, and the total is P = Pa + Po.
#pragma once

#include <vector>

#include "motionlab/common.hpp"
#include "motionlab/field.hpp"  // FieldPart
#include "motionlab/geometry.hpp"
#include "motionlab/option_table.hpp"

namespace motionlab {

// s: distance of influence; r: distance of imminent contact (0 < r < s);
// beta: slope in the influence zone; m: slope in the contact zone (m > beta).
struct LineFieldParams {
  double s = 2.0;
  double r = 0.3;
  double beta = 2.0;
  double m = 10.0;
};

// Po(DO) of docs/models/p000.md Hot-loop helper: no validation (call
// validate() once on the parameters). A negative DO (a signed distance that
// has entered a disc, say) keeps growing along the contact-zone line.
inline double line_obstacle_potential(double DO, const LineFieldParams& p) {
  if (DO >= p.s) return 0.0;
  if (DO >= p.r) return p.beta * (p.s - DO);
  return p.beta * (p.s - p.r) + p.m * (p.r - DO);
}

// dPo/dDO: 0 beyond s, -beta in the influence zone, -m in the contact zone
// (one-sided from above at the kinks r and s).
inline double line_obstacle_slope(double DO, const LineFieldParams& p) {
  if (DO >= p.s) return 0.0;
  if (DO >= p.r) return -p.beta;
  return -p.m;
}

// Po at contact (DO = 0): the value the fuzzy units normalise by.
inline double line_obstacle_contact_value(const LineFieldParams& p) {
  return p.beta * (p.s - p.r) + p.m * p.r;
}

// The parameters by name (Python keywords, Octave pairs): s, r, beta > 0,
// m finite, with the rules r < s and m > beta.
const OptionTable<LineFieldParams>& line_field_option_table();
// The table's ranges and rules (throws std::invalid_argument naming s, r,
// beta or m).
void validate(const LineFieldParams& p);

// Several segment obstacles, a goal and one parameter set.
//
// Gradient: Po is piecewise linear in DO, and grad DO is the unit
// away-direction, so grad Po_k = slope(DO_k) * (cos phi_k, sin phi_k): it
// points toward the obstacle with magnitude beta or m (not Po). The
// attractive part contributes the unit vector from the goal. The gradient is
// one-sided at the kinks DO = r and DO = s, undefined on a segment itself
// (there the geometry's left normal is used) and zero at the goal.
class LineObstacleField {
 public:
  // segments: k x 4 rows (x0, y0, x1, y1); k = 0 is allowed (attraction only).
  LineObstacleField(const Eigen::Ref<const MatX>& segments, const Vec2& goal,
                    const LineFieldParams& params = LineFieldParams());
  LineObstacleField(const std::vector<Segment>& segments, const Vec2& goal,
                    const LineFieldParams& params = LineFieldParams());

  const std::vector<Segment>& segments() const { return segments_; }
  MatX segments_matrix() const;  // k x 4
  Eigen::Index num_segments() const { return static_cast<Eigen::Index>(segments_.size()); }
  const Vec2& goal() const { return goal_; }
  const LineFieldParams& params() const { return params_; }

  // ---- one point (checked: x finite) --------------------------------------
  double potential(const Vec2& x, FieldPart part = FieldPart::total) const;
  double attractive(const Vec2& x) const { return potential(x, FieldPart::attractive); }
  double repulsive(const Vec2& x) const { return potential(x, FieldPart::repulsive); }
  // Paper's vector form: sum over segments of Po_k (cos phi_k, sin phi_k).
  Vec2 repulsive_vector(const Vec2& x) const;
  // grad P (or of one part); descend along its negative.
  Vec2 gradient(const Vec2& x, FieldPart part = FieldPart::total) const;

  // ---- m points, rows of P (m x 2) (checked) -------------------------------
  VecX potential_batch(const Eigen::Ref<const MatX>& P, FieldPart part = FieldPart::total) const;
  MatX repulsive_vector_batch(const Eigen::Ref<const MatX>& P) const;
  MatX gradient_batch(const Eigen::Ref<const MatX>& P, FieldPart part = FieldPart::total) const;

  // ---- unchecked, allocation-free kernels -----------------------------------
  // Repulsive magnitude at one point (sum over the segments).
  double repulsive_unchecked(double x, double y) const noexcept;
  // n points (px[i], py[i]) -> value[i]; gx/gy (both or neither) receive the
  // gradient of the same part.
  void evaluate(const double* px, const double* py, Eigen::Index n, double* value, double* gx,
                double* gy, FieldPart part = FieldPart::total) const noexcept;

  // Grid over xs x ys: ny*nx values, row-major (row i = ys[i], contiguous in
  // x; numpy) or column-major (Eigen/Octave). Allocates nothing.
  void grid(const double* xs, Eigen::Index nx, const double* ys, Eigen::Index ny, double* out,
            bool row_major, FieldPart part = FieldPart::total) const noexcept;
  // Checked grid: (ny, nx) matrix, entry (i, j) at (xs[j], ys[i]).
  MatX grid(const Eigen::Ref<const VecX>& xs, const Eigen::Ref<const VecX>& ys,
            FieldPart part = FieldPart::total) const;

 private:
  void init();

  std::vector<Segment> segments_;
  Vec2 goal_;
  LineFieldParams params_;
};

// The rule of the front ends for a field a user builds: its goal must not lie
// on a segment (docs/models/conventions.md; the planners' own fields, built in
// C++, may have one there). Throws std::invalid_argument naming goal.
void require_goal_off_segments(const LineObstacleField& field);

}  // namespace motionlab
