function c = ml_p000_case(dof, mode, name)
% ML_P000_CASE  One of the eleven two-arm cases of paper 000 (tables 1, 2, 4).
%   c = ml_p000_case(dof, mode, name)
%   dof: '3dof' or '7dof'; mode: 'static' or 'dynamic'; name: 'I', 'II', ...
%   Returns a struct with fields name, cell (see ml_two_arm_cell), mode,
%   start_a, goal_a, start_b, goal_b (angles in radians) and paper (the
%   paper's segments, seconds and seconds per segment).
%   The table is the same as data/p000/cases.yaml (angles in degrees there);
%   a Python test checks that the two agree.
%
%   Example:
%     c = ml_p000_case('7dof', 'static', 'III');
%     r = ml_plan_fugatp(c.cell, c);
%
%   See also ml_plan_fugatp.
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_p000_case: not enough input arguments (%d given, 3 needed); usage: c = ml_p000_case(dof, mode, name)', nargin);
  end
  % dof mode name | start_a (deg) | goal_a | start_b (deg) | goal_b | paper: segments seconds per_segment
  T = {
    '3dof', 'static',  'I',   [90 0 0],                 [0 -2],        [0 0 0],                 [1.5 0],     [63 9 0.14]
    '3dof', 'static',  'II',  [90 0 0],                 [1.9 -0.5],    [0 0 0],                 [1.5 0],     [61 17 0.28]
    '3dof', 'static',  'III', [-35 20 15],              [1.95 0.5],    [0 0 0],                 [1.5 0],     [50 7 0.14]
    '7dof', 'static',  'I',   [90 0 0 0 0 0 0],         [0 -4],        [0 0 0 0 0 0 0],         [1.75 0],    [182 36 0.20]
    '7dof', 'static',  'II',  [90 0 0 0 0 0 0],         [2.75 -1.705], [0 0 0 0 0 0 0],         [1.75 0],    [177 34 0.19]
    '7dof', 'static',  'III', [90 0 0 0 0 0 0],         [3.5 -1.1],    [0 0 0 0 0 0 0],         [1.75 0],    [165 31 0.19]
    '7dof', 'static',  'IV',  [90 0 0 0 0 0 0],         [3.95 -0.45],  [0 0 0 0 0 0 0],         [1.75 0],    [199 40 0.20]
    '7dof', 'static',  'V',   [85 -25 -25 -35 0 0 0],   [2.75 -1.705], [0 0 0 0 0 0 0],         [1.75 0],    [170 35 0.20]
    '7dof', 'dynamic', 'I',   [-15 15 0 0 0 0 0],       [3.8 1],       [-15 15 0 0 0 0 0],      [1.95 -1],   [71 14 0.20]
    '7dof', 'dynamic', 'II',  [-90 0 0 0 0 0 0],        [0.5 3.5],     [-90 0 0 0 0 0 0],       [5.25 -3.5], [128 26 0.20]
    '7dof', 'dynamic', 'III', [90 0 0 0 0 0 0],         [3.8 -0.5],    [90 0 0 0 0 0 0],        [2 0.5],     [138 27 0.20]
  };
  % Same checks and messages as Python's scenarios.p000.case.
  if isnumeric(dof) && isscalar(dof) && any(dof == [3 7])
    dof = sprintf('%ddof', dof);
  end
  if ~ischar(dof) || size(dof, 1) > 1
    error('motionlab:invalidArgument', 'dof: must be ''3dof'' or ''7dof''');
  elseif ~any(strcmp(dof, {'3dof', '7dof'}))
    error('motionlab:invalidArgument', 'dof: must be ''3dof'' or ''7dof'', got ''%s''', dof);
  end
  if ~ischar(mode) || size(mode, 1) > 1
    error('motionlab:invalidArgument', 'mode: must be a string');
  end
  if ~ischar(name) || size(name, 1) > 1
    error('motionlab:invalidArgument', 'name: must be a string');
  end
  k = find(strcmp(T(:, 1), dof) & strcmp(T(:, 2), mode) & strcmp(T(:, 3), name), 1);
  if isempty(k)
    error('motionlab:invalidArgument', 'case: no case %s %s ''%s''', dof, mode, name);
  end
  if strcmp(dof, '3dof')
    L = 0.7 * ones(1, 3); xb = 3.6;
  else
    L = 0.6 * ones(1, 7); xb = 5.95;
  end
  cell = ml_two_arm_cell(ml_planar_arm(L), ml_planar_arm(L, [xb 0], pi));
  p = T{k, 8};
  c = struct('name', sprintf('%s %s %s', dof, mode, name), 'cell', cell, 'mode', mode, ...
             'start_a', T{k, 4} * pi / 180, 'goal_a', T{k, 5}, ...
             'start_b', T{k, 6} * pi / 180, 'goal_b', T{k, 7}, ...
             'paper', struct('segments', p(1), 'seconds', p(2), 'per_segment', p(3)));
end

%!test
%! c = ml_p000_case('3dof', 'static', 'I');
%! assert (c.name, '3dof static I');
%! assert (c.start_a, [pi/2 0 0], 1e-12);
%! assert (c.cell.arm_a.lengths, [0.7 0.7 0.7]);
%! assert (c.cell.arm_b.base, [3.6 0]);
%! % B's start, all zeros, points back along -x from its base
%! assert (ml_arm_end_effector (c.cell.arm_b, c.start_b), [3.6 - 2.1, 0], 1e-12);
%!test
%! c = ml_p000_case(7, 'dynamic', 'II');
%! assert (numel (c.start_a), 7);
%! assert (c.mode, 'dynamic');
%!error id=motionlab:invalidArgument ml_p000_case ('5dof', 'static', 'I')
%!error <^dof:> ml_p000_case ('5dof', 'static', 'I')
%!error <^case:> ml_p000_case ('3dof', 'static', 'IX')
%!error <ml_p000_case: not enough input arguments> ml_p000_case ()
