// Inverse kinematics of planar chains (docs/models/p001.md):
//  * ik_jacobian: iterative damped-least-squares IK for any n-link chain;
//  * ik_halfangle: closed-form IK of a 2-link arm in the half-angle form,
//    single target or a batch.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "motionlab/common.hpp"
#include "motionlab/kinematics.hpp"
#include "motionlab/option_table.hpp"

namespace motionlab {

// ---------------------------------------------------------------------------
// Jacobian (damped least squares) IK
// ---------------------------------------------------------------------------

// Outcome of ik_jacobian. Precise meanings:
//  converged      the target is reachable and |e| <= tol at the returned q.
//  unreachable    |target - base| > reach + margin or < inner_reach - margin
//                 (margin = 1e-12 (reach + |base|), absorbs rounding of
//                 targets built on the boundary). The solver still runs and
//                 returns the closest configuration it found; this status is
//                 used even if |e| <= tol (never a false "converged").
//  singular       the target is reachable, the solver stalled (J^T e = 0 so
//                 no damping gives a descent step, the trust region shrank
//                 below 1e-12 rad without progress, or a fixed-damping step
//                 no longer moves q) and the Jacobian at the stall point has
//                 lost rank: sigma_min(J) <= 1e-6 sigma_max(J). Typical
//                 case: starting fully stretched or folded with the error
//                 along the arm, so J^T e = 0 and no update exists.
//  joint_limit    the target is reachable, the solver stalled (as above) with
//                 a joint on a limit that the descent direction J^T e pushes
//                 outward: the limits, not the arm, block the way.
//  max_iterations anything else: max_iter steps without reaching tol, or a
//                 stall at a full-rank J away from the limits (e.g. a tol
//                 below what rounding allows).
enum class IKStatus { converged, max_iterations, unreachable, singular, joint_limit };

const char* to_string(IKStatus s);

struct IKOptions {
  double tol = 1e-10;  // on |e| = |target - fk(q)|, > 0
  int max_iter = 200;  // number of update steps attempted, >= 1
  // Not set: adaptive damping, Levenberg-Marquardt in trust-region form.
  // lambda is the smallest value whose step fits a radius in joint space
  // (0.5 rad at the start, at most 2 rad); a step that lowers |e| is kept,
  // one that does not is rejected; the radius shrinks when the linear model
  // over-promised and grows when it was accurate. Set: fixed lambda >= 0 and
  // every step is taken; 0 gives the plain (truncated) pseudo-inverse step,
  // so max_iter = 1 is the textbook single update q0 + J^+ e.
  std::optional<double> damping;
  // Joint limits, each empty (no limit) or of length n; -inf/+inf entries
  // allowed, NaN not, lower <= upper. q0 and every step are clamped; a joint
  // on a limit that the descent direction J^T e pushes outward is left out
  // of that step, so the other joints take over.
  VecX lower, upper;
  // Singular start (adaptive damping only, no joint limits, reachable
  // target): when J(q0) has lost rank, sigma_min <= 1e-3 sigma_max (a
  // stretched or folded chain), q0 is replaced by the uniform curl
  // (theta, delta, ..., delta) whose end effector lies at the target's
  // distance and bearing from the base (delta solved for in closed form of
  // the chain's shape, theta from the bearing; of the two mirror images the
  // one nearer q0). Kept only if it lowers |e|. At a stretched start the
  // linear model sees only the error across the arm; the curl also removes
  // the error along it. false: the plain local iteration from q0
  // (docs/models/p001.md, "Singular starts").
  bool reshape_singular_start = true;
};

// The scalar options of ik_jacobian by name (Python keywords, Octave pairs;
// max_iter is named max_iterations there), with ranges and defaults. The
// joint limits lower/upper are arrays, passed beside them and checked
// against the arm by ik_jacobian.
const OptionTable<IKOptions>& ik_option_table();
// The table's ranges (throws std::invalid_argument naming the option).
void validate(const IKOptions& options);

struct IKResult {
  VecX q;                                   // final joint angles (not wrapped)
  IKStatus status = IKStatus::max_iterations;
  int iterations = 0;                       // update steps attempted
  double error = 0.0;                       // |target - fk(q)| at the returned q
  bool limited = false;                     // some joint of q sits on a limit
};

// Scratch buffers for ik_jacobian; reuse one per thread to solve many
// targets without any allocation.
struct IKWorkspace {
  VecX q_trial, lo, hi, free_mask;
  Jacobian J, J_trial;
};

// Solves fk(q) = target from q0. Validates everything first
// (std::invalid_argument naming the argument).
IKResult ik_jacobian(const PlanarArm& arm, const Vec2& target, const Eigen::Ref<const VecX>& q0,
                     const IKOptions& options = IKOptions());
// Hot-loop form: writes into `out`; allocation-free once ws and out.q have
// been used for an arm of the same n.
void ik_jacobian(const PlanarArm& arm, const Vec2& target, const Eigen::Ref<const VecX>& q0,
                 const IKOptions& options, IKWorkspace& ws, IKResult& out);

// ---------------------------------------------------------------------------
// Half-angle analytic IK of a 2-link arm
// ---------------------------------------------------------------------------
// With (x, y) the target in the base frame, r2 = x^2 + y^2:
//   q2 = +-2 atan2(sqrt((L1+L2)^2 - r2), sqrt(r2 - (L1-L2)^2)),
//   q1 = atan2(y, x) - atan2(L2 sin q2, L1 + L2 cos q2), wrapped to (-pi, pi].
// elbow_up has q2 <= 0, elbow_down q2 >= 0 (for a target to the right of the
// base the elbow lies above, resp. below, the base-target line).
// Conventions:
//  * Reachable iff (L1-L2)^2 <= r2 <= (L1+L2)^2 up to a rounding margin of
//    16 eps ((L1+L2)^2 + |base|^2); inside the margin the target is put on
//    the boundary, so boundary targets give q2 = 0 (outer) or +-pi (inner)
//    exactly.
//  * Target at the base (only reachable when L1 == L2): q1 = 0, q2 = +-pi.
//  * Unreachable: reachable = false and all four angles are NaN.
struct HalfAngleIK {
  Vec2 elbow_up;    // (q1, q2)
  Vec2 elbow_down;  // (q1, q2)
  bool reachable = false;
};

struct HalfAngleBatch {
  MatX elbow_up;                                  // m x 2, row i = (q1, q2)
  MatX elbow_down;                                // m x 2
  Eigen::Array<bool, Eigen::Dynamic, 1> reachable;  // m
};

HalfAngleIK ik_halfangle(double L1, double L2, const Vec2& target, const Vec2& base = Vec2::Zero(),
                         double base_angle = 0.0);
// targets: m x 2 (m may be 0).
HalfAngleBatch ik_halfangle_batch(double L1, double L2, const Eigen::Ref<const MatX>& targets,
                                  const Vec2& base = Vec2::Zero(), double base_angle = 0.0);
// Allocation-free when `out` already holds m rows.
void ik_halfangle_batch(double L1, double L2, const Eigen::Ref<const MatX>& targets,
                        const Vec2& base, double base_angle, HalfAngleBatch& out);
// Raw-buffer form, for callers that own the memory (the Python binding
// fills its numpy arrays in place): `targets`, `elbow_up` and `elbow_down`
// are row-major m x 2 arrays (x0, y0, x1, y1, ...), `reachable` holds m
// flags. Validates everything before writing; never allocates. Each target
// is read before its own row is written, so an output may be the targets
// buffer itself; the three outputs must not overlap each other.
void ik_halfangle_batch(double L1, double L2, const double* targets, Eigen::Index m,
                        const Vec2& base, double base_angle, double* elbow_up,
                        double* elbow_down, bool* reachable);

}  // namespace motionlab
