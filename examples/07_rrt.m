% 07 - kinodynamic RRT: a point mass must get round a wall from rest at (0, 0)
% to rest at (2, 0). Each tree edge applies one input for dt seconds. The
% complementarity RRT propagates through contact time steps, so an edge that
% meets the wall slides along it instead of being lost; the basic RRT
% (plain Euler) throws colliding edges away. Both are seeded; the tree comes
% from the core's generator, so the C++, Python and Octave forms
% (07_rrt.cpp, .py, .m) grow the same trees. One seed is an anecdote, hence
% the count over seeds 0-9.
% Lesson: lessons/05_complementarity_kinodynamic.ipynb; model:
% docs/models/p004.md (section 3).
wall = [1 -0.5; 1.2 -0.5; 1.2 2; 1 2];
robot = ml_point_robot({wall}, []);
start = [0 0 0 0];  goal = [2 0 0 0];   % states (x, y, vx, vy)
plan = @(propagation, seed) ml_kino_rrt(robot, start, goal, 'propagation', propagation, ...
    'dt', 1, 'u_max', 2, 'max_nodes', 300, 'seed', seed, ...
    'lower', [-1 -1 -2 -2], 'upper', [3 3 2 2]);

for c = {'complementarity', 'euler'}
  propagation = c{1};
  r = plan(propagation, 1);
  fprintf('%s seed 1: status %s, nodes %d, rejected %d, path time %.2f s\n', ...
          propagation, r.status, r.n_nodes, r.rejected, sum(r.path_t(end:end)));  % no path: 0
  nodes = [];  % tree sizes of the runs that reached the goal
  for seed = 0:9
    r = plan(propagation, seed);
    if strcmp(r.status, 'reached')
      nodes(end + 1) = r.n_nodes;
    end
  end
  fprintf('%s seeds 0-9: reached %d of 10, median nodes when reached %.1f\n', ...
          propagation, numel(nodes), median(nodes));
end
