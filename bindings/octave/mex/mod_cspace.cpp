// MEX commands of the C-space maps, the C-space potential and the fitness space.
#include <cmath>

#include "mex_args.hpp"
#include "mex_options.hpp"
#include "mex_types.hpp"
#include "mexutil.hpp"
#include "motionlab/cspace.hpp"

using namespace motionlab;
using namespace motionlab_mex;

namespace {

MatX obstacle_arg(const mxArray* a, const char* name, Eigen::Index cols) {
  if (mxGetNumberOfElements(a) == 0) return MatX(0, cols);
  return MatX(arg_matrix(a, name, -1, cols));
}

// ml_cspace_axis(n) -> 1 x n cell centres
void cmd_cspace_axis(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 0, 1, "cspace_axis");
  const auto& t = cspace_map_option_table();  // the maps' resolution and its default
  CSpaceOptions o;
  if (nrhs > 0) t.set(o, "resolution", OptionValue{arg_scalar(prhs[0], "resolution")});  // a double, positional
  plhs[0] = to_mx(MatX(cspace_axis(o.resolution).transpose()));
}

// [M, q] = ml_cspace_map(arm, segments, circles, 'clearance', c, 'resolution', n)
// 2 dof: logical n x n, M(i2, i1); 3 dof: logical n x n x n, M(i1, i2, i3).
void cmd_cspace_map(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 3) need_args(nrhs, 3, 3, "cspace_map");
  const CSpaceOptions opt = options_from_pairs(cspace_map_option_table(), Options(nrhs, prhs, 3));
  const PlanarArm arm = arm_from_struct(prhs[0], "arm");
  CSpaceObstacles o;
  o.segments = obstacle_arg(prhs[1], "segments", 4);
  o.circles = obstacle_arg(prhs[2], "circles", 3);
  const CSpaceMap m = cspace_map(arm, o, opt.clearance, opt.resolution);
  const mwSize n = static_cast<mwSize>(m.resolution);
  mxArray* out;
  if (m.dof == 2) {
    out = mxCreateLogicalMatrix(n, n);
    mxLogical* d = mxGetLogicals(out);
    // Raw map has q1 fastest; Octave's column-major n x n with rows q2 wants q2 fastest.
    for (mwSize i1 = 0; i1 < n; ++i1)
      for (mwSize i2 = 0; i2 < n; ++i2) d[i2 + n * i1] = m.occupied[m.index(int(i1), int(i2))] != 0;
  } else {
    const mwSize dims[3] = {n, n, n};
    out = mxCreateLogicalArray(3, dims);
    mxLogical* d = mxGetLogicals(out);
    for (std::size_t i = 0; i < m.occupied.size(); ++i) d[i] = m.occupied[i] != 0;  // same order
  }
  plhs[0] = out;
  if (nlhs > 1) plhs[1] = to_mx(MatX(m.axis.transpose()));
}

// [P, q] = ml_cspace_potential(arm, f, 'resolution', n, 'samples_per_link', S) -> n x n, rows q2
void cmd_cspace_potential(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 2) need_args(nrhs, 2, 2, "cspace_potential");
  const CSpaceOptions opt = options_from_pairs(cspace_potential_option_table(), Options(nrhs, prhs, 2));
  const PlanarArm arm = arm_from_struct(prhs[0], "arm");
  const auto fa = lfield_arg(prhs[1], "field");
  const LineObstacleField& f = fa->value;
  const int n = opt.resolution;
  plhs[0] = to_mx(cspace_potential(arm, f, n, opt.samples_per_link));
  if (nlhs > 1) plhs[1] = to_mx(MatX(cspace_axis(n).transpose()));
}

// ml_fitness_space(arm, f, goal, 'resolution', n, 'samples_per_link', S) -> struct
void cmd_fitness_space(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 3) need_args(nrhs, 3, 3, "fitness_space");
  const CSpaceOptions opt = options_from_pairs(fitness_space_option_table(), Options(nrhs, prhs, 3));
  const PlanarArm arm = arm_from_struct(prhs[0], "arm");
  const auto fa = lfield_arg(prhs[1], "field");
  const LineObstacleField& f = fa->value;
  const Vec2 goal = arg_vector(prhs[2], "goal", 2);
  const FitnessSpace fs = fitness_space(arm, f, goal, opt.resolution, opt.samples_per_link);
  MatX mx(static_cast<Eigen::Index>(fs.maxima.size()), 3);
  for (std::size_t i = 0; i < fs.maxima.size(); ++i)
    mx.row(static_cast<Eigen::Index>(i)) << fs.maxima[i].q1, fs.maxima[i].q2, fs.maxima[i].value;
  plhs[0] = make_struct({{"F", to_mx(fs.F)},
                         {"Po", to_mx(fs.Po)},
                         {"q1", to_mx(MatX(fs.q1.transpose()))},
                         {"q2", to_mx(MatX(fs.q2.transpose()))},
                         {"maxima", to_mx(mx)}});
}

}  // namespace

MOTIONLAB_MEX_COMMAND("cspace_axis", cmd_cspace_axis)
MOTIONLAB_MEX_COMMAND("cspace_map", cmd_cspace_map)
MOTIONLAB_MEX_COMMAND("cspace_potential", cmd_cspace_potential)
MOTIONLAB_MEX_COMMAND("fitness_space", cmd_fitness_space)
