function P = ml_arm_fk_batch(arm, Q)
% ML_ARM_FK_BATCH  Forward kinematics for many configurations at once.
%   P = ml_arm_fk_batch(arm, Q)
%   Q is m x n (one configuration per row); P is m x (n+1) x 2 with
%   P(i, j, :) the j-th joint point of configuration i.
%
%   Example:
%     arm = ml_planar_arm([1 1]);
%     P = ml_arm_fk_batch(arm, [0 0; pi 0]);
%     squeeze(P(:, end, :))          % [2 0; -2 0]
%
%   See also ml_arm_fk.
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_arm_fk_batch: not enough input arguments (%d given, 2 needed); usage: P = ml_arm_fk_batch(arm, Q)', nargin);
  end
  P = motionlab_mex('arm_fk_batch', arm, Q);
end

%!test
%! arm = ml_planar_arm([1 1]);
%! P = ml_arm_fk_batch (arm, [0 0; pi 0; pi/2 pi/2]);
%! assert (size (P), [3 3 2]);
%! assert (squeeze (P(:, end, :)), [2 0; -2 0; -1 1], 1e-12);
%! assert (squeeze (P(3, :, :)), [0 0; 0 1; -1 1], 1e-12);
%!error id=motionlab:invalidArgument ml_arm_fk_batch (ml_planar_arm ([1 1]), [0 0 0])
%!error <^Q:> ml_arm_fk_batch (ml_planar_arm ([1 1]), [0 0 0])
%!error <ml_arm_fk_batch: not enough input arguments> ml_arm_fk_batch ()
