function [U, Fx, Fy] = ml_field_grid(f, xs, ys)
% ML_FIELD_GRID  Potential and force of a field on the mesh xs x ys.
%   [U, Fx, Fy] = ml_field_grid(f, xs, ys)
%
%   Each output is numel(ys) x numel(xs); entry (i, j) belongs to the point
%   (xs(j), ys(i)), the layout of meshgrid(xs, ys), so contour(xs, ys, U) and
%   quiver(xs, ys, Fx, Fy) work directly.
%
%   Example:
%     f = ml_potential_field([100 100], [30 10; 30 50; 50 10]);
%     xs = linspace(-10, 110, 121);
%     [U, Fx, Fy] = ml_field_grid(f, xs, xs);
%     ml_plot_field(f, 'field.png', 'levels', 40);   % or contour(xs, xs, min(U, 5000), 40)
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_field_grid: not enough input arguments (%d given, 3 needed); usage: [U, Fx, Fy] = ml_field_grid(f, xs, ys)', nargin);
  end
  [U, Fx, Fy] = motionlab_mex('field_grid', f, xs, ys);
end

%!test
%! % no obstacles, goal at the origin, all points within d: U = (x^2 + y^2) / 2, F = -(x, y)
%! f = ml_potential_field([0 0], []);
%! [U, Fx, Fy] = ml_field_grid(f, [0 1 2], [0 1]);
%! assert (U, [0 0.5 2; 0.5 1 2.5], 1e-12);
%! assert (Fx, -[0 1 2; 0 1 2], 1e-12);
%! assert (Fy, -[0 0 0; 1 1 1], 1e-12);
%!error id=motionlab:invalidArgument ml_field_grid (ml_potential_field ([0 0], []), [0 NaN], [0 1])
%!error <^xs:> ml_field_grid (ml_potential_field ([0 0], []), [0 NaN], [0 1])
%!error <ml_field_grid: not enough input arguments> ml_field_grid ()
