// MEX commands of the potential field and the gradient-descent planner.
// A field travels through Octave as a plain struct (goal, obstacles, zeta,
// d, eta, rho0) and is rebuilt, and so re-validated, on every call; an
// MlPotentialField object is the live field (field_arg).
#include <cmath>

#include "mex_args.hpp"
#include "mex_options.hpp"
#include "mex_types.hpp"
#include "mexutil.hpp"
#include "motionlab/field.hpp"

using namespace motionlab;
using namespace motionlab_mex;

namespace motionlab_mex {

PotentialField field_from_struct(const mxArray* s, const char* name) {
  if (s == nullptr || !mxIsStruct(s) || mxGetNumberOfElements(s) != 1)
    invalid(name, "must be a potential-field struct (from ml_potential_field) or an MlPotentialField");
  const std::string n(name);
  auto field = [&](const char* f) { return struct_field(s, f, n, "ml_potential_field"); };
  const Vec2 goal = arg_vector(field("goal"), (n + ".goal").c_str(), 2);
  const mxArray* o = field("obstacles");
  MatX obs = mxGetNumberOfElements(o) == 0 ? MatX(0, 2) : MatX(arg_matrix(o, (n + ".obstacles").c_str()));
  return PotentialField(goal, obs, arg_scalar(field("zeta"), (n + ".zeta").c_str()),
                        arg_scalar(field("d"), (n + ".d").c_str()), arg_scalar(field("eta"), (n + ".eta").c_str()),
                        arg_scalar(field("rho0"), (n + ".rho0").c_str()));
}

mxArray* pfield_struct(const PotentialField& f) {
  return make_struct({{"goal", to_mx(MatX(f.goal().transpose()))},
                      {"obstacles", to_mx(f.obstacles())},
                      {"zeta", to_mx(f.zeta())},
                      {"d", to_mx(f.d())},
                      {"eta", to_mx(f.eta())},
                      {"rho0", to_mx(f.rho0())}});
}

ObjectArg<FieldObject> pfield_arg(const mxArray* a, const char* name) {
  return ObjectArg<FieldObject>(a, name, [](const mxArray* s, const char* n) { return field_from_struct(s, n); });
}

GradientOptions gradient_options(const Options& opts) {
  return options_from_pairs(gradient_option_table(), respelled(opts, "max_iterations", "max_iter"));
}

mxArray* gradient_path_struct(const GradientPath& p) {
  // Walk segments as 1-based inclusive rows: path(s(i,1):s(i,2), :).
  MatX seg(static_cast<Eigen::Index>(p.walk_segments.size()), 2);
  for (size_t i = 0; i < p.walk_segments.size(); ++i) {
    seg(i, 0) = p.walk_segments[i].first + 1;
    seg(i, 1) = p.walk_segments[i].second;
  }
  return make_struct({{"path", to_mx(p.path)},
                      {"status", to_mx(std::string(to_string(p.status)))},
                      {"iterations", to_mx(static_cast<double>(p.iterations))},
                      {"escapes", to_mx(static_cast<double>(p.escapes))},
                      {"final_distance", to_mx(p.final_distance)},
                      {"walk_segments", to_mx(seg)}});
}

FieldPart part_option(const Options& opts) {
  const mxArray* a = opts.get("part");
  if (a == nullptr) return FieldPart::total;
  const std::string p = arg_string(a, "part");
  if (p == "total") return FieldPart::total;
  if (p == "attractive") return FieldPart::attractive;
  if (p == "repulsive") return FieldPart::repulsive;
  invalid("part", "must be 'total', 'attractive' or 'repulsive' (got '" + p + "')");
}

}  // namespace motionlab_mex

namespace {

// ml_potential_field(goal, obstacles, 'zeta', z, 'd', d, 'eta', e, 'rho0', r): potential_field_option_table()
void cmd_potential_field(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 2) need_args(nrhs, 2, 2, "potential_field");
  const PotentialFieldParams p = options_from_pairs(potential_field_option_table(), Options(nrhs, prhs, 2));
  const Vec2 goal = arg_vector(prhs[0], "goal", 2);
  MatX obs = mxGetNumberOfElements(prhs[1]) == 0 ? MatX(0, 2) : MatX(arg_matrix(prhs[1], "obstacles"));
  PotentialField f(goal, obs, p);
  plhs[0] = pfield_struct(f);
}

