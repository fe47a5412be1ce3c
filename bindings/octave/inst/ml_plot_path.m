function out = ml_plot_path(P, varargin)
% ML_PLOT_PATH  A path over a field or a map, drawn by motionlab's renderer.
%   img = ml_plot_path(P)
%   file = ml_plot_path(P, file, 'field', f)
%   file = ml_plot_path(P, file, 'map', m, 'inflate', 0.2)
%
%   P     a k x 2 polyline, a result struct with a field path (from
%         ml_plan_gradient, ml_astar, ml_navigate, ...), or a cell array of
%         these for several paths.
%   file  .png or .svg (returns the name); without it the image comes back
%         as an H x W x 3 uint8 array (see ml_plot_field).
%   Paths are drawn C3 (red) first, then C0, C2, C1, ...; the start (black
%   disc) and goal (black star) default to the first path's ends. A result
%   struct's legend entry names its status and length ("path (reached,
%   165 points)"). Beneath: the field's contours ('field', as
%   ml_plot_field, with its 'n', 'levels', 'cap', 'colormap', 'colorbar'
%   options) or the occupancy map ('map', as ml_plot_map, with 'inflate').
%
%   Options: 'field' f or 'map' m; 'start', 'goal' [x y]; 'labels' (a
%   string or a cell array, one per path); 'title', 'xlabel', 'ylabel',
%   'size', 'xlim', 'ylim', 'legend', 'dpi', 'grid' (as ml_plot_field;
%   without field or map the limits follow the path and grid is on).
%
%   Example:
%     m = ml_grid_map(false(20, 30), 0.1); m.occupied(5:15, 12:14) = true;
%     r = ml_astar(m, [0.25 1.05], [2.75 1.05]);
%     ml_plot_path(r, 'astar.png', 'map', m, 'title', 'A* round a wall');
%
%   See also ml_plot_map, ml_plot_field, ml_plan_gradient, ml_astar.
  if nargin < 1  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_plot_path: not enough input arguments (%d given, 1 needed); usage: img = ml_plot_path(P)', nargin);
  end
  out = motionlab_mex('plot_path', P, varargin{:});
end

%!test
%! P = [0 0; 1 2; 3 3];
%! file = [tempname() '.png'];
%! assert (ml_plot_path (P, file, 'size', [200 160]), file);
%! fid = fopen (file, 'r'); b = fread (fid, 24, 'uint8')'; fclose (fid); delete (file);
%! assert ([b(17:20); b(21:24)] * 256 .^ (3:-1:0)', [200; 160]);
%!test
%! % the path is C3 (214 39 40): red pixels; two paths add C0 (31 119 180) blue ones
%! img = double (ml_plot_path ([0 0; 1 2; 3 3], 'size', [320 240], 'legend', 'none'));
%! red = img(:, :, 1) > 180 & img(:, :, 2) < 90 & img(:, :, 3) < 90;
%! blue = @(I) I(:, :, 3) > 150 & I(:, :, 1) < 80 & I(:, :, 2) > 90 & I(:, :, 2) < 150;
%! assert (nnz (red) > 100);
%! assert (nnz (blue (img)), 0);
%! two = double (ml_plot_path ({[0 0; 1 2; 3 3], [0 0; 2 1; 3 3]}, 'size', [320 240], 'legend', 'none'));
%! assert (nnz (blue (two)) > 100);
%!test
%! % over a map and over a field
%! m = ml_grid_map(false(20, 30), 0.1); m.occupied(5:15, 12:14) = true;
%! r = ml_astar(m, [0.25 1.05], [2.75 1.05]);
%! img = ml_plot_path (r, 'map', m, 'size', [300 200], 'legend', 'none');
%! assert (size (img), [200 300 3]);
%! assert (nnz (all (abs (double (img) - 64) <= 2, 3)) > 100);   % occupied cells: grey 0.25
%! f = ml_potential_field([100 100], [30 10; 30 50; 50 10]);
%! assert (size (ml_plot_path (ml_plan_gradient (f, [0 0]), 'field', f, 'size', [300 200])), [200 300 3]);
%!error <ml_plot_path: not enough input arguments> ml_plot_path ()
%!error id=motionlab:invalidArgument ml_plot_path ([0 0 0; 1 1 1])
%!error <^P:> ml_plot_path ([0 0 0; 1 1 1])
%!error <^P.path:> ml_plot_path (struct ('path', [1 2 3]))
%!error <^labels:> ml_plot_path ([0 0; 1 1], 'labels', {'a', 'b'})
%!error <^map:> ml_plot_path ([0 0; 1 1], 'map', struct ('a', 1))
