function ts = ml_min_node_spacing(p0, v0, p1, p2, v2, v_max)
% ML_MIN_NODE_SPACING  Smallest node spacing keeping |q'(t)| <= v_max.
%   ts = ml_min_node_spacing(p0, v0, p1, p2, v2, v_max)
%   For the two cubics of ml_two_cubic, the maximum is taken over the whole
%   curve, not only the nodes. Closed form for zero end velocities; a
%   bracketed search otherwise. Errors (motionlab:invalidArgument) when
%   |v0| or |v2| exceeds v_max.
%
%   Example:
%     ts = ml_min_node_spacing(0, 0, 0.5, 1.2, 0, 1.0)   % 0.96
  if nargin < 6  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_min_node_spacing: not enough input arguments (%d given, 6 needed); usage: ts = ml_min_node_spacing(p0, v0, p1, p2, v2, v_max)', nargin);
  end
  ts = motionlab_mex('min_node_spacing', p0, v0, p1, p2, v2, v_max);
end

%!test
%! % at the smallest spacing the fastest point of the curve (found here by sampling) moves at v_max
%! ts = ml_min_node_spacing(0, 0, 0.5, 1.2, 0, 1.0);
%! c = ml_two_cubic(0, 0, 0.5, 1.2, 0, ts);
%! v = ml_spline_eval(c, linspace(0, 2 * ts, 20001), 1);
%! assert (max (abs (v)), 1.0, 1e-6);
%! c2 = ml_two_cubic(0, 0, 0.5, 1.2, 0, 0.99 * ts);
%! assert (max (abs (ml_spline_eval (c2, linspace(0, 1.98 * ts, 2001), 1))) > 1);
%!error id=motionlab:invalidArgument ml_min_node_spacing (0, 2, 0.5, 1.2, 0, 1.0)
%!error <^v0:> ml_min_node_spacing (0, 2, 0.5, 1.2, 0, 1.0)
%!error <ml_min_node_spacing: not enough input arguments> ml_min_node_spacing ()
