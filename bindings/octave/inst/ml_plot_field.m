function out = ml_plot_field(f, varargin)
% ML_PLOT_FIELD  Contours of a potential field, drawn by motionlab's renderer.
%   img = ml_plot_field(f)
%   file = ml_plot_field(f, file)
%   ... = ml_plot_field(f, file, 'start', s, 'path', P, name, value, ...)
%
%   f     a field struct from ml_potential_field (point or circle
%         obstacles) or ml_line_obstacle_field (segment obstacles).
%   file  a file name ending in .png or .svg; the figure is written there and
%         the name returned. Without it (or with '') the image comes back as
%         an H x W x 3 uint8 array (image(img) or imwrite(img, ...) use it).
%         The file is the argument after f when an odd number follows f.
%   Draws the equipotential lines of U on an n x n grid (viridis), a colour
%   bar, the obstacles (points: black crosses, circles: grey discs,
%   segments: thick black lines), the goal (black star) and, when given,
%   the start (black disc) and paths (C3 red first). The potential is
%   clipped for display at the attractive part's largest value on the
%   domain ('cap' sets another value): a point obstacle's peak is infinite.
%   No Octave graphics toolkit is needed.
%
%   Options: 'start' [x y]; 'path' k x 2, a result struct with a field
%   path (ml_plan_gradient, ml_astar), or a cell array of them; 'n' grid
%   nodes per axis (121); 'levels' a count (30) or the level values; 'cap';
%   'colormap' ('viridis', 'plasma', 'jet', 'gray', 'coolwarm');
%   'colorbar' (true); and the options of every ml_plot_* function:
%   'title', 'xlabel', 'ylabel', 'size' [width height] in pixels
%   ([640 480]), 'xlim', 'ylim' ([lo hi]; default: the goal, obstacles,
%   start and path, 10 % wider each side), 'legend' ('best', 'outside',
%   'upper right', ..., or 'none' / false), 'dpi' (PNG resolution, 100:
%   the size in pixels; 200 doubles it), 'grid' (false).
%   Bad values are motionlab:invalidArgument errors naming the argument.
%
%   Example:
%     f = ml_potential_field([100 100], [30 10; 30 50; 50 10], 'eta', 2e5, 'rho0', 80);
%     p = ml_plan_gradient(f, [0 0]);
%     ml_plot_field(f, 'field.png', 'start', [0 0], 'path', p, 'title', 'equipotential lines');
%
%   See also ml_plot_quiver, ml_plot_path, ml_field_grid, ml_lfield_grid.
  if nargin < 1  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_plot_field: not enough input arguments (%d given, 1 needed); usage: img = ml_plot_field(f)', nargin);
  end
  out = motionlab_mex('plot_field', f, varargin{:});
end

%!test
%! % the PNG header holds the requested size; dpi 200 doubles it
%! f = ml_potential_field([100 100], [30 10; 30 50; 50 10]);
%! file = [tempname() '.png'];
%! assert (ml_plot_field (f, file, 'start', [0 0], 'size', [320 240]), file);
%! fid = fopen (file, 'r'); b = fread (fid, 24, 'uint8')'; fclose (fid); delete (file);
%! assert (b(1:8), [137 80 78 71 13 10 26 10]);
%! assert ([b(17:20); b(21:24)] * 256 .^ (3:-1:0)', [320; 240]);
%! ml_plot_field (f, file, 'size', [160 120], 'dpi', 200);
%! fid = fopen (file, 'r'); b = fread (fid, 24, 'uint8')'; fclose (fid); delete (file);
%! assert ([b(17:20); b(21:24)] * 256 .^ (3:-1:0)', [320; 240]);
%!test
%! % without a file: the image; contours in viridis colours, not one colour
%! f = ml_potential_field([100 100], [30 10; 30 50; 50 10]);
%! img = ml_plot_field (f, 'size', [320 240], 'legend', 'none');
%! assert (class (img), 'uint8');
%! assert (size (img), [240 320 3]);
%! px = reshape (double (img), [], 3);
%! assert (size (unique (px, 'rows'), 1) > 20);
%! % viridis spans dark violet (68 1 84) to yellow (253 231 37): blue-dominant pixels exist
%! assert (any (px(:, 3) > px(:, 1) + 40 & px(:, 3) > px(:, 2)));
%!test
%! % a line-obstacle field, written as SVG
%! lf = ml_line_obstacle_field ([1.2 -1.0 1.2 -0.4], [1.7 0.5]);
%! file = [tempname() '.svg'];
%! ml_plot_field (lf, file, 'start', [0 0]);
%! s = fileread (file); delete (file);
%! assert (! isempty (strfind (s, '<svg')));
%! assert (! isempty (strfind (s, 'obstacles')));
%!error <ml_plot_field: not enough input arguments> ml_plot_field ()
%!error id=motionlab:invalidArgument ml_plot_field (ml_potential_field ([0 0], []), 'size', [0 10])
%!error <^size:> ml_plot_field (ml_potential_field ([0 0], []), 'size', [0 10])
%!error <^file:> ml_plot_field (ml_potential_field ([0 0], []), 'x.jpg')
%!error <^f:> ml_plot_field (struct ('a', 1))
%!error <^colormap:> ml_plot_field (ml_potential_field ([0 0], []), 'colormap', 'rainbow')
%!error <^legend:> ml_plot_field (ml_potential_field ([0 0], []), 'legend', 'middle')
