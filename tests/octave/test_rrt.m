% Octave tests of the kinodynamic planners: the paper examples, structural
% facts of the solutions, determinism, and the error identifier on bad input.
id = 'motionlab:invalidArgument';

% Example data: the paper's numbers.
e1 = ml_p004_example(1);
e2 = ml_p004_example(2);
assert(isequal(e1.start, [0.4 0.9 0 0]) && isequal(e1.goal, [5 0.5 0 0]));
assert(isequal(e2.start, [0.227 1.947 0 0]) && isequal(e2.goal, [0.57 0.17 0 0]));
assert(e1.h == 0.01 && e1.eps == 0.01 && isequal(e1.Kp, eye(2)));
assert(isequal(e2.Kp, 3 * eye(2)) && isequal(e2.Kd, 4 * eye(2)) && e2.dt == 2);
assert(strcmp(e1.robot.kind, 'point') && numel(e1.robot.polygons) == 8);
assert(strcmp(e2.robot.kind, 'two_link') && isequal(size(e2.robot.circles), [3 3]));
% The same robot struct as ml_two_link_dynamics builds.
arm = ml_two_link_dynamics(e2.robot.circles);
assert(isequal(arm, e2.robot));

% Example 1: the single PD input reaches the goal region by sliding along the teeth.
r = ml_level_expansion(e1.robot, e1.start, e1.goal, 'dt', e1.duration, 'max_levels', 1, ...
                       'Kp', e1.Kp, 'Kd', e1.Kd);
assert(strcmp(r.status, 'reached') && r.levels == 1 && r.n_nodes == 2);
assert(r.input_index(r.goal_node) == 1 && r.input_index(1) == 0);  % 1 = the PD input, 0 = the root
last = r.path(end, :);
assert(norm(last(1:2) - e1.goal(1:2)) <= e1.goal_tol && norm(last(3:4)) <= e1.goal_vel_tol);
assert(isequal(r.path(1, :), e1.start));
assert(max(r.path(:, 2)) > 1.3);                 % it climbs over the first tooth
% q+ = q + h v+ on every step; final input = applied + contact.
dq = diff(r.path(:, 1:2));
assert(max(max(abs(dq - e1.h * r.path(2:end, 3:4)))) < 1e-12);
assert(max(max(abs(r.inputs.final - r.inputs.applied - r.inputs.contact))) < 1e-15);
assert(size(r.inputs.applied, 1) == size(r.path, 1) - 1);

% Example 2: the paper's input set (goal pull + one torque per joint) and
% stuck rule; three levels, at most 27 nodes; tree structure.
assert(strcmp(e2.input_set, 'one_sign') && strcmp(e2.stuck_rule, 'reject') && isequal(e2.input_signs, [-1 -1]));
r2 = ml_level_expansion(e2.robot, e2.start, e2.goal, 'Kp', e2.Kp, 'Kd', e2.Kd, 'dt', e2.dt, ...
                        'input_signs', e2.input_signs);
assert(strcmp(r2.status, 'reached'));
assert(r2.levels == 3 && r2.n_nodes <= 27 && max(r2.input_index) <= 3);
r5 = ml_level_expansion(e2.robot, e2.start, e2.goal, 'Kp', e2.Kp, 'Kd', e2.Kd, 'input_set', 'both_signs', ...
                        'stuck_rule', 'truncate');
assert(r5.n_nodes > r2.n_nodes);
eo = ml_p004_example(2, 'open');
assert(isequal(eo.robot.circles, [0.155 1.412 0.197; 0.795 1.112 0.259; 1.249 1.225 0.181]));
assert(r2.parents(1) == 0 && all(r2.parents(2:end) >= 1));
assert(all(r2.depth(2:end) == r2.depth(r2.parents(2:end)) + 1));
assert(isequal(r2.path(r2.path_node_rows, :), r2.nodes(r2.path_nodes, :)));
assert(r2.path_nodes(end) == r2.goal_node);

% RRT: seeded runs are identical; Euler vs complementarity both run.
a = ml_kino_rrt(e2.robot, e2.start, e2.goal, 'Kp', e2.Kp, 'Kd', e2.Kd, 'lower', e2.lower, ...
                'upper', e2.upper, 'seed', 4, 'max_nodes', 60);
b = ml_kino_rrt(e2.robot, e2.start, e2.goal, 'Kp', e2.Kp, 'Kd', e2.Kd, 'lower', e2.lower, ...
                'upper', e2.upper, 'seed', 4, 'max_nodes', 60);
assert(isequal(a.nodes, b.nodes) && isequal(a.path, b.path));
assert(any(strcmp(a.status, {'reached', 'max_iterations'})) && a.n_nodes <= 60);
c = ml_kino_rrt(e2.robot, e2.start, e2.goal, 'propagation', 'euler', 'dt', 0.5, 'max_nodes', 20, ...
                'lower', e2.lower, 'upper', e2.upper);
assert(strcmp(c.propagation, 'euler') && max(max(abs(vertcat(c.segments{2:end}))) ) < 100);
m = ml_kino_rrt(e2.robot, e2.start, e2.goal, 'max_nodes', 3, 'dt', 0.1);
assert(strcmp(m.status, 'max_iterations') && m.n_nodes == 3 && m.goal_node == 0 && isempty(m.path));

% Bad input -> motionlab:invalidArgument naming the argument.
ml_assert_error(@() ml_kino_rrt(e2.robot, [0.78 0.3 0 0], e2.goal), id, 'start');
ml_assert_error(@() ml_kino_rrt(e2.robot, e2.start, e2.goal, 'input_set', 'all'), id, 'input_set');
ml_assert_error(@() ml_kino_rrt(e2.robot, e2.start, e2.goal, 'input_signs', [1 0]), id, 'input_signs');
ml_assert_error(@() ml_level_expansion(e2.robot, e2.start, e2.goal, 'stuck_rule', 'keep'), id, 'stuck_rule');
ml_assert_error(@() ml_p004_example(2, 'closed'), id, 'variant');
ml_assert_error(@() ml_kino_rrt(e2.robot, [NaN 0 0 0], e2.goal), id, 'start');
ml_assert_error(@() ml_kino_rrt(e2.robot, e2.start(1:3), e2.goal), id, 'start');
ml_assert_error(@() ml_kino_rrt(e2.robot, e2.start, e2.goal, 'dt', 0), id, 'dt');
ml_assert_error(@() ml_kino_rrt(e2.robot, e2.start, e2.goal, 'dt', -1), id, 'dt');
ml_assert_error(@() ml_kino_rrt(e2.robot, e2.start, e2.goal, 'propagation', 'rk4'), id, 'propagation');
ml_assert_error(@() ml_kino_rrt(e2.robot, e2.start, e2.goal, 'bogus', 1), id, 'bogus');
ml_assert_error(@() ml_level_expansion(e2.robot, e2.start, e2.goal, 'max_levels', 0), id, 'max_levels');
ml_assert_error(@() ml_level_expansion(struct('kind', 'tank'), e2.start, e2.goal), id, 'robot');
ml_assert_error(@() ml_level_expansion(42, e2.start, e2.goal), id, 'robot');
ml_assert_error(@() ml_p004_example(3), id, 'n');
disp('test_rrt: all assertions passed');
