// Octave/MATLAB commands of the cubic-spline trajectories. Spline results
// are returned as piecewise-polynomial structs in the layout of mkpp/ppval
// (form, breaks, coefs, pieces, order, dim): coefs has one row per
// (segment, joint), row (seg-1)*dim + joint, with descending powers of local
// time, so Octave's own ppval works on them as well as ml_spline_eval.
#include <cstring>

#include "mex_options.hpp"
#include "mex_types.hpp"
#include "mexutil.hpp"
#include "motionlab/spline.hpp"

using namespace motionlab_mex;
using motionlab::CubicSpline;

namespace {

mxArray* row_mx(const Eigen::VectorXd& v) { return to_mx(Eigen::MatrixXd(v.transpose())); }

// pp-form fields of a spline (ascending local coefficients -> descending rows).
std::vector<std::pair<const char*, mxArray*>> pp_fields(const CubicSpline& s) {
  const int S = s.n_segments(), n = s.n_joints();
  Eigen::MatrixXd coefs(S * n, 4);
  for (int i = 0; i < S; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < 4; ++k) coefs(i * n + j, 3 - k) = s.coefficient(i, j, k);
  return {{"form", to_mx(std::string("pp"))}, {"breaks", row_mx(s.t_nodes())}, {"coefs", to_mx(coefs)},
          {"pieces", to_mx(double(S))},        {"order", to_mx(4.0)},            {"dim", to_mx(double(n))}};
}

}  // namespace

mxArray* motionlab_mex::spline_struct(const CubicSpline& s) {
  auto f = pp_fields(s);
  f.push_back({"n_joints", to_mx(double(s.n_joints()))});
  f.push_back({"max_velocity", row_mx(s.max_velocity())});
  f.push_back({"max_acceleration", row_mx(s.max_acceleration())});
  f.push_back({"max_jerk", row_mx(s.max_jerk())});
  return make_struct(f);
}

namespace {

// Reads a pp struct (from ml_cubic_spline, ml_two_cubic or mkpp with order 4).
CubicSpline spline_from_struct(const mxArray* s) {
  if (s == nullptr || !mxIsStruct(s) || mxGetNumberOfElements(s) != 1)
    motionlab::invalid("s", "must be a spline struct (from ml_cubic_spline or ml_two_cubic)");
  const mxArray* br = mxGetField(s, 0, "breaks");
  const mxArray* co = mxGetField(s, 0, "coefs");
  const mxArray* dm = mxGetField(s, 0, "dim");
  if (!br || !co || !dm) motionlab::invalid("s", "must have fields breaks, coefs and dim");
  const Eigen::VectorXd breaks = arg_vector(br, "s.breaks");
  const double dim = arg_scalar(dm, "s.dim");
  // Bounded before the cast: a huge dim must not overflow the int.
  if (!(dim >= 1.0 && dim <= 1e6) || dim != std::floor(dim))
    motionlab::invalid("s.dim", "must be a positive integer");
  const int n = static_cast<int>(dim);
  if (breaks.size() < 2) motionlab::invalid("s.breaks", "need at least 2 breaks");
  for (Eigen::Index i = 1; i < breaks.size(); ++i)
    if (!(breaks[i] > breaks[i - 1])) motionlab::invalid("s.breaks", "must be strictly increasing");
  const auto C = arg_matrix(co, "s.coefs", (breaks.size() - 1) * n, 4);
  Eigen::MatrixXd local(4, C.rows());
  for (Eigen::Index r = 0; r < C.rows(); ++r)
    for (int k = 0; k < 4; ++k) local(k, r) = C(r, 3 - k);
  return CubicSpline::from_coefficients(breaks, local, n);
}

// Node values: a vector is one joint, otherwise rows are nodes.
Eigen::MatrixXd nodes(const mxArray* a, const char* name) {
  const auto Q = arg_matrix(a, name);
  if (Q.rows() == 1 || Q.cols() == 1) return Eigen::Map<const Eigen::VectorXd>(Q.data(), Q.size());
  return Q;
}

Eigen::VectorXd optional_vector(const mxArray* a, const char* name) {
  if (a == nullptr || mxIsEmpty(a)) return Eigen::VectorXd();
  return arg_vector(a, name);
}

int derivative_arg(const mxArray* a) {
  const double k = arg_scalar(a, "derivative");
  if (k != std::floor(k) || k < 0 || k > 3) motionlab::invalid("derivative", "must be 0, 1, 2 or 3");
  return static_cast<int>(k);
}

}  // namespace

