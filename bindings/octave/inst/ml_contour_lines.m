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
  if nargin < 4  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_contour_lines: not enough input arguments (%d given, 4 needed); usage: C = ml_contour_lines(xs, ys, Z, level)', nargin);
  end
  C = motionlab_mex('contour_lines', xs, ys, Z, level);
end

%!test
%! % the level 1 of x^2 + y^2 is the unit circle, one closed line
%! xs = linspace(-2, 2, 81); ys = xs;
%! [X, Y] = meshgrid(xs, ys);
%! C = ml_contour_lines(xs, ys, X.^2 + Y.^2, 1);
%! assert (numel (C), 1);
%! assert (C{1}(1, :), C{1}(end, :));
%! assert (max (abs (hypot (C{1}(:, 1), C{1}(:, 2)) - 1)) < 2e-3);
%!test
%! % a plane z = x: the level 0.5 is the straight line x = 0.5
%! xs = 0:0.25:1; ys = 0:0.5:1;
%! C = ml_contour_lines(xs, ys, repmat(xs, numel(ys), 1), 0.5);
%! assert (numel (C), 1);
%! assert (C{1}(:, 1), 0.5 * ones (rows (C{1}), 1), 1e-12);
%! assert (sort (C{1}(:, 2))', [0 0.5 1], 1e-12);
%!error id=motionlab:invalidArgument ml_contour_lines ([0 1], [0 1], zeros (3), 0)
%!error <^Z:> ml_contour_lines ([0 1], [0 1], zeros (3), 0)
%!error <ml_contour_lines: not enough input arguments> ml_contour_lines ()
