function [dq, inputs] = ml_fugatp_correction(arm, q, goal, start_error, other, q_other, varargin)
% ML_FUGATP_CORRECTION  Fuzzy correction of an arm at its proposed pose.
%   [dq, inputs] = ml_fugatp_correction(arm, q, goal, start_error, other, q_other)
%   [dq, inputs] = ml_fugatp_correction(arm, q, goal, start_error, other, q_other, 'name', value, ...)
%   dq is the correction in radians after distal propagation; inputs is
%   n x 3 with each unit's inputs (side, apf, error).
%
%   Example:
%     a = ml_planar_arm([0.7 0.7 0.7]); b = ml_planar_arm([0.7 0.7 0.7], [3.6 0], pi);
%     [dq, in] = ml_fugatp_correction(a, [0.3 -0.1 -0.1], [1.9 -0.5], 2.0, b, [0 0 0]);
%     dq(1) > 0      % A lies just above B: turned further up
%
%   See also ml_fugatp_link_apf, ml_plan_fugatp.
  if nargin < 6  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_fugatp_correction: not enough input arguments (%d given, 6 needed); usage: [dq, inputs] = ml_fugatp_correction(arm, q, goal, start_error, other, q_other)', nargin);
  end
  [dq, inputs] = motionlab_mex('fugatp_correction', arm, q, goal, start_error, other, q_other, varargin{:});
end

%!test
%! % A lies just above B: the correction turns A's first joint further up, away from B
%! a = ml_planar_arm([0.7 0.7 0.7]); b = ml_planar_arm([0.7 0.7 0.7], [3.6 0], pi);
%! [dq, in] = ml_fugatp_correction(a, [0.3 -0.1 -0.1], [1.9 -0.5], 2.0, b, [0 0 0]);
%! assert (size (dq), [3 1]);
%! assert (size (in), [3 3]);
%! assert (dq(1) > 0);
%! % the inputs lie in the units' universes: side in [-1, 1], apf and error in [0, 1]
%! assert (all (abs (in(:, 1)) <= 1) && all (in(:, 2:3)(:) >= 0 & in(:, 2:3)(:) <= 1));
%!error id=motionlab:invalidArgument ml_fugatp_correction (ml_planar_arm ([1 1]), [0 0], [1 1], -1, ml_planar_arm ([1 1], [3 0], pi), [0 0])
%!test
%! % (%!error <pattern> cannot check this name: test() cuts messages after "error:")
%! try
%!   ml_fugatp_correction(ml_planar_arm([1 1]), [0 0], [1 1], -1, ml_planar_arm([1 1], [3 0], pi), [0 0]);
%!   msg = '';
%! catch e
%!   msg = e.message;
%! end
%! assert (strncmp (msg, 'start_error:', 12));
%!error <ml_fugatp_correction: not enough input arguments> ml_fugatp_correction ()
