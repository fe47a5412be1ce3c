function out = ml_plot_map(m, varargin)
% ML_PLOT_MAP  An occupancy grid map (and paths on it), drawn by motionlab's renderer.
%   img = ml_plot_map(m)
%   file = ml_plot_map(m, file, 'path', P, 'inflate', 0.2, name, value, ...)
%
%   m     a map struct from ml_grid_map or ml_grid_map_load.
%   file  .png or .svg (returns the name); without it the image comes back
%         as an H x W x 3 uint8 array (see ml_plot_field).
%   Cells are grey levels, as in the Python figures: free 1 (white),
%   occupied 0.25, unknown 0.55 and, with 'inflate' r > 0, the margin
%   that inflating the map by r metres adds 0.82. The axes are the map's
%   extent in metres with equal scales. Paths are drawn C3 (red) first;
%   the start (black disc) and goal (black star) default to the first
%   path's ends.
%
%   Options: 'path' (k x 2, a result struct with a field path, or a cell
%   array of them); 'start', 'goal' [x y]; 'inflate' r (0); 'labels';
%   'title', 'xlabel', 'ylabel', 'size', 'xlim', 'ylim', 'legend', 'dpi',
%   'grid' (as ml_plot_field).
%
%   Example:
%     occ = false(20, 30); occ(5:15, 12:14) = true;
%     m = ml_grid_map(occ, 0.1);
%     r = ml_astar(m, [0.25 1.05], [2.75 1.05], 'inflate', 0.1);
%     ml_plot_map(m, 'map.png', 'path', r, 'inflate', 0.1);
%
%   See also ml_plot_path, ml_grid_map, ml_astar, ml_map_inflate.
  if nargin < 1  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_plot_map: not enough input arguments (%d given, 1 needed); usage: img = ml_plot_map(m)', nargin);
  end
  out = motionlab_mex('plot_map', m, varargin{:});
end

%!test
%! occ = false(20, 30); occ(5:15, 12:14) = true;
%! m = ml_grid_map(occ, 0.1);
%! file = [tempname() '.png'];
%! assert (ml_plot_map (m, file, 'size', [300 200]), file);
%! fid = fopen (file, 'r'); b = fread (fid, 24, 'uint8')'; fclose (fid); delete (file);
%! assert ([b(17:20); b(21:24)] * 256 .^ (3:-1:0)', [300; 200]);
%!test
%! % grey levels: occupied 0.25 (64); the inflated margin 0.82 (209) only
%! % with 'inflate' (without it, 209 is only the blend along the block's edge)
%! occ = false(20, 30); occ(5:15, 12:14) = true;
%! m = ml_grid_map(occ, 0.1);
%! grey = @(I, v) nnz (all (abs (double (I) - v) <= 2, 3));
%! plain = ml_plot_map (m, 'size', [320 240]);
%! assert (size (plain), [240 320 3]);
%! assert (grey (plain, 64) > 200);
%! inflated = ml_plot_map (m, 'size', [320 240], 'inflate', 0.2);
%! assert (grey (inflated, 209) > grey (plain, 209) + 500);
%! assert (grey (inflated, 64), grey (plain, 64), 10);
%!error <ml_plot_map: not enough input arguments> ml_plot_map ()
%!error id=motionlab:invalidArgument ml_plot_map (ml_grid_map (false (3), 1), 'inflate', -1)
%!error <^inflate:> ml_plot_map (ml_grid_map (false (3), 1), 'inflate', -1)
%!error <^m:> ml_plot_map (struct ('a', 1))
%!error <^path:> ml_plot_map (ml_grid_map (false (3), 1), 'path', [1 2 3])
