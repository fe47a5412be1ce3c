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
  J = motionlab_mex('arm_jacobian', arm, q);
end
