function r = ml_time_optimal_spline(Q, v_max, a_max, j_max, varargin)
% ML_TIME_OPTIMAL_SPLINE  Segment durations of minimum total time.
%   r = ml_time_optimal_spline(Q, v_max, a_max, j_max)
%   r = ml_time_optimal_spline(Q, v_max, a_max, j_max, 'v_start', vs, 'v_end', ve)
%   Q: N x n nodes (rows are nodes; a vector is one joint). Limits are
%   scalars or one value per joint. Options: 'v_start', 'v_end' (clamped
%   end velocities, default 0), and NLopt's 'xtol_rel', 1e-10, 'ftol_rel',
%   1e-12, 'max_evaluations', 3000 (the defaults; ranges in table
%   time_optimal_spline of docs/options.md).
%   Solved with NLopt's SLSQP, then rescaled so every limit holds and at
%   least one is met exactly.
%   Fields: durations (N-1 x 1), knots (N x 1), total_time, initial_time,
%   status (NLopt's result as a string, e.g. 'ftol_reached'), evaluations,
%   max_velocity, max_acceleration, max_jerk (1 x n), spline (pp struct for
%   ml_spline_eval).
%
%   Example:
%     r = ml_time_optimal_spline([0 0; 1 0.5; 1.5 2], 1, 2, 10);
%     r.total_time
%     v = ml_spline_eval(r.spline, linspace(0, r.total_time, 50), 1);
  if nargin < 4  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_time_optimal_spline: not enough input arguments (%d given, 4 needed); usage: r = ml_time_optimal_spline(Q, v_max, a_max, j_max)', nargin);
  end
  r = motionlab_mex('time_optimal_spline', Q, v_max, a_max, j_max, varargin{:});
end

%!test
%! Q = [0 0; 1 0.5; 1.5 2];
%! r = ml_time_optimal_spline(Q, 1, 2, 10);
%! assert (numel (r.durations), 2);
%! assert (r.total_time, sum (r.durations), 1e-12);
%! assert (ml_spline_eval (r.spline, r.knots), Q, 1e-9);
%! % limits checked on a dense sample; the rescaling meets one of them exactly
%! t = linspace(0, r.total_time, 4001);
%! v = max (abs (ml_spline_eval (r.spline, t, 1))(:));
%! a = max (abs (ml_spline_eval (r.spline, t, 2))(:));
%! j = max (abs (ml_spline_eval (r.spline, t, 3))(:));
%! assert (v <= 1 + 1e-9 && a <= 2 + 1e-9 && j <= 10 + 1e-9);
%! assert (max ([v, a / 2, j / 10]), 1, 1e-3);
%!error id=motionlab:invalidArgument ml_time_optimal_spline ([0; 1; 2], -1, 2, 10)
%!error <^v_max:> ml_time_optimal_spline ([0; 1; 2], -1, 2, 10)
%!error <ml_time_optimal_spline: not enough input arguments> ml_time_optimal_spline ()
