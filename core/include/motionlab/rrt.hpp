// Kinodynamic planners of docs/models/p004.md (paper algorithm 1): the basic
// kinodynamic RRT (plain Euler propagation, a segment is thrown away at its
// first collision), the complementarity RRT (propagation through the
// complementarity time stepping, so every segment is collision-free and the
// stored input is P_app + W p), and the level expansion the paper ran for its
// 2R example (every input applied to every node of the last level).
//
// All three grow one tree. A node is a state x = (q, v) (2 dof values); the
// edge into it records the input law, the duration it was applied for and
// the number of time steps. The solution path is rebuilt by re-simulating
// the edges from the root to the goal node: propagation is deterministic, so
// the dense states and per-step inputs are exactly those of the search.
//
// Input set (paper eq. 8-9; docs/models/p004.md), in this order:
//   0            the PD pull toward the goal, P_app = -h (Kp (q - q_goal) + Kd v)
//   one_sign (the paper's set, default):
//   1 .. dof     one constant input s_i u_max e_i per coordinate, with the
//                signs s_i = input_signs (default: the sign of the start-to-
//                goal step q_goal - q_start in that coordinate, + where 0)
//   both_signs (an option, not the paper's):
//   1 .. 2 dof   +u_max e_i, -u_max e_i for each coordinate i in turn
//   last         (RRT only, when random_input) one constant input drawn
//                uniformly from [-u_max, u_max]^dof per extension
//
// Accepting a propagated segment (both propagations):
//   - Euler: rejected when it reaches a collision (the basic planner);
//   - a segment that enters the goal region is cut at its first state
//     inside and kept;
//   - a segment that stops early or ends stuck (stuck for two steps,
//     blocked, infeasible input):
//       stuck_rule reject (the paper's rule, default): rejected, nothing of
//         it is kept;
//       stuck_rule truncate (an option): kept, truncated where it stopped,
//         if its end state moved away from the node (weighted state
//         distance > move_tol);
//   - any kept segment must move further than move_tol from its node.
// Goal region: |q - q_goal| <= goal_tol and |v - v_goal| <= goal_vel_tol
// (Euclidean norms).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "motionlab/common.hpp"
#include "motionlab/contact.hpp"
#include "motionlab/option_table.hpp"
#include "motionlab/plan_status.hpp"
#include "motionlab/timestep.hpp"

namespace motionlab {

enum class RRTPropagation { euler, complementarity };

const char* to_string(RRTPropagation p);
// "euler" | "complementarity"; anything else is an error naming `name`.
RRTPropagation rrt_propagation_from_string(const std::string& s, const char* name = "propagation");

// The fixed inputs besides the PD pull: one signed maximum input per
// coordinate (the paper's set) or both signs per coordinate.
enum class RRTInputSet { one_sign, both_signs };
const char* to_string(RRTInputSet s);
// "one_sign" | "both_signs"; anything else is an error naming `name`.
RRTInputSet rrt_input_set_from_string(const std::string& s, const char* name = "input_set");

// What happens to a segment that got stuck, blocked or infeasible.
enum class RRTStuckRule { reject, truncate };
const char* to_string(RRTStuckRule r);
// "reject" | "truncate"; anything else is an error naming `name`.
RRTStuckRule rrt_stuck_rule_from_string(const std::string& s, const char* name = "stuck_rule");

// Defaults of the goal region and of the state metric (documented values).
constexpr double kRRTGoalTol = 0.05;     // position tolerance |q - q_goal|
constexpr double kRRTGoalVelTol = 0.1;   // velocity tolerance |v - v_goal|
constexpr double kRRTVelocityWeight = 0.25;  // metric weight of each v coordinate (q weight 1)
constexpr double kRRTMoveTol = 1e-6;     // a kept segment moves at least this far (metric)
// Tree size budgets when max_nodes is unset: the RRT's, and the level
// expansion's (which grows every input from every node of a level).
constexpr int kRRTMaxNodes = 1000;
constexpr int kLevelMaxNodes = 5000;

// The two planners on the tree (their options differ: below).
enum class RRTPlanner { rrt, level_expansion };

struct RRTOptions {
  RRTPropagation propagation = RRTPropagation::complementarity;
  double dt = 2.0;      // Delta t: duration of one input, s
  StepOptions step;     // h, eps, actuator bounds, LCP method of the time stepping
  double u_max = 2.0;   // magnitude of the coordinate inputs (eq. 9)
  RRTInputSet input_set = RRTInputSet::one_sign;
  // one_sign: the sign (+1 or -1) of each coordinate input, dof values;
  // empty = the sign of q_goal - q_start per coordinate (+1 where equal).
  VecX input_signs;
  RRTStuckRule stuck_rule = RRTStuckRule::reject;
  MatX Kp, Kd;          // PD gains (dof x dof); empty = identity
  double goal_tol = kRRTGoalTol;
  double goal_vel_tol = kRRTGoalVelTol;
  // Weights of the squared state metric sum_i w_i (x_i - y_i)^2 (2 dof
  // values); empty = 1 for q and kRRTVelocityWeight for v.
  VecX weights;
  // Sampling box of the RRT per state coordinate (2 dof values each).
  VecX lower, upper;
  // Tree size budget (root included); unset: kRRTMaxNodes (RRT) or
  // kLevelMaxNodes (level expansion).
  std::optional<int> max_nodes;
  std::optional<int> max_iterations;  // samples; unset: 20 * max_nodes
  double goal_bias = 0.05;   // probability of sampling the goal state
  bool random_input = true;  // RRT: add one random input per extension
  double move_tol = kRRTMoveTol;
  std::uint64_t seed = 0;
  // Level expansion only.
  int max_levels = 6;

