% Octave tests of the fuzzy-GA two-arm planner wrappers.
% Good input against closed forms; bad input against the error identifier.

% The case table: radians, the paper cell (B mirrored at x_B = 3.6).
c = ml_p000_case('3dof', 'static', 'I');
assert(abs(c.start_a(1) - pi / 2) < 1e-15);
assert(isequal(c.goal_a, [0 -2]));
assert(strcmp(c.mode, 'static'));
assert(c.paper.segments == 63);
% B's zero pose ends at its table goal (1.5, 0) = x_B - 3 * 0.7.
P = ml_arm_fk(c.cell.arm_b, [0 0 0]);
assert(norm(P(end, :) - [1.5 0]) < 1e-12);

% Plan one 3-dof case: reached, goal within goal_tol, never below r = 0.1.
r = ml_plan_fugatp(c.cell, c, 'seed', 1);
assert(strcmp(r.status, 'reached'));
k = r.segments;
assert(isequal(size(r.q_a), [k + 1, 3]));
P = ml_arm_fk(c.cell.arm_a, r.q_a(end, :));
assert(norm(P(end, :) - c.goal_a) < 0.01);
assert(min(r.min_distance) > 0.1);
% q_{k+1} = q_k + dq_k, and B stays frozen.
assert(max(max(abs(diff(r.q_a) - r.dq_a))) < 1e-12);
assert(all(r.q_b(:) == 0));
% Trajectory: times k dt, positions = the recorded poses.
r2 = ml_plan_fugatp(c.cell, c, 'seed', 1, 'dt', 0.1);
assert(abs(r2.trajectory.times(end) - 0.1 * k) < 1e-12);
assert(isequal(r2.trajectory.q(:, 1:3), r.q_a));

% With eq. 4 alone (no units, no obstacle term, no detour) case II collides
% (the straight path crosses B's tip).
c2 = ml_p000_case('3dof', 'static', 'II');
r = ml_plan_fugatp(c2.cell, c2, 'fuzzy', false, 'apf_weight', 0, 'apf_weight_settled', 0, 'detour', 0);
assert(strcmp(r.status, 'collision'));
assert(r.min_distance(end) <= 0.1);

% The paper variant (eq. 4 plus the fuzzy units only): its units keep the arms
% apart in case II, and without them it collides; same outcome as Python.
r = ml_plan_fugatp(c2.cell, c2, 'seed', 3, 'variant', 'paper');
assert(strcmp(r.status, 'reached'));
assert(min(r.min_distance) > 0.1);
assert(max(abs(r.dq_fuzzy_a(:))) > 3 * pi / 180);  % the units act, beyond dq_max
r = ml_plan_fugatp(c2.cell, c2, 'seed', 3, 'variant', 'paper', 'fuzzy', false);
assert(strcmp(r.status, 'collision'));
ml_assert_error(@() ml_plan_fugatp(c2.cell, c2, 'variant', 'papers'), 'motionlab:invalidArgument', 'variant');
ml_assert_error(@() ml_plan_fugatp(c2.cell, c2, 'variant', 3), 'motionlab:invalidArgument', 'variant');
ml_assert_error(@() ml_plan_fugatp(c2.cell, c2, 'correction_gain', 0), 'motionlab:invalidArgument', 'correction_gain');

% A hand-made cell and case struct work the same way.
a = ml_planar_arm([0.7 0.7 0.7]);
b = ml_planar_arm([0.7 0.7 0.7], [3.6 0], pi);
cell = ml_two_arm_cell(a, b);
assert(isequal(cell.arm_b.base, [3.6 0]));
mine = struct('start_a', [pi/2 0 0], 'goal_a', [0 -2], 'start_b', [0 0 0], 'goal_b', [1.5 0], 'mode', 'static');
r = ml_plan_fugatp(cell, mine, 'max_segments', 4);
assert(strcmp(r.status, 'max_iterations'));
assert(r.segments == 4);

% Bad input.
ml_assert_error(@() ml_plan_fugatp(cell, setfield(mine, 'goal_a', [5 0])), 'motionlab:invalidArgument', 'goal_a');
ml_assert_error(@() ml_plan_fugatp(cell, setfield(mine, 'goal_a', [NaN 0])), 'motionlab:invalidArgument', 'goal_a');
ml_assert_error(@() ml_plan_fugatp(cell, setfield(mine, 'start_a', [0 0])), 'motionlab:invalidArgument', 'start_a');
ml_assert_error(@() ml_plan_fugatp(cell, setfield(mine, 'mode', 'sideways')), 'motionlab:invalidArgument', 'mode');
ml_assert_error(@() ml_plan_fugatp(cell, rmfield(mine, 'goal_b')), 'motionlab:invalidArgument', 'case');
ml_assert_error(@() ml_plan_fugatp(cell, mine, 'colour', 1), 'motionlab:invalidArgument', 'colour');
ml_assert_error(@() ml_plan_fugatp(cell, mine, 'population', 0), 'motionlab:invalidArgument', 'population');
ml_assert_error(@() ml_plan_fugatp(1, mine), 'motionlab:invalidArgument', 'cell');
ml_assert_error(@() ml_two_arm_cell(a, 3), 'motionlab:invalidArgument', 'arm_b');
ml_assert_error(@() ml_p000_case('3dof', 'static', 'IX'), 'motionlab:invalidArgument', 'case');
% teaching pieces: eq. 4 by hand, far-apart arms feel no potential, the
% correction turns A's first joint up when it lies just above B
f = ml_fugatp_fitness(a, [0 0 0], [2.1 0]);
assert(abs(f - 1) < 1e-12);
f = ml_fugatp_fitness(a, [0 0 0], [1.1 0], 0.0);
assert(abs(f - 1 / (1 + 1.0)) < 1e-12);
P = ml_fugatp_link_apf(a, [pi/2 0 0], b, [0 0 0]);
assert(isequal(size(P), [3 1]) && all(P == 0));
P = ml_fugatp_link_apf(a, [0.3 -0.1 -0.1], b, [0 0 0]);
assert(P(1) > 0 && all(diff(P) <= 0));   % links i..n: fewer links, never more potential
[dq, in] = ml_fugatp_correction(a, [0.3 -0.1 -0.1], [1.9 -0.5], 2.0, b, [0 0 0]);
assert(dq(1) > 0 && isequal(size(in), [3 3]));
ml_assert_error(@() ml_fugatp_fitness(a, [0 0], [1 0]), 'motionlab:invalidArgument', 'q');
ml_assert_error(@() ml_fugatp_link_apf(a, [0 0 0], b, [0 0 0], 'bogus', 1), 'motionlab:invalidArgument', 'bogus');
ml_assert_error(@() ml_fugatp_correction(a, [0 0 0], [NaN 0], 2, b, [0 0 0]), 'motionlab:invalidArgument', 'goal');
disp('test_fugatp: all passed');
