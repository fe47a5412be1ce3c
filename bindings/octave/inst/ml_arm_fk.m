function P = ml_arm_fk(arm, q)
% ML_ARM_FK  Forward kinematics of a planar arm: every joint point.
%   P = ml_arm_fk(arm, q)
%   arm from ml_planar_arm, q: n joint angles (radians). P is (n+1) x 2:
%   row 1 the base, last row the end effector.
%
%   Example:
%     arm = ml_planar_arm([2 1]);
%     ml_arm_fk(arm, [pi/2 -pi/2])   % [0 0; 0 2; 1 2]
%
%   See also ml_arm_fk_batch, ml_arm_jacobian.
  P = motionlab_mex('arm_fk', arm, q);
end
