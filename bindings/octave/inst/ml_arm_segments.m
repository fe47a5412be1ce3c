function S = ml_arm_segments(arm, q)
% ML_ARM_SEGMENTS  The links of a planar arm as segments, for distance queries.
%   S = ml_arm_segments(arm, q)
%   S is n x 4; row i is [ax ay bx by]: link i runs from joint point i
%   (ax, ay) to joint point i+1 (bx, by).
%
%   Example:
%     arm = ml_planar_arm([1 1]);
%     ml_arm_segments(arm, [0 pi/2])   % [0 0 1 0; 1 0 1 1]
%
%   See also ml_arm_fk.
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_arm_segments: not enough input arguments (%d given, 2 needed); usage: S = ml_arm_segments(arm, q)', nargin);
  end
  S = motionlab_mex('arm_segments', arm, q);
end

%!test
%! arm = ml_planar_arm([1 1]);
%! assert (ml_arm_segments (arm, [0 pi/2]), [0 0 1 0; 1 0 1 1], 1e-12);
%!error id=motionlab:invalidArgument ml_arm_segments (ml_planar_arm ([1 1]), 0)
%!error <^q:> ml_arm_segments (ml_planar_arm ([1 1]), 0)
%!error <ml_arm_segments: not enough input arguments> ml_arm_segments ()
