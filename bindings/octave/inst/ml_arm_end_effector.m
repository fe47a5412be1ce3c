function p = ml_arm_end_effector(arm, q)
% ML_ARM_END_EFFECTOR  Position of a planar arm's end effector.
%   p = ml_arm_end_effector(arm, q)
%   arm from ml_planar_arm, q: n joint angles (radians). p is 1 x 2; it is
%   the last row of ml_arm_fk(arm, q).
%
%   Example:
%     arm = ml_planar_arm([60 60], [100 0], 0);
%     ml_arm_end_effector(arm, [0 pi/2])   % [160 60]
%
%   See also ml_arm_fk, ml_arm_segments.
  p = motionlab_mex('arm_end_effector', arm, q);
end
