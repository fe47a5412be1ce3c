% 05 - A* on a small occupancy grid: a wall with a gap at the top. The
% textbook variant (moves cost their length) hugs the wall's end; the costmap
% variant also pays for passing closer than r_o to an obstacle and keeps away
% from it; inflating the map by a robot radius does the same by forbidding
% cells. A closed wall gives the status no_path.
% The same program in C++ and Python (05_astar.cpp, .py) prints the same lines.
% Lesson: lessons/04_mobile_evolutionary.ipynb; model: docs/models/p003.md
% ("Maps", "A*").
occ = false(12, 12);       % 12 x 12 cells of 0.5 m; row 1 is the lowest y
occ(1:8, 6) = true;        % a wall in column 6, rows 1-8: a 2 m gap above it
grid = ml_grid_map(occ, 0.5);
start = [0.75 0.75];  goal = [5.25 0.75];
C = ml_map_clearance(grid);  % metres from each cell centre to the nearest obstacle

runs = {'length',         ml_astar(grid, start, goal);
        'costmap',        ml_astar(grid, start, goal, 'variant', 'costmap', 'r_o', 1.0);
        'inflated 0.5 m', ml_astar(grid, start, goal, 'inflate', 0.5)};
for i = 1:size(runs, 1)
  [name, r] = runs{i, :};
  near = min(C(sub2ind(size(C), r.cells(:, 1), r.cells(:, 2))));  % closest approach along the path
  fprintf('%s: status %s, cells %d, length %.4f m, cost %.4f, expanded %d, min clearance %.4f m\n', ...
          name, r.status, size(r.cells, 1), r.length, r.cost, r.expanded, near);
end

occ(:, 6) = true;          % close the gap
closed = ml_astar(ml_grid_map(occ, 0.5), start, goal);
fprintf('closed wall: status %s, expanded %d\n', closed.status, closed.expanded);
