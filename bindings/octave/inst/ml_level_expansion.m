function r = ml_level_expansion(robot, start, goal, varargin)
% ML_LEVEL_EXPANSION  Level expansion (the paper's example-2 planner).
%   r = ml_level_expansion(robot, start, goal)
%   r = ml_level_expansion(robot, start, goal, 'dt', 2, 'h', 0.01, 'eps', 0.01, ...
%                          'u_max', 2, 'Kp', 1, 'Kd', 1, 'goal_tol', 0.05, ...
%                          'goal_vel_tol', 0.1, 'max_levels', 6, 'max_nodes', 5000, ...
%                          'propagation', 'complementarity', 'actuator_limit', lim, ...
%                          'input_set', 'one_sign', 'input_signs', [1 -1], 'stuck_rule', 'reject')
%   (the defaults; docs/options.md, table level_expansion, gives the ranges)
%
%   From the start, applies every input of the set (the PD pull to the goal
%   and the coordinate inputs, as in ml_kino_rrt) for dt seconds to every
%   node of the last level, until a segment enters the goal region. With
%   'stuck_rule' 'reject' (default) an input whose propagation gets stuck
%   (state unchanged over two steps), blocked or infeasible is rejected. status is 'reached',
%   'max_iterations' (level or node budget spent) or 'no_path'; levels is
%   the depth of the goal node. Other fields as in ml_kino_rrt (indices
%   count from 1: parents, input_index, path_nodes, goal_node).
%
%   Example:
%     ex = ml_p004_example(2);
%     r = ml_level_expansion(ex.robot, ex.start, ex.goal, 'Kp', ex.Kp, 'Kd', ex.Kd, ...
%                            'input_signs', ex.input_signs);
%     printf('%s in %d levels, %d nodes\n', r.status, r.levels, r.n_nodes);
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_level_expansion: not enough input arguments (%d given, 3 needed); usage: r = ml_level_expansion(robot, start, goal)', nargin);
  end
  r = motionlab_mex('level_expansion', robot, start, goal, varargin{:});
end

%!test
%! % free space: the PD pull alone reaches the goal region at some level
%! robot = ml_point_robot({}, []);
%! r = ml_level_expansion(robot, [0 0 0 0], [1 0 0 0]);
%! assert (r.status, 'reached');
%! assert (r.path(1, :), [0 0 0 0]);
%! assert (norm (r.path(end, 1:2) - [1 0]) <= 0.05 + 1e-12);
%!test
%! % example 1, one level: the pulled point slides along the teeth and never enters one
%! ex = ml_p004_example(1);
%! r = ml_level_expansion(ex.robot, ex.start, ex.goal, 'dt', ex.duration, 'max_levels', 1);
%! assert (r.status, 'reached');
%! for i = 1:10:rows (r.path)
%!   for k = 1:numel (ex.robot.polygons)
%!     assert (ml_point_polygon_distance (r.path(i, 1:2), ex.robot.polygons{k}).distance > -1e-9);
%!   end
%! end
%!error id=motionlab:invalidArgument ml_level_expansion (ml_point_robot ({}, []), [0 0 0 0], [1 0 0])
%!error <^goal:> ml_level_expansion (ml_point_robot ({}, []), [0 0 0 0], [1 0 0])
%!error <ml_level_expansion: not enough input arguments> ml_level_expansion ()
