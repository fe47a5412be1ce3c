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
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_arm_fk: not enough input arguments (%d given, 2 needed); usage: P = ml_arm_fk(arm, q)', nargin);
  end
  P = motionlab_mex('arm_fk', arm, q);
end

%!test
%! arm = ml_planar_arm([2 1]);
%! assert (ml_arm_fk (arm, [pi/2 -pi/2]), [0 0; 0 2; 1 2], 1e-12);
%!test
%! % a mirrored arm (base angle pi) at zero angles points along -x
%! arm = ml_planar_arm([1 2], [5 1], pi);
%! assert (ml_arm_fk (arm, [0 0]), [5 1; 4 1; 2 1], 1e-12);
%!error id=motionlab:invalidArgument ml_arm_fk (ml_planar_arm ([2 1]), [0 0 0])
%!error <^q:> ml_arm_fk (ml_planar_arm ([2 1]), [0 0 0])
%!error <ml_arm_fk: not enough input arguments> ml_arm_fk ()
