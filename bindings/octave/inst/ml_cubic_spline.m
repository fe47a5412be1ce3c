function s = ml_cubic_spline(t, Q, v_start, v_end)
% ML_CUBIC_SPLINE  Clamped cubic spline through nodes, one per joint.
%   s = ml_cubic_spline(t, Q)
%   s = ml_cubic_spline(t, Q, v_start, v_end)
%   t: N strictly increasing knots. Q: N x n node values (rows are nodes,
%   columns joints; a vector is one joint). v_start, v_end: n clamped end
%   velocities (default zeros; [] also means zeros). Velocity and
%   acceleration are continuous at every knot.
%   The result is a pp struct (form, breaks, coefs, pieces, order, dim) as
%   made by mkpp, so ppval(s, t) also works; it also carries n_joints and
%   the exact max_velocity, max_acceleration, max_jerk (1 x n).
%
%   Example:
%     s = ml_cubic_spline([0 1 2], [0 0.5 1.2]');
%     q = ml_spline_eval(s, linspace(0, 2, 5));
%     v = ml_spline_eval(s, 1, 1)       % 0.9
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_cubic_spline: not enough input arguments (%d given, 2 needed); usage: s = ml_cubic_spline(t, Q)', nargin);
  end
  if nargin < 3
    s = motionlab_mex('cubic_spline', t, Q);
  elseif nargin < 4
    s = motionlab_mex('cubic_spline', t, Q, v_start);
  else
    s = motionlab_mex('cubic_spline', t, Q, v_start, v_end);
  end
end

%!test
%! % clamped, equal spacing h: the middle velocity is 3 (p2 - p0) / (4 h) - (v0 + v2) / 4 = 0.9
%! s = ml_cubic_spline([0 1 2], [0 0.5 1.2]');
%! assert (ml_spline_eval (s, [0 1 2]), [0; 0.5; 1.2], 1e-12);
%! assert (ml_spline_eval (s, 1, 1), 0.9, 1e-12);
%! assert (ml_spline_eval (s, [0 2], 1), [0; 0], 1e-12);
%! assert (ppval (s, 0.5), ml_spline_eval (s, 0.5), 1e-12);
%!test
%! % a cubic spline reproduces a cubic polynomial: q = t^3 - t with its end velocities
%! t = [0 0.5 1.7 3];
%! s = ml_cubic_spline(t, (t.^3 - t)', -1, 26);
%! assert (ml_spline_eval (s, 2.2), 2.2^3 - 2.2, 1e-10);
%! assert (s.max_velocity, 26, 1e-10);
%!error id=motionlab:invalidArgument ml_cubic_spline ([0 1 1], [0 1 2]')
%!error <^t_nodes:> ml_cubic_spline ([0 1 1], [0 1 2]')
%!error <ml_cubic_spline: not enough input arguments> ml_cubic_spline ()
