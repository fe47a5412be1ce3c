% Octave tests of ml_astar: closed forms on open ground, a path around a
% wall, no_path, inflation, and bad start/goal.
id = 'motionlab:invalidArgument';
root = fileparts(fileparts(fileparts(fileparts(which('ml_astar')))));

m = ml_grid_map(false(5), 1);
r = ml_astar(m, [0.5 0.5], [4.5 2.5]);
assert(strcmp(r.status, 'reached'));
assert(abs(r.length - (2 * sqrt(2) + 2)) < 1e-12);
assert(isequal(r.cells(1, :), [1 1]) && isequal(r.cells(end, :), [3 5]));
assert(norm(r.path - ml_map_to_world(m, r.cells)) < 1e-12);
assert(abs(sum(sqrt(sum(diff(r.path).^2, 2))) - r.length) < 1e-12);
assert(r.expanded >= size(r.cells, 1));

% A wall with a gap in the top row: the path must go up and back down.
occ = false(6, 7); occ(1:5, 4) = true;
w = ml_grid_map(occ, 1);
r = ml_astar(w, [0.5 0.5], [6.5 0.5]);
assert(strcmp(r.status, 'reached'));
assert(any(r.cells(:, 1) == 6));
assert(~any(occ(sub2ind(size(occ), r.cells(:, 1), r.cells(:, 2)))));
% By hand: (1,1) -> (6,3) costs 2 sqrt(2) + 3; the cells (6,3) -> (6,4) -> (6,5)
% must be straight moves (a diagonal beside the wall would cut its corner);
% (6,5) -> (1,7) mirrors the first leg: 4 sqrt(2) + 8 in total.
assert(abs(r.length - (4 * sqrt(2) + 8)) < 1e-12);

occ(6, 4) = true;
r = ml_astar(ml_grid_map(occ, 1), [0.5 0.5], [6.5 0.5]);
assert(strcmp(r.status, 'no_path') && r.length == 0 && isempty(r.path));

% Shipped map, inflated by the robot radius.
u = ml_grid_map_load(fullfile(root, 'data', 'p003', 'u_shape.yaml'));
r = ml_astar(u, [0 0], [1.67 -3.24], 'inflate', 0.2);
assert(strcmp(r.status, 'reached'));
assert(~ml_map_polyline_collides(ml_map_inflate(u, 0.2), r.path));

% Bad input.
b = ml_grid_map(logical([0 0; 0 1]), 1);
ml_assert_error(@() ml_astar(b, [1.5 1.5], [0.5 0.5]), id, 'start');
ml_assert_error(@() ml_astar(b, [0.5 0.5], [1.5 1.5]), id, 'goal');
ml_assert_error(@() ml_astar(b, [0.5 0.5], [9 9]), id, 'goal');
ml_assert_error(@() ml_astar(b, [NaN 0.5], [0.5 1.5]), id, 'start');
ml_assert_error(@() ml_astar(b, [0.5 0.5], [0.5 1.5], 'inflate', -1), id, 'inflate');
ml_assert_error(@() ml_astar(b, [0.5 0.5], [0.5 1.5], 'radius', 1), id, 'radius');

% The costmap variant: a wall along the first column; each entered cell also
% pays max(0, r_o - d). Hand check on a 1-cell-wide strip: every cell of
% the column next to the wall has d = 1 (cell units, resolution 1), so with
% r_o = 3 a straight run of 4 moves pays 4 * (3 - 1) on top of its length.
occ = false(5, 2); occ(:, 1) = true;
s = ml_grid_map(occ, 1);
c = ml_astar(s, [1.5 0.5], [1.5 4.5], 'variant', 'costmap', 'r_o', 3);
assert(strcmp(c.status, 'reached'));
assert(abs(c.length - 4) < 1e-12 && abs(c.clearance - 8) < 1e-12 && abs(c.cost - 12) < 1e-12);
c = ml_astar(s, [1.5 0.5], [1.5 4.5], 'variant', 'costmap', 'r_o', 3, 'gamma', 0.5);
assert(abs(c.cost - 8) < 1e-12);
t = ml_astar(s, [1.5 0.5], [1.5 4.5]);
assert(t.clearance == 0 && t.cost == t.length);
% On the shipped map the costmap path is longer than the textbook one and
% cheaper on its own objective.
rc = ml_astar(u, [0 0], [1.67 -3.24], 'inflate', 0.2, 'variant', 'costmap');
rl = ml_astar(u, [0 0], [1.67 -3.24], 'inflate', 0.2, 'variant', 'length');
assert(rc.length >= rl.length - 1e-12 && rc.cost <= rl.length + 0.6 * size(rl.cells, 1));
ml_assert_error(@() ml_astar(b, [0.5 0.5], [0.5 1.5], 'variant', 'dijkstra'), id, 'variant');
ml_assert_error(@() ml_astar(b, [0.5 0.5], [0.5 1.5], 'variant', 3), id, 'variant');
ml_assert_error(@() ml_astar(b, [0.5 0.5], [0.5 1.5], 'variant', 'costmap', 'r_o', -0.1), id, 'r_o');
ml_assert_error(@() ml_astar(b, [0.5 0.5], [0.5 1.5], 'r_o', -0.1), id, 'r_o');
ml_assert_error(@() ml_astar(b, [0.5 0.5], [0.5 1.5], 'gamma', -1), id, 'gamma');
