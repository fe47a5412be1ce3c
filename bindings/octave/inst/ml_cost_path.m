function P = ml_cost_path(c, x)
% ML_COST_PATH  The polyline of a via-point candidate: start, via points, goal.
%   P = ml_cost_path(c, x)
%
%   Example:
%     c = ml_via_point_cost(ml_grid_map(false(8), 1), [1 1], [7 7], 'k', 2);
%     ml_cost_path(c, [2 3 4 5])   % [1 1; 2 3; 4 5; 7 7]
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_cost_path: not enough input arguments (%d given, 2 needed); usage: P = ml_cost_path(c, x)', nargin);
  end
  P = motionlab_mex('cost_path', c, x);
end

%!test
%! c = ml_via_point_cost(ml_grid_map(false(8), 1), [1 1], [7 7], 'k', 2);
%! assert (ml_cost_path (c, [2 3 4 5]), [1 1; 2 3; 4 5; 7 7]);
%!error id=motionlab:invalidArgument ml_cost_path (ml_via_point_cost (ml_grid_map (false (8), 1), [1 1], [7 7], 'k', 2), [2 3 4])
%!error <^x:> ml_cost_path (ml_via_point_cost (ml_grid_map (false (8), 1), [1 1], [7 7], 'k', 2), [2 3 4])
%!error <ml_cost_path: not enough input arguments> ml_cost_path ()
