// Paper 001's whole pipeline as one call: a potential-field path for the end
// effector, half-angle IK at nodes taken along it (one elbow branch, kept
// continuous), and a clamped cubic spline per joint through those nodes,
// timed so the fastest joint just reaches its velocity limit.
#pragma once

#include "motionlab/common.hpp"
#include "motionlab/field.hpp"
#include "motionlab/ik.hpp"
#include "motionlab/kinematics.hpp"
#include "motionlab/spline.hpp"

namespace motionlab {

// ok           a joint trajectory through every node was built;
// path_failed  the field planner did not reach the goal (see path.status);
//              nodes, IK and spline are still built along the partial path;
// unreachable  some node lies outside the arm's workspace (unreachable_node).
enum class PipelineStatus { ok, path_failed, unreachable };

const char* to_string(PipelineStatus s);

// The IK branch of every node: up has q2 <= 0, down q2 >= 0.
enum class ElbowBranch { up, down };
const char* to_string(ElbowBranch b);  // "up", "down"

struct ArmTrajectoryOptions {
  GradientOptions plan;   // the field planner's options
  int n_nodes = 10;       // nodes taken at equal index spacing along the path, ends included
  ElbowBranch elbow = ElbowBranch::up;
  double v_max = 1.0;     // joint velocity limit [rad/s] that sets the node spacing
};

// The options by name (Python keywords, Octave pairs): n_nodes, elbow,
// v_max and those of gradient_option_table() for the path.
const OptionTable<ArmTrajectoryOptions>& arm_trajectory_option_table();
// The table's ranges (throws std::invalid_argument naming the option).
void validate(const ArmTrajectoryOptions& options);

struct ArmTrajectory {
  GradientPath path;      // the end effector's path from the field
  MatX nodes;             // k x 2 Cartesian nodes (rows of path)
  Eigen::VectorXi node_index;  // row of path each node came from
  MatX q_nodes;           // k x 2 joint angles at the nodes, unwrapped to be continuous
  VecX t_nodes;           // k node times, equally spaced by ts
  double ts = 0.0;        // node spacing [s]
  CubicSpline spline;     // joint trajectory q(t), 2 joints
  PipelineStatus status = PipelineStatus::ok;
  int unreachable_node = -1;
};

// arm must have 2 links. Throws std::invalid_argument for bad input (start or
// goal inside an obstacle, n_nodes < 2, v_max <= 0, non-2-link arm, ...).
ArmTrajectory plan_arm_trajectory(const PlanarArm& arm, const PotentialField& field,
                                  const Vec2& start,
                                  const ArmTrajectoryOptions& options = ArmTrajectoryOptions());

}  // namespace motionlab
