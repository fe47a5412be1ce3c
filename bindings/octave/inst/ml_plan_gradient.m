function p = ml_plan_gradient(f, start, varargin)
% ML_PLAN_GRADIENT  Gradient-descent path on a potential field.
%   p = ml_plan_gradient(f, start)
%   p = ml_plan_gradient(f, start, 'step', 1, 'goal_tol', 1, 'max_iterations', 5000, ...
%                        'escape', false, 'seed', 0, 'n_walk', 20, 'max_escapes', 10, ...
%                        'oscillation_lag', 8, 'progress_window', 100)
%   (the defaults; ranges in table plan_gradient of docs/options.md)
%
%   Steps x <- x + step*F/|F| from start until |x - goal| < goal_tol. Stuck
%   points: no step/2 of progress in progress_window steps, or back within
%   step/2 of a point visited oscillation_lag or more steps earlier; with
%   'escape', true a stuck descent random-walks n_walk steps (seeded), at
%   most max_escapes times.
%   The result struct has fields
%     path            kx2, the start, every step, the last point
%     status          'reached', 'local_minimum', 'oscillation' or 'max_iterations'
%     iterations      steps taken (random-walk steps included)
%     escapes         random walks made (when 'escape' is true)
%     final_distance  |last point - goal|
%     walk_segments   wx2 rows [first last] (1-based, inclusive): path(first:last, :)
%                     is a random walk
%
%   'max_iter', the old spelling of 'max_iterations', is still accepted for one
%   release (warning motionlab:deprecated).
%
%   Example:
%     f = ml_potential_field([100 100], [30 10; 30 50; 50 10]);
%     p = ml_plan_gradient(f, [0 0]);
%     ml_plot_path(p, 'path.png', 'field', f); disp(p.status)   % reached
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_plan_gradient: not enough input arguments (%d given, 2 needed); usage: p = ml_plan_gradient(f, start)', nargin);
  end
  p = motionlab_mex('plan_gradient', f, start, varargin{:});
end

%!test
%! % no obstacles: unit steps straight at the goal, stopping once closer than goal_tol
%! f = ml_potential_field([10 0], []);
%! p = ml_plan_gradient(f, [0 0], 'step', 1, 'goal_tol', 1);
%! assert (p.status, 'reached');
%! assert (p.path, [(0:10)' zeros(11, 1)], 1e-9);
%! assert (p.final_distance < 1);
%!test
%! % an obstacle on the straight line: the forces cancel on it and the descent stalls
%! f = ml_potential_field([100 0], [50 0]);
%! p = ml_plan_gradient(f, [0 0]);
%! assert (any (strcmp (p.status, {'local_minimum', 'oscillation'})));
%! assert (p.final_distance > 1);
%!error id=motionlab:invalidArgument ml_plan_gradient (ml_potential_field ([10 0], []), [0 0], 'step', 0)
%!error <^step:> ml_plan_gradient (ml_potential_field ([10 0], []), [0 0], 'step', 0)
%!error <ml_plan_gradient: not enough input arguments> ml_plan_gradient ()
