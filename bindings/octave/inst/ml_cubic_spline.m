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
  if nargin < 3
    s = motionlab_mex('cubic_spline', t, Q);
  elseif nargin < 4
    s = motionlab_mex('cubic_spline', t, Q, v_start);
  else
    s = motionlab_mex('cubic_spline', t, Q, v_start, v_end);
  end
end
