// MEX commands of the robots and the complementarity time stepper:
// point_robot, two_link_dynamics (validated structs), complementarity_step,
// propagate. A robot travels through Octave as a plain struct with a `kind`
// field ('point' or 'two_link', the same layout the planners' module reads
// and writes) and is rebuilt, and so re-validated, on every call.
#include <cmath>
#include <memory>

#include "mex_args.hpp"
#include "mex_options.hpp"
#include "mex_types.hpp"
#include "mexutil.hpp"
#include "motionlab/timestep.hpp"

using namespace motionlab;
using namespace motionlab_mex;

namespace motionlab_mex {

static const mxArray* robot_field(const mxArray* s, const char* field, const char* name) {
  return struct_field(s, field, name, "ml_point_robot or ml_two_link_dynamics");
}

static MatX circles_arg(const mxArray* a, const char* name) {
  if (mxGetNumberOfElements(a) == 0) return MatX(0, 3);
  return arg_matrix(a, name, -1, 3, false);
}

static MatX circles_matrix(const std::vector<Circle>& cs) {
  MatX C(static_cast<Eigen::Index>(cs.size()), 3);
  for (size_t i = 0; i < cs.size(); ++i) C.row(i) << cs[i].c.x(), cs[i].c.y(), cs[i].r;
  return C;
}

static std::vector<ConvexPolygon> polygons_arg(const mxArray* a, const char* name) {
  std::vector<ConvexPolygon> out;
  if (mxGetNumberOfElements(a) == 0) return out;
  if (!mxIsCell(a)) invalid(name, "must be a cell array of k x 2 vertex matrices");
  for (size_t i = 0; i < mxGetNumberOfElements(a); ++i) {
    const std::string nm = std::string(name) + "{" + std::to_string(i + 1) + "}";
    out.push_back(make_convex_polygon(arg_matrix(mxGetCell(a, i), nm.c_str(), -1, -1, false), nm));
  }
  return out;
}

// Rebuilds a robot from its struct (ml_point_robot / ml_two_link_dynamics).
// Not static: the planners' MEX module reuses it (declare it there).
std::unique_ptr<Robot> robot_from_struct(const mxArray* s, const char* name) {
  if (s == nullptr || !mxIsStruct(s) || mxGetNumberOfElements(s) != 1)
    invalid(name, "must be a robot struct (from ml_point_robot or ml_two_link_dynamics)");
  const std::string kind = arg_string(robot_field(s, "kind", name), name);
  if (kind == "point") {
    Obstacles o;
    o.polygons = polygons_arg(robot_field(s, "polygons", name), "polygons");
    o.circles = make_circles(circles_arg(robot_field(s, "circles", name), "circles"), "circles");
    return std::make_unique<PointRobot>(std::move(o), arg_scalar(robot_field(s, "mass", name), "mass"));
  }
  if (kind == "two_link") {
    TwoLinkParams p;
    p.m1 = arg_scalar(robot_field(s, "m1", name), "m1");
    p.m2 = arg_scalar(robot_field(s, "m2", name), "m2");
    p.l1 = arg_scalar(robot_field(s, "l1", name), "l1");
    p.l2 = arg_scalar(robot_field(s, "l2", name), "l2");
    p.r1 = arg_scalar(robot_field(s, "r1", name), "r1");
    p.r2 = arg_scalar(robot_field(s, "r2", name), "r2");
    p.I1 = arg_scalar(robot_field(s, "I1", name), "I1");
    p.I2 = arg_scalar(robot_field(s, "I2", name), "I2");
    return std::make_unique<TwoLinkDynamics>(make_circles(circles_arg(robot_field(s, "circles", name), "circles"), "circles"), p);
  }
  invalid(name, "unknown robot kind '" + kind + "' (expected 'point' or 'two_link')");
}

// The input law and step options shared by complementarity_step and propagate
// (and the planners): 'u' | 'q_goal' ['Kp', 'Kd'], 'h', 'eps', ...
InputLaw input_from_options(const Options& o, int n) {
  const mxArray* u = o.get("u");
  const mxArray* qg = o.get("q_goal");
  if (qg) {
    if (u) invalid("u", "give either 'u' (constant input) or 'q_goal' (PD input), not both");
    const mxArray* kp = o.get("Kp");
    const mxArray* kd = o.get("Kd");
    return InputLaw::pd(arg_vector(qg, "q_goal", n), kp ? MatX(arg_matrix(kp, "Kp", n, n)) : MatX(MatX::Identity(n, n)),
                        kd ? MatX(arg_matrix(kd, "Kd", n, n)) : MatX(MatX::Identity(n, n)));
  }
  if (o.get("Kp")) invalid("Kp", "needs 'q_goal'");
  if (o.get("Kd")) invalid("Kd", "needs 'q_goal'");
  return InputLaw::constant(u ? VecX(arg_vector(u, "u", n)) : VecX());
}

static VecX bound_option(const Options& o, const char* name, int n) {
  const mxArray* a = o.get(name);
  if (!a) return VecX();
  const VecX v = arg_vector(a, name, -1, false);
  if (v.hasNaN()) invalid(name, "must not contain NaN");
  if (v.size() == 1) return VecX::Constant(n, v[0]);
  require_size(v, n, name);
  return v;
}

// The actuator bounds (vectors, outside the option tables); u_min defaults to -u_max.
static void step_bounds(const Options& o, int n, StepOptions& s) {
  s.u_max = bound_option(o, "u_max", n);
  s.u_min = o.get("u_min") ? bound_option(o, "u_min", n) : VecX(-s.u_max);
  s.check(n);
}

mxArray* propagation_struct(const Propagation& p) {
  return make_struct({{"q", to_mx(p.q)},
                      {"v", to_mx(p.v)},
                      {"P_app", to_mx(p.P_app)},
                      {"Wp", to_mx(p.Wp)},
                      {"t", to_mx(MatX(p.t))},
                      {"status", to_mx(std::string(to_string(p.status)))},
                      {"steps", to_mx(static_cast<double>(p.steps))},
                      {"requested_steps", to_mx(static_cast<double>(p.requested_steps))},
                      {"stopped_early", mxCreateLogicalScalar(p.stopped_early)},
                      {"collision", mxCreateLogicalScalar(p.collision)},
                      {"min_clearance", to_mx(p.min_clearance)},
                      {"max_contacts", to_mx(static_cast<double>(p.max_contacts))}});
}

}  // namespace motionlab_mex

