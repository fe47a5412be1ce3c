function P = ml_fugatp_link_apf(arm, q, other, q_other, varargin)
% ML_FUGATP_LINK_APF  Potential of the other arm's links on links i..n of an arm.
%   P = ml_fugatp_link_apf(arm, q, other, q_other)
%   P = ml_fugatp_link_apf(arm, q, other, q_other, 'name', value, ...)
%   P(i) is the largest line-obstacle potential over the pairs (link k >= i
%   of arm, any link of other). Options: the planner's, e.g. 's', 'r',
%   'beta', 'm'.
%
%   Example:
%     cell = ml_two_arm_cell(ml_planar_arm([0.7 0.7 0.7]), ml_planar_arm([0.7 0.7 0.7], [3.6 0], pi));
%     ml_fugatp_link_apf(cell.arm_a, [pi/2 0 0], cell.arm_b, [0 0 0])   % zeros: far apart
%
%   See also ml_fugatp_correction, ml_plan_fugatp.
  if nargin < 4  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_fugatp_link_apf: not enough input arguments (%d given, 4 needed); usage: P = ml_fugatp_link_apf(arm, q, other, q_other)', nargin);
  end
  P = motionlab_mex('fugatp_link_apf', arm, q, other, q_other, varargin{:});
end

%!test
%! % A straight up, B stretched towards A's base: B's tip is 1.5 from A's links, far
%! % beyond the influence distance, so nothing repels
%! cell = ml_two_arm_cell(ml_planar_arm([0.7 0.7 0.7]), ml_planar_arm([0.7 0.7 0.7], [3.6 0], pi));
%! assert (ml_fugatp_link_apf (cell.arm_a, [pi/2 0 0], cell.arm_b, [0 0 0]), zeros (3, 1));
%!test
%! % close arms: P(i) is a maximum over links i..n, so it cannot grow with i
%! cell = ml_two_arm_cell(ml_planar_arm([0.7 0.7 0.7]), ml_planar_arm([0.7 0.7 0.7], [3.6 0], pi));
%! P = ml_fugatp_link_apf(cell.arm_a, [0 0 0], cell.arm_b, [0 0 0]);
%! assert (P(1) > 0);
%! assert (all (diff (P) <= 0));
%!error id=motionlab:invalidArgument ml_fugatp_link_apf (ml_planar_arm ([1 1]), [0 0 0], ml_planar_arm ([1 1]), [0 0])
%!error <^q:> ml_fugatp_link_apf (ml_planar_arm ([1 1]), [0 0 0], ml_planar_arm ([1 1]), [0 0])
%!error <ml_fugatp_link_apf: not enough input arguments> ml_fugatp_link_apf ()
