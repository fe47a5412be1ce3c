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
%     contour(xs, xs, min(U, 5000), 40);
  [U, Fx, Fy] = motionlab_mex('field_grid', f, xs, ys);
end
