function c = ml_two_cubic(p0, v0, p1, p2, v2, ts, t0)
% ML_TWO_CUBIC  The two cubics through three equally spaced nodes.
%   c = ml_two_cubic(p0, v0, p1, p2, v2, ts)
%   c = ml_two_cubic(p0, v0, p1, p2, v2, ts, t0)
%   Nodes (t0,p0), (t0+ts,p1), (t0+2ts,p2) with end velocities v0, v2 and
%   continuous velocity and acceleration at the middle node (one 8x8 solve).
%   Fields: coeffs (2x4, absolute time, ascending powers: row k is
%   a_k0..a_k3), via_velocity, max_velocity (exact max |q'|), t_nodes, and
%   the pp form (form, breaks, coefs, pieces, order, dim) accepted by
%   ml_spline_eval and by Octave's ppval.
%
%   Example:
%     c = ml_two_cubic(0, 0, 0.5, 1.2, 0, 1);
%     c.via_velocity                  % 0.9
%     v = ml_spline_eval(c, 0:0.5:2, 1);
  if nargin < 6  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_two_cubic: not enough input arguments (%d given, 6 needed); usage: c = ml_two_cubic(p0, v0, p1, p2, v2, ts)', nargin);
  end
  if nargin < 7
    c = motionlab_mex('two_cubic', p0, v0, p1, p2, v2, ts);
  else
    c = motionlab_mex('two_cubic', p0, v0, p1, p2, v2, ts, t0);
  end
end

%!test
%! % via velocity 3 (p2 - p0) / (4 ts) - (v0 + v2) / 4 = 0.9; the curve hits the nodes
%! c = ml_two_cubic(0, 0, 0.5, 1.2, 0, 1);
%! assert (c.via_velocity, 0.9, 1e-12);
%! assert (ml_spline_eval (c, [0 1 2]), [0; 0.5; 1.2], 1e-12);
%! assert (ml_spline_eval (c, [0 2], 1), [0; 0], 1e-12);
%!test
%! % shifted start time; a straight line through the nodes stays a straight line
%! c = ml_two_cubic(1, 2, 3, 5, 2, 1, 4);
%! assert (c.t_nodes(:)', [4 5 6], 1e-12);
%! assert (ml_spline_eval (c, 5.3), 3.6, 1e-12);
%! assert (c.max_velocity, 2, 1e-12);
%!error id=motionlab:invalidArgument ml_two_cubic (0, 0, 0.5, 1.2, 0, 0)
%!error <^ts:> ml_two_cubic (0, 0, 0.5, 1.2, 0, 0)
%!error <ml_two_cubic: not enough input arguments> ml_two_cubic ()
