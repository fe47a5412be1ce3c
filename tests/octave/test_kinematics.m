function test_kinematics()
% Tests of ml_planar_arm, ml_arm_fk, ml_arm_fk_batch, ml_arm_jacobian
% against closed forms, finite differences and bad input.
  id = 'motionlab:invalidArgument';

  % --- ml_planar_arm ------------------------------------------------------
  arm = ml_planar_arm([60 60], [100 0], 0);
  assert(isstruct(arm));
  assert(arm.lengths, [60 60]);
  assert(arm.base, [100 0]);
  assert(arm.base_angle, 0);
  a0 = ml_planar_arm([1 2]);
  assert(a0.base, [0 0]);
  assert(a0.base_angle, 0);
  ml_assert_error(@() ml_planar_arm([1 -1]), id, 'lengths');
  ml_assert_error(@() ml_planar_arm([1 0]), id, 'lengths');
  ml_assert_error(@() ml_planar_arm([]), id, 'lengths');
  ml_assert_error(@() ml_planar_arm([1 NaN]), id, 'lengths');
  ml_assert_error(@() ml_planar_arm([1 1], [0 Inf]), id, 'base');
  ml_assert_error(@() ml_planar_arm([1 1], [0 0 0]), id, 'base');
  ml_assert_error(@() ml_planar_arm([1 1], [0 0], NaN), id, 'base_angle');

  % --- ml_arm_fk: hand-computed poses ------------------------------------
  assert(ml_arm_fk(arm, [0 0]), [100 0; 160 0; 220 0], 1e-12);
  assert(ml_arm_fk(ml_planar_arm([2 1]), [pi/2 -pi/2]), [0 0; 0 2; 1 2], 1e-14);
  % mirrored three-link arm: absolute link angles pi, 3pi/2, 2pi
  arm3 = ml_planar_arm([1 2 3], [1 2], pi);
  assert(ml_arm_fk(arm3, [0 pi/2 pi/2]), [1 2; 0 2; 0 0; 3 0], 1e-14);
  % closed form x = L1 c1 + L2 c12
  q = [0.7 -1.9];
  P = ml_arm_fk(a0, q);
  assert(P(end, :), [cos(q(1)) + 2*cos(sum(q)), sin(q(1)) + 2*sin(sum(q))], 1e-14);
  ml_assert_error(@() ml_arm_fk(arm, [0 0 0]), id, 'q');
  ml_assert_error(@() ml_arm_fk(arm, [0 NaN]), id, 'q');
  ml_assert_error(@() ml_arm_fk(struct('lengths', [1 1]), [0 0]), id, 'arm');
  ml_assert_error(@() ml_arm_fk(42, [0 0]), id, 'arm');

  % --- ml_arm_fk_batch ----------------------------------------------------
  Q = [0 0; pi 0; 0.3 -0.4];
  B = ml_arm_fk_batch(a0, Q);
  assert(size(B), [3 3 2]);
  for i = 1:3
    assert(squeeze(B(i, :, :)), ml_arm_fk(a0, Q(i, :)), 0);
  end
  assert(squeeze(B(2, end, :))', [-3 0], 1e-14);
  ml_assert_error(@() ml_arm_fk_batch(a0, [0 0 0]), id, 'Q');
  ml_assert_error(@() ml_arm_fk_batch(a0, [0 Inf]), id, 'Q');

  % --- ml_arm_jacobian ----------------------------------------------------
  J = ml_arm_jacobian(a0, [0 0]);
  assert(J, [0 0; 3 2], 1e-15);
  L1 = 1; L2 = 2; q = [0.4 1.1];
  J = ml_arm_jacobian(a0, q);
  assert(J, [-L1*sin(q(1)) - L2*sin(sum(q)), -L2*sin(sum(q)); ...
              L1*cos(q(1)) + L2*cos(sum(q)),  L2*cos(sum(q))], 1e-14);
  % finite differences on a 4-link arm
  arm4 = ml_planar_arm([0.5 1.2 0.7 0.3], [0.2 -0.1], 0.6);
  q = [0.3 -1.2 2.0 0.5];
  J = ml_arm_jacobian(arm4, q);
  assert(size(J), [2 4]);
  h = 1e-6;
  for i = 1:4
    dq = zeros(1, 4); dq(i) = h;
    Pp = ml_arm_fk(arm4, q + dq); Pm = ml_arm_fk(arm4, q - dq);
    assert(J(:, i), ((Pp(end, :) - Pm(end, :)) / (2*h))', 1e-7);
  end
  ml_assert_error(@() ml_arm_jacobian(arm4, [0 0]), id, 'q');
end
