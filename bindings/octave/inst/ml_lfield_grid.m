function V = ml_lfield_grid(f, xs, ys, varargin)
% ML_LFIELD_GRID  A line-obstacle field on the mesh xs x ys.
%   V = ml_lfield_grid(f, xs, ys)
%   V = ml_lfield_grid(f, xs, ys, 'part', 'repulsive')
%
%   V is numel(ys) x numel(xs); V(i, j) belongs to (xs(j), ys(i)), the layout
%   of meshgrid(xs, ys), so surf(xs, ys, V) and contour(xs, ys, V) work directly.
%
%   Example:
%     f = ml_line_obstacle_field([3 7 7 3], [10 10]);
%     xs = linspace(0, 12, 121);
%     ml_plot_field(f, 'lfield.png');   % or surf(xs, xs, ml_lfield_grid(f, xs, xs))
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_lfield_grid: not enough input arguments (%d given, 3 needed); usage: V = ml_lfield_grid(f, xs, ys)', nargin);
  end
  V = motionlab_mex('lfield_grid', f, xs, ys, varargin{:});
end

%!test
%! % the segment from (3, 7) to (7, 3) is farther than s = 2 from (0, 0), (5, 0) and (0, 5)
%! f = ml_line_obstacle_field([3 7 7 3], [10 10]);
%! V = ml_lfield_grid(f, [0 5], [0 5], 'part', 'repulsive');
%! assert (V, [0 0; 0 2*(2 - 0.3) + 10*0.3], 1e-12);
%! T = ml_lfield_grid(f, [0 5], [0 5]);
%! assert (T(1, 1), hypot (10, 10), 1e-12);
%!error id=motionlab:invalidArgument ml_lfield_grid (ml_line_obstacle_field ([], [0 0]), [0 1], [0 Inf])
%!error <^ys:> ml_lfield_grid (ml_line_obstacle_field ([], [0 0]), [0 1], [0 Inf])
%!error <ml_lfield_grid: not enough input arguments> ml_lfield_grid ()
