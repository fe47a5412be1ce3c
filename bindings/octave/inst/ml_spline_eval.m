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
  if nargin < 3
    y = motionlab_mex('spline_eval', s, t);
  else
    y = motionlab_mex('spline_eval', s, t, k);
  end
end
