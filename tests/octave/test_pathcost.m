% Octave tests of the via-point cost: hand-computed terms, rows = candidates,
% path layout and bounds, and bad input.
id = 'motionlab:invalidArgument';

% Free map: cost = length (r_o = 0 or infinite clearance).
c = ml_via_point_cost(ml_grid_map(false(20), 0.5), [1 1], [9 1], 'k', 1, 'r_o', 0);
assert(isequal(ml_cost_evaluate(c, [5 1; 5 4]), [8; 10]));
assert(isequal(c.lower, [0 0]) && isequal(c.upper, [10 10]) && c.k == 1);

% Clearance penalty: one blocked cell at (row 4, col 4), path along row 1.
occ = false(4, 10); occ(4, 4) = true;
c = ml_via_point_cost(ml_grid_map(occ, 1), [0.5 0.5], [6.5 0.5], 'k', 1, 'r_o', 3.5, 'gamma', 2, 'inflate', 0);
pen = (3.5 - 3) + 2 * (3.5 - sqrt(10));
assert(abs(ml_cost_evaluate(c, [3.5 0.5]) - (6 + 2 * pen)) < 1e-12);

% Through a wall: one sample inside costs c_coll.
occ = false(10); occ(1:8, 6) = true;
c = ml_via_point_cost(ml_grid_map(occ, 1), [1.5 1.5], [8.5 1.5], 'k', 1, 'r_o', 0, 'inflate', 0);
assert(ml_cost_evaluate(c, [5.5 1.5]) == 1007);
f = ml_cost_evaluate(c, [5.5 1.5; 5.5 9.5; NaN 1]);
assert(isequal(size(f), [3 1]) && f(2) < 20 && isinf(f(3)));

% Path layout.
c = ml_via_point_cost(ml_grid_map(false(8), 1), [1 1], [7 7], 'k', 2);
assert(isequal(ml_cost_path(c, [2 3 4 5]), [1 1; 2 3; 4 5; 7 7]));
assert(c.k == 2 && c.r_o == 0.6 && c.gamma == 1 && c.c_coll == 1000 && c.inflate == 0.2);

% Bad input.
m = ml_grid_map(false(8), 1);
ml_assert_error(@() ml_via_point_cost(m, [-1 1], [7 7]), id, 'start');
ml_assert_error(@() ml_via_point_cost(m, [1 1], [7 70]), id, 'goal');
ml_assert_error(@() ml_via_point_cost(m, [1 1], [7 7], 'k', 1.5), id, 'k');
ml_assert_error(@() ml_via_point_cost(m, [1 1], [7 7], 'r_o', -1), id, 'r_o');
ml_assert_error(@() ml_via_point_cost(m, [1 1], [7 7], 'speed', 1), id, 'speed');
ml_assert_error(@() ml_cost_evaluate(c, [1 2 3]), id, 'X');
ml_assert_error(@() ml_cost_evaluate(struct('k', 2), [1 2 3 4]), id, 'c');
ml_assert_error(@() ml_cost_path(c, [1 2 NaN 4]), id, 'x');

% A start or goal in an occupied cell is invalid input, as in Python.
occ = false(4, 10); occ(1, 4) = true;
ml_assert_error(@() ml_via_point_cost(ml_grid_map(occ, 1), [3.5 0.5], [6.5 0.5], 'inflate', 0), ...
                'motionlab:invalidArgument', 'start');
ml_assert_error(@() ml_via_point_cost(ml_grid_map(occ, 1), [0.5 0.5], [3.5 0.5], 'inflate', 0), ...
                'motionlab:invalidArgument', 'goal');
