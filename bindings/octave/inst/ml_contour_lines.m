function C = ml_contour_lines(xs, ys, Z, level)
% ML_CONTOUR_LINES  Iso-lines Z(x, y) = level by marching squares.
%   C = ml_contour_lines(xs, ys, Z, level)
%   Z is numel(ys) x numel(xs): row i holds the samples at y = ys(i) (the
%   layout of meshgrid). C is a cell array of k x 2 polylines [x y]; a
%   closed line repeats its first point at the end. Cells with NaN or Inf
%   corners are skipped.
%
%   Example:
%     xs = linspace(-2, 2, 81); ys = xs;
%     [X, Y] = meshgrid(xs, ys);
%     C = ml_contour_lines(xs, ys, X.^2 + Y.^2, 1);   % one circle of radius 1
%     max(abs(hypot(C{1}(:,1), C{1}(:,2)) - 1))      % small
%
%   See also ml_field_grid.
  C = motionlab_mex('contour_lines', xs, ys, Z, level);
end
