// Contour lines of a scalar field sampled on a rectangular grid (marching
// squares). Pure geometry: no rendering, usable from every binding.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "motionlab/common.hpp"

namespace motionlab {

// One contour polyline, one point per row (x, y). A closed loop repeats its
// first point at the end.
using ContourLine = Eigen::Matrix<double, Eigen::Dynamic, 2>;

// Iso-lines Z(x, y) = level. Z has shape (len(ys), len(xs)); row i holds the
// samples at y = ys[i], column j those at x = xs[j]. xs and ys must be
// finite, strictly increasing and have at least two values. Z may contain NaN
// or inf: every grid cell touching such a sample is skipped. Crossings are
// placed by linear interpolation along cell edges; the ambiguous saddle cells
// are resolved by the average of the four corners (the cell centre value).
// Segments are joined into maximal polylines. A level outside the data
// range gives an empty list.
std::vector<ContourLine> contour_lines(const VecX& xs, const VecX& ys, const MatX& Z,
                                       double level);

// The same for many levels in one pass over the grid: element k holds the
// lines of levels[k], exactly as contour_lines(xs, ys, Z, levels[k]) gives
// them. Levels may come in any order and repeat; they must be finite and
// there must be at least one.
std::vector<std::vector<ContourLine>> contour_lines(const VecX& xs, const VecX& ys, const MatX& Z,
                                                    const std::vector<double>& levels);

}  // namespace motionlab
