function test_pipeline()
% Tests of ml_plan_arm_trajectory, ml_arm_end_effector and ml_arm_segments.
  id = 'motionlab:invalidArgument';
  arm = ml_planar_arm([60 60], [100 0], 0);
  f = ml_potential_field([100 100], [30 10; 30 50; 50 10]);

  tr = ml_plan_arm_trajectory(arm, f, [0 0], 'n_nodes', 8, 'v_max', 0.5);
  assert(strcmp(tr.status, 'ok'));
  assert(strcmp(tr.path.status, 'reached'));
  assert(size(tr.q_nodes), [8 2]);
  assert(tr.node_index(1) == 1 && tr.node_index(end) == rows(tr.path.path));
  % the spline passes through the joint nodes, whose FK is the Cartesian node
  Q = ml_spline_eval(tr.spline, tr.t_nodes);
  assert(max(abs(Q(:) - tr.q_nodes(:))) < 1e-9);
  for i = 1:8
    p = ml_arm_end_effector(arm, tr.q_nodes(i, :));
    assert(norm(p - tr.nodes(i, :)) < 1e-8);
  end
  assert(all(tr.q_nodes(:, 2) <= 1e-12));              % elbow up
  assert(abs(max(tr.spline.max_velocity) - 0.5) < 1e-9);  % fastest joint at v_max
  % Octave's own ppval agrees with ml_spline_eval
  V = ppval(tr.spline, tr.t_nodes(:)');
  assert(max(abs(V(:) - reshape(Q', [], 1))) < 1e-9);

  down = ml_plan_arm_trajectory(arm, f, [0 0], 'elbow', 'down');
  assert(all(down.q_nodes(:, 2) >= -1e-12));

  short = ml_planar_arm([30 30], [100 0], 0);
  u = ml_plan_arm_trajectory(short, f, [0 0]);
  assert(strcmp(u.status, 'unreachable') && u.unreachable_node == 1);
  trap = ml_potential_field([100 100], [50 50]);
  s = ml_plan_arm_trajectory(arm, trap, [0 0]);
  assert(strcmp(s.status, 'path_failed') && ~strcmp(s.path.status, 'reached'));

  % end effector and segments against closed forms
  assert(norm(ml_arm_end_effector(arm, [0 pi/2]) - [160 60]) < 1e-12);
  S = ml_arm_segments(ml_planar_arm([1 1]), [0 pi/2]);
  assert(max(max(abs(S - [0 0 1 0; 1 0 1 1]))) < 1e-12);

  ml_assert_error(@() ml_plan_arm_trajectory(arm, f, [30 10]), id, 'start');
  ml_assert_error(@() ml_plan_arm_trajectory(arm, f, [0 0], 'elbow', 'left'), id, 'elbow');
  ml_assert_error(@() ml_plan_arm_trajectory(arm, f, [0 0], 'n_nodes', 1), id, 'n_nodes');
  ml_assert_error(@() ml_plan_arm_trajectory(arm, f, [0 0], 'v_max', -1), id, 'v_max');
  ml_assert_error(@() ml_plan_arm_trajectory(arm, f, [0 0], 'bogus', 1), id, 'bogus');
  ml_assert_error(@() ml_plan_arm_trajectory(ml_planar_arm([1 1 1]), f, [0 0]), id, 'arm');
  ml_assert_error(@() ml_arm_end_effector(arm, [0 NaN]), id, 'q');
  ml_assert_error(@() ml_arm_segments(arm, [0 0 0]), id, 'q');
end