// motionlab_mex('two_cubic', p0, v0, p1, p2, v2, ts [, t0])
static void cmd_two_cubic(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 6, 7, "two_cubic");
  const motionlab::TwoCubic c = motionlab::two_cubic(
      arg_scalar(prhs[0], "p0"), arg_scalar(prhs[1], "v0"), arg_scalar(prhs[2], "p1"), arg_scalar(prhs[3], "p2"),
      arg_scalar(prhs[4], "v2"), arg_scalar(prhs[5], "ts"), nrhs > 6 ? arg_scalar(prhs[6], "t0") : 0.0);
  // Local-time pp coefficients from the derivatives at the start of each piece.
  Eigen::MatrixXd coefs(2, 4);
  for (int k = 0; k < 2; ++k) {
    const double t = c.t_nodes(k);
    const double a0 = c.coeffs(k, 0), a1 = c.coeffs(k, 1), a2 = c.coeffs(k, 2), a3 = c.coeffs(k, 3);
    coefs(k, 3) = a0 + t * (a1 + t * (a2 + t * a3));
    coefs(k, 2) = a1 + t * (2 * a2 + 3 * a3 * t);
    coefs(k, 1) = a2 + 3 * a3 * t;
    coefs(k, 0) = a3;
  }
  plhs[0] = make_struct({{"coeffs", to_mx(Eigen::MatrixXd(c.coeffs))},
                         {"via_velocity", to_mx(c.via_velocity)},
                         {"max_velocity", to_mx(c.max_velocity)},
                         {"t_nodes", row_mx(c.t_nodes)},
                         {"form", to_mx(std::string("pp"))},
                         {"breaks", row_mx(c.t_nodes)},
                         {"coefs", to_mx(coefs)},
                         {"pieces", to_mx(2.0)},
                         {"order", to_mx(4.0)},
                         {"dim", to_mx(1.0)}});
}
MOTIONLAB_MEX_COMMAND("two_cubic", cmd_two_cubic)

// motionlab_mex('min_node_spacing', p0, v0, p1, p2, v2, v_max)
static void cmd_min_node_spacing(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 6, 6, "min_node_spacing");
  plhs[0] = to_mx(motionlab::min_node_spacing(arg_scalar(prhs[0], "p0"), arg_scalar(prhs[1], "v0"),
                                              arg_scalar(prhs[2], "p1"), arg_scalar(prhs[3], "p2"),
                                              arg_scalar(prhs[4], "v2"), arg_scalar(prhs[5], "v_max")));
}
MOTIONLAB_MEX_COMMAND("min_node_spacing", cmd_min_node_spacing)

// motionlab_mex('cubic_spline', t, Q [, v_start [, v_end]])
static void cmd_cubic_spline(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 4, "cubic_spline");
  const Eigen::VectorXd t = arg_vector(prhs[0], "t_nodes");
  Eigen::MatrixXd Q = arg_matrix(prhs[1], "Q_nodes");
  if ((Q.rows() == 1 || Q.cols() == 1) && Q.size() == t.size())
    Q = Eigen::Map<const Eigen::VectorXd>(Q.data(), Q.size()).eval();
  const CubicSpline s(t, Q, optional_vector(nrhs > 2 ? prhs[2] : nullptr, "v_start"),
                      optional_vector(nrhs > 3 ? prhs[3] : nullptr, "v_end"));
  plhs[0] = spline_struct(s);
}
MOTIONLAB_MEX_COMMAND("cubic_spline", cmd_cubic_spline)

// motionlab_mex('spline_eval', s, t [, k]) -> numel(t) x dim
static void cmd_spline_eval(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 3, "spline_eval");
  const CubicSpline s = spline_from_struct(prhs[0]);
  const auto t = arg_vector(prhs[1], "t");
  const int k = nrhs > 2 ? derivative_arg(prhs[2]) : 0;
  mxArray* out = mxCreateDoubleMatrix(static_cast<mwSize>(t.size()), static_cast<mwSize>(s.n_joints()), mxREAL);
  Eigen::Map<Eigen::MatrixXd> y(mxGetPr(out), t.size(), s.n_joints());
  s.evaluate(t, k, y);  // written straight into the Octave array
  plhs[0] = out;
}
MOTIONLAB_MEX_COMMAND("spline_eval", cmd_spline_eval)

// motionlab_mex('time_optimal_spline', Q, v_max, a_max, j_max, name, value, ...): the options of
// time_optimal_option_table(), beside the end velocities 'v_start' and 'v_end'
static void cmd_time_optimal_spline(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 4) need_args(nrhs, 4, 4, "time_optimal_spline");
  const Eigen::MatrixXd Q = nodes(prhs[0], "Q_nodes");
  const Eigen::VectorXd vm = arg_vector(prhs[1], "v_max"), am = arg_vector(prhs[2], "a_max"),
                        jm = arg_vector(prhs[3], "j_max");
  const Options opts(nrhs, prhs, 4);
  const motionlab::TimeOptimalOptions o =
      options_from_pairs(motionlab::time_optimal_option_table(), opts, {"v_start", "v_end"});
  const auto r = motionlab::time_optimal_spline(Q, vm, am, jm, optional_vector(opts.get("v_start"), "v_start"),
                                                optional_vector(opts.get("v_end"), "v_end"), o);
  plhs[0] = make_struct({{"durations", to_mx(Eigen::MatrixXd(r.durations))},
                         {"knots", to_mx(Eigen::MatrixXd(r.knots))},
                         {"total_time", to_mx(r.total_time)},
                         {"initial_time", to_mx(r.initial_time)},
                         {"status", to_mx(motionlab::to_string(r.status))},
                         {"evaluations", to_mx(double(r.evaluations))},
                         {"max_velocity", row_mx(r.max_velocity)},
                         {"max_acceleration", row_mx(r.max_acceleration)},
                         {"max_jerk", row_mx(r.max_jerk)},
                         {"spline", spline_struct(r.spline)}});
}
MOTIONLAB_MEX_COMMAND("time_optimal_spline", cmd_time_optimal_spline)
