// Artificial potential field for a point robot (the end effector) in the
// plane, and a gradient-descent path planner on it (docs/models/p001.md, section 1).
//
//   U = U_att + sum_k U_rep,k,  F = -grad U
//   U_att: parabolic bowl within distance d of the goal, cone beyond it,
//          glued so that U and F are continuous at rho_f = d.
//   U_rep,k: 0.5 eta (1/rho_k - 1/rho0)^2 within rho0 of obstacle k, else 0;
//          rho_k is the clearance (distance to the centre minus the radius).
//
// Inside an obstacle (rho_k <= 0) the potential is +inf. The force there is
// kept finite and NaN-free: it points out of the obstacle (away from its
// centre; +x at the exact centre) with the magnitude the repulsive formula
// gives at the clearance floor rho = kRhoFloor * rho0. The same floor is
// applied for 0 < rho < floor, so F never overflows.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "motionlab/common.hpp"
#include "motionlab/option_table.hpp"
#include "motionlab/plan_status.hpp"

namespace motionlab {

// Which part of the field an evaluation returns.
enum class FieldPart { total, attractive, repulsive };

// Result of a grid evaluation: each matrix has shape (ny, nx); entry (i, j)
// belongs to the point (xs[j], ys[i]) (numpy meshgrid 'xy' convention).
struct FieldGrid {
  MatX U, Fx, Fy;
};

// The field's gains: the constructor's parameters by name (Python keywords,
// Octave pairs), all positive.
struct PotentialFieldParams {
  double zeta = 1.0;   // attractive gain
  double d = 20.0;     // distance from the goal where the parabolic bowl becomes a cone
  double eta = 2e4;    // repulsive gain
  double rho0 = 15.0;  // distance of influence of an obstacle, from its rim
};

const OptionTable<PotentialFieldParams>& potential_field_option_table();
// The table's ranges (throws std::invalid_argument naming the parameter).
void validate(const PotentialFieldParams& params);

class PotentialField {
 public:
  // Clearance floor, relative to rho0, used for the force near and inside an obstacle.
  static constexpr double kRhoFloor = 1e-9;

  // obstacles: k x 2 (points x, y) or k x 3 (circles x, y, R); 0 rows = none.
  PotentialField(const Vec2& goal, const Eigen::Ref<const MatX>& obstacles,
                 const PotentialFieldParams& params);
  PotentialField(const Vec2& goal, const Eigen::Ref<const MatX>& obstacles,
                 double zeta = PotentialFieldParams().zeta, double d = PotentialFieldParams().d,
                 double eta = PotentialFieldParams().eta, double rho0 = PotentialFieldParams().rho0)
      : PotentialField(goal, obstacles, PotentialFieldParams{zeta, d, eta, rho0}) {}

  const Vec2& goal() const { return goal_; }
  // The obstacles as given (k x 2 or k x 3; 0 x 2 when there are none).
  MatX obstacles() const;
  Eigen::Index num_obstacles() const { return static_cast<Eigen::Index>(ox_.size()); }
  bool circles() const { return circles_; }
  double zeta() const { return zeta_; }
  double d() const { return d_; }
  double eta() const { return eta_; }
  double rho0() const { return rho0_; }
  PotentialFieldParams params() const { return {zeta_, d_, eta_, rho0_}; }

  // One point.
  double potential(const Vec2& x, FieldPart part = FieldPart::total) const;
  double attractive(const Vec2& x) const { return potential(x, FieldPart::attractive); }
  double repulsive(const Vec2& x) const { return potential(x, FieldPart::repulsive); }
  Vec2 force(const Vec2& x, FieldPart part = FieldPart::total) const;
  // Potential and force together (one pass).
  double evaluate(const Vec2& x, Vec2& F, FieldPart part = FieldPart::total) const;