// The pairs that are the input law and the bounds, not table options.
static const std::vector<std::string> kStepArgs = {"u", "q_goal", "Kp", "Kd", "u_min", "u_max"};

static void cmd_point_robot(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 2) need_args(nrhs, 2, 2, "point_robot");
  const Options o(nrhs, prhs, 2);
  o.check_known({"mass"});
  Obstacles obs;
  obs.polygons = polygons_arg(prhs[0], "polygons");
  obs.circles = make_circles(circles_arg(prhs[1], "circles"), "circles");
  const PointRobot r(obs, o.scalar("mass", 1.0));
  mxArray* cell = mxCreateCellMatrix(1, r.obstacles().polygons.size());
  for (size_t i = 0; i < r.obstacles().polygons.size(); ++i)
    mxSetCell(cell, i, to_mx(MatX(r.obstacles().polygons[i].vertices)));
  plhs[0] = make_struct({{"kind", to_mx(std::string("point"))},
                         {"polygons", cell},
                         {"circles", to_mx(circles_matrix(r.obstacles().circles))},
                         {"mass", to_mx(r.mass_value())}});
}

static void cmd_two_link_dynamics(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 1) need_args(nrhs, 1, 1, "two_link_dynamics");
  const TwoLinkParams p = options_from_pairs(two_link_option_table(), Options(nrhs, prhs, 1));
  const TwoLinkDynamics a(make_circles(circles_arg(prhs[0], "circles"), "circles"), p);
  plhs[0] = make_struct({{"kind", to_mx(std::string("two_link"))},
                         {"circles", to_mx(circles_matrix(a.circles()))},
                         {"m1", to_mx(p.m1)}, {"m2", to_mx(p.m2)}, {"l1", to_mx(p.l1)}, {"l2", to_mx(p.l2)},
                         {"r1", to_mx(p.r1)}, {"r2", to_mx(p.r2)}, {"I1", to_mx(p.I1)}, {"I2", to_mx(p.I2)}});
}

