% 01 - potential field: a gradient path round two circular obstacles, then a
% trap where the obstacle sits on the straight line to the goal.
% The same program in C++ and Python (01_potential_field.cpp, .py) prints the
% same lines. Lesson: lessons/01_two_link_arm.ipynb; model: docs/models/p001.md
% (section 1, the field and the planner's stopping rules).

% Goal (100, 100), obstacles as rows (x, y, R); eta and rho0 set the repulsion.
field = ml_potential_field([100 100], [35 30 8; 70 60 10], 'eta', 2e5, 'rho0', 30);
% On the symmetry line the repulsion pushes straight back: the path stalls.
trap = ml_potential_field([100 100], [50 50 10], 'eta', 2e5, 'rho0', 30);
runs = {'two circles',   field, ml_plan_gradient(field, [0 0]);
        'trap',          trap,  ml_plan_gradient(trap, [0 0]);
        % Random-walk escapes leave the stall; the walk is seeded, so every
        % run (and every language) takes the same walk.
        'trap + escape', trap,  ml_plan_gradient(trap, [0 0], 'escape', true, 'seed', 1)};

for i = 1:size(runs, 1)
  [name, f, p] = runs{i, :};
  % Path length (each step is 1 long, so it equals the steps) and the
  % smallest clearance to any obstacle rim, by hand.
  P = p.path;  O = f.obstacles;
  len = sum(sqrt(sum(diff(P).^2, 2)));
  clearance = inf;
  for k = 1:size(O, 1)
    clearance = min([clearance; sqrt((P(:, 1) - O(k, 1)).^2 + (P(:, 2) - O(k, 2)).^2) - O(k, 3)]);
  end
  fprintf('%s: status %s, steps %d, escapes %d\n', name, p.status, p.iterations, p.escapes);
  fprintf('%s: length %.3f, final distance %.4f, min clearance %.3f\n', name, len, ...
          p.final_distance, clearance);
end