  // m points given as the rows of P (m x 2).
  VecX potential_batch(const Eigen::Ref<const MatX>& P, FieldPart part = FieldPart::total) const;
  MatX force_batch(const Eigen::Ref<const MatX>& P, FieldPart part = FieldPart::total) const;

  // Allocation-free kernel: n points (px[i], py[i]) -> U[i], Fx[i], Fy[i].
  // Fx and Fy may both be null when only U is wanted.
  void evaluate(const double* px, const double* py, Eigen::Index n, double* U, double* Fx,
                double* Fy, FieldPart part = FieldPart::total) const;

  // Grid over xs x ys. The raw form writes ny*nx values into each buffer,
  // either row-major (row i = ys[i], contiguous in x; numpy) or column-major
  // (Eigen/Octave); it allocates nothing.
  void grid(const double* xs, Eigen::Index nx, const double* ys, Eigen::Index ny, double* U,
            double* Fx, double* Fy, bool row_major) const;
  FieldGrid grid(const Eigen::Ref<const VecX>& xs, const Eigen::Ref<const VecX>& ys) const;

  // Smallest clearance rho_k over all obstacles (+inf without obstacles).
  double clearance(const Vec2& x) const;
  // True when the straight segment a-b keeps a positive clearance from every obstacle.
  bool segment_free(const Vec2& a, const Vec2& b) const;

 private:
  template <bool Att, bool Rep, bool WantF>
  void kernel(const double* px, const double* py, Eigen::Index n, double* U, double* Fx,
              double* Fy) const;

  Vec2 goal_;
  bool circles_ = false;
  // Struct-of-arrays obstacle storage: the inner loops stream over points
  // for one obstacle at a time.
  std::vector<double> ox_, oy_, orad_;
  double zeta_, d_, eta_, rho0_;
};

// ---- gradient-descent planner ---------------------------------------------


// Detection constants of the planner (documented so students can reason
// about them):
//  - oscillation: the new point lies within step/2 of a descent point
//    visited at least oscillation_lag (default kOscillationLag) steps earlier;
//  - local_minimum: |F| < kForceTol * zeta * min(goal_tol, d) (the weakest
//    attraction outside the goal region, scaled way down), or the best
//    distance to the goal has not improved by step/2 for progress_window
//    (default kProgressWindow) steps, or the next step would enter (or cross)
//    an obstacle - the path itself never does.
constexpr int kOscillationLag = 8;
constexpr int kProgressWindow = 100;
constexpr double kForceTol = 1e-9;

struct GradientOptions {
  double step = 1.0;       // alpha: length of every step
  double goal_tol = 1.0;   // reached when |x - goal| < goal_tol
  int max_iter = 5000;     // descent steps plus random-walk steps (named max_iterations)
  bool escape = false;     // random-walk escape from stuck points
  std::uint64_t seed = 0;  // seed of the walk's std::mt19937_64
  int n_walk = 20;         // steps per random walk
  int max_escapes = 10;    // at most this many walks
  // Detection settings (see above).
  int oscillation_lag = kOscillationLag;
  int progress_window = kProgressWindow;
};

// The planner's options by name (Python keywords, Octave pairs; max_iter is
// named max_iterations there), with ranges and defaults.
const OptionTable<GradientOptions>& gradient_option_table();
// The table's ranges (throws std::invalid_argument naming the option).
void validate(const GradientOptions& options);

struct GradientPath {
  MatX path;  // k x 2: the start, every visited point, the last point
  PlanStatus status = PlanStatus::max_iterations;
  int iterations = 0;  // steps taken (descent and walk)
  int escapes = 0;     // random walks performed
  double final_distance = 0.0;
  // Half-open row ranges [begin, end) of path that are random walks;
  // begin is the stuck point the walk started from.
  std::vector<std::pair<int, int>> walk_segments;
};

GradientPath plan_gradient(const PotentialField& field, const Vec2& start,
                           const GradientOptions& options = GradientOptions());

}  // namespace motionlab
