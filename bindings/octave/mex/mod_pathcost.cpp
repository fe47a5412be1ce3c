// MEX commands of the via-point path cost. The cost travels as a struct
// (map, start, goal, k, r_o, gamma, c_coll, inflate, lower, upper) and is
// rebuilt on every call (inflation + distance transform, O(cells)).
#include <cmath>

#include "mex_args.hpp"
#include "mex_types.hpp"
#include "mexutil.hpp"
#include "motionlab/pathcost.hpp"

using namespace motionlab;
using namespace motionlab_mex;

namespace {

const mxArray* cost_field(const mxArray* s, const char* field) {
  return struct_field(s, field, "c", "ml_via_point_cost");
}

int k_value(double v) {
  if (v != std::floor(v) || v < 0 || v > 10000) invalid("k", "must be a whole number in 0..10000");
  return static_cast<int>(v);
}

ViaPointCost cost_from_struct(const mxArray* s) {
  if (s == nullptr || !mxIsStruct(s) || mxGetNumberOfElements(s) != 1)
    invalid("c", "must be a via-point cost struct (from ml_via_point_cost)");
  return ViaPointCost(map_arg(cost_field(s, "map"), "c.map")->value, arg_vector(cost_field(s, "start"), "c.start", 2),
                      arg_vector(cost_field(s, "goal"), "c.goal", 2), k_value(arg_scalar(cost_field(s, "k"), "c.k")),
                      arg_scalar(cost_field(s, "r_o"), "c.r_o"), arg_scalar(cost_field(s, "gamma"), "c.gamma"),
                      arg_scalar(cost_field(s, "c_coll"), "c.c_coll"), arg_scalar(cost_field(s, "inflate"), "c.inflate"));
}

// c = ml_via_point_cost(m, start, goal, 'k', 6, 'r_o', 0.6, 'gamma', 1, 'c_coll', 1000, 'inflate', 0.2)
void cmd_via_point_cost(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 3) need_args(nrhs, 3, 3, "via_point_cost");
  Options opts(nrhs, prhs, 3);
  opts.check_known({"k", "r_o", "gamma", "c_coll", "inflate"});
  const auto ma = map_arg(prhs[0], "m");
  const GridMap& m = ma->value;
  const Vec2 start = arg_vector(prhs[1], "start", 2), goal = arg_vector(prhs[2], "goal", 2);
  ViaPointCost::require_free_endpoints(m, start, goal);  // docs/models/conventions.md: invalid input for a user, as in Python
  const ViaPointCost c(m, start, goal,
                       k_value(opts.scalar("k", 6)), opts.scalar("r_o", 0.6), opts.scalar("gamma", 1.0),
                       opts.scalar("c_coll", 1000.0), opts.scalar("inflate", 0.2));
  plhs[0] = make_struct({{"map", map_struct(c.map())},
                         {"start", to_mx(MatX(c.start().transpose()))},
                         {"goal", to_mx(MatX(c.goal().transpose()))},
                         {"k", to_mx(static_cast<double>(c.k()))},
                         {"r_o", to_mx(c.r_o())},
                         {"gamma", to_mx(c.gamma())},
                         {"c_coll", to_mx(c.c_coll())},
                         {"inflate", to_mx(c.inflate())},
                         {"lower", to_mx(MatX(c.lower().transpose()))},
                         {"upper", to_mx(MatX(c.upper().transpose()))}});
}

// f = ml_cost_evaluate(c, X): X is n x 2k (rows = candidates) -> n x 1
void cmd_cost_evaluate(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "cost_evaluate");
  const ViaPointCost c = cost_from_struct(prhs[0]);
  // Not checked for finiteness: a row with NaN or inf gets cost Inf, as in the core.
  const ConstMap X = arg_matrix(prhs[1], "X", -1, c.dim(), false);
  const MatX cols = X.transpose();
  mxArray* out = mxCreateDoubleMatrix(static_cast<mwSize>(X.rows()), 1, mxREAL);
  Eigen::Map<VecX> f(mxGetPr(out), X.rows());
  c.evaluate(cols, f);
  plhs[0] = out;
}

// P = ml_cost_path(c, x): (k + 2) x 2 polyline
void cmd_cost_path(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "cost_path");
  const ViaPointCost c = cost_from_struct(prhs[0]);
  plhs[0] = to_mx(c.path(arg_vector(prhs[1], "x")));
}

}  // namespace

MOTIONLAB_MEX_COMMAND("via_point_cost", cmd_via_point_cost)
MOTIONLAB_MEX_COMMAND("cost_evaluate", cmd_cost_evaluate)
MOTIONLAB_MEX_COMMAND("cost_path", cmd_cost_path)
