// MEX commands of the kinodynamic RRTs, the level expansion and the paper
// 004 examples. A robot travels through Octave as the plain struct of
// ml_point_robot / ml_two_link_dynamics (mod_timestep.cpp), rebuilt and so
// re-validated on every call.
// Indices into Octave arrays (parents, path_nodes, path_node_rows,
// goal_node) are 1-based; 0 stands for "none" (the root's parent, no goal).
#include <cmath>
#include <memory>

#include "mex_args.hpp"
#include "mex_options.hpp"
#include "mex_types.hpp"
#include "mexutil.hpp"
#include "motionlab/rrt.hpp"

using namespace motionlab;
using namespace motionlab_mex;

namespace {

mxArray* robot_struct(const Robot& r) {
  if (auto* p = dynamic_cast<const PointRobot*>(&r)) {
    const auto& polys = p->obstacles().polygons;
    mxArray* cell = mxCreateCellMatrix(1, polys.size());
    for (size_t i = 0; i < polys.size(); ++i) mxSetCell(cell, i, to_mx(MatX(polys[i].vertices)));
    MatX c(static_cast<Eigen::Index>(p->obstacles().circles.size()), 3);
    for (size_t i = 0; i < p->obstacles().circles.size(); ++i) {
      const Circle& ci = p->obstacles().circles[i];
      c.row(static_cast<Eigen::Index>(i)) << ci.c.x(), ci.c.y(), ci.r;
    }
    return make_struct({{"kind", to_mx(std::string("point"))},
                        {"polygons", cell},
                        {"circles", to_mx(c)},
                        {"mass", to_mx(p->mass_value())}});
  }
  const auto& a = dynamic_cast<const TwoLinkDynamics&>(r);
  MatX c(static_cast<Eigen::Index>(a.circles().size()), 3);
  for (size_t i = 0; i < a.circles().size(); ++i)
    c.row(static_cast<Eigen::Index>(i)) << a.circles()[i].c.x(), a.circles()[i].c.y(), a.circles()[i].r;
  const TwoLinkParams& p = a.params();
  return make_struct({{"kind", to_mx(std::string("two_link"))},
                      {"circles", to_mx(c)},
                      {"m1", to_mx(p.m1)},
                      {"m2", to_mx(p.m2)},
                      {"l1", to_mx(p.l1)},
                      {"l2", to_mx(p.l2)},
                      {"r1", to_mx(p.r1)},
                      {"r2", to_mx(p.r2)},
                      {"I1", to_mx(p.I1)},
                      {"I2", to_mx(p.I2)}});
}

// Gains: scalar (times identity), vector (diagonal) or dof x dof matrix.
MatX gain_opt(const Options& opts, const char* name, int dof) {
  const mxArray* a = opts.get(name);
  if (a == nullptr) return MatX::Identity(dof, dof);
  const ConstMap m = arg_matrix(a, name);
  if (m.size() == 1) return m(0, 0) * MatX::Identity(dof, dof);
  if (m.rows() == 1 || m.cols() == 1) return arg_vector(a, name, dof).asDiagonal();
  return MatX(arg_matrix(a, name, dof, dof));
}

// The named scalars through the planner's option table; the vectors and
// gains are pairs of their own.
RRTOptions rrt_options(const Options& pairs, int dof, RRTPlanner planner) {
  Options opts = pairs;
  const Options own = take_pairs(opts, {"Kp", "Kd", "input_signs", "actuator_limit", "lower", "upper", "weights"});
  if (planner == RRTPlanner::level_expansion) {
    // The RRT's sampling box and metric weights are not level-expansion pairs: the table's words for them.
    for (const char* name : {"lower", "upper", "weights"})
      if (own.get(name)) option_unknown("level_expansion", name, rrt_option_table(planner).names());
  }
  RRTOptions o = options_from_pairs(rrt_option_table(planner), opts);
  if (const mxArray* p = own.get("input_signs")) o.input_signs = arg_vector(p, "input_signs", dof);
  o.Kp = gain_opt(own, "Kp", dof);
  o.Kd = gain_opt(own, "Kd", dof);
  if (const mxArray* a = own.get("actuator_limit")) {
    VecX lim = mxGetNumberOfElements(a) == 1 ? VecX::Constant(dof, arg_scalar(a, "actuator_limit"))
                                             : VecX(arg_vector(a, "actuator_limit", dof));
    o.step.set_symmetric_limit(lim);
  }
  if (const mxArray* a = own.get("lower")) o.lower = arg_vector(a, "lower", 2 * dof);
  if (const mxArray* a = own.get("upper")) o.upper = arg_vector(a, "upper", 2 * dof);
  if (const mxArray* a = own.get("weights")) o.weights = arg_vector(a, "weights", 2 * dof);
  return o;
}

MatX int_column(const std::vector<int>& v, int offset) {
  MatX m(static_cast<Eigen::Index>(v.size()), 1);
  for (size_t i = 0; i < v.size(); ++i) m(static_cast<Eigen::Index>(i), 0) = v[i] + offset;
  return m;
}

mxArray* result_struct(const RRTResult& r) {
  mxArray* segs = mxCreateCellMatrix(r.segments.size(), 1);
  for (size_t i = 0; i < r.segments.size(); ++i) mxSetCell(segs, i, to_mx(r.segments[i]));
  return make_struct({{"status", to_mx(std::string(to_string(r.status)))},
                      {"propagation", to_mx(std::string(to_string(r.propagation)))},
                      {"nodes", to_mx(r.nodes)},
                      {"parents", to_mx(int_column(r.parents, 1))},
                      {"depth", to_mx(int_column(r.depth, 0))},
                      {"input_index", to_mx(int_column(r.input_index, 1))},
                      {"edge_u", to_mx(r.edge_u)},
                      {"edge_duration", to_mx(MatX(r.edge_duration))},
                      {"edge_steps", to_mx(int_column(r.edge_steps, 0))},
                      {"segments", segs},
                      {"path", to_mx(r.path)},
                      {"path_t", to_mx(MatX(r.path_t))},
                      {"inputs", make_struct({{"applied", to_mx(r.inputs.applied)},
                                              {"contact", to_mx(r.inputs.contact)},
                                              {"final", to_mx(r.inputs.final)}})},
                      {"path_nodes", to_mx(int_column(r.path_nodes, 1))},
                      {"path_node_rows", to_mx(int_column(r.path_node_rows, 1))},
                      {"goal_node", to_mx(static_cast<double>(r.goal_node + 1))},
                      {"n_nodes", to_mx(static_cast<double>(r.n_nodes))},
                      {"levels", to_mx(static_cast<double>(r.levels))},
                      {"iterations", to_mx(static_cast<double>(r.iterations))},
                      {"propagations", to_mx(static_cast<double>(r.propagations))},
                      {"rejected", to_mx(static_cast<double>(r.rejected))}});
}

// ml_kino_rrt(robot, start, goal, name, value, ...) -> result struct
void cmd_kino_rrt(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 3) need_args(nrhs, 3, 3, "kino_rrt");
  Options opts(nrhs, prhs, 3);
  auto robot = robot_from_struct(prhs[0], "robot");
  const int n = 2 * robot->dof();
  const VecX s = arg_vector(prhs[1], "start", n), g = arg_vector(prhs[2], "goal", n);
  KinoRRT planner(*robot, s, g, rrt_options(opts, robot->dof(), RRTPlanner::rrt));
  plhs[0] = result_struct(planner.plan());
}

