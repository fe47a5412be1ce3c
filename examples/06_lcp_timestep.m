% 06 - complementarity: Lemke's method on two small LCPs (find z >= 0 with
% w = M z + q >= 0 and z_i w_i = 0), one with no solution; then a point mass
% dropped onto a floor. The complementarity time step solves a contact LCP at
% every step, so the mass lands and slides at the safety distance eps above
% the floor; plain Euler steps fall into the floor and are stopped there.
% The same program in C++ and Python (06_lcp_timestep.cpp, .py) prints the same
% lines. Lesson: lessons/05_complementarity_kinodynamic.ipynb; model:
% docs/models/p004.md (section 1).
yesno = {'no', 'yes'};
M = [2 1; 1 2];
for q = [-5 -6; 1 -6]'
  r = ml_lcp_lemke(M, q);
  fprintf('lemke q (%.0f, %.0f): status %s, pivots %d, z (%.4f, %.4f), residual below 1e-12: %s\n', ...
          q(1), q(2), r.status, r.pivots, r.z(1), r.z(2), yesno{1 + (r.residual < 1e-12)});
end
% w_1 = -z_1 - 1 < 0 for every z_1 >= 0: no solution, Lemke ends on a ray.
r = ml_lcp_lemke([-1 0; 0 1], [-1; 1]);
fprintf('lemke infeasible: status %s, pivots %d\n', r.status, r.pivots);

floor_box = [-5 -1; 5 -1; 5 0; -5 0];          % a box whose top is y = 0
robot = ml_point_robot({floor_box}, [], 'mass', 1);
% One step just above the floor, falling at 1 m/s: the impulse p stops it at eps = 0.01.
s = ml_complementarity_step(robot, [0 0.015], [0 -1], 'h', 0.01, 'eps', 0.01);
fprintf('one step: status %s, contacts %d, impulse %.4f, y %.4f, vy %.4f\n', ...
        s.status, s.contacts, s.p(1), s.q(2), s.v(2));

% Drop from y = 1 with vx = 0.5 under a constant force (0, -9.81) for 1 s.
methods = {'complementarity', 'euler'};
for i = 1:2
  p = ml_propagate(robot, [0 1], [0.5 0], 'u', [0 -9.81], 'duration', 1, 'h', 0.01, 'method', methods{i});
  fprintf('drop, %s: status %s, steps %d of %d, end q (%.4f, %.4f), min clearance %.4f\n', ...
          methods{i}, p.status, p.steps, p.requested_steps, p.q(end, 1), p.q(end, 2), p.min_clearance);
end
