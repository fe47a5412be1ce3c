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
  c = motionlab_mex('via_point_cost', m, start, goal, varargin{:});
end
