function arm = ml_planar_arm(lengths, base, base_angle)
% ML_PLANAR_ARM  An n-link planar serial chain, as a struct.
%   arm = ml_planar_arm(lengths)
%   arm = ml_planar_arm(lengths, base, base_angle)
%   lengths: n link lengths (> 0); base: [x0 y0] (default [0 0]);
%   base_angle: direction of the zero configuration in radians (default 0,
%   pi for a mirrored arm). Joint i turns link i relative to link i-1.
%   Returns a struct with fields lengths (1 x n), base (1 x 2), base_angle.
%
%   Example:
%     arm = ml_planar_arm([60 60], [100 0], 0);
%     ml_arm_fk(arm, [0 0])     % [100 0; 160 0; 220 0]
%
%   See also ml_arm_fk, ml_arm_jacobian, ml_ik_jacobian.
  if nargin < 1  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_planar_arm: not enough input arguments (%d given, 1 needed); usage: arm = ml_planar_arm(lengths)', nargin);
  end
  if nargin < 2
    arm = motionlab_mex('planar_arm', lengths);
  elseif nargin < 3
    arm = motionlab_mex('planar_arm', lengths, base);
  else
    arm = motionlab_mex('planar_arm', lengths, base, base_angle);
  end
end

%!test
%! arm = ml_planar_arm([60 60], [100 0], 0);
%! assert (arm.lengths, [60 60]);
%! assert (arm.base, [100 0]);
%! assert (arm.base_angle, 0);
%! assert (ml_arm_fk (arm, [0 0]), [100 0; 160 0; 220 0], 1e-12);
%!test
%! arm = ml_planar_arm([1 2 3]);
%! assert (arm.base, [0 0]);
%! assert (arm.base_angle, 0);
%!error id=motionlab:invalidArgument ml_planar_arm ([1 0])
%!error <^lengths:> ml_planar_arm ([1 0])
%!error <ml_planar_arm: not enough input arguments> ml_planar_arm ()
