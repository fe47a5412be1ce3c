function [M, q] = ml_cspace_map(arm, segments, circles, varargin)
% ML_CSPACE_MAP  C-space obstacle of a 2- or 3-link planar arm.
%   [M, q] = ml_cspace_map(arm, segments, circles)
%   [M, q] = ml_cspace_map(arm, segments, circles, 'clearance', c, 'resolution', n)
%   (defaults and ranges: table cspace_map of docs/options.md)
%
%   arm        struct from ml_planar_arm with 2 or 3 links.
%   segments   kx4 rows [x0 y0 x1 y1] (or []); circles kx3 rows [x y R] (or []).
%   A configuration is forbidden (true) when some link comes within
%   'clearance' of an obstacle (touching counts). Each joint range [-pi, pi)
%   is cut into 'resolution' cells sampled at their centres q (ml_cspace_axis).
%   2 links: M is n x n with M(i2, i1) (rows q2, columns q1), so
%            imagesc(q, q, M) puts q1 across; 3 links: M is n x n x n, M(i1, i2, i3).
%
%   Example:
%     arm = ml_planar_arm([1 1]);
%     [M, q] = ml_cspace_map(arm, [1.2 -1.0 1.2 -0.4], [], 'resolution', 128);
%     graphics_toolkit('gnuplot'); h = figure('visible', 'off');
%     imagesc(q, q, M); axis xy; print(h, 'cspace.png', '-dpngcairo');
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_cspace_map: not enough input arguments (%d given, 3 needed); usage: [M, q] = ml_cspace_map(arm, segments, circles)', nargin);
  end
  [M, q] = motionlab_mex('cspace_map', arm, segments, circles, varargin{:});
end

%!test
%! % resolution 3 samples -2pi/3, 0, 2pi/3: only the stretched arm (0, 0) reaches the
%! % short wall at x = 1.5 across y = 0; the wall is at column q1 = 0, row q2 = 0
%! arm = ml_planar_arm([1 1]);
%! [M, q] = ml_cspace_map(arm, [1.5 -0.1 1.5 0.1], [], 'resolution', 3);
%! assert (q, [-2*pi/3 0 2*pi/3], 1e-12);
%! assert (M, logical ([0 0 0; 0 1 0; 0 0 0]));
%!test
%! % a circle around the base is touched by every configuration, a far one by none
%! arm = ml_planar_arm([1 1]);
%! assert (all (ml_cspace_map (arm, [], [0 0 0.1], 'resolution', 16)(:)));
%! assert (! any (ml_cspace_map (arm, [], [10 10 1], 'resolution', 16)(:)));
%! assert (size (ml_cspace_map (ml_planar_arm ([1 1 1]), [], [10 10 1], 'resolution', 5)), [5 5 5]);
%!error id=motionlab:invalidArgument ml_cspace_map (ml_planar_arm ([1 1]), [1 2 3], [])
%!error <^segments:> ml_cspace_map (ml_planar_arm ([1 1]), [1 2 3], [])
%!error <ml_cspace_map: not enough input arguments> ml_cspace_map ()
