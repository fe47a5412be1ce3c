function tr = ml_plan_arm_trajectory(arm, f, start, varargin)
% ML_PLAN_ARM_TRAJECTORY  Paper 001's pipeline: field path -> IK -> joint splines.
%   tr = ml_plan_arm_trajectory(arm, f, start)
%   tr = ml_plan_arm_trajectory(arm, f, start, 'n_nodes', 10, 'elbow', 'up', 'v_max', 1)
%   arm: 2-link arm from ml_planar_arm; f: field from ml_potential_field;
%   start: 1 x 2 start of the end effector. The end effector's path comes
%   from ml_plan_gradient (its options step, goal_tol, max_iterations,
%   escape, seed, n_walk, max_escapes, oscillation_lag and progress_window
%   are accepted too; defaults and ranges in table plan_arm_trajectory of
%   docs/options.md); n_nodes
%   points along it get half-angle IK on one elbow branch; a clamped cubic
%   spline per joint runs through them, timed so the fastest joint just
%   reaches v_max.
%   tr.status is 'ok', 'path_failed' (planner stuck; see tr.path.status) or
%   'unreachable' (node tr.unreachable_node is outside the workspace).
%   tr.nodes are the points tr.path.path(tr.node_index, :); node_index and
%   unreachable_node count from 1 (unreachable_node is 0 when all are
%   reachable; Python's are 0-based, -1 for none).
%   tr.spline works with ml_spline_eval and with Octave's ppval.
%
%   'max_iter', the old spelling of 'max_iterations', is still accepted for one
%   release (warning motionlab:deprecated).
%
%   Example:
%     arm = ml_planar_arm([60 60], [100 0], 0);
%     f = ml_potential_field([100 100], [30 10; 30 50; 50 10]);
%     tr = ml_plan_arm_trajectory(arm, f, [0 0], 'n_nodes', 8);
%     q = ml_spline_eval(tr.spline, tr.t_nodes);   % equals tr.q_nodes
%
%   See also ml_plan_gradient, ml_ik_halfangle, ml_cubic_spline.
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_plan_arm_trajectory: not enough input arguments (%d given, 3 needed); usage: tr = ml_plan_arm_trajectory(arm, f, start)', nargin);
  end
  tr = motionlab_mex('plan_arm_trajectory', arm, f, start, varargin{:});
end

%!test
%! arm = ml_planar_arm([60 60], [100 0], 0);
%! f = ml_potential_field([100 100], [30 10; 30 50; 50 10]);
%! tr = ml_plan_arm_trajectory(arm, f, [0 0], 'n_nodes', 8);
%! assert (tr.status, 'ok');
%! % every node's joint angles put the tip on that node (forward kinematics by hand);
%! % elbow 'up' is q2 <= 0
%! q = tr.q_nodes;
%! tip = [100 0] + 60 * [cos(q(:,1)) + cos(q(:,1) + q(:,2)), sin(q(:,1)) + sin(q(:,1) + q(:,2))];
%! assert (tip, tr.nodes, 1e-8);
%! assert (all (q(:, 2) <= 0));
%! % the splines run through the nodes at equal spacing ts; the fastest joint just reaches v_max = 1
%! assert (ml_spline_eval (tr.spline, tr.t_nodes), q, 1e-9);
%! assert (diff (tr.t_nodes), tr.ts * ones (7, 1), 1e-12);
%! v = ml_spline_eval(tr.spline, linspace(0, tr.t_nodes(end), 4001), 1);
%! assert (max (abs (v(:))), 1, 1e-4);
%!error id=motionlab:invalidArgument ml_plan_arm_trajectory (ml_planar_arm ([60 60], [100 0], 0), ml_potential_field ([100 100], []), [0 0], 'n_nodes', 1)
%!error <^n_nodes:> ml_plan_arm_trajectory (ml_planar_arm ([60 60], [100 0], 0), ml_potential_field ([100 100], []), [0 0], 'n_nodes', 1)
%!error <ml_plan_arm_trajectory: not enough input arguments> ml_plan_arm_trajectory ()
