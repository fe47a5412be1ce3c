function cell = ml_two_arm_cell(arm_a, arm_b)
% ML_TWO_ARM_CELL  Two planar arms sharing one workspace, as a struct.
%   cell = ml_two_arm_cell(arm_a, arm_b)
%   arm_a, arm_b: arm structs made by ml_planar_arm. Each arm treats the
%   other's links as moving segment obstacles in ml_plan_fugatp.
%   Returns a struct with fields arm_a and arm_b.
%
%   Example (the 3-dof cell of paper 000, B mirrored at x = 3.6):
%     a = ml_planar_arm([0.7 0.7 0.7]);
%     b = ml_planar_arm([0.7 0.7 0.7], [3.6 0], pi);
%     cell = ml_two_arm_cell(a, b);
%
%   See also ml_plan_fugatp, ml_p000_case, ml_planar_arm.
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_two_arm_cell: not enough input arguments (%d given, 2 needed); usage: cell = ml_two_arm_cell(arm_a, arm_b)', nargin);
  end
  cell = motionlab_mex('two_arm_cell', arm_a, arm_b);
end

%!test
%! a = ml_planar_arm([0.7 0.7 0.7]);
%! b = ml_planar_arm([0.7 0.7 0.7], [3.6 0], pi);
%! cell = ml_two_arm_cell(a, b);
%! assert (cell.arm_a.lengths, a.lengths);
%! assert (cell.arm_b.base, [3.6 0]);
%! assert (cell.arm_b.base_angle, pi);
%!error id=motionlab:invalidArgument ml_two_arm_cell (ml_planar_arm ([1 1]), struct ('lengths', [1 -1]))
%!error <^arm_b> ml_two_arm_cell (ml_planar_arm ([1 1]), struct ('lengths', [1 -1]))
%!error <ml_two_arm_cell: not enough input arguments> ml_two_arm_cell ()
