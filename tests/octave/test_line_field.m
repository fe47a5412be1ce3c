% Octave tests of the line-obstacle field wrappers: the piecewise formula,
% the gradient against central differences, the grid layout, bad input.
id = 'motionlab:invalidArgument';
f = ml_line_obstacle_field([0 0 0 4], [3 0]);
assert(isstruct(f));
assert(isequal(f.segments, [0 0 0 4]) && isequal(f.goal, [3 0]));
assert(f.s == 2 && f.r == 0.3 && f.beta == 2 && f.m == 10);

% Po along the normal of the segment: influence zone, contact zone, outside.
d = [0; 0.1; 0.3; 1; 1.9; 2; 3];
Po = ml_lfield_potential(f, [d 2 * ones(size(d))], 'part', 'repulsive');
expect = zeros(size(d));
expect(d < 2) = 2 * (2 - d(d < 2));
expect(d < 0.3) = 2 * (2 - 0.3) + 10 * (0.3 - d(d < 0.3));
assert(max(abs(Po - expect)) < 1e-12);
% continuity at r
assert(abs(ml_lfield_potential(f, [0.3 - 1e-9 2], 'part', 'repulsive') - 3.4) < 1e-6);
% attractive part and total
assert(abs(ml_lfield_potential(f, [3 4], 'part', 'attractive') - 4) < 1e-12);
assert(abs(ml_lfield_potential(f, [1 2]) - (sqrt(8) + 2)) < 1e-12);

% Gradient against central differences, and the vector form.
g = ml_line_obstacle_field([3 7 7 3; 1 1 2 1], [10 10]);
P = [4.1 4.3; 6.2 5.0; 1.4 1.6; 9 2; 2.5 0.7];
[V, G, W] = ml_lfield_potential(g, P);
h = 1e-6;
for c = 1:2
  e = zeros(1, 2); e(c) = h;
  fd = (ml_lfield_potential(g, P + e) - ml_lfield_potential(g, P - e)) / (2 * h);
  assert(max(abs(G(:, c) - fd)) < 1e-5);
end
assert(isequal(size(W), [5 2]));
% far from both segments the vector form vanishes
[~, ~, W0] = ml_lfield_potential(g, [11 11]);
assert(isequal(W0, [0 0]));
% one segment, beside it: Po * (unit away direction)
[~, ~, W1] = ml_lfield_potential(f, [-1 2]);
assert(norm(W1 - [-2 0]) < 1e-12);

% Grid: rows follow ys, columns xs, equal to pointwise evaluation.
xs = linspace(0, 12, 13); ys = linspace(-1, 12, 7);
Vg = ml_lfield_grid(g, xs, ys);
assert(isequal(size(Vg), [7 13]));
[X, Y] = meshgrid(xs, ys);
assert(isequal(Vg(:), ml_lfield_potential(g, [X(:) Y(:)])));
Vr = ml_lfield_grid(g, xs, ys, 'part', 'repulsive');
assert(isequal(Vr(:), ml_lfield_potential(g, [X(:) Y(:)], 'part', 'repulsive')));
% no segments
n = ml_line_obstacle_field([], [0 0]);
assert(ml_lfield_potential(n, [3 4]) == 5);

% Bad input.
ml_assert_error(@() ml_line_obstacle_field([0 0 1 1], [0 0], 's', 1, 'r', 1), id, 'r');
ml_assert_error(@() ml_line_obstacle_field([0 0 1 1], [0 0], 'beta', 5, 'm', 4), id, 'm');
ml_assert_error(@() ml_line_obstacle_field([0 0 1 1], [0 0], 's', NaN), id, 's');
ml_assert_error(@() ml_line_obstacle_field([0 0 1], [0 0]), id, 'segments');
ml_assert_error(@() ml_line_obstacle_field([0 0 1 Inf], [0 0]), id, 'segments');
ml_assert_error(@() ml_line_obstacle_field([0 0 1 1], [NaN 0]), id, 'goal');
ml_assert_error(@() ml_line_obstacle_field([0 0 1 1], [0 0], 'q', 1), id, 'q');
ml_assert_error(@() ml_lfield_potential(f, [1 2 3]), id, 'P');
ml_assert_error(@() ml_lfield_potential(f, [1 NaN]), id, 'P');
ml_assert_error(@() ml_lfield_potential(f, [1 2], 'part', 'both'), id, 'part');
ml_assert_error(@() ml_lfield_potential(struct('a', 1), [1 2]), id, 'f');
ml_assert_error(@() ml_lfield_grid(f, [], [1 2]), id, 'xs');
disp('test_line_field: ok');

% A goal on an obstacle segment is invalid input, as in Python.
ml_assert_error(@() ml_line_obstacle_field([0 0 2 0], [1 0]), 'motionlab:invalidArgument', 'goal');
