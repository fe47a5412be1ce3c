function r = ml_kino_rrt(robot, start, goal, varargin)
% ML_KINO_RRT  Kinodynamic RRT (basic or complementarity) between two states.
%   r = ml_kino_rrt(robot, start, goal)
%   r = ml_kino_rrt(robot, start, goal, 'propagation', 'complementarity', 'dt', 2, ...
%                   'h', 0.01, 'eps', 0.01, 'u_max', 2, 'Kp', 1, 'Kd', 1, ...
%                   'goal_tol', 0.05, 'goal_vel_tol', 0.1, 'max_nodes', 1000, ...
%                   'max_iterations', 20*max_nodes, 'seed', 0, 'lower', lo, 'upper', hi, ...
%                   'weights', w, 'goal_bias', 0.05, 'random_input', true, ...
%                   'actuator_limit', lim, 'input_set', 'one_sign', ...
%                   'input_signs', [1 -1], 'stuck_rule', 'reject')
%   (the defaults of the named options; docs/options.md, table KinoRRT,
%   gives their ranges)
%
%   Builds the planner of Python's ml.KinoRRT and runs its plan() at once.
%   robot is a robot struct (from ml_point_robot, ml_two_link_dynamics
%   or ml_p004_example); start and goal are states [q v]. 'propagation' is
%   'complementarity' (default: every segment collision-free, stored input
%   P_app + W p) or 'euler' (the basic planner: segments that collide are
%   thrown away). The input set is the PD pull to the goal, the maximum
%   input u_max along each coordinate and one random input: 'input_set'
%   'one_sign' (the paper's set, default) gives each coordinate one input of
%   sign 'input_signs' (default: the sign of goal - start in it),
%   'both_signs' gives +-u_max. 'stuck_rule' 'reject' (default) throws away a
%   segment that got stuck, blocked or infeasible; 'truncate' keeps it up to
%   where it stopped if it moved. The result struct has fields
%     status          'reached' or 'max_iterations'
%     nodes           n x 2dof tree states (row 1 = start); parents (rows
%                     of nodes, 0 for the root), depth, input_index (1 = PD,
%                     then the coordinate inputs, last = random; 0 for the root),
%                     edge_u, edge_duration, edge_steps, segments (cell)
%     path, path_t    dense solution states every h and their times
%     inputs          struct applied / contact / final (impulses per step)
%     path_nodes, path_node_rows, goal_node (rows, 0 when no goal node),
%     n_nodes, levels, iterations, propagations, rejected
%   Indices count from 1 (Python's are 0-based: its input_index 0 is the PD
%   input, its root is -1; see docs/octave.md).
%
%   Example:
%     ex = ml_p004_example(2);
%     r = ml_kino_rrt(ex.robot, ex.start, ex.goal, 'Kp', ex.Kp, 'Kd', ex.Kd, ...
%                     'lower', ex.lower, 'upper', ex.upper, 'seed', 1);
%     disp(r.status); ml_plot_path(r.path(:, 1:2), 'rrt.png');
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_kino_rrt: not enough input arguments (%d given, 3 needed); usage: r = ml_kino_rrt(robot, start, goal)', nargin);
  end
  r = motionlab_mex('kino_rrt', robot, start, goal, varargin{:});
end

%!test
%! % free space: the tree's path runs from the start into the goal region, every h
%! robot = ml_point_robot({}, []);
%! r = ml_kino_rrt(robot, [0 0 0 0], [1 0 0 0], 'seed', 1, 'lower', -2 * ones(1, 4), 'upper', 2 * ones(1, 4));
%! assert (r.status, 'reached');
%! assert (r.path(1, :), [0 0 0 0]);
%! assert (norm (r.path(end, 1:2) - [1 0]) <= 0.05 + 1e-12);
%! assert (norm (r.path(end, 3:4)) <= 0.1 + 1e-12);
%! assert (diff (r.path_t), 0.01 * ones (rows (r.path) - 1, 1), 1e-9);
%! assert (r.nodes(1, :), [0 0 0 0]);
%! assert (r.parents(1), 0);
%! assert (all (r.parents(2:end) >= 1 & r.parents(2:end) < (2:r.n_nodes)'));
%!error id=motionlab:invalidArgument ml_kino_rrt (ml_point_robot ({}, []), [0 0 0 0], [1 0 0 0], 'max_nodes', 0)
%!error <^max_nodes:> ml_kino_rrt (ml_point_robot ({}, []), [0 0 0 0], [1 0 0 0], 'max_nodes', 0)
%!error <ml_kino_rrt: not enough input arguments> ml_kino_rrt ()
