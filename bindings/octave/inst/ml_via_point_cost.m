function c = ml_via_point_cost(m, start, goal, varargin)
% ML_VIA_POINT_COST  Via-point path cost of docs/models/p003.md (paper eq. 7, minimised).
%   c = ml_via_point_cost(m, start, goal)
%   c = ml_via_point_cost(m, start, goal, 'k', 6, 'r_o', 0.6, 'gamma', 1, ...
%                         'c_coll', 1000, 'inflate', 0.2)
%
%   A path is start, k via points, goal; a candidate is the row
%   x = [x1 y1 x2 y2 ... xk yk] inside [c.lower, c.upper] (the map's box).
%     cost = length + gamma * sum_j max(0, r_o - d_j) + c_coll * n_coll
%   with samples j every map cell along the path, d_j the clearance of the
%   raw map and n_coll the samples in blocked cells of the map inflated by
%   'inflate'. Returns a struct for ml_cost_evaluate and ml_cost_path.
%
%   Example:
%     occ = false(10); occ(1:8, 6) = true;
%     c = ml_via_point_cost(ml_grid_map(occ, 1), [1.5 1.5], [8.5 1.5], 'k', 1, 'r_o', 0, 'inflate', 0);
%     ml_cost_evaluate(c, [5.5 1.5])   % 1007: 7 m plus one sample in the wall
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_via_point_cost: not enough input arguments (%d given, 3 needed); usage: c = ml_via_point_cost(m, start, goal)', nargin);
  end
  c = motionlab_mex('via_point_cost', m, start, goal, varargin{:});
end

%!test
%! % the candidates' box is the map's; with r_o = 0 and no walls the cost is the length
%! c = ml_via_point_cost(ml_grid_map(false(20, 10), 0.5), [1 1], [4 9], 'k', 2, 'r_o', 0);
%! assert (c.lower, [0 0 0 0], 1e-12);
%! assert (c.upper, [5 10 5 10], 1e-12);
%! assert (ml_cost_evaluate (c, [1 5 4 5]), 4 + 3 + 4, 1e-9);
%!test
%! % crossing a wall adds at least one collision penalty c_coll
%! occ = false(10); occ(1:8, 6) = true;
%! m = ml_grid_map(occ, 1);
%! c = ml_via_point_cost(m, [1.5 1.5], [8.5 1.5], 'k', 1, 'r_o', 0, 'inflate', 0);
%! f = ml_cost_evaluate(c, [5.5 1.5]);
%! assert (f >= 7 + 1000);
%! assert (ml_cost_evaluate (c, [5.5 9.5]), hypot (4, 8) + hypot (3, 8), 1e-9);
%!error id=motionlab:invalidArgument ml_via_point_cost (ml_grid_map (false (4), 1), [1 1], [3 3], 'r_o', -1)
%!error <^r_o:> ml_via_point_cost (ml_grid_map (false (4), 1), [1 1], [3 3], 'r_o', -1)
%!error <ml_via_point_cost: not enough input arguments> ml_via_point_cost ()
