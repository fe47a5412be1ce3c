% Octave tests of the cuckoo optimisers and the GA: the motion coefficient
% of eq. 5-6, function-handle costs against the built-in ones, bounds, the
% evaluation counts, and errors with their identifiers.
1;
function c = box_cost(X, lo, hi)
  % a cost that refuses any candidate outside the box [lo, hi]
  if any(any(X < lo(:) | X > hi(:)))
    error('box_cost: candidate outside the box');
  end
  c = -sum(X, 1);
end

id = 'motionlab:invalidArgument';

% eq. 6: b = 1, U = 0.5 -> 0.5 inside, 4 outside; b = 2 -> 0.75^2, 0.75^-3
assert(ml_emcoa_motion_coefficient(0.5, 1, true), 0.5, 1e-15);
assert(ml_emcoa_motion_coefficient(0.5, 1, false), 4, 1e-15);
assert(ml_emcoa_motion_coefficient(0.5, 2, true), 0.5625, 1e-15);
assert(ml_emcoa_motion_coefficient(0.5, 2, false), 64 / 27, 1e-14);
assert(ml_emcoa_motion_coefficient(1, 1, false), 10, 0);
assert(ml_emcoa_motion_coefficient(0.9, 1, false, 1e3), 100, 1e-9);
ml_assert_error(@() ml_emcoa_motion_coefficient(2, 1, true), id, 'U');
ml_assert_error(@() ml_emcoa_motion_coefficient(0.5, 0, true), id, 'b');

lo = -5 * ones(1, 4);
hi = 5 * ones(1, 4);
fns = {@ml_coa, @ml_mcoa, @ml_emcoa};
for k = 1:3
  f = fns{k};
  % a handle (candidates in columns) gives the same numbers as the built-in
  % sphere: both sum the squares in the same order
  a = f(@(X) sum(X .^ 2, 1), lo, hi, 'seed', 5, 'max_iterations', 30);
  b = f('sphere', lo, hi, 'seed', 5, 'max_iterations', 30);
  assert(a.best_cost, b.best_cost, 0);
  assert(isequal(a.history, b.history));
  assert(a.evaluations == b.evaluations);
  assert(abs(sum(a.best .^ 2) - a.best_cost) < 1e-12);
  assert(all(diff(a.history) <= 0));
  assert(numel(a.history) == a.iterations + 1);
  assert(numel(a.mc_history) == a.iterations);
  assert(any(strcmp(a.status, {'completed', 'converged', 'target_reached'})));
  c = f('sphere', lo, hi, 'seed', 6, 'max_iterations', 30);
  assert(!isequal(c.history, b.history));
  % bounds: the cost errors on any candidate outside the box
  blo = [1 -2 0];
  bhi = [2 -1 0.25];
  r = f(@(X) box_cost(X, blo, bhi), blo, bhi, 'max_iterations', 20);
  assert(r.best_cost, -sum(bhi), 0.05);
  % evaluation count with exactly 2 eggs per cuckoo: 14 + 55 + 83*(it - 1)
  r = f('rastrigin', lo, hi, 'min_eggs', 2, 'max_eggs', 2, 'variance_tol', 0, 'max_iterations', 9);
  assert(r.evaluations == 14 + 55 + 83 * 8);
end
m = ml_mcoa('sphere', lo, hi, 'max_iterations', 3, 'variance_tol', 0);
assert(m.mc_history(:)', [0.8 0.8 0.8]);
c = ml_coa('sphere', lo, hi, 'max_iterations', 3, 'variance_tol', 0, 'motion_coefficient', 1.5);
assert(c.mc_history(:)', [1.5 1.5 1.5]);
% 10-D sphere, the thresholds of the C++ tests, 10 seeds
for k = 1:3
  ok = 0;
  for s = 0:9
    ok = ok + (fns{k}('sphere', -5.12 * ones(1, 10), 5.12 * ones(1, 10), 'seed', s).best_cost < 0.15);
  end
  assert(ok >= 9);
end

% GA: evaluation count, elitism, handle vs built-in
g = ml_ga('sphere', lo, hi, 'generations', 40, 'seed', 2);
assert(g.evaluations == 30 + 40 * 29);
assert(numel(g.history) == 41 && all(diff(g.history) <= 0));
h = ml_ga(@(X) sum(X .^ 2, 1), lo, hi, 'generations', 40, 'seed', 2);
assert(isequal(h.history, g.history));
assert(strcmp(g.status, 'completed'));
t = ml_ga('sphere', lo, hi, 'generations', 500, 'target_cost', 1);
assert(strcmp(t.status, 'target_reached') && t.best_cost <= 1 && t.generations < 500);

% errors
ml_assert_error(@() ml_emcoa('sphere', [0 1], [1 0]), id, 'lower');
ml_assert_error(@() ml_emcoa('sphere', [0 NaN], [1 1]), id, 'lower');
ml_assert_error(@() ml_emcoa('sphere', [0 0], [1 1 1]), id, 'upper');
ml_assert_error(@() ml_emcoa('sphere', [0 0], [1 1], 'population', 1), id, 'population');
ml_assert_error(@() ml_emcoa('sphere', [0 0], [1 1], 'motion_coefficient', 1), id, 'motion_coefficient');
ml_assert_error(@() ml_coa('sphere', [0 0], [1 1], 'sigma', 0.1), id, 'sigma');
ml_assert_error(@() ml_mcoa('sphere', [0 0], [1 1], 'b', 1), id, 'b');
ml_assert_error(@() ml_mcoa('sphere', [0 0], [1 1], 'seed', -1), id, 'seed');
ml_assert_error(@() ml_mcoa('cube', [0 0], [1 1]), id, 'cost');
ml_assert_error(@() ml_mcoa(42, [0 0], [1 1]), id, 'cost');
ml_assert_error(@() ml_mcoa(@(X) [1 2 3], [0 0], [1 1]), id, 'cost');
ml_assert_error(@() ml_mcoa(@(X) NaN(1, columns(X)), [0 0], [1 1]), id, 'cost');
ml_assert_error(@() ml_ga('sphere', [0 0], [1 1], 'crossover', 'two_point'), id, 'crossover');
ml_assert_error(@() ml_ga('sphere', [0 0], [1 1], 'elites', 30), id, 'elites');
ml_assert_error(@() ml_ga('sphere', [0 0], [1 1], 'popsize', 3), id, 'popsize');
% an error inside the handle comes back with its own message
ml_assert_error(@() ml_emcoa(@(X) error('my cost failed'), [0 0], [1 1]), 'motionlab:runtimeError', 'my cost failed');

% immigration: the direct form (default) and eq. 3 give different runs from
% one seed; both stay within the bounds; a bad form names the option.
a = ml_emcoa('sphere', -2 * ones(1, 4), 3 * ones(1, 4), 'seed', 4, 'max_iterations', 20);
d = ml_emcoa('sphere', -2 * ones(1, 4), 3 * ones(1, 4), 'seed', 4, 'max_iterations', 20, 'immigration', 'direct');
e = ml_emcoa('sphere', -2 * ones(1, 4), 3 * ones(1, 4), 'seed', 4, 'max_iterations', 20, 'immigration', 'eq3');
assert(isequal(a.history, d.history) && ~isequal(a.history, e.history));
assert(all(d.best >= -2 & d.best <= 3) && all(a.best >= -2 & a.best <= 3));
ml_assert_error(@() ml_mcoa('sphere', [0 0], [1 1], 'immigration', 'paper'), id, 'immigration');
