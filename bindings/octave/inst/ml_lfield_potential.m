function [V, G, W] = ml_lfield_potential(f, P, varargin)
% ML_LFIELD_POTENTIAL  Evaluate a line-obstacle field at points.
%   V = ml_lfield_potential(f, P)
%   [V, G, W] = ml_lfield_potential(f, P, 'part', 'total')
%
%   f     struct from ml_line_obstacle_field.
%   P     mx2 points [x y].
%   'part'  'total' (default), 'attractive' or 'repulsive'.
%   V     mx1 values of that part; G mx2 its gradient (descend along -G);
%   W     mx2 the paper's vector form Po*(cos phi, sin phi), phi pointing
%         away from each segment (repulsive part only, whatever 'part' is).
%
%   Example:
%     f = ml_line_obstacle_field([0 0 0 4], [1 5]);
%     [V, G] = ml_lfield_potential(f, [1 2])   % V = 3 + 2 (attraction + Po), G = [-2 -1]
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_lfield_potential: not enough input arguments (%d given, 2 needed); usage: V = ml_lfield_potential(f, P)', nargin);
  end
  if nargout > 2
    [V, G, W] = motionlab_mex('lfield_potential', f, P, varargin{:});
  elseif nargout > 1
    [V, G] = motionlab_mex('lfield_potential', f, P, varargin{:});
  else
    V = motionlab_mex('lfield_potential', f, P, varargin{:});
  end
end

%!test
%! % one unit from the segment x = 0 (inside s = 2, outside r): Po = beta (s - DO) = 2,
%! % attraction |x - goal| = 3; gradients (-2, 0) and (0, -1)
%! f = ml_line_obstacle_field([0 0 0 4], [1 5]);
%! [V, G] = ml_lfield_potential(f, [1 2]);
%! assert (V, 3 + 2, 1e-12);
%! assert (G, [-2 -1], 1e-12);
%! [Va, Ga] = ml_lfield_potential(f, [1 2], 'part', 'attractive');
%! assert ([Va Ga], [3 0 -1], 1e-12);
%!test
%! % the paper's vector form points away from the segment with length Po
%! f = ml_line_obstacle_field([0 0 0 4], [1 5]);
%! [~, ~, W] = ml_lfield_potential(f, [1 2]);
%! assert (W, [2 0], 1e-12);
%!error id=motionlab:invalidArgument ml_lfield_potential (ml_line_obstacle_field ([], [0 0]), [1 2], 'part', 'x')
%!error <^part:> ml_lfield_potential (ml_line_obstacle_field ([], [0 0]), [1 2], 'part', 'x')
%!error <ml_lfield_potential: not enough input arguments> ml_lfield_potential ()
