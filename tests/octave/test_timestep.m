% Robots and complementarity time stepping from Octave: the exact stop on
% a flat floor, the 2R mass matrix in closed form through a free step,
% blocked / stuck / infeasible_input, Euler collision rejection, bad input.
floor = [-50 -5; 50 -5; 50 0; -50 0];
robot = ml_point_robot({floor}, []);
assert(strcmp(robot.kind, 'point'));
r = ml_complementarity_step(robot, [0.3 0.015], [0.2 -1]);
assert(strcmp(r.status, 'ok'));
assert(r.contacts, 1);
assert(r.q(2), 0.01, 1e-14);        % lands on the safety distance
assert(r.v(2), -0.5, 1e-12);        % (eps - y) / h
assert(r.p, 0.5, 1e-12);            % v+ - v for unit mass
assert(r.Wp(:)', [0 0.5], 1e-12);

% Free step of the 2R arm with a constant torque: v+ = v + h M^-1 u with
% M(q2 = 0) = [alpha+2beta, delta+beta; delta+beta, delta] for uniform rods.
arm = ml_two_link_dynamics([]);
alpha = 1/12 + 1/12 + 0.25 + 1.25; beta = 0.5; delta = 1/12 + 0.25;
M = [alpha + 2*beta, delta + beta; delta + beta, delta];
r = ml_complementarity_step(arm, [0.3 0], [0 0], 'u', [1 -0.5]);
assert(r.v, 0.01 * (M \ [1; -0.5]), 1e-14);
assert(r.q, [0.3; 0] + 0.01 * r.v, 1e-15);

% Two walls 0.015 apart (< 2 eps): no solution, blocked.
gap = ml_point_robot({[-1 -1; 0 -1; 0 1; -1 1], [0.015 -1; 1 -1; 1 1; 0.015 1]}, []);
r = ml_complementarity_step(gap, [0.0075 0], [0 0.3]);
assert(strcmp(r.status, 'blocked'));
assert(strcmp(r.lcp_status, 'ray_termination'));

p = ml_propagate(robot, [0.5 0.01], [0 0], 'q_goal', [0.5 -2], 'duration', 1);
assert(strcmp(p.status, 'stuck'));
assert(p.steps, 2);
assert(p.stopped_early);

r = ml_complementarity_step(robot, [0 1], [0 0], 'u', [2.5 0], 'u_max', 2);
assert(strcmp(r.status, 'infeasible_input'));

p = ml_propagate(robot, [0 0.505], [0.1 -1], 'duration', 2, 'method', 'euler');
assert(strcmp(p.status, 'blocked'));
assert(p.collision);
assert(p.steps, 50);                % y = 0.505 - 0.01 k stays >= 0 up to k = 50
assert(size(p.q), [51 2]);

% The recorded impulses satisfy the equations of motion of the arm.
arm = ml_two_link_dynamics([1.2 0.9 0.3; -0.5 1.0 0.25; 0.4 -1.3 0.35]);
p = ml_propagate(arm, [0.2 0.3], [0 0], 'q_goal', [2.5 -0.5], 'Kp', 3*eye(2), 'Kd', 4*eye(2), 'duration', 3);
assert(max(abs(p.Wp(:))) > 0);
assert(p.min_clearance > 0);
for k = 1:p.steps
  q = p.q(k, :)'; v = p.v(k, :)'; v1 = p.v(k + 1, :)';
  c2 = cos(q(2)); s2 = sin(q(2));
  Mq = [alpha + 2*beta*c2, delta + beta*c2; delta + beta*c2, delta];
  C = [-beta*s2*v(2), -beta*s2*(v(1) + v(2)); beta*s2*v(1), 0];
  assert(Mq * (v1 - v), -0.01 * C * v + p.Wp(k, :)' + p.P_app(k, :)', 1e-12);
end

ml_assert_error(@() ml_point_robot({[0 0; 2 0; 1 0.5; 1 2]}, []), 'motionlab:invalidArgument', 'polygons{1}');
ml_assert_error(@() ml_point_robot({}, [0 0 -1]), 'motionlab:invalidArgument', 'circles');
ml_assert_error(@() ml_two_link_dynamics([], 'l1', -1), 'motionlab:invalidArgument', 'l1');
ml_assert_error(@() ml_complementarity_step(robot, [0 0 0], [0 0]), 'motionlab:invalidArgument', 'q');
ml_assert_error(@() ml_complementarity_step(robot, [0 0], [NaN 0]), 'motionlab:invalidArgument', 'v');
ml_assert_error(@() ml_complementarity_step(robot, [0 0], [0 0], 'h', 0), 'motionlab:invalidArgument', 'h');
ml_assert_error(@() ml_propagate(robot, [0 0], [0 0], 'duration', -1), 'motionlab:invalidArgument', 'duration');
ml_assert_error(@() ml_propagate(robot, [0 0], [0 0], 'method', 'rk4'), 'motionlab:invalidArgument', 'method');
ml_assert_error(@() ml_propagate(struct('a', 1), [0 0], [0 0]), 'motionlab:invalidArgument', 'robot');

% signed distance to a convex polygon: outside, inside (negative), on a corner
sq = [0 0; 1 0; 1 1; 0 1];
d = ml_point_polygon_distance([2 0.5], sq);
assert(abs(d.distance - 1) < 1e-12 && norm(d.normal(:)' - [1 0]) < 1e-12);
d = ml_point_polygon_distance([0.5 0.4], sq);
assert(abs(d.distance + 0.4) < 1e-12);
d = ml_point_polygon_distance([2 2], sq(end:-1:1, :));   % clockwise input is fine
assert(abs(d.distance - sqrt(2)) < 1e-12);
ml_assert_error(@() ml_point_polygon_distance([0 0], [0 0; 1 0]), 'motionlab:invalidArgument', 'vertices');
ml_assert_error(@() ml_point_polygon_distance([NaN 0], sq), 'motionlab:invalidArgument', 'p');

% A state inside an obstacle is invalid input, as in Python.
wall = ml_point_robot({[1 -5; 2 -5; 2 5; 1 5]}, []);
ml_assert_error(@() ml_complementarity_step(wall, [1.5 0], [0 0]), 'motionlab:invalidArgument', 'q');
ml_assert_error(@() ml_propagate(wall, [1.5 0], [0 0]), 'motionlab:invalidArgument', 'q0');
try, ml_propagate(wall, [1.5 0], [0 0]); catch e, assert(strncmp(e.message, 'q0: is in collision', 19)); end
p = ml_propagate(wall, [0.5 0], [0 0], 'duration', 0.05);   % a free start is fine
assert(isfield(p, 'status'));
