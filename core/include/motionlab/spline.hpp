// Cubic-spline joint trajectories (docs/models/p001.md).
//
//  * two_cubic: the paper's pair of cubics through three equally spaced
//    nodes, coefficients in absolute time from one 8x8 linear solve.
//  * min_node_spacing: the smallest node spacing whose curve respects a
//    velocity limit everywhere (not only at the nodes).
//  * CubicSpline: N-node clamped cubic spline, one per joint on shared knots,
//    C2 at every interior knot, built with an O(N) tridiagonal solve.
//  * time_optimal_spline: segment durations minimising the total time under
//    velocity, acceleration and jerk limits (Lin-Chang-Luh idea), via NLopt.
#pragma once

#include <Eigen/Core>
#include <string>

#include "motionlab/common.hpp"
#include "motionlab/option_table.hpp"

namespace motionlab {

// ---------------------------------------------------------------------------
// Two cubics through three nodes
// ---------------------------------------------------------------------------

// q_k(t) = coeffs(k,0) + coeffs(k,1) t + coeffs(k,2) t^2 + coeffs(k,3) t^3,
// k = 0 on [t0, t1], k = 1 on [t1, t2] (t in absolute time).
struct TwoCubic {
  Eigen::Matrix<double, 2, 4> coeffs = Eigen::Matrix<double, 2, 4>::Zero();
  Eigen::Vector3d t_nodes = Eigen::Vector3d::Zero();
  double via_velocity = 0.0;  // q'(t1), shared by both pieces
  double max_velocity = 0.0;  // exact max over [t0, t2] of |q'(t)|

  // Outside [t0, t2] the end cubics are extrapolated (same rule as
  // CubicSpline). derivative in 0..3.
  double operator()(double t, int derivative = 0) const;
  Eigen::VectorXd evaluate(const Eigen::VectorXd& t, int derivative = 0) const;
};

// Solves the eight conditions of docs/models/p001.md (positions at the nodes, clamped
// end velocities, C1 and C2 at the via node) as one 8x8 system.
// Throws std::invalid_argument for non-finite input or ts <= 0.
TwoCubic two_cubic(double p0, double v0, double p1, double p2, double v2, double ts,
                   double t0 = 0.0);

// Smallest ts such that max_t |q'(t)| <= v_max for two_cubic(p0,v0,p1,p2,v2,ts).
// Zero end velocities: exact 1/ts scaling, closed form. Otherwise a bracketed
// bisection on u = 1/ts (see spline.cpp for why it is robust). Returns 0 when
// every ts works (p0 = p1 = p2 and the end velocities already satisfy v_max).
// Throws if v_max <= 0 or if |v0| or |v2| > v_max (no spacing can satisfy it).
double min_node_spacing(double p0, double v0, double p1, double p2, double v2, double v_max);

// ---------------------------------------------------------------------------
// N-node clamped cubic spline, n joints on shared knots
// ---------------------------------------------------------------------------
class CubicSpline {
 public:
  CubicSpline() = default;

  // t_nodes: N >= 2 strictly increasing knots; Q_nodes: N x n node values;
  // v_start, v_end: clamped end velocities (size n, or empty for zeros).
  CubicSpline(const Eigen::VectorXd& t_nodes, const Eigen::MatrixXd& Q_nodes,
              const Eigen::VectorXd& v_start = Eigen::VectorXd(),
              const Eigen::VectorXd& v_end = Eigen::VectorXd());

  // Rebuilds a spline from its pieces: local_coeffs is 4 x ((N-1) n), column
  // seg*n + j holds ascending local-time coefficients of joint j on segment
  // seg (the layout of coefficients()). Used by the Octave gateway.
  static CubicSpline from_coefficients(const Eigen::VectorXd& t_nodes,
                                       const Eigen::MatrixXd& local_coeffs, int n_joints);

  int n_joints() const { return n_; }
  int n_segments() const { return static_cast<int>(t_.size()) - 1; }
  const Eigen::VectorXd& t_nodes() const { return t_; }
  // 4 x ((N-1) n): column seg*n + j = [c0 c1 c2 c3] of joint j, segment seg,
  // in local time tau = t - t_seg.
  const Eigen::MatrixXd& coefficients() const { return c_; }
  double coefficient(int segment, int joint, int power) const {
    return c_(power, segment * n_ + joint);
  }

