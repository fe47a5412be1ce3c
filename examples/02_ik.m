% 02 - inverse kinematics of a two-link arm: the iterative Jacobian
% (damped least squares) solver and the closed-form half-angle solution reach
% the same joint angles; a target out of reach is reported as 'unreachable',
% and bad input is an error that names the argument.
% The same program in C++ and Python (02_ik.cpp, .py) prints the same lines.
% Lesson: lessons/01_two_link_arm.ipynb; model: docs/models/p001.md (section 2).
yesno = {'no', 'yes'};

% Links of 60 and 60, base at (100, 0), base angle 0.
arm = ml_planar_arm([60 60], [100 0], 0);
target = [150 60];

r = ml_ik_jacobian(arm, target, [0.5 0.5], 'tol', 1e-10);
fprintf('jacobian: status %s, iterations %d, q (%.6f, %.6f), error below 1e-10: %s\n', ...
        r.status, r.iterations, r.q(1), r.q(2), yesno{1 + (r.error < 1e-10)});

s = ml_ik_halfangle(arm, target);  % both elbow branches at once
fprintf('half-angle elbow up:   q (%.6f, %.6f)\n', s.elbow_up(1), s.elbow_up(2));
fprintf('half-angle elbow down: q (%.6f, %.6f)\n', s.elbow_down(1), s.elbow_down(2));
% From q0 = (0.5, 0.5) the iteration lands on the elbow-down branch.
fprintf('jacobian equals elbow down: %s\n', yesno{1 + (norm(r.q - s.elbow_down) < 1e-8)});

% 400 is beyond the reach 120 of the base: a status, not an error.
far = ml_ik_jacobian(arm, [400 0], [0.5 0.5]);
fprintf('far target: jacobian status %s, error %.4f\n', far.status, far.error);
sf = ml_ik_halfangle(arm, [400 0]);
fprintf('far target: half-angle reachable %s\n', yesno{1 + sf.reachable});

% Bad input is an error with identifier motionlab:invalidArgument; the message
% starts with the argument's name.
try
  ml_ik_halfangle(-1, 60, [1 1]);
catch err
  fprintf('bad input: %s\n', err.message);
end
try
  ml_ik_jacobian(arm, target, [0.5 0.5], 'tol', -1);
catch err
  fprintf('bad input: %s\n', err.message);
end
