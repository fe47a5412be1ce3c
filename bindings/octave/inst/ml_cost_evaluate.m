function f = ml_cost_evaluate(c, X)
% ML_COST_EVALUATE  Via-point costs of candidates (rows of X).
%   f = ml_cost_evaluate(c, X)
%
%   c  struct from ml_via_point_cost;  X  n x 2k, one candidate per row.
%   f  n x 1 costs (Inf for a row holding NaN or Inf).
%
%   Example:
%     c = ml_via_point_cost(ml_grid_map(false(20), 0.5), [1 1], [9 1], 'k', 1, 'r_o', 0);
%     ml_cost_evaluate(c, [5 1; 5 4])   % [8; 10]
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_cost_evaluate: not enough input arguments (%d given, 2 needed); usage: f = ml_cost_evaluate(c, X)', nargin);
  end
  f = motionlab_mex('cost_evaluate', c, X);
end

%!test
%! % no walls, r_o = 0: the cost is the length of start -> via -> goal
%! c = ml_via_point_cost(ml_grid_map(false(20), 0.5), [1 1], [9 1], 'k', 1, 'r_o', 0);
%! assert (ml_cost_evaluate (c, [5 1; 5 4]), [8; 10], 1e-9);
%! assert (ml_cost_evaluate (c, [NaN 1]), Inf);
%!error id=motionlab:invalidArgument ml_cost_evaluate (ml_via_point_cost (ml_grid_map (false (20), 0.5), [1 1], [9 1], 'k', 1), [1 2 3])
%!error <^X:> ml_cost_evaluate (ml_via_point_cost (ml_grid_map (false (20), 0.5), [1 1], [9 1], 'k', 1), [1 2 3])
%!error <ml_cost_evaluate: not enough input arguments> ml_cost_evaluate ()
