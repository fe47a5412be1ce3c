// The fuzzy-GA trajectory planner for two planar arms sharing a workspace
// (FuGATP, docs/models/p000.md sections 3-5).
//
// Every trajectory segment, for each moving arm:
//  1. a small binary GA (the library's GeneticAlgorithm) picks the joint
//     increment dq_GA that maximises the reconstructed fitness of eq. 4,
//       f = 1 / (1 + error + lambda_ext (1 - R / R_max)),
//     error = |goal - tip|, R = |base - tip|, R_max = sum of the lengths;
//     the engine minimises, so the cost handed to it is 1/f;
//     Our addition: the GA cost also carries an obstacle term,
//     w * APF / Po(r) (w = apf_weight_settled = 0.6 against a settled arm,
//     apf_weight = 0.05 against a moving one), so that the GA's choice slides along the
//     other arm instead of pushing straight into the fuzzy units (with eq. 4
//     alone every case with an arm in the way stalls at the influence zone);
//  2. one Mamdani unit per joint (fuzzy.hpp correction_unit) looks at the
//     line-obstacle potential (line_field.hpp, s = 0.5, r = 0.1) of the
//     other arm's links on links i..n at the proposed pose: side = the sign
//     of d APF / d q_i by central difference, apf = APF / Po(r) clipped to
//     1 (APF = the largest Po over the link pairs; 1 at the edge of the
//     contact zone, so the units act at full strength before contact),
//     error = |goal - tip| / start error; it returns a correction in units
//     of dq_max; a correction of joint j also acts on every joint i < j with
//     weight kappa^(j-i) (distal propagation);
//     Gate (our reading of the paper's intent that the units correct the
//     GA's estimate near obstacles): unit i acts only when the GA's
//     increment raises the APF on links i..n; a step that keeps or gains
//     clearance (sliding along the other arm) is left alone;
//  3. the arm moves by dq = dq_GA + dq_fuzzy, unless the contact guard
//     (our addition, part of the fuzzy layer) shortens it;
//  4. detour (our addition): the other arm is a chain fixed at its base, so
//     the only way past it is around its free tip. When the straight way of
//     this arm's tip to its goal passes within (r + s) / 2 of the other arm,
//     the GA aims (for this segment) at a point at distance `detour` around
//     the other arm's tip instead: on the goal's side of its last link if
//     the tip can see that point, else straight ahead of the last link, else
//     on the tip's own side. This replaces the long stall in front of the
//     other arm that the greedy eq. 4 step produced (7-dof II went from ~630
//     to ~320 segments, IV from 0/20 to 20/20). Only around a settled arm
//     (static case, or the other arm at its goal): a moving arm's tip is no
//     landmark (with it on, dynamic I needed 3x the segments);
//  5. goal fade (our addition): within 2 % of the start error, and against a
//     settled arm, the GA obstacle term and the fuzzy correction scale down
//     linearly to 0 at the goal. With centre-of-sets defuzzification the
//     rule "error is zero -> Z" only averages Z into the apf rules, which
//     held the tip 0.05 off a goal lying inside the influence zone (7-dof IV,
//     goal 0.45 below B); the guard still keeps r;
//  6. escape (our addition, the fallback): an arm whose route (the error,
//     or tip -> detour point -> goal while detouring) has not shrunk for
//     escape_window segments aims its GA at a point between its base and its
//     tip (retract_fraction) for a while, then resumes; it mostly serves the
//     dynamic cases, where one arm folding lets the other pass.
// The run stops with reached (both goals within goal_tol), collision (a
// link-link distance <= r after a segment), oscillation / local_minimum (no
// progress of the summed routes for stall_window segments, still moving /
// standing still) or max_iterations.
// Steps 1 (its obstacle term), 4, 5, 6, the gate and the guard are the
// enhanced variant; variant = paper keeps only the eq. 4 GA and the units
// (FugatpVariant, fugatp_options(); docs/models/p000.md).
// Both arms are planned in the same loop (dynamic case: both move, each
// sees the other's links where they are at the start of the segment; static
// case: arm B is frozen at its start).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "motionlab/common.hpp"
#include "motionlab/plan_status.hpp"
#include "motionlab/kinematics.hpp"
#include "motionlab/option_table.hpp"

namespace motionlab {

// Two arms in one cell. The arms are independent PlanarArms (any dof each);
// docs/models/p000.md puts A at (0, 0) angle 0 and B at (x_B, 0) angle pi,
// see two_arm_cell_paper().
class TwoArmCell {
 public:
  TwoArmCell(const PlanarArm& arm_a, const PlanarArm& arm_b) : a_(arm_a), b_(arm_b) {}
  const PlanarArm& arm_a() const { return a_; }
  const PlanarArm& arm_b() const { return b_; }
  // Smallest link-link distance between A at q_a and B at q_b (checked).
  double min_distance(const Eigen::Ref<const VecX>& q_a, const Eigen::Ref<const VecX>& q_b) const;

