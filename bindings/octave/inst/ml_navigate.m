function r = ml_navigate(world_map, known_map, start, goal, varargin)
% ML_NAVIGATE  Drive the mobile robot through a partially known map, replanning on what the LiDAR sees.
%   r = ml_navigate(world_map, known_map, start, goal)
%   r = ml_navigate(world_map, known_map, start, goal, 'planner', 'emcoa', 'seed', 0, ...)
%   world_map: the truth (grid-map struct); known_map: the robot's prior map
%   (same size). Options: 'planner' ('astar' default, 'astar_length', 'ga',
%   'coa', 'mcoa', 'emcoa'), 'lidar' (struct from ml_lidar) and the navigate
%   table of docs/options.md (names, defaults, ranges): 'seed' 0,
%   'robot_radius' 0.2, 'body_radius' 0.15, 'v_max' 0.3, 'a_max' 0.5,
%   'dt' 0.05, 'goal_tol' 0.1, 'max_time' 300 and 'max_replans' 50;
%   Returns a struct: status ('reached', 'no_path', 'collision' or
%   'max_iterations'), trajectory (rows t, x, y, heading), time, length,
%   replans, log (struct array: time, pose, reason 'initial'/'blocked',
%   success, path, cpu_time, new_cells), collided, planning_time and known
%   (the robot's map at the end).
%
%   Example:
%     w = ml_grid_map(false(40, 100), 0.05);
%     r = ml_navigate(w, w, [0.5 1], [4.5 1]);
%     r.status, r.length     % 'reached', about 4 (A* runs along cell centres)
%
%   See also ml_lidar, ml_follow_path, ml_astar.
  if nargin < 4  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_navigate: not enough input arguments (%d given, 4 needed); usage: r = ml_navigate(world_map, known_map, start, goal)', nargin);
  end
  r = motionlab_mex('navigate', world_map, known_map, start, goal, varargin{:});
end

%!test
%! % a known empty map: one plan, straight to the goal 4 m away
%! w = ml_grid_map(false(40, 100), 0.05);
%! r = ml_navigate(w, w, [0.5 1], [4.5 1]);
%! assert (r.status, 'reached');
%! assert (abs (r.length - 4) < 0.1);
%! assert (r.replans, 0);
%! assert (norm (r.trajectory(end, 2:3) - [4.5 1]) <= 0.1 + 1e-9);
%!error id=motionlab:invalidArgument ml_navigate (ml_grid_map (false (40, 100), 0.05), ml_grid_map (false (40, 100), 0.05), [0.5 1], [4.5 1], 'planner', 'dijkstra')
%!error <^planner:> ml_navigate (ml_grid_map (false (40, 100), 0.05), ml_grid_map (false (40, 100), 0.05), [0.5 1], [4.5 1], 'planner', 'dijkstra')
%!error <ml_navigate: not enough input arguments> ml_navigate ()
