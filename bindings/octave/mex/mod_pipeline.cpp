// MEX command of paper 001's pipeline (field path -> IK -> joint spline).
#include "mex_args.hpp"
#include "mex_options.hpp"
#include "mex_types.hpp"
#include "mexutil.hpp"
#include "motionlab/pipeline.hpp"

using namespace motionlab;
using namespace motionlab_mex;

// plan_arm_trajectory(arm, f, start, name, value, ...): the options of arm_trajectory_option_table()
static void cmd_plan_arm_trajectory(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 3) need_args(nrhs, 3, 3, "plan_arm_trajectory");
  const ArmTrajectoryOptions o =
      options_from_pairs(arm_trajectory_option_table(), respelled(Options(nrhs, prhs, 3), "max_iterations", "max_iter"));
  const PlanarArm arm = arm_from_struct(prhs[0], "arm");
  const auto fa = pfield_arg(prhs[1], "f");
  const PotentialField& f = fa->value;
  const Vec2 start = arg_vector(prhs[2], "start", 2);
  const ArmTrajectory tr = plan_arm_trajectory(arm, f, start, o);
  MatX idx = tr.node_index.cast<double>().array() + 1.0;  // 1-based rows of path
  plhs[0] = make_struct({{"status", to_mx(std::string(to_string(tr.status)))},
                         {"path", gradient_path_struct(tr.path)},
                         {"nodes", to_mx(tr.nodes)},
                         {"node_index", to_mx(idx)},
                         {"q_nodes", to_mx(tr.q_nodes)},
                         {"t_nodes", to_mx(MatX(tr.t_nodes))},
                         {"ts", to_mx(tr.ts)},
                         {"spline", tr.t_nodes.size() >= 2 ? spline_struct(tr.spline) : to_mx(MatX(0, 0))},
                         {"unreachable_node", to_mx(tr.unreachable_node >= 0 ? tr.unreachable_node + 1.0 : 0.0)}});
}

MOTIONLAB_MEX_COMMAND("plan_arm_trajectory", cmd_plan_arm_trajectory)