 private:
  PlanarArm a_, b_;
};

// The cell of docs/models/p000.md for n = 3 (links 0.7, x_B = 3.6) or n = 7
// (links 0.6, x_B = 5.95). Other n: invalid_argument naming "dof".
TwoArmCell two_arm_cell_paper(int dof);

// One planning problem: start joint angles (radians) and end-effector goals.
struct FugatpCase {
  std::string name;  // free text (e.g. "7dof static III")
  VecX start_a, start_b;
  Vec2 goal_a = Vec2::Zero(), goal_b = Vec2::Zero();
  bool dynamic = false;  // false: B frozen at start_b (its goal is then only reported)
};

// Which planner runs (docs/models/p000.md):
//  paper    - the paper's structure: the simple GA on eq. 4 alone, then the
//             fuzzy correction units with distal propagation as the only
//             avoidance (no GA obstacle term, no detour, no goal fade, no
//             escape, no gate, no contact guard);
//  enhanced - the planner with our additions (the default, unchanged).
enum class FugatpVariant { enhanced, paper };

// "enhanced" / "paper"; anything else is invalid_argument naming "variant".
FugatpVariant fugatp_variant(const std::string& name);
const char* to_string(FugatpVariant v);

struct FugatpOptions;
// The default options of a variant. enhanced: FugatpOptions(). paper: the
// paper's structure with our reconstruction of its open values (each
// measured in docs/models/p000.md): kappa = 1 (a proximal joint takes the
// whole correction of every distal unit), correction_gain = 4 (the output
// universe spans 4 dq_max, so a unit can reverse the GA's step, as the
// paper says it may) and s = 0.35 (a narrower influence zone lets the arm
// slide closer round the other arm). With FugatpOptions() and only
// variant = paper, the units stall 3-dof II/III and 7-dof II/V.
FugatpOptions fugatp_options(FugatpVariant v);

struct FugatpOptions {
  // The planner's structure (see FugatpVariant). With paper, the options of
  // the additions (apf_weight*, detour, goal_fade, escape_window,
  // fuzzy_gate, guard) are ignored; start from fugatp_options(paper) for
  // the paper variant's values of kappa, correction_gain and s.
  FugatpVariant variant = FugatpVariant::enhanced;
  // GA (simple-GABTP step). An unset dq_max is the default per arm (docs/models/p000.md):
  // 3 degrees for arms with at most 3 joints, 1 degree otherwise.
  int bits = 5;                // b bits per joint: 1 sign bit + (b-1) magnitude bits
  std::optional<double> dq_max;  // largest |dq_i| of the GA, radians (m_inc = dq_max / (2^(b-1) - 1))
  double lambda_ext = 0.05;    // weight of the "keep the arm extended" term of eq. 4
  // Weight of the obstacle term added to the GA cost (our addition, see the
  // file comment): weight * max over link pairs of Po / Po(r). 0 = eq. 4 alone.
  // Against a moving arm (dynamic case): 0.05 (0.1 before; 0.05 raised
  // dynamic III from 14/20 to 18/20 and left I and II within a factor 2).
  double apf_weight = 0.05;
  // The same weight against a settled arm (static case, or the other arm at
  // its goal). At 0.6 the term's slope (0.6 / (s - r) = 1.5 per unit of
  // clearance) beats the error's (1), so the GA's own choice stays near the
  // edge of the influence zone and, with the detour, slides around the other
  // arm; the units then only catch what the GA gets wrong. Against a moving
  // arm so steep a term makes both arms back off each other at once and
  // deadlock (dynamic I-III: 0-2 of 20 reached), hence the small apf_weight.
  double apf_weight_settled = 0.6;
  int population = 30;
  int generations = 25;
  int tournament = 2;
  double crossover = 0.9;      // single-point crossover at substring boundaries
  std::optional<double> mutation;  // bit-flip probability; unset means 1 / (n b)
  int elitism = 1;
  // Fuzzy correction units.
  bool fuzzy = true;           // false: dq = dq_GA (no collision avoidance at all)
  bool ga = true;              // false: dq_GA = 0 (the fuzzy units alone have no goal)
  double kappa = 0.5;          // distal propagation weight
  // Scale of the units' output: the correction universe [-1, 1] is in
  // units of correction_gain * dq_max.
  double correction_gain = 1.0;
  double fd_step = 1e-4;
  // Contact guard of the fuzzy layer (our addition): with fuzzy on, a final
  // increment that would end closer than guard * r to the other arm (and
  // closer than before) is halved up to four times, then dropped. 0 = off.
  double guard = 1.5;       // finite-difference step of d APF / d q_i (radians)
  // Link-link field (docs/models/p000.md with s = 0.5, r = 0.1).
  double s = 0.5, r = 0.1, beta = 1.0, m = 10.0;
  // Termination.
  double goal_tol = 0.01;
  int max_segments = 3000;
  // Stall detection: when the summed route (the error, or the way via the
  // detour point) of the moving arms has not dropped by stall_tol within
  // stall_window segments the run stops with oscillation (still moving) or
  // local_minimum (standing still).
  int stall_window = 150;
  double stall_tol = 1e-3;
  // Escape (our addition; the greedy step alone stalls in front of the other
  // arm): an arm whose route has not improved by stall_tol for escape_window
  // segments aims its GA for up to escape_segments segments at the point
  // base + retract_fraction (tip - base), then resumes; at most max_escapes
  // times per arm. escape_window = 0 disables it.
  // 40: more patience before folding. Judged on seeds 100-139, which no test
  // uses: dynamic III reaches in 38/40 with a median of 281 segments (35/40
  // and 299 with 30); the static cases are unchanged. This case stays the
  // planner's weak spot (see the closing notes of issue 3).
  int escape_window = 40;
  int escape_segments = 60;
  int max_escapes = 8;
  double retract_fraction = 0.5;
  // Detour (our addition): when the straight way of the tip to its goal
  // passes closer than (r + s) / 2 to the other arm, the GA aims instead at
  // a point at distance `detour` around the other arm's free tip. 0 = off.
  double detour = 0.5;
  // Fuzzy gate (our reading of the paper's intent): unit i corrects only
  // when the GA's increment raises the APF on links i..n. false = always.
  bool fuzzy_gate = true;
  // Goal fade (our addition): within 2 % of the start error of its goal, and
  // while the other arm is settled (static, or at its goal), an arm's GA
  // obstacle term and fuzzy correction scale down linearly to 0 at the goal.
  bool goal_fade = true;
};

// The planner's options with ranges, defaults (FugatpOptions(), the enhanced
// variant's) and docs: the one contract of plan_fugatp's keywords and
// ml_plan_fugatp's name/value pairs. A front end applies `variant` first
// (fugatp_options(variant)) and the other options over it.
const OptionTable<FugatpOptions>& fugatp_option_table();
// Throws std::invalid_argument naming the offending option (the table).
void validate(const FugatpOptions& options);

// Per-arm record of a run; k = number of segments, n = dof of the arm.
struct FugatpArmTrace {
  MatX q;         // (k+1) x n joint angles, row 0 = start
  MatX dq_ga;     // k x n GA increments
  MatX dq_fuzzy;  // k x n fuzzy corrections (after distal propagation, radians)
  MatX dq;        // k x n final increments
  VecX error;     // k+1 end-effector errors |goal - tip|
};

// Joint positions, velocities and accelerations sampled at the segment
// boundaries t_k = k dt. The arm is at rest before the start and after the
// end (q_{-1} = q_0, q_{k+1} = q_k), and central differences give
//   qd_k = (q_{k+1} - q_{k-1}) / (2 dt),  qdd_k = (q_{k+1} - 2 q_k + q_{k-1}) / dt^2.
// Columns: A's joints, then B's.
struct FugatpTrajectory {
  VecX times;
  MatX q, qd, qdd;
};

struct FugatpResult {
  // reached | collision | oscillation | local_minimum | max_iterations
  PlanStatus status = PlanStatus::max_iterations;
  int segments = 0;
  FugatpArmTrace a, b;
  VecX min_distance;        // k link-link minimum distances after each segment
  double start_distance = 0.0;  // link-link minimum distance at the start
  double goal_tol = 0.01, r = 0.1;
  bool dynamic = false;
  long long evaluations = 0;  // GA fitness evaluations over the run
  FugatpTrajectory trajectory(double dt = 0.05) const;
};

// Plans both arms of `cell` for `problem`. Validates every input
// (invalid_argument naming it). A goal farther from its base than the
// arm's reach (or inside its inner reach) is an error naming "goal_a" /
// "goal_b" rather than a status: no run could succeed. A start pose whose
// arms are already closer than r is an error naming "start_a".
FugatpResult plan_fugatp(const TwoArmCell& cell, const FugatpCase& problem,
                         const FugatpOptions& options = FugatpOptions(), std::uint64_t seed = 0);

// ---- pieces of the step, exposed for teaching and tests --------------------

// Fitness of eq. 4 for arm at q (checked).
double fugatp_fitness(const PlanarArm& arm, const Eigen::Ref<const VecX>& q, const Vec2& goal,
                      double lambda_ext = 0.05);

// APF of the other arm's links on links i..n-1 of `arm` at q: the largest
// line-obstacle potential Po(distance) over the link pairs (k >= i, any
// link of the other arm); checked; n entries, entry i for links i..n-1.
VecX fugatp_link_apf(const PlanarArm& arm, const Eigen::Ref<const VecX>& q, const PlanarArm& other,
                     const Eigen::Ref<const VecX>& q_other, const FugatpOptions& options = FugatpOptions());

// Fuzzy correction (radians, after distal propagation) for arm at the
// proposed pose q, and the three inputs of every unit (n x 3: side, apf,
// error) when `inputs` is given.
VecX fugatp_correction(const PlanarArm& arm, const Eigen::Ref<const VecX>& q, const Vec2& goal,
                       double start_error, const PlanarArm& other, const Eigen::Ref<const VecX>& q_other,
                       const FugatpOptions& options = FugatpOptions(), MatX* inputs = nullptr);

}  // namespace motionlab
