function r = ml_plan_fugatp(cell, case_, varargin)
% ML_PLAN_FUGATP  Fuzzy-GA trajectory planner for two arms (paper 000).
%   r = ml_plan_fugatp(cell, case)
%   r = ml_plan_fugatp(cell, case, 'seed', 0, 'fuzzy', true, 'ga', true, ...)
%   cell: struct from ml_two_arm_cell; case: struct with start_a, goal_a,
%   start_b, goal_b (radians; end-effector goals) and mode ('static': B
%   frozen, 'dynamic': both arms move), e.g. from ml_p000_case.
%   Options (name/value): seed (default 0), dt (segment duration of
%   r.trajectory, default 0.05 s) and the planner's options, the
%   plan_fugatp table of docs/options.md (names, defaults, ranges), e.g.
%   'variant' 'enhanced' (with our additions; 'paper': the simple GA on
%   eq. 4 plus the fuzzy units only, with kappa 1, correction_gain 4,
%   s 0.35 unless given), 'max_segments' 3000, 'bits' 5, 'population' 30,
%   'generations' 25, 'goal_tol' 0.01, fuzzy, ga, dq_max, kappa, ...
%   Returns a struct: status ('reached', 'collision', 'oscillation',
%   'local_minimum' or 'max_iterations'), segments, q_a, q_b ((segments+1)
%   x n), dq_ga_a/b, dq_fuzzy_a/b, dq_a/b (segments x n), error_a/b,
%   min_distance (per segment), start_distance, evaluations and trajectory
%   (times, q, qd, qdd with A's joints first).
%
%   Example:
%     c = ml_p000_case('3dof', 'static', 'I');
%     r = ml_plan_fugatp(c.cell, c, 'seed', 1);
%     r.status            % 'reached'
%     p = ml_plan_fugatp(c.cell, c, 'seed', 1, 'variant', 'paper');
%
%   See also ml_p000_case, ml_two_arm_cell.
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_plan_fugatp: not enough input arguments (%d given, 2 needed); usage: r = ml_plan_fugatp(cell, case)', nargin);
  end
  r = motionlab_mex('plan_fugatp', cell, case_, varargin{:});
end

%!test
%! % reached means A's tip (forward kinematics here) ends within goal_tol = 0.01 of its goal,
%! % and no link of A ever touched B (min_distance > 0)
%! c = ml_p000_case('3dof', 'static', 'I');
%! r = ml_plan_fugatp(c.cell, c, 'seed', 1);
%! assert (r.status, 'reached');
%! tip = ml_arm_end_effector(c.cell.arm_a, r.q_a(end, :));
%! assert (norm (tip - c.goal_a) <= 0.01);
%! assert (min (r.min_distance) > 0);
%! assert (r.q_a(1, :), c.start_a, 1e-12);
%! assert (rows (r.q_a), r.segments + 1);
%! % static mode: B stays where it started
%! assert (r.q_b, repmat (c.start_b, rows (r.q_b), 1), 1e-12);
%!error id=motionlab:invalidArgument ml_plan_fugatp (ml_p000_case ('3dof', 'static', 'I').cell, ml_p000_case ('3dof', 'static', 'I'), 'seed', -1)
%!error <^seed:> ml_plan_fugatp (ml_p000_case ('3dof', 'static', 'I').cell, ml_p000_case ('3dof', 'static', 'I'), 'seed', -1)
%!error <ml_plan_fugatp: not enough input arguments> ml_plan_fugatp ()