  // Validates every field for a robot with `dof` coordinates: the scalars
  // through the option table, then the vectors' sizes and values.
  void check(int dof, bool sampling) const;
};

// The options each planner accepts by name, with ranges, docs and defaults
// (the vectors and gains - input_signs, Kp, Kd, weights, lower, upper and
// the actuator bounds - are arguments of their own). KinoRRT refuses
// max_levels; the level expansion refuses the sampling options (seed,
// max_iterations, goal_bias, random_input).
const OptionTable<RRTOptions>& rrt_option_table(RRTPlanner planner);

// The options with the unset budgets filled in for `planner`.
RRTOptions resolved(const RRTOptions& options, RRTPlanner planner);

// The inputs along a solution path, one row per time step (impulses over
// one step h, as in the paper's figures 7-8).
struct RRTInputs {
  MatX applied;  // P_app: the input used for the simulation
  MatX contact;  // W p: contact impulses mapped to the actuator space
  MatX final;    // P_app + W p: the collision-free input
};

struct RRTResult {
  PlanStatus status = PlanStatus::max_iterations;  // reached | max_iterations | no_path
  RRTPropagation propagation = RRTPropagation::complementarity;
  // Tree: row i of nodes is the state of node i (root = 0); the edge into
  // node i starts at parents[i] (-1 for the root) and applied input
  // input_index[i] (see the input set above; -1 for the root), a constant
  // force/torque edge_u.row(i) (the PD input stores NaN), for edge_steps[i]
  // steps of h (edge_duration[i] seconds). depth[i] = level of node i.
  MatX nodes;
  std::vector<int> parents;
  std::vector<int> input_index;
  MatX edge_u;
  VecX edge_duration;
  std::vector<int> edge_steps;
  std::vector<int> depth;
  // segments[i]: dense states of the edge into node i, (edge_steps[i] + 1)
  // x 2 dof, row 0 the parent's state (for the root: its state alone).
  std::vector<MatX> segments;
  // Solution (empty unless reached): dense states (steps + 1) x 2 dof, time
  // stamps, the inputs per step, and the path rows where tree nodes sit.
  MatX path;
  VecX path_t;
  RRTInputs inputs;
  std::vector<int> path_nodes;      // node ids from the root to the goal node
  std::vector<int> path_node_rows;  // their rows in `path`
  int goal_node = -1;
  int n_nodes = 0;
  int levels = 0;        // level expansion: levels expanded; RRT: depth of the goal node (0 if none)
  int iterations = 0;    // RRT: samples drawn; level expansion: propagations run
  int propagations = 0;  // input applications (accepted or not)
  int rejected = 0;      // input applications thrown away
};

// The tree search shared by all three planners.
class KinoRRT {
 public:
  // start, goal: states (q, v), 2 dof values each. Validates everything,
  // including start not in collision (Euler: clearance < 0; complementarity:
  // clearance < 0) -> error naming `start`.
  KinoRRT(const Robot& robot, const VecX& start, const VecX& goal, RRTOptions options = RRTOptions());
  RRTResult plan() const;
  const Robot& robot() const { return robot_; }
  const VecX& start() const { return start_; }
  const VecX& goal() const { return goal_; }
  const RRTOptions& options() const { return opt_; }
  // The fixed part of the input set (PD + the coordinate inputs) as laws.
  std::vector<InputLaw> input_set() const;
  // The signs of the one_sign coordinate inputs (resolved; dof values).
  const VecX& input_signs() const { return signs_; }
  // Weighted squared state distance.
  double distance2(const double* x, const double* y) const;
  bool in_goal(const double* x) const;

 private:
  friend RRTResult level_expansion(const Robot&, const VecX&, const VecX&, RRTOptions);
  RRTResult expand_levels() const;

  const Robot& robot_;
  VecX start_, goal_;
  RRTOptions opt_;
  VecX w_, signs_;
};

// Level expansion (paper example 2). Options: dt, step, u_max, Kp, Kd,
// input_set, input_signs, stuck_rule, goal tolerances, weights (move_tol
// test), max_levels, max_nodes (unset: kLevelMaxNodes), propagation
// (complementarity by default). Status: reached | max_iterations (level or
// node budget spent) | no_path (a level produced no new node).
RRTResult level_expansion(const Robot& robot, const VecX& start, const VecX& goal, RRTOptions options = RRTOptions());

// Re-simulates edge `i` of a tree (node parents[i] with its input for
// edge_steps[i] steps), for checks: returns the propagation.
Propagation resimulate_edge(const Robot& robot, const RRTResult& tree, int i, const VecX& goal_state,
                            const RRTOptions& options);

// The paper's two examples with our choices (the same numbers as
// data/p004/examples.yaml, which the Python scenarios read): 1 = point robot
// in the sawtooth passage, 2 = 2R arm among three circles. Example 2 has two
// variants: "passages" (the default, "" too: the paper's scene, two narrow
// C-space passages with start and goal at their ends, joined by a large free
// region) and "open" (an earlier scene without the passages). options holds
// h, eps, Kp, Kd, dt, u_max, the input set and its signs, the stuck rule,
// the goal tolerances and the sampling box.
struct P004Example {
  std::shared_ptr<Robot> robot;
  VecX start, goal;
  RRTOptions options;
  double duration = 0.0;  // example 1: how long the single PD input runs (figs 2-3)
};
P004Example p004_example(int number, const std::string& variant = "");

}  // namespace motionlab
