#include "motionlab/pipeline.hpp"

#include <algorithm>
#include <cmath>

namespace motionlab {

const char* to_string(PipelineStatus s) {
  switch (s) {
    case PipelineStatus::ok: return "ok";
    case PipelineStatus::path_failed: return "path_failed";
    case PipelineStatus::unreachable: return "unreachable";
  }
  return "?";
}

const char* to_string(ElbowBranch b) { return b == ElbowBranch::up ? "up" : "down"; }

const OptionTable<ArmTrajectoryOptions>& arm_trajectory_option_table() {
  using O = ArmTrajectoryOptions;
  // More nodes than the longest path has points add nothing.
  static const OptionTable<O> t =
      OptionTable<O>("plan_arm_trajectory")
          .add("n_nodes", &O::n_nodes, "nodes along the path, ends included", within(2, 10000000))
          .choice("elbow", &O::elbow, {to_string(ElbowBranch::up), to_string(ElbowBranch::down)}, "IK branch of every node (up: q2 <= 0)")
          .add("v_max", &O::v_max, "joint velocity limit [rad/s] that sets the node spacing", positive())
          .include(&O::plan, gradient_option_table());
  return t;
}

void validate(const ArmTrajectoryOptions& o) { arm_trajectory_option_table().validate(o); }

ArmTrajectory plan_arm_trajectory(const PlanarArm& arm, const PotentialField& field,
                                  const Vec2& start, const ArmTrajectoryOptions& options) {
  require(arm.n() == 2, "arm", "the pipeline uses the half-angle IK: the arm needs 2 links, has " +
                                   fmt(arm.n()));
  validate(options);

  ArmTrajectory out;
  out.path = plan_gradient(field, start, options.plan);  // validates start, goal, options
  if (out.path.status != PlanStatus::reached) out.status = PipelineStatus::path_failed;

  // Nodes at equal index spacing along the path (all points if it is short).
  const Eigen::Index m = out.path.path.rows();
  const Eigen::Index k = std::min<Eigen::Index>(options.n_nodes, m);
  out.node_index.resize(k);
  out.nodes.resize(k, 2);
  for (Eigen::Index i = 0; i < k; ++i) {
    const Eigen::Index row = k == 1 ? 0 : (i * (m - 1) + (k - 1) / 2) / (k - 1);
    out.node_index(i) = static_cast<int>(row);
    out.nodes.row(i) = out.path.path.row(row);
  }

  const double L1 = arm.lengths()(0), L2 = arm.lengths()(1);
  const HalfAngleBatch ik = ik_halfangle_batch(L1, L2, out.nodes, arm.base(), arm.base_angle());
  out.q_nodes.resize(k, 2);
  for (Eigen::Index i = 0; i < k; ++i) {
    if (!ik.reachable(i)) {
      out.status = PipelineStatus::unreachable;
      out.unreachable_node = static_cast<int>(i);
      out.q_nodes.resize(0, 2);
      out.t_nodes.resize(0);
      return out;
    }
    out.q_nodes.row(i) = options.elbow == ElbowBranch::up ? ik.elbow_up.row(i) : ik.elbow_down.row(i);
    // The IK wraps angles to (-pi, pi]; a joint crossing pi would jump by 2 pi.
    if (i > 0) {
      for (int j = 0; j < 2; ++j) {
        const double prev = out.q_nodes(i - 1, j);
        out.q_nodes(i, j) += 2.0 * M_PI * std::round((prev - out.q_nodes(i, j)) / (2.0 * M_PI));
      }
    }
  }

  if (k < 2) {  // a path of one point: nothing to move
    out.t_nodes = VecX::Zero(k);
    return out;
  }
  // With zero end velocities every velocity scales exactly as 1/ts, so one
  // spline on unit spacing gives the spacing that meets v_max.
  VecX t = VecX::LinSpaced(k, 0.0, static_cast<double>(k - 1));
  CubicSpline unit(t, out.q_nodes);
  const double vpeak = unit.max_velocity().maxCoeff();
  out.ts = vpeak > 0.0 ? vpeak / options.v_max : 1.0;
  out.t_nodes = t * out.ts;
  out.spline = CubicSpline(out.t_nodes, out.q_nodes);
  return out;
}

}  // namespace motionlab