// ml_level_expansion(robot, start, goal, name, value, ...) -> result struct
void cmd_level_expansion(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 3) need_args(nrhs, 3, 3, "level_expansion");
  Options opts(nrhs, prhs, 3);
  auto robot = robot_from_struct(prhs[0], "robot");
  const int n = 2 * robot->dof();
  const VecX s = arg_vector(prhs[1], "start", n), g = arg_vector(prhs[2], "goal", n);
  plhs[0] = result_struct(level_expansion(*robot, s, g, rrt_options(opts, robot->dof(), RRTPlanner::level_expansion)));
}

// ml_p004_example(n [, variant]) -> struct of the example's robot, states and parameters
void cmd_p004_example(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 1, 2, "p004_example");
  const double n = arg_scalar(prhs[0], "n");
  if (n != 1.0 && n != 2.0) invalid("n", "must be 1 or 2 (got " + fmt(n) + ")");
  const std::string variant = nrhs > 1 ? arg_string(prhs[1], "variant") : std::string();
  const P004Example ex = p004_example(static_cast<int>(n), variant);
  const RRTOptions& o = ex.options;
  plhs[0] = make_struct({{"robot", robot_struct(*ex.robot)},
                         {"start", to_mx(MatX(ex.start.transpose()))},
                         {"goal", to_mx(MatX(ex.goal.transpose()))},
                         {"h", to_mx(o.step.h)},
                         {"eps", to_mx(o.step.eps)},
                         {"Kp", to_mx(o.Kp)},
                         {"Kd", to_mx(o.Kd)},
                         {"dt", to_mx(o.dt)},
                         {"u_max", to_mx(o.u_max)},
                         {"input_set", to_mx(std::string(to_string(o.input_set)))},
                         {"input_signs", to_mx(MatX(o.input_signs.transpose()))},
                         {"stuck_rule", to_mx(std::string(to_string(o.stuck_rule)))},
                         {"goal_tol", to_mx(o.goal_tol)},
                         {"goal_vel_tol", to_mx(o.goal_vel_tol)},
                         {"lower", to_mx(MatX(o.lower.transpose()))},
                         {"upper", to_mx(MatX(o.upper.transpose()))},
                         {"duration", to_mx(ex.duration)}});
}

}  // namespace

MOTIONLAB_MEX_COMMAND("kino_rrt", cmd_kino_rrt)
MOTIONLAB_MEX_COMMAND("level_expansion", cmd_level_expansion)
MOTIONLAB_MEX_COMMAND("p004_example", cmd_p004_example)