// Evaluates the field at the rows of P (m x 2) for ml_field_potential and
// ml_field_force: writes U (always) and, with want_force, Fx and Fy.
void evaluate_points(int nrhs, const mxArray* prhs[], const char* cmd, bool want_force, mxArray** out) {
  if (nrhs < 2) need_args(nrhs, 2, 2, cmd);
  Options opts(nrhs, prhs, 2);
  opts.check_known({"part"});
  const auto fa = pfield_arg(prhs[0], "f");
  const PotentialField& f = fa->value;
  const ConstMap P = arg_matrix(prhs[1], "P", -1, 2);
  const FieldPart part = part_option(opts);
  const Eigen::Index m = P.rows();
  *out = mxCreateDoubleMatrix(static_cast<mwSize>(m), want_force ? 2 : 1, mxREAL);
  if (m == 0) return;
  if (want_force) {
    VecX U(m);
    double* F = mxGetPr(*out);  // column-major: Fx column, then Fy column
    f.evaluate(P.col(0).data(), P.col(1).data(), m, U.data(), F, F + m, part);
  } else {
    f.evaluate(P.col(0).data(), P.col(1).data(), m, mxGetPr(*out), nullptr, nullptr, part);
  }
}

// ml_field_potential(f, P, 'part', p) -> m x 1
void cmd_field_potential(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  evaluate_points(nrhs, prhs, "field_potential", false, &plhs[0]);
}

// ml_field_force(f, P, 'part', p) -> m x 2
void cmd_field_force(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  evaluate_points(nrhs, prhs, "field_force", true, &plhs[0]);
}

// [U, Fx, Fy] = ml_field_grid(f, xs, ys), each numel(ys) x numel(xs)
void cmd_field_grid(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 3, 3, "field_grid");
  const auto fa = pfield_arg(prhs[0], "f");
  const PotentialField& f = fa->value;
  const auto xs = arg_vector(prhs[1], "xs");
  const auto ys = arg_vector(prhs[2], "ys");
  require_nonempty(xs, "xs");
  require_nonempty(ys, "ys");
  const mwSize nx = static_cast<mwSize>(xs.size()), ny = static_cast<mwSize>(ys.size());
  mxArray* U = mxCreateDoubleMatrix(ny, nx, mxREAL);
  mxArray* Fx = mxCreateDoubleMatrix(ny, nx, mxREAL);
  mxArray* Fy = mxCreateDoubleMatrix(ny, nx, mxREAL);
  f.grid(xs.data(), xs.size(), ys.data(), ys.size(), mxGetPr(U), mxGetPr(Fx), mxGetPr(Fy), false);
  plhs[0] = U;
  if (nlhs > 1) plhs[1] = Fx; else mxDestroyArray(Fx);
  if (nlhs > 2) plhs[2] = Fy; else mxDestroyArray(Fy);
}

// ml_plan_gradient(f, start, name, value, ...): the options of gradient_option_table()
void cmd_plan_gradient(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 2) need_args(nrhs, 2, 2, "plan_gradient");
  const GradientOptions o = gradient_options(Options(nrhs, prhs, 2));
  const auto fa = pfield_arg(prhs[0], "f");
  const PotentialField& f = fa->value;
  const Vec2 start = arg_vector(prhs[1], "start", 2);
  plhs[0] = gradient_path_struct(plan_gradient(f, start, o));
}

}  // namespace

MOTIONLAB_MEX_COMMAND("potential_field", cmd_potential_field)
MOTIONLAB_MEX_COMMAND("field_potential", cmd_field_potential)
MOTIONLAB_MEX_COMMAND("field_force", cmd_field_force)
MOTIONLAB_MEX_COMMAND("field_grid", cmd_field_grid)
MOTIONLAB_MEX_COMMAND("plan_gradient", cmd_plan_gradient)