  // Segment containing t (binary search); times outside the knot range map
  // to the first or last segment, whose cubic is extrapolated.
  int segment(double t) const;

  // Writes d^k q / dt^k at times t into out (size t.size() x n). No
  // allocation: the hot loop for plots and animation.
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& t, int derivative,
                Eigen::Ref<Eigen::MatrixXd> out) const;
  Eigen::MatrixXd evaluate(const Eigen::VectorXd& t, int derivative = 0) const;
  Eigen::VectorXd evaluate(double t, int derivative = 0) const;  // size n

  // Exact extremes over [t0, tN] per joint: velocity includes the interior
  // vertex of each quadratic piece; acceleration (linear per piece) is
  // extreme at knots; jerk is constant per piece.
  Eigen::VectorXd max_velocity() const;
  Eigen::VectorXd max_acceleration() const;
  Eigen::VectorXd max_jerk() const;

 private:
  Eigen::VectorXd t_;
  Eigen::MatrixXd c_;
  int n_ = 0;
};

// ---------------------------------------------------------------------------
// Time-optimal segment durations
// ---------------------------------------------------------------------------

// NLopt's result codes in the field's lowercase words.
enum class NloptStatus {
  success,
  stopval_reached,
  ftol_reached,
  xtol_reached,
  maxeval_reached,
  maxtime_reached,
  failure,
  invalid_args,
  out_of_memory,
  roundoff_limited,
  forced_stop
};
std::string to_string(NloptStatus s);

struct TimeOptimalOptions {
  double xtol_rel = 1e-10;     // NLopt's relative tolerance on the durations
  double ftol_rel = 1e-12;     // NLopt's relative tolerance on the total time
  int max_evaluations = 3000;  // NLopt's evaluation budget
};

// The solver's options by name (Python keywords, Octave pairs); the end
// velocities v_start/v_end are arrays, passed beside them.
const OptionTable<TimeOptimalOptions>& time_optimal_option_table();
// The table's ranges (throws std::invalid_argument naming the option).
void validate(const TimeOptimalOptions& options);

struct TimeOptimalResult {
  Eigen::VectorXd durations;  // h_i, N-1
  Eigen::VectorXd knots;      // t_0 = 0, t_{i+1} = t_i + h_i
  CubicSpline spline;
  double total_time = 0.0;
  double initial_time = 0.0;  // total of the uniformly scaled initial guess
  NloptStatus status = NloptStatus::failure;
  int evaluations = 0;        // constraint evaluations made by NLopt
  Eigen::VectorXd max_velocity, max_acceleration, max_jerk;  // achieved, per joint
};

// Q_nodes: N x n (N >= 2). Limits: size 1 (shared) or n, all > 0.
// v_start, v_end: size n or empty (zeros); must satisfy |v| <= v_max.
TimeOptimalResult time_optimal_spline(const Eigen::MatrixXd& Q_nodes, const Eigen::VectorXd& v_max,
                                      const Eigen::VectorXd& a_max, const Eigen::VectorXd& j_max,
                                      const Eigen::VectorXd& v_start = Eigen::VectorXd(),
                                      const Eigen::VectorXd& v_end = Eigen::VectorXd(),
                                      const TimeOptimalOptions& options = TimeOptimalOptions());

namespace detail {
// Normalised constraints g(h) <= 0 of the time-optimal problem and their
// Jacobian dg/dh (rows = constraints, cols = durations); exposed for tests.
// Limits must already be expanded to size n.
void time_optimal_constraints(const Eigen::MatrixXd& Q_nodes, const Eigen::VectorXd& h,
                              const Eigen::VectorXd& v_start, const Eigen::VectorXd& v_end,
                              const Eigen::VectorXd& v_max, const Eigen::VectorXd& a_max,
                              const Eigen::VectorXd& j_max, Eigen::VectorXd& g,
                              Eigen::MatrixXd* jacobian);
}  // namespace detail

}  // namespace motionlab
