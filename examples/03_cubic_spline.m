% 03 - a joint-space trajectory through via points: a clamped cubic spline per
% joint on shared knots (zero velocity at both ends, velocity and acceleration
% continuous at the via points). Prints positions and velocities at a few
% times and the exact largest speed and acceleration of each joint.
% The same program in C++ and Python (03_cubic_spline.cpp, .py) prints the same
% lines. Lesson: lessons/01_two_link_arm.ipynb; model: docs/models/p001.md
% (section 3).
t = [0 1 2.5 4];                              % knots, s
Q = [0 0.5; 0.8 1.2; 1.5 0.4; 1.0 -0.3];      % a row per knot: (q1, q2), rad
s = ml_cubic_spline(t, Q);                    % end velocities default to 0 (a pp struct)

for tt = [0.5 1 1.75 3]
  q = ml_spline_eval(s, tt);  v = ml_spline_eval(s, tt, 1);  % position and its first derivative
  fprintf('t %.2f s: q (%.4f, %.4f) rad, v (%.4f, %.4f) rad/s\n', tt, q(1), q(2), v(1), v(2));
end
q = ml_spline_eval(s, 4);
fprintf('t 4.00 s: q (%.4f, %.4f) rad (the last knot)\n', q(1), q(2));
vm = s.max_velocity;  am = s.max_acceleration;
fprintf('max |v|: (%.4f, %.4f) rad/s, max |a|: (%.4f, %.4f) rad/s^2\n', vm(1), vm(2), am(1), am(2));
