function J = ml_arm_jacobian(arm, q)
% ML_ARM_JACOBIAN  Positional Jacobian of the end effector, 2 x n.
%   J = ml_arm_jacobian(arm, q)
%   Column i is the end-effector velocity when joint i turns at 1 rad/s.
%
%   Example:
%     arm = ml_planar_arm([1 1]);
%     ml_arm_jacobian(arm, [0 0])    % [0 0; 2 1]
%
%   See also ml_arm_fk, ml_ik_jacobian.
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_arm_jacobian: not enough input arguments (%d given, 2 needed); usage: J = ml_arm_jacobian(arm, q)', nargin);
  end
  J = motionlab_mex('arm_jacobian', arm, q);
end

%!test
%! arm = ml_planar_arm([1 1]);
%! assert (ml_arm_jacobian (arm, [0 0]), [0 0; 2 1], 1e-12);
%!test
%! % the closed form of a 2-link arm: d/dq of (l1 c1 + l2 c12, l1 s1 + l2 s12)
%! arm = ml_planar_arm([1.5 0.5]);
%! q = [0.3 0.4]; s1 = sin(0.3); c1 = cos(0.3); s12 = sin(0.7); c12 = cos(0.7);
%! J = [-1.5*s1 - 0.5*s12, -0.5*s12; 1.5*c1 + 0.5*c12, 0.5*c12];
%! assert (ml_arm_jacobian (arm, q), J, 1e-12);
%!error id=motionlab:invalidArgument ml_arm_jacobian (ml_planar_arm ([1 1]), [0 Inf])
%!error <^q:> ml_arm_jacobian (ml_planar_arm ([1 1]), [0 Inf])
%!error <ml_arm_jacobian: not enough input arguments> ml_arm_jacobian ()
