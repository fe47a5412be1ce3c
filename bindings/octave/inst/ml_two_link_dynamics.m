function arm = ml_two_link_dynamics(circles, varargin)
% ML_TWO_LINK_DYNAMICS  Gravity-free planar 2R arm among circles.
%   arm = ml_two_link_dynamics(circles)
%   arm = ml_two_link_dynamics(circles, 'm1', 1, 'm2', 1, 'l1', 1, 'l2', 1, ...
%                              'r1', 0.5, 'r2', 0.5, 'I1', I1, 'I2', I2)
%   (the defaults; I1 = I2 = 1/12, uniform rods; docs/options.md lists the ranges)
%
%   Base at the origin; masses m1, m2, lengths l1, l2, centre-of-mass
%   distances r1, r2 from the proximal joint, inertias I1, I2 about the
%   centres (uniform rods by default). circles is k x 3 [x y r]; every
%   (circle, link) pair is a contact. Returns a validated struct (kind = 'two_link', circles, m1, ..., I2) for
%   ml_complementarity_step and ml_propagate.
%
%   Example:
%     arm = ml_two_link_dynamics([1.2 0.9 0.3; -0.5 1.0 0.25]);
%     p = ml_propagate(arm, [0.2 0.3], [0 0], 'q_goal', [2.5 -0.5], ...
%                      'Kp', 3*eye(2), 'Kd', 4*eye(2), 'duration', 2);
%     ml_plot_path(p.q, 'q.png', 'xlabel', 'q1 [rad]', 'ylabel', 'q2 [rad]');   % the joint-space path
  if nargin < 1  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_two_link_dynamics: not enough input arguments (%d given, 1 needed); usage: arm = ml_two_link_dynamics(circles)', nargin);
  end
  arm = motionlab_mex('two_link_dynamics', circles, varargin{:});
end

%!test
%! % defaults: unit rods, centres of mass at the middle, I = m l^2 / 12
%! arm = ml_two_link_dynamics([1.2 0.9 0.3]);
%! assert (arm.kind, 'two_link');
%! assert ([arm.m1 arm.m2 arm.l1 arm.l2 arm.r1 arm.r2], [1 1 1 1 0.5 0.5]);
%! assert ([arm.I1 arm.I2], [1 1] / 12, 1e-15);
%! assert (arm.circles, [1.2 0.9 0.3]);
%!test
%! % gravity-free and at rest with no input: a step changes nothing
%! arm = ml_two_link_dynamics([5 5 0.3]);
%! r = ml_complementarity_step(arm, [0.2 0.3], [0 0]);
%! assert (r.q(:)', [0.2 0.3], 1e-12);
%!error id=motionlab:invalidArgument ml_two_link_dynamics ([1.2 0.9 0.3], 'm1', -1)
%!error <^m1:> ml_two_link_dynamics ([1.2 0.9 0.3], 'm1', -1)
%!error <ml_two_link_dynamics: not enough input arguments> ml_two_link_dynamics ()
