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
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_arm_end_effector: not enough input arguments (%d given, 2 needed); usage: p = ml_arm_end_effector(arm, q)', nargin);
  end
  p = motionlab_mex('arm_end_effector', arm, q);
end

%!test
%! % link 1 along +x to (160, 0), link 2 turned a right angle: straight up 60
%! arm = ml_planar_arm([60 60], [100 0], 0);
%! assert (ml_arm_end_effector (arm, [0 pi/2]), [160 60], 1e-12);
%! q = [0.3 -1.1];
%! assert (ml_arm_end_effector (arm, q), [100 0] + 60 * [cos(0.3) + cos(-0.8), sin(0.3) + sin(-0.8)], 1e-12);
%!error id=motionlab:invalidArgument ml_arm_end_effector (ml_planar_arm ([1 1]), [NaN 0])
%!error <^q:> ml_arm_end_effector (ml_planar_arm ([1 1]), [NaN 0])
%!error <ml_arm_end_effector: not enough input arguments> ml_arm_end_effector ()