static void cmd_complementarity_step(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 3) need_args(nrhs, 3, 3, "complementarity_step");
  const std::unique_ptr<Robot> robot = robot_from_struct(prhs[0], "robot");
  const int n = robot->dof();
  const VecX q = arg_vector(prhs[1], "q", n), v = arg_vector(prhs[2], "v", n);
  // docs/models/conventions.md: a state inside an obstacle is invalid input (as in Python)
  if (robot->clearance(q) < 0.0) invalid("q", "is in collision (clearance " + fmt(robot->clearance(q)) + ")");
  Options o(nrhs, prhs, 3);
  const Options args = take_pairs(o, kStepArgs);
  StepOptions s = options_from_pairs(complementarity_step_option_table(), o);
  step_bounds(args, n, s);
  const StepResult r = complementarity_step(*robot, q, v, input_from_options(args, n), s);
  plhs[0] = make_struct({{"q", to_mx(MatX(r.q))},
                         {"v", to_mx(MatX(r.v))},
                         {"p", to_mx(MatX(r.p))},
                         {"psi", to_mx(MatX(r.psi))},
                         {"Wp", to_mx(MatX(r.Wp))},
                         {"P_app", to_mx(MatX(r.P_app))},
                         {"status", to_mx(std::string(to_string(r.status)))},
                         {"lcp_status", to_mx(std::string(to_string(r.lcp_status)))},
                         {"contacts", to_mx(static_cast<double>(r.contacts))},
                         {"pivots", to_mx(static_cast<double>(r.pivots))}});
}

static void cmd_propagate(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 3) need_args(nrhs, 3, 3, "propagate");
  const std::unique_ptr<Robot> robot = robot_from_struct(prhs[0], "robot");
  const int n = robot->dof();
  const VecX q0 = arg_vector(prhs[1], "q0", n), v0 = arg_vector(prhs[2], "v0", n);
  if (robot->clearance(q0) < 0.0) invalid("q0", "is in collision (clearance " + fmt(robot->clearance(q0)) + ")");
  Options o(nrhs, prhs, 3);
  const Options args = take_pairs(o, kStepArgs);
  PropagateOptions p = options_from_pairs(propagate_option_table(), o);
  step_bounds(args, n, p.step);
  plhs[0] = propagation_struct(propagate(*robot, q0, v0, input_from_options(args, n), p));
}

// point_polygon_distance(p, vertices) -> struct(distance, normal, witness_obstacle)
static void cmd_point_polygon_distance(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "point_polygon_distance");
  const Vec2 p(arg_vector(prhs[0], "p", 2));
  const SignedDistance d =
      point_polygon_distance(p, make_convex_polygon(arg_matrix(prhs[1], "vertices", -1, 2), "vertices"));
  plhs[0] = make_struct({{"distance", to_mx(d.distance)},
                         {"normal", to_mx(Eigen::MatrixXd(d.normal))},
                         {"witness_obstacle", to_mx(Eigen::MatrixXd(d.witness_obstacle))}});
}

MOTIONLAB_MEX_COMMAND("point_polygon_distance", cmd_point_polygon_distance)
MOTIONLAB_MEX_COMMAND("point_robot", cmd_point_robot)
MOTIONLAB_MEX_COMMAND("two_link_dynamics", cmd_two_link_dynamics)
MOTIONLAB_MEX_COMMAND("complementarity_step", cmd_complementarity_step)
MOTIONLAB_MEX_COMMAND("propagate", cmd_propagate)
