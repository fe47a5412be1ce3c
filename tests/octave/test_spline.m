% Octave tests of the cubic-spline wrappers: closed forms, Octave's own
% spline/ppval as a second method, and error identifiers for bad input.
1;

function check(cond, msg)
  if ~cond
    error('test_spline: %s', msg);
  end
end

% ---- two cubics: paper fig. 3 by hand (ts = 1): via velocity 0.9, peak speed 0.96
c = ml_two_cubic(0, 0, 0.5, 1.2, 0, 1);
check(abs(c.via_velocity - 0.9) < 1e-12, 'via velocity');
check(abs(c.max_velocity - 0.96) < 1e-12, 'max velocity');
check(isequal(size(c.coeffs), [2 4]), 'coeffs shape');
p1 = fliplr(c.coeffs(1, :)); p2 = fliplr(c.coeffs(2, :));
check(abs(polyval(p1, 0)) < 1e-12 && abs(polyval(p1, 1) - 0.5) < 1e-12, 'piece 1 nodes');
check(abs(polyval(p2, 1) - 0.5) < 1e-12 && abs(polyval(p2, 2) - 1.2) < 1e-12, 'piece 2 nodes');
check(abs(polyval(polyder(p1), 0)) < 1e-12 && abs(polyval(polyder(p2), 2)) < 1e-12, 'end velocities');
check(abs(polyval(polyder(polyder(p1)), 1) - polyval(polyder(polyder(p2)), 1)) < 1e-12, 'C2');
% The via velocity of a C2 pair with equal h: (3 (p2 - p0)/h - v0 - v2)/4.
c2 = ml_two_cubic(0.3, -0.4, 1.1, -0.2, 0.7, 0.8, 1.5);
check(abs(c2.via_velocity - (3 * (-0.2 - 0.3) / 0.8 + 0.4 - 0.7) / 4) < 1e-11, 'via closed form');
tt = linspace(1.5, 3.1, 9);
q = ml_spline_eval(c2, tt);
check(isequal(size(q), [9 1]), 'eval shape');
qa = polyval(fliplr(c2.coeffs(1, :)), tt) .* (tt < 2.3) + polyval(fliplr(c2.coeffs(2, :)), tt) .* (tt >= 2.3);
check(max(abs(q' - qa)) < 1e-10, 'pp form agrees with absolute coefficients');
check(max(abs(ppval(c2, tt) - q')) < 1e-12, 'ppval compatible');

% ---- minimum node spacing
check(abs(ml_min_node_spacing(0, 0, 0.5, 1.2, 0, 1.0) - 0.96) < 1e-12, 'ts_min fig 3');
check(abs(ml_min_node_spacing(0, 0, 0.5, 1.2, 0, 2.0) - 0.48) < 1e-12, 'ts_min scales as 1/v_max');
ts = ml_min_node_spacing(0.1, 0.4, 0.9, -0.4, -0.3, 1.0);
check(abs(ml_two_cubic(0.1, 0.4, 0.9, -0.4, -0.3, ts).max_velocity - 1.0) < 1e-9, 'ts_min tight');
check(ml_two_cubic(0.1, 0.4, 0.9, -0.4, -0.3, 0.99 * ts).max_velocity > 1.0, 'ts_min minimal');

% ---- N-node spline against Octave's complete (clamped) spline
t = [0 0.4 1.1 1.5 2.6 3.0];
Q = [0 1; 0.5 0.2; 1.4 -0.3; 0.9 0.8; 0.2 1.5; 0.7 0.1];
vs = [0.3 -1.0]; ve = [-0.2 0.5];
s = ml_cubic_spline(t, Q, vs, ve);
check(s.dim == 2 && s.pieces == 5 && s.n_joints == 2, 'spline struct');
te = linspace(-0.5, 3.5, 81);
y = ml_spline_eval(s, te);
for j = 1:2
  ref = spline(t, [vs(j) Q(:, j)' ve(j)]);
  check(max(abs(y(:, j) - ppval(ref, te)')) < 1e-10, 'agrees with Octave spline');
end
check(max(max(abs(ml_spline_eval(s, t) - Q))) < 1e-12, 'interpolates');
check(max(abs(ml_spline_eval(s, 0, 1) - vs)) < 1e-12, 'clamped start');
check(max(abs(ml_spline_eval(s, 3, 1) - ve)) < 1e-12, 'clamped end');
check(max(max(abs(ppval(s, te)' - y))) < 1e-12, 'ppval on the spline struct');
% A cubic reproduces itself, derivatives included.
pc = [0.25 0.7 -1.0 0.5];
sc = ml_cubic_spline(t, polyval(pc, t), polyval(polyder(pc), 0), polyval(polyder(pc), 3));
dp = pc;
for k = 0:3
  check(max(abs(ml_spline_eval(sc, te, k) - polyval(dp, te)')) < 1e-9, sprintf('derivative %d', k));
  dp = polyder(dp);
end
% Row-vector nodes for one joint.
s1 = ml_cubic_spline([0 1 2], [0 0.5 1.2]);
check(abs(ml_spline_eval(s1, 1, 1) - 0.9) < 1e-12, 'single joint via velocity');

% ---- time-optimal: one rest-to-rest segment has h = max(1.5D/v, sqrt(6D/a), cbrt(12D/j))
r = ml_time_optimal_spline([0; 2], 1, 100, 1000);
check(abs(r.total_time - 3.0) < 1e-9, 'single segment closed form');
check(ischar(r.status), 'status is a string');
Qo = [0 0; 0.2 1.0; 0.3 1.8; 1.5 2.0; 1.6 1.0; 2.5 0];
vm = [1.0 1.5]; am = [2.0 3.0]; jm = [10 12];
r = ml_time_optimal_spline(Qo, vm, am, jm);
check(any(strcmp(r.status, {'success', 'ftol_reached', 'xtol_reached'})), ['status ' r.status]);
check(all(r.max_velocity <= vm * (1 + 1e-9)) && all(r.max_acceleration <= am * (1 + 1e-9)) ...
      && all(r.max_jerk <= jm * (1 + 1e-9)), 'feasible');
check(max([r.max_velocity ./ vm, r.max_acceleration ./ am, r.max_jerk ./ jm]) > 1 - 1e-6, 'tight');
check(abs(sum(r.durations) - r.total_time) < 1e-12, 'durations sum');
tv = linspace(0, r.total_time, 5001);
check(all(max(abs(ml_spline_eval(r.spline, tv, 1))) <= vm * (1 + 1e-9)), 'sampled velocity');
r2 = ml_time_optimal_spline(Qo, 1, 2, 10, 'v_start', [0.2 0.1], 'v_end', [0 -0.3]);
check(max(abs(ml_spline_eval(r2.spline, 0, 1) - [0.2 0.1])) < 1e-12, 'option v_start');
check(max(abs(ml_spline_eval(r2.spline, r2.total_time, 1) - [0 -0.3])) < 1e-12, 'option v_end');

% ---- bad input
id = 'motionlab:invalidArgument';
ml_assert_error(@() ml_two_cubic(0, 0, 1, 2, 0, 0), id, 'ts');
ml_assert_error(@() ml_two_cubic(NaN, 0, 1, 2, 0, 1), id, 'p0');
ml_assert_error(@() ml_two_cubic(0, 0, [1 2], 2, 0, 1), id, 'p1');
ml_assert_error(@() ml_min_node_spacing(0, 1.5, 1, 2, 0, 1), id, 'v0');
ml_assert_error(@() ml_min_node_spacing(0, 0, 1, 2, 0, -1), id, 'v_max');
ml_assert_error(@() ml_cubic_spline([0 1 1], [0 1 2]), id, 't_nodes');
ml_assert_error(@() ml_cubic_spline(0, 1), id, 't_nodes');
ml_assert_error(@() ml_cubic_spline([0 1 2], ones(4, 2)), id, 'Q_nodes');
ml_assert_error(@() ml_cubic_spline([0 1 2], [0 NaN 1]), id, 'Q_nodes');
ml_assert_error(@() ml_cubic_spline([0 1 2], ones(3, 2), [0 0 0]), id, 'v_start');
ml_assert_error(@() ml_spline_eval(s, 0.5, 4), id, 'derivative');
ml_assert_error(@() ml_spline_eval(s, [0 NaN]), id, 't');
ml_assert_error(@() ml_spline_eval(42, 0.5), id, 's');
ml_assert_error(@() ml_spline_eval(struct('breaks', [0 1]), 0.5), id, 's');
ml_assert_error(@() ml_time_optimal_spline(Qo, 0, 1, 1), id, 'v_max');
ml_assert_error(@() ml_time_optimal_spline(Qo, [1 1 1], 1, 1), id, 'v_max');
ml_assert_error(@() ml_time_optimal_spline(5, 1, 1, 1), id, 'Q_nodes');
ml_assert_error(@() ml_time_optimal_spline(zeros(3, 2), 1, 1, 1), id, 'Q_nodes');
ml_assert_error(@() ml_time_optimal_spline(Qo, 1, 1, 1, 'v_start', [2 0]), id, 'v_start');
ml_assert_error(@() ml_time_optimal_spline(Qo, 1, 1, 1, 'speed', 1), id, 'speed');
