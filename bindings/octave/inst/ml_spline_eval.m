function y = ml_spline_eval(s, t, k)
% ML_SPLINE_EVAL  Evaluate a cubic spline or its derivative.
%   y = ml_spline_eval(s, t)      % position
%   y = ml_spline_eval(s, t, k)   % k = 0 position, 1 velocity, 2 acceleration, 3 jerk
%   s comes from ml_cubic_spline, ml_two_cubic or ml_time_optimal_spline
%   (field spline). y has numel(t) rows and one column per joint. Times
%   outside the knots extrapolate the first or last cubic.
%
%   Example:
%     c = ml_two_cubic(0, 0, 0.5, 1.2, 0, 1);
%     a = ml_spline_eval(c, [0 0.5 1.5], 2);
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_spline_eval: not enough input arguments (%d given, 2 needed); usage: y = ml_spline_eval(s, t)', nargin);
  end
  if nargin < 3
    y = motionlab_mex('spline_eval', s, t);
  else
    y = motionlab_mex('spline_eval', s, t, k);
  end
end

%!test
%! % the clamped spline through t^3 at t = 0..3 (end velocities 0 and 27) is t^3 itself
%! s = ml_cubic_spline(0:3, ((0:3).^3)', 0, 27);
%! assert (ml_spline_eval (s, 1.5), 1.5^3, 1e-10);
%! assert (ml_spline_eval (s, 1.5, 1), 3 * 1.5^2, 1e-10);
%! assert (ml_spline_eval (s, 1.5, 2), 6 * 1.5, 1e-10);
%! assert (ml_spline_eval (s, [0.2 2.9], 3), [6; 6], 1e-9);
%!test
%! % two joints: one column each
%! s = ml_cubic_spline([0 1 2], [0 0; 1 2; 2 4], [1 2], [1 2]);
%! assert (ml_spline_eval (s, 0.25), [0.25 0.5], 1e-12);
%!error id=motionlab:invalidArgument ml_spline_eval (ml_cubic_spline ([0 1 2], [0 1 2]'), 1, 4)
%!error <^derivative:> ml_spline_eval (ml_cubic_spline ([0 1 2], [0 1 2]'), 1, 4)
%!error <ml_spline_eval: not enough input arguments> ml_spline_eval ()
