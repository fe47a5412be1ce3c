// MEX command of the marching-squares contour lines.
#include "mexutil.hpp"
#include "motionlab/contour.hpp"

using namespace motionlab_mex;

// contour_lines(xs, ys, Z, level) -> cell array of k x 2 polylines.
// Z is numel(ys) x numel(xs) (row i at y = ys(i)), as from meshgrid; NaN
// cells are skipped, so Z is not required to be finite.
static void cmd_contour_lines(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 4, 4, "contour_lines");
  const auto xs = arg_vector(prhs[0], "xs");
  const auto ys = arg_vector(prhs[1], "ys");
  const auto Z = arg_matrix(prhs[2], "Z", -1, -1, /*finite=*/false);
  const double level = arg_scalar(prhs[3], "level");
  const auto lines = motionlab::contour_lines(xs, ys, Z, level);
  mxArray* cell = mxCreateCellMatrix(lines.size(), 1);
  for (size_t i = 0; i < lines.size(); ++i) mxSetCell(cell, i, to_mx(Eigen::MatrixXd(lines[i])));
  plhs[0] = cell;
}

MOTIONLAB_MEX_COMMAND("contour_lines", cmd_contour_lines)
