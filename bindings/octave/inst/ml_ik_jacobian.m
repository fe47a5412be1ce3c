function r = ml_ik_jacobian(arm, target, q0, varargin)
% ML_IK_JACOBIAN  Iterative IK of a planar arm by damped least squares.
%   r = ml_ik_jacobian(arm, target, q0)
%   r = ml_ik_jacobian(arm, target, q0, 'tol', t, 'max_iterations', k, ...
%                      'damping', d, 'reshape_singular_start', tf, 'lower', lo, 'upper', hi)
%   Steps q <- q + J' (J J' + lambda^2 I)^-1 e, e = target - fk(q).
%   The options' defaults and ranges: table ik_jacobian of docs/options.md.
%   'damping' empty (default): adaptive lambda (Levenberg-Marquardt trust
%   region); a number fixes lambda, 0 = plain pseudo-inverse (with
%   'max_iterations', 1 the textbook single update). 'lower'/'upper': joint limits
%   (n values, -Inf/Inf allowed); the joints are clamped.
%   r has fields q (1 x n), status ('converged', 'max_iterations',
%   'unreachable', 'singular', or 'joint_limit': stalled against a limit), iterations, error (final |e|), limited (true
%   when some joint sits on a limit). A target outside the workspace is
%   always 'unreachable', with the closest configuration found. With adaptive
%   damping and no limits, a singular q0 (stretched or folded arm) is first
%   bent into the uniform curl whose end effector lies at the target's
%   distance and bearing; a fixed 'damping' (or 'reshape_singular_start',
%   false) starts from q0 as given.
%
%   'max_iter', the old spelling of 'max_iterations', is still accepted for one
%   release (warning motionlab:deprecated).
%
%   Example:
%     arm = ml_planar_arm([60 60], [100 0], 0);
%     r = ml_ik_jacobian(arm, [150 50], [0.5 0.5], 'tol', 1e-10);
%     r.status                       % 'converged'
%
%   See also ml_ik_halfangle, ml_arm_jacobian.
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_ik_jacobian: not enough input arguments (%d given, 3 needed); usage: r = ml_ik_jacobian(arm, target, q0)', nargin);
  end
  r = motionlab_mex('ik_jacobian', arm, target, q0, varargin{:});
end

%!test
%! arm = ml_planar_arm([60 60], [100 0], 0);
%! r = ml_ik_jacobian(arm, [150 50], [0.5 0.5], 'tol', 1e-10);
%! assert (r.status, 'converged');
%! q = r.q;
%! tip = [100 0] + 60 * [cos(q(1)) + cos(q(1)+q(2)), sin(q(1)) + sin(q(1)+q(2))];
%! assert (tip, [150 50], 1e-8);
%!test
%! % 400 is beyond the reach 60 + 60 (from the base at x = 100)
%! r = ml_ik_jacobian(ml_planar_arm([60 60], [100 0], 0), [400 0], [0.5 0.5]);
%! assert (r.status, 'unreachable');
%!error id=motionlab:invalidArgument ml_ik_jacobian (ml_planar_arm ([1 1]), [1 1], [0 0], 'tol', -1)
%!error <^tol:> ml_ik_jacobian (ml_planar_arm ([1 1]), [1 1], [0 0], 'tol', -1)
%!error <ml_ik_jacobian: not enough input arguments> ml_ik_jacobian ()
