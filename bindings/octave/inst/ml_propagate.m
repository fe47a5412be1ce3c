function p = ml_propagate(robot, q0, v0, varargin)
% ML_PROPAGATE  Apply one input for a duration: complementarity or Euler steps.
%   p = ml_propagate(robot, q0, v0)
%   p = ml_propagate(robot, q0, v0, 'duration', 1)
%   p = ml_propagate(robot, q0, v0, 'q_goal', qg, 'Kp', Kp, 'Kd', Kd, 'duration', 1)
%   p = ml_propagate(..., 'method', 'complementarity', 'collision_margin', 0)
%   (the defaults; 'method' may be 'euler'), plus the options of
%   ml_complementarity_step (docs/options.md, table propagate).
%
%   'complementarity' (default) stops early when blocked, stuck for two
%   steps or outside the actuator bounds; 'euler' integrates without
%   contact forces and stops before the first state whose clearance is
%   below collision_margin (status 'blocked', collision true).
%   Result fields: q, v ((steps+1) x dof), P_app, Wp (steps x dof), t,
%   status, steps, requested_steps, stopped_early, collision,
%   min_clearance, max_contacts.
%
%   Example:
%     wall = ml_point_robot({[1 -5; 2 -5; 2 5; 1 5]}, []);
%     p = ml_propagate(wall, [0 0], [0 0], 'q_goal', [3 1], 'duration', 10);
%     ml_plot_path(p.q, 'slide.png');   % slides along the wall at x = 0.99
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_propagate: not enough input arguments (%d given, 3 needed); usage: p = ml_propagate(robot, q0, v0)', nargin);
  end
  p = motionlab_mex('propagate', robot, q0, v0, varargin{:});
end

%!test
%! % free space, constant force u: semi-implicit Euler gives v_n = n h u and
%! % q_n = h^2 u n (n + 1) / 2; at n = 100, h = 0.01: 0.505
%! robot = ml_point_robot({}, []);
%! p = ml_propagate(robot, [0 0], [0 0], 'u', [1 0], 'duration', 1);
%! assert (p.steps, 100);
%! assert (p.q(end, :), [0.505 0], 1e-12);
%! assert (p.v(end, :), [1 0], 1e-12);
%!test
%! % pulled through a wall at x = 1, the point stops eps = 0.01 short of it
%! wall = ml_point_robot({[1 -5; 2 -5; 2 5; 1 5]}, []);
%! p = ml_propagate(wall, [0 0], [0 0], 'q_goal', [3 1], 'duration', 10);
%! assert (max (p.q(:, 1)) <= 0.99 + 1e-9);
%! assert (p.min_clearance >= 0);
%!error id=motionlab:invalidArgument ml_propagate (ml_point_robot ({}, []), [0 0], [0 0], 'duration', -1)
%!error <^duration:> ml_propagate (ml_point_robot ({}, []), [0 0], [0 0], 'duration', -1)
%!error <ml_propagate: not enough input arguments> ml_propagate ()
