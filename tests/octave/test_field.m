% Octave tests of the potential-field wrappers: closed forms, layouts, the
% planner statuses, and the error identifier on bad input.
id = 'motionlab:invalidArgument';
obs = [30 10; 30 50; 50 10];
f = ml_potential_field([100 100], obs, 'zeta', 1, 'd', 20, 'eta', 2e4, 'rho0', 15);
assert(isstruct(f));
assert(isequal(f.goal, [100 100]));
assert(isequal(f.obstacles, obs));
assert(f.zeta == 1 && f.d == 20 && f.eta == 2e4 && f.rho0 == 15);

% Attractive closed forms: bowl (rho_f = 5) and cone (rho_f = 30).
U = ml_field_potential(f, [103 104; 118 124]);
assert(isequal(size(U), [2 1]));
assert(abs(U(1) - 12.5) < 1e-12);
assert(abs(U(2) - 400) < 1e-12);
F = ml_field_force(f, [103 104; 118 124]);
assert(isequal(size(F), [2 2]));
assert(norm(F(1, :) - [-3 -4]) < 1e-12);
assert(norm(F(2, :) - [-12 -16]) < 1e-12);

% Repulsive closed form: point obstacle, rho = 5.
g = ml_potential_field([500 500], [0 0]);
Ur = ml_field_potential(g, [3 4], 'part', 'repulsive');
assert(abs(Ur - 1e4 * 4 / 225) < 1e-9);
Fr = ml_field_force(g, [3 4], 'part', 'repulsive');
assert(norm(Fr - 2e4 * (2 / 15) / 25 * [0.6 0.8]) < 1e-9);
Ua = ml_field_potential(g, [3 4], 'part', 'attractive');
assert(abs(ml_field_potential(g, [3 4]) - (Ua + Ur)) < 1e-9);
assert(ml_field_potential(g, [0 16], 'part', 'repulsive') == 0);

% Inside an obstacle: U = Inf, force finite.
c = ml_potential_field([100 100], [0 0 5]);
assert(isinf(ml_field_potential(c, [1 1])));
assert(all(isfinite(ml_field_force(c, [1 1]))));

% Grid layout: rows follow ys, columns xs, same as pointwise.
xs = linspace(-10, 110, 13);
ys = linspace(-10, 110, 7);
[Ug, Fx, Fy] = ml_field_grid(f, xs, ys);
assert(isequal(size(Ug), [7 13]) && isequal(size(Fx), [7 13]) && isequal(size(Fy), [7 13]));
[X, Y] = meshgrid(xs, ys);
Up = ml_field_potential(f, [X(:) Y(:)]);
Fp = ml_field_force(f, [X(:) Y(:)]);
assert(isequal(Ug(:), Up));
assert(isequal(Fx(:), Fp(:, 1)) && isequal(Fy(:), Fp(:, 2)));

% Planner: paper scenario reaches the goal with unit steps.
p = ml_plan_gradient(f, [0 0], 'step', 1, 'goal_tol', 1);
assert(strcmp(p.status, 'reached'));
assert(p.final_distance < 1);
assert(isequal(size(p.path), [p.iterations + 1, 2]));
assert(max(abs(sqrt(sum(diff(p.path) .^ 2, 2)) - 1)) < 1e-12);
assert(isequal(p.path(1, :), [0 0]));
assert(isempty(p.walk_segments));

% Trap on the diagonal, escape by random walk, tiny max_iter.
t = ml_potential_field([100 100], [50 50]);
q = ml_plan_gradient(t, [0 0]);
assert(any(strcmp(q.status, {'local_minimum', 'oscillation'})));
reached = 0;
for s = 0:9
  e = ml_plan_gradient(t, [0 0], 'escape', true, 'seed', s);
  reached = reached + strcmp(e.status, 'reached');
  assert(e.escapes >= 1 && size(e.walk_segments, 2) == 2);
  seg = e.path(e.walk_segments(1, 1):e.walk_segments(1, 2), :);
  assert(max(abs(sqrt(sum(diff(seg) .^ 2, 2)) - 1)) < 1e-12);
end
assert(reached >= 8);
a = ml_plan_gradient(t, [0 0], 'escape', true, 'seed', 7);
b = ml_plan_gradient(t, [0 0], 'escape', true, 'seed', 7);
assert(isequal(a.path, b.path));
m = ml_plan_gradient(f, [0 0], 'max_iterations', 4);
assert(strcmp(m.status, 'max_iterations') && m.iterations == 4);

% Empty obstacle list.
n = ml_potential_field([0 0], []);
assert(ml_field_potential(n, [3 4], 'part', 'repulsive') == 0);

% Bad input -> motionlab:invalidArgument naming the argument.
ml_assert_error(@() ml_potential_field([NaN 0], obs), id, 'goal');
ml_assert_error(@() ml_potential_field([30 10], obs), id, 'goal');
ml_assert_error(@() ml_potential_field([1 2 3], obs), id, 'goal');
ml_assert_error(@() ml_potential_field([0 0], obs, 'zeta', 0), id, 'zeta');
ml_assert_error(@() ml_potential_field([0 0], obs, 'd', -1), id, 'd');
ml_assert_error(@() ml_potential_field([0 0], obs, 'eta', 0), id, 'eta');
ml_assert_error(@() ml_potential_field([0 0], obs, 'rho0', Inf), id, 'rho0');
ml_assert_error(@() ml_potential_field([0 0], obs, 'gain', 1), id, 'gain');
ml_assert_error(@() ml_potential_field([0 0], [1 2 3 4]), id, 'obstacles');
ml_assert_error(@() ml_potential_field([0 0], [10 10 -1]), id, 'obstacles');
ml_assert_error(@() ml_potential_field([0 0], [10 NaN]), id, 'obstacles');
ml_assert_error(@() ml_field_potential(42, [1 2]), id, 'f');
ml_assert_error(@() ml_field_potential(f, [1 2 3]), id, 'P');
ml_assert_error(@() ml_field_force(f, [NaN 2]), id, 'P');
ml_assert_error(@() ml_field_force(f, [1 2], 'part', 'both'), id, 'part');
ml_assert_error(@() ml_field_grid(f, [], [1 2]), id, 'xs');
ml_assert_error(@() ml_field_grid(f, [1 2], [1 NaN]), id, 'ys');
ml_assert_error(@() ml_plan_gradient(f, [30 10]), id, 'start');
ml_assert_error(@() ml_plan_gradient(f, [NaN 0]), id, 'start');
ml_assert_error(@() ml_plan_gradient(f, [0 0], 'step', 0), id, 'step');
ml_assert_error(@() ml_plan_gradient(f, [0 0], 'goal_tol', -1), id, 'goal_tol');
ml_assert_error(@() ml_plan_gradient(f, [0 0], 'max_iterations', 2.5), id, 'max_iterations');
ml_assert_error(@() ml_plan_gradient(f, [0 0], 'seed', -1), id, 'seed');
ml_assert_error(@() ml_plan_gradient(f, [0 0], 'n_walk', 0), id, 'n_walk');
bad = f;
bad.rho0 = -1;
ml_assert_error(@() ml_plan_gradient(bad, [0 0]), id, 'rho0');
