function r = ml_astar(m, start, goal, varargin)
% ML_ASTAR  8-connected A* on an occupancy grid map.
%   r = ml_astar(m, start, goal)
%   r = ml_astar(m, start, goal, 'inflate', 0.2)
%   r = ml_astar(m, start, goal, 'inflate', 0.2, 'variant', 'length', 'r_o', 0.6, 'gamma', 1)
%   (the options' defaults; docs/options.md, table astar, lists them with their ranges)
%
%   start, goal  1x2 world points; their cells must be free (on the map
%                inflated by 'inflate' metres when given).
%   Moves cost 1 or sqrt(2) cells; a diagonal move needs both cells beside
%   it free (no corner cutting); Euclidean heuristic; binary heap; ties go
%   to the larger cost-so-far, then the smaller cell index.
%   'variant'  'length' (default, the textbook A*: moves cost their length)
%              or 'costmap' (the paper's global planner: each move also pays
%              gamma * max(0, r_o - d), d the clearance of the entered cell on
%              m before inflation, the clearance term of ml_via_point_cost).
%   'r_o'      safety radius in metres (>= 0); 'gamma' its
%              weight (>= 0). Unknown variants and negative
%              values are motionlab:invalidArgument errors naming the option.
%   Returns a struct: status ('reached' or 'no_path'), path (k x 2 cell
%   centres), cells (k x 2, 1-based [row col]), length (metres), clearance
%   (sum of max(0, r_o - d) over the entered cells), cost (length +
%   gamma * clearance), expanded.
%
%   Example:
%     m = ml_grid_map(false(5), 1);
%     r = ml_astar(m, [0.5 0.5], [4.5 2.5]);
%     r.length   % 2*sqrt(2) + 2
%     c = ml_astar(m, [0.5 0.5], [4.5 2.5], 'variant', 'costmap');
%     c.cost >= c.length   % the clearance term is never negative
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_astar: not enough input arguments (%d given, 3 needed); usage: r = ml_astar(m, start, goal)', nargin);
  end
  r = motionlab_mex('astar', m, start, goal, varargin{:});
end

%!test
%! % an empty 5 x 5 map: 2 diagonal and 2 straight moves, 2 sqrt(2) + 2
%! m = ml_grid_map(false(5), 1);
%! r = ml_astar(m, [0.5 0.5], [4.5 2.5]);
%! assert (r.status, 'reached');
%! assert (r.length, 2*sqrt(2) + 2, 1e-12);
%! assert (r.path([1 end], :), [0.5 0.5; 4.5 2.5]);
%! c = ml_astar(m, [0.5 0.5], [4.5 2.5], 'variant', 'costmap');
%! assert (c.cost, c.length + c.clearance, 1e-12);
%!test
%! % a wall across the map: no path
%! occ = false(5); occ(:, 3) = true;
%! r = ml_astar(ml_grid_map(occ, 1), [0.5 0.5], [4.5 0.5]);
%! assert (r.status, 'no_path');
%!error id=motionlab:invalidArgument ml_astar (ml_grid_map (logical ([1 0]), 1), [0.5 0.5], [1.5 0.5])
%!error <^start:> ml_astar (ml_grid_map (logical ([1 0]), 1), [0.5 0.5], [1.5 0.5])
%!error <ml_astar: not enough input arguments> ml_astar ()
