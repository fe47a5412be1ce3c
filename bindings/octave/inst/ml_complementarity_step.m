function r = ml_complementarity_step(robot, q, v, varargin)
% ML_COMPLEMENTARITY_STEP  One complementarity time step of a robot.
%   r = ml_complementarity_step(robot, q, v)
%   r = ml_complementarity_step(robot, q, v, 'u', u)                  % constant force
%   r = ml_complementarity_step(robot, q, v, 'q_goal', qg, 'Kp', Kp, 'Kd', Kd)  % PD pull
%   options (defaults; docs/options.md gives the ranges): 'h', 0.01,
%            'eps', 0.01, 'activation_extra', 0.05, 'lcp', 'lemke' (or 'pgs'),
%            'stuck_tol', 1e-09; 'u_min', 'u_max' bound (P_app + W p)/h
%            (u_min = -u_max by default)
%
%   Solves M v+ = M v - h C v + W p + P_app, q+ = q + h v+ with the contact
%   impulses p >= 0 of the LCP psi + h W' v+ - eps >= 0, p'(...) = 0.
%   Result fields: q, v, p, psi, Wp, P_app, status ('ok', 'blocked',
%   'stuck', 'infeasible_input'), lcp_status, contacts, pivots.
%
%   Example:
%     robot = ml_point_robot({[-9 -1; 9 -1; 9 0; -9 0]}, []);
%     r = ml_complementarity_step(robot, [0 0.015], [0 -1]);
%     disp(r.p)   % 0.5
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_complementarity_step: not enough input arguments (%d given, 3 needed); usage: r = ml_complementarity_step(robot, q, v)', nargin);
  end
  r = motionlab_mex('complementarity_step', robot, q, v, varargin{:});
end

%!test
%! % floor top at y = 0, eps = h = 0.01: free flight would end at 0.005 < eps, so the
%! % impulse p makes 0.015 + h (v + p) = eps: p = 0.5, v+ = -0.5, q+ = 0.01
%! robot = ml_point_robot({[-9 -1; 9 -1; 9 0; -9 0]}, []);
%! r = ml_complementarity_step(robot, [0 0.015], [0 -1]);
%! assert (r.p, 0.5, 1e-9);
%! assert (r.v(:)', [0 -0.5], 1e-9);
%! assert (r.q(:)', [0 0.01], 1e-9);
%!test
%! % far from the floor nothing pushes: q+ = q + h (v + h u / m)
%! robot = ml_point_robot({[-9 -1; 9 -1; 9 0; -9 0]}, [], 'mass', 2);
%! r = ml_complementarity_step(robot, [0 5], [1 0], 'u', [2 0]);
%! assert (r.v(:)', [1.01 0], 1e-12);
%! assert (r.q(:)', [0.0101 5], 1e-12);
%!error id=motionlab:invalidArgument ml_complementarity_step (ml_point_robot ({}, []), [0 0], [0 0], 'h', 0)
%!error <^h:> ml_complementarity_step (ml_point_robot ({}, []), [0 0], [0 0], 'h', 0)
%!error <ml_complementarity_step: not enough input arguments> ml_complementarity_step ()
