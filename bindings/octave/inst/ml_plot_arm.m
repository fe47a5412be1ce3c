function out = ml_plot_arm(arm, Q, varargin)
% ML_PLOT_ARM  Planar arm poses, drawn by motionlab's renderer.
%   img = ml_plot_arm(arm, q)
%   file = ml_plot_arm(arm, Q, file, 'target', [x y], name, value, ...)
%
%   arm   a struct from ml_planar_arm, or a vector of link lengths (an arm
%         with its base at the origin and base angle 0).
%   Q     joint angles in radians, one pose per row (m x n for n links).
%   file  .png or .svg (returns the name); without it the image comes back
%         as an H x W x 3 uint8 array (see ml_plot_field).
%   Each pose is its joint points (ml_arm_fk) joined by a thick line, with a
%   disc at the base and every joint and a square at the end effector. Up
%   to 10 poses take the colours C0, C1, ... and a legend entry each; more
%   poses shade from viridis violet (first) to yellow (last), with the
%   first and last in the legend. The axes cover every joint of every pose,
%   target and obstacle, 10 % wider.
%
%   Options: 'target' k x 2 (black stars); 'obstacles' k x 2 points (black
%   crosses) or k x 3 circles [x y r] (grey discs); 'segments' k x 4
%   [x0 y0 x1 y1] (thick black lines); 'labels' (one per pose); 'title',
%   'xlabel', 'ylabel', 'size', 'xlim', 'ylim', 'legend', 'dpi', 'grid'
%   (as ml_plot_field; grid on here).
%
%   Example:
%     arm = ml_planar_arm([60 60], [100 0], 0);
%     r = ml_ik_jacobian(arm, [150 60], [0.5 0.5]);
%     ml_plot_arm(arm, [0.5 0.5; r.q(:)'], 'arm.png', 'target', [150 60], ...
%                 'labels', {'start', 'IK solution'});
%
%   See also ml_planar_arm, ml_arm_fk, ml_ik_jacobian.
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_plot_arm: not enough input arguments (%d given, 2 needed); usage: img = ml_plot_arm(arm, q)', nargin);
  end
  out = motionlab_mex('plot_arm', arm, Q, varargin{:});
end

%!test
%! file = [tempname() '.png'];
%! assert (ml_plot_arm ([1 1], [0 pi/2], file, 'size', [240 240]), file);
%! fid = fopen (file, 'r'); b = fread (fid, 24, 'uint8')'; fclose (fid); delete (file);
%! assert ([b(17:20); b(21:24)] * 256 .^ (3:-1:0)', [240; 240]);
%!test
%! % one pose is C0 (31 119 180); a second pose adds C1 (255 127 14) orange
%! orange = @(I) I(:, :, 1) > 200 & I(:, :, 2) > 90 & I(:, :, 2) < 160 & I(:, :, 3) < 60;
%! blue = @(I) I(:, :, 3) > 150 & I(:, :, 1) < 80;
%! arm = ml_planar_arm([60 60], [100 0], 0);
%! one = double (ml_plot_arm (arm, [0.5 0.5], 'size', [320 240], 'legend', 'none'));
%! assert (size (one), [240 320 3]);
%! assert (nnz (blue (one)) > 100);
%! assert (nnz (orange (one)), 0);
%! two = double (ml_plot_arm (arm, [0.5 0.5; 1 -0.5], 'size', [320 240], 'legend', 'none'));
%! assert (nnz (orange (two)) > 100);
%!test
%! % many poses and obstacles; SVG output
%! file = [tempname() '.svg'];
%! Q = [linspace(0, pi/2, 12)' zeros(12, 1)];
%! ml_plot_arm (ml_planar_arm ([1 1]), Q, file, 'obstacles', [1.5 1.5 0.3], 'segments', [-1 1 -1 2]);
%! s = fileread (file); delete (file);
%! assert (! isempty (strfind (s, 'pose 12')));
%!error <ml_plot_arm: not enough input arguments> ml_plot_arm ([1 1])
%!error id=motionlab:invalidArgument ml_plot_arm ([1 1], [0 0 0])
%!error <^Q:> ml_plot_arm ([1 1], [0 0 0])
%!error <^lengths:> ml_plot_arm ([1 -1], [0 0])
%!error <^obstacles:> ml_plot_arm ([1 1], [0 0], 'obstacles', [1 1 1 1])
%!error <^labels:> ml_plot_arm ([1 1], [0 0; 1 1], 'labels', {'a'})
