function out = ml_plot_quiver(f, varargin)
% ML_PLOT_QUIVER  Arrows of a field's force F = -grad U, drawn by motionlab's renderer.
%   img = ml_plot_quiver(f)
%   file = ml_plot_quiver(f, file, name, value, ...)
%
%   f     a field struct from ml_potential_field or ml_line_obstacle_field.
%   file  .png or .svg (returns the name); without it the image comes back
%         as an H x W x 3 uint8 array (see ml_plot_field).
%   One arrow at the centre of each of n x n cells (C0 blue), centred on
%   its point, with the obstacles, the goal (black star) and, when given,
%   the start and paths. Arrows have one common length and show the
%   direction ('normalize', false: lengths proportional to |F|, the
%   largest 0.8 cell); near a point obstacle |F| grows without bound.
%
%   Options: 'n' arrows per axis (20); 'normalize' (true); 'color' ('C0';
%   names, 'C0'..'C9', '#rrggbb'); 'start'; 'path' (as ml_plot_field);
%   'title', 'xlabel', 'ylabel', 'size', 'xlim', 'ylim', 'legend', 'dpi',
%   'grid' (as ml_plot_field).
%
%   Example:
%     f = ml_potential_field([100 100], [30 10; 30 50; 50 10], 'eta', 2e5, 'rho0', 80);
%     ml_plot_quiver(f, 'force.png', 'start', [0 0], 'n', 16);
%
%   See also ml_plot_field, ml_field_force, ml_field_grid.
  if nargin < 1  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_plot_quiver: not enough input arguments (%d given, 1 needed); usage: img = ml_plot_quiver(f)', nargin);
  end
  out = motionlab_mex('plot_quiver', f, varargin{:});
end

%!test
%! f = ml_potential_field([100 100], [30 10; 30 50; 50 10]);
%! file = [tempname() '.png'];
%! assert (ml_plot_quiver (f, file, 'size', [300 200], 'n', 10), file);
%! fid = fopen (file, 'r'); b = fread (fid, 24, 'uint8')'; fclose (fid); delete (file);
%! assert (b(1:8), [137 80 78 71 13 10 26 10]);
%! assert ([b(17:20); b(21:24)] * 256 .^ (3:-1:0)', [300; 200]);
%!test
%! % the arrows are C0 (31 119 180): bluish pixels exist; no field, no arrows: none
%! f = ml_potential_field([100 100], [30 10; 30 50; 50 10]);
%! img = double (ml_plot_quiver (f, 'size', [320 240], 'legend', false));
%! assert (size (img), [240 320 3]);
%! blue = img(:, :, 3) > img(:, :, 1) + 60 & img(:, :, 3) > img(:, :, 2) + 20;
%! assert (nnz (blue) > 200);
%! red = double (ml_plot_quiver (f, 'size', [320 240], 'legend', false, 'color', 'r'));
%! assert (nnz (red(:, :, 3) > red(:, :, 1) + 60 & red(:, :, 3) > red(:, :, 2) + 20) < nnz (blue) / 10);
%!error <ml_plot_quiver: not enough input arguments> ml_plot_quiver ()
%!error id=motionlab:invalidArgument ml_plot_quiver (ml_potential_field ([0 0], []), 'n', 1)
%!error <^n:> ml_plot_quiver (ml_potential_field ([0 0], []), 'n', 1)
%!error <^color:> ml_plot_quiver (ml_potential_field ([0 0], []), 'color', 'nocolour')
%!error <^start:> ml_plot_quiver (ml_potential_field ([0 0], []), 'start', [0 0 0])
