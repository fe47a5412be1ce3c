function test_ik()
% Tests of ml_ik_jacobian and ml_ik_halfangle against closed forms,
% statuses and bad input.
  id = 'motionlab:invalidArgument';

  % --- ml_ik_jacobian -----------------------------------------------------
  arm = ml_planar_arm([60 60], [100 0], 0);
  r = ml_ik_jacobian(arm, [150 50], [0.5 0.5]);
  assert(strcmp(r.status, 'converged'));
  P = ml_arm_fk(arm, r.q);
  assert(norm(P(end, :) - [150 50]) <= 1e-10);
  assert(abs(r.error - norm(P(end, :) - [150 50])) < 1e-15);
  assert(size(r.q), [1 2]);
  assert(islogical(r.limited) && ~r.limited);
  assert(r.iterations >= 1);

  % 7-link round trips
  arm7 = ml_planar_arm([1 0.9 0.8 0.7 0.6 0.5 0.4], [0.1 0.2], 0.3);
  rand('seed', 7);
  for k = 1:20
    qt = (rand(1, 7) - 0.5) * 2 * pi;
    Pt = ml_arm_fk(arm7, qt);
    r = ml_ik_jacobian(arm7, Pt(end, :), (rand(1, 7) - 0.5) * 2 * pi, 'tol', 1e-10);
    if norm(Pt(end, :) - arm7.base) < 0.95 * sum(arm7.lengths)
      assert(strcmp(r.status, 'converged'));
      P = ml_arm_fk(arm7, r.q);
      assert(norm(P(end, :) - Pt(end, :)) <= 1e-10);
    end
  end

  % unreachable: beyond reach, closest configuration stretched toward target
  r = ml_ik_jacobian(arm, [300 0], [0.5 0.5]);
  assert(strcmp(r.status, 'unreachable'));
  assert(r.error, 80, 1e-6);
  r = ml_ik_jacobian(arm, [220.001 0], [0.5 0.5], 'tol', 0.1);
  assert(strcmp(r.status, 'unreachable'));
  % singular: stretched start, error along the arm, fixed damping (as given)
  r = ml_ik_jacobian(ml_planar_arm([1 1]), [1.5 0], [0 0], 'damping', 0);
  assert(strcmp(r.status, 'singular'));
  assert(r.error, 0.5, 1e-15);
  % adaptive damping reshapes that start into the two-link solution
  r = ml_ik_jacobian(ml_planar_arm([1 1]), [1.5 0], [0 0]);
  assert(strcmp(r.status, 'converged'));
  assert(abs(r.q(2)), acos((1.5^2 - 2) / 2), 1e-9);
  % one undamped step = q0 + J^-1 e (2 links, square J)
  a2 = ml_planar_arm([1.2 0.9]);
  q0 = [0.4 0.9]; t = [0.6 1.4];
  J = ml_arm_jacobian(a2, q0); P0 = ml_arm_fk(a2, q0);
  r = ml_ik_jacobian(a2, t, q0, 'damping', 0, 'max_iterations', 1);
  assert(r.iterations, 1);
  assert(r.q, q0 + (J \ (t - P0(end, :))')', 1e-12);
  % the old spelling 'max_iter': the same result, with a motionlab:deprecated warning
  lastwarn('');
  r_old = ml_ik_jacobian(a2, t, q0, 'damping', 0, 'max_iter', 1);
  [~, wid] = lastwarn();
  assert(strcmp(wid, 'motionlab:deprecated'));
  assert(isequal(r_old.q, r.q) && r_old.iterations == 1);
  ml_assert_error(@() ml_ik_jacobian(a2, t, q0, 'max_iter', 1, 'max_iterations', 1), id, 'max_iterations');
  % joint limits: |q2| <= 0.5 blocks a target that needs |q2| = 1
  a11 = ml_planar_arm([1 1]);
  rt = sqrt(2 + 2*cos(1));
  r = ml_ik_jacobian(a11, [rt 0], [0.2 0.3], 'lower', [-Inf -0.5], 'upper', [Inf 0.5]);
  assert(r.limited);
  assert(strcmp(r.status, 'joint_limit'));
  assert(abs(r.q(2)), 0.5);
  assert(r.error, sqrt(2 + 2*cos(0.5)) - rt, 1e-6);
  % reshape_singular_start, false: the stretched start stays, J' e = 0, error |220 - 180|
  a60 = ml_planar_arm([60 60], [100 0], 0);
  r = ml_ik_jacobian(a60, [180 0], [0 0], 'reshape_singular_start', false);
  assert(strcmp(r.status, 'singular'));
  assert(r.error, 40, 1e-12);
  r = ml_ik_jacobian(a60, [180 0], [0 0]);
  assert(strcmp(r.status, 'converged') && r.iterations == 0);
  % explicit adaptive damping
  r = ml_ik_jacobian(arm, [150 50], [0.5 0.5], 'damping', []);
  assert(strcmp(r.status, 'converged'));

  ml_assert_error(@() ml_ik_jacobian(arm, [NaN 0], [0 0]), id, 'target');
  ml_assert_error(@() ml_ik_jacobian(arm, [1 0 0], [0 0]), id, 'target');
  ml_assert_error(@() ml_ik_jacobian(arm, [150 50], [0 0 0]), id, 'q0');
  ml_assert_error(@() ml_ik_jacobian(arm, [150 50], [0 Inf]), id, 'q0');
  ml_assert_error(@() ml_ik_jacobian(arm, [150 50], [0 0], 'tol', 0), id, 'tol');
  ml_assert_error(@() ml_ik_jacobian(arm, [150 50], [0 0], 'tol', -1), id, 'tol');
  ml_assert_error(@() ml_ik_jacobian(arm, [150 50], [0 0], 'max_iterations', 0), id, 'max_iterations');
  ml_assert_error(@() ml_ik_jacobian(arm, [150 50], [0 0], 'max_iterations', 2.5), id, 'max_iterations');
  ml_assert_error(@() ml_ik_jacobian(arm, [150 50], [0 0], 'damping', -1), id, 'damping');
  ml_assert_error(@() ml_ik_jacobian(arm, [150 50], [0 0], 'lower', [1 1], 'upper', [0 0]), id, 'lower');
  ml_assert_error(@() ml_ik_jacobian(arm, [150 50], [0 0], 'lower', [0 NaN]), id, 'lower');
  ml_assert_error(@() ml_ik_jacobian(arm, [150 50], [0 0], 'upper', [1 2 3]), id, 'upper');
  ml_assert_error(@() ml_ik_jacobian(arm, [150 50], [0 0], 'tolerance', 1), id, 'tolerance');
  ml_assert_error(@() ml_ik_jacobian(arm, [150 50], [0 0], 'tol'), id, 'options');

  % --- ml_ik_halfangle ----------------------------------------------------
  L1 = 1.5; L2 = 1.0;
  T = [2.5 0; 0 0.5; 1 1; 3 0; 0.1 0.1];
  s = ml_ik_halfangle(L1, L2, T);
  assert(size(s.elbow_up), [5 2]);
  assert(s.reachable', logical([1 1 1 0 0]));
  assert(s.elbow_up(1, 2) == 0 && s.elbow_down(1, 2) == 0);
  assert(s.elbow_up(2, 2) == -pi && s.elbow_down(2, 2) == pi);
  assert(all(isnan(s.elbow_up(4, :))) && all(isnan(s.elbow_down(5, :))));
  % textbook formulas with Octave's atan2
  x = 1; y = 1; r2 = x^2 + y^2;
  q2 = 2 * atan2(sqrt((L1+L2)^2 - r2), sqrt(r2 - (L1-L2)^2));
  q1 = atan2(y, x) - atan2(L2*sin(q2), L1 + L2*cos(q2));
  assert(s.elbow_down(3, :), [q1 q2], 1e-13);
  assert(s.elbow_up(3, 2), -q2, 1e-13);
  % FK round trip of both branches, with a base offset and base angle
  a = ml_planar_arm([L1 L2], [100 -3], 0.8);
  th = linspace(-pi, pi, 13)'; rr = linspace(0.6, 2.4, 13)';
  T = [100 + rr .* cos(th), -3 + rr .* sin(th)];
  s = ml_ik_halfangle(L1, L2, T, 'base', [100 -3], 'base_angle', 0.8);
  assert(all(s.reachable));
  for i = 1:rows(T)
    Pu = ml_arm_fk(a, s.elbow_up(i, :)); Pd = ml_arm_fk(a, s.elbow_down(i, :));
    assert(Pu(end, :), T(i, :), 1e-11);
    assert(Pd(end, :), T(i, :), 1e-11);
    assert(s.elbow_up(i, 2) < 0 && s.elbow_down(i, 2) > 0);
  end
  % single target
  s1 = ml_ik_halfangle(1, 1, [1 1]);
  assert(s1.elbow_up, [pi/2 -pi/2], 1e-14);
  assert(s1.reachable);

  ml_assert_error(@() ml_ik_halfangle(0, 1, [1 0]), id, 'L1');
  ml_assert_error(@() ml_ik_halfangle(1, NaN, [1 0]), id, 'L2');
  ml_assert_error(@() ml_ik_halfangle(1, 1, [1 0 0]), id, 'targets');
  ml_assert_error(@() ml_ik_halfangle(1, 1, [NaN 0]), id, 'targets');
  ml_assert_error(@() ml_ik_halfangle(1, 1, [1 0], 'base', [Inf 0]), id, 'base');
  ml_assert_error(@() ml_ik_halfangle(1, 1, [1 0], 'base_angle', NaN), id, 'base_angle');
  ml_assert_error(@() ml_ik_halfangle(1, 1, [1 0], 'origin', [0 0]), id, 'origin');
end
