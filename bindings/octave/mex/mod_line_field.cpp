// MEX commands of the line-obstacle field. A field travels through Octave as
// a plain struct (segments, goal, s, r, beta, m) and is rebuilt, and so
// re-validated, on every call.
#include "mex_args.hpp"
#include "mex_options.hpp"
#include "mex_types.hpp"
#include "mexutil.hpp"
#include "motionlab/line_field.hpp"

using namespace motionlab;
using namespace motionlab_mex;

namespace motionlab_mex {

// Also used by mod_cspace.cpp (declared there).
LineObstacleField lfield_from_struct(const mxArray* s, const char* name) {
  if (s == nullptr || !mxIsStruct(s) || mxGetNumberOfElements(s) != 1)
    invalid(name, "must be a line-obstacle field struct (from ml_line_obstacle_field) or an MlLineObstacleField");
  auto field = [&](const char* f) { return struct_field(s, f, name, "ml_line_obstacle_field"); };
  const mxArray* seg = field("segments");
  const MatX segs = mxGetNumberOfElements(seg) == 0 ? MatX(0, 4) : MatX(arg_matrix(seg, "segments", -1, 4));
  const Vec2 goal = arg_vector(field("goal"), "goal", 2);
  const LineFieldParams p{arg_scalar(field("s"), "s"), arg_scalar(field("r"), "r"), arg_scalar(field("beta"), "beta"),
                          arg_scalar(field("m"), "m")};
  return LineObstacleField(segs, goal, p);
}

mxArray* lfield_struct(const LineObstacleField& f) {
  const LineFieldParams& p = f.params();
  return make_struct({{"segments", to_mx(f.segments_matrix())},
                      {"goal", to_mx(MatX(f.goal().transpose()))},
                      {"s", to_mx(p.s)},
                      {"r", to_mx(p.r)},
                      {"beta", to_mx(p.beta)},
                      {"m", to_mx(p.m)}});
}

ObjectArg<LineFieldObject> lfield_arg(const mxArray* a, const char* name) {
  return ObjectArg<LineFieldObject>(a, name, [](const mxArray* s, const char* n) { return lfield_from_struct(s, n); });
}

}  // namespace motionlab_mex

namespace {

// ml_line_obstacle_field(segments, goal, 's', .., 'r', .., 'beta', .., 'm', ..): line_field_option_table()
void cmd_line_obstacle_field(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 2) need_args(nrhs, 2, 2, "line_obstacle_field");
  const LineFieldParams p = options_from_pairs(line_field_option_table(), Options(nrhs, prhs, 2));
  const MatX segs = mxGetNumberOfElements(prhs[0]) == 0 ? MatX(0, 4) : MatX(arg_matrix(prhs[0], "segments", -1, 4));
  const Vec2 goal = arg_vector(prhs[1], "goal", 2);
  const LineObstacleField f(segs, goal, p);
  require_goal_off_segments(f);
  plhs[0] = lfield_struct(f);
}

// [V, G, W] = ml_lfield_potential(f, P, 'part', p): V m x 1, gradient G and
// the paper's vector Po (cos phi, sin phi) W, both m x 2.
void cmd_lfield_potential(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 2) need_args(nrhs, 2, 2, "lfield_potential");
  Options opts(nrhs, prhs, 2);
  opts.check_known({"part"});
  const auto fa = lfield_arg(prhs[0], "f");
  const LineObstacleField& f = fa->value;
  const ConstMap P = arg_matrix(prhs[1], "P", -1, 2);
  const FieldPart part = part_option(opts);
  const Eigen::Index m = P.rows();
  mxArray* V = mxCreateDoubleMatrix(static_cast<mwSize>(m), 1, mxREAL);
  mxArray* G = mxCreateDoubleMatrix(static_cast<mwSize>(m), 2, mxREAL);
  if (m > 0) {
    double* g = mxGetPr(G);  // column-major: x column, then y column
    f.evaluate(P.col(0).data(), P.col(1).data(), m, mxGetPr(V), g, g + m, part);
  }
  plhs[0] = V;
  if (nlhs > 1) plhs[1] = G; else mxDestroyArray(G);
  if (nlhs > 2) plhs[2] = to_mx(f.repulsive_vector_batch(P));
}

// ml_lfield_grid(f, xs, ys, 'part', p) -> numel(ys) x numel(xs)
void cmd_lfield_grid(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 3) need_args(nrhs, 3, 3, "lfield_grid");
  Options opts(nrhs, prhs, 3);
  opts.check_known({"part"});
  const auto fa = lfield_arg(prhs[0], "f");
  const LineObstacleField& f = fa->value;
  const auto xs = arg_vector(prhs[1], "xs");
  const auto ys = arg_vector(prhs[2], "ys");
  require_nonempty(xs, "xs");
  require_nonempty(ys, "ys");
  mxArray* out = mxCreateDoubleMatrix(static_cast<mwSize>(ys.size()), static_cast<mwSize>(xs.size()), mxREAL);
  f.grid(xs.data(), xs.size(), ys.data(), ys.size(), mxGetPr(out), false, part_option(opts));
  plhs[0] = out;
}

}  // namespace

MOTIONLAB_MEX_COMMAND("line_obstacle_field", cmd_line_obstacle_field)
MOTIONLAB_MEX_COMMAND("lfield_potential", cmd_lfield_potential)
MOTIONLAB_MEX_COMMAND("lfield_grid", cmd_lfield_grid)
