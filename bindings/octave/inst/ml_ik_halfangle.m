function s = ml_ik_halfangle(L1, L2, targets, varargin)
% ML_IK_HALFANGLE  Closed-form IK of a 2-link arm (half-angle form), both branches.
%   s = ml_ik_halfangle(L1, L2, targets)
%   s = ml_ik_halfangle(L1, L2, targets, 'base', [x0 y0], 'base_angle', phi0)
%   s = ml_ik_halfangle(arm, targets)   a two-link arm of ml_planar_arm (its
%                                       lengths, base and base angle)
%   targets: m x 2. s.elbow_up and s.elbow_down are m x 2 rows [q1 q2]
%   (q2 <= 0 resp. q2 >= 0); s.reachable is m x 1 logical. Unreachable
%   targets give NaN angles. Boundary targets give q2 = 0 or +-pi exactly;
%   a target at the base (L1 == L2) gives q1 = 0.
%
%   Example:
%     s = ml_ik_halfangle(1, 1, [1 1; 3 0]);
%     s.elbow_up(1, :)               % [pi/2 -pi/2]
%     s.reachable'                   % [1 0]
%
%   See also ml_ik_jacobian.
  if nargin == 2 && isstruct (L1)
    % The arm form, as ik_jacobian takes it (a struct among three or more
    % arguments is a bad L1, which the gateway names).
    arm = L1;
    if ~isfield (arm, 'lengths') || ~isfield (arm, 'base') || ~isfield (arm, 'base_angle')
      error ('motionlab:invalidArgument', 'arm: expected a struct of ml_planar_arm (lengths, base, base_angle)');
    end
    if numel (arm.lengths) ~= 2
      error ('motionlab:invalidArgument', 'arm: the half-angle IK is for a two-link arm (this one has %d links); use ml_ik_jacobian', numel (arm.lengths));
    end
    s = motionlab_mex('ik_halfangle', arm.lengths(1), arm.lengths(2), L2, 'base', arm.base, 'base_angle', arm.base_angle);
    return;
  end
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_ik_halfangle: not enough input arguments (%d given, 3 needed); usage: s = ml_ik_halfangle(L1, L2, targets)', nargin);
  end
  s = motionlab_mex('ik_halfangle', L1, L2, targets, varargin{:});
end

%!test
%! % (1, 1) with unit links: elbow up (pi/2, -pi/2), elbow down (0, pi/2); (3, 0) is out of reach
%! s = ml_ik_halfangle(1, 1, [1 1; 3 0]);
%! assert (s.elbow_up(1, :), [pi/2 -pi/2], 1e-12);
%! assert (s.elbow_down(1, :), [0 pi/2], 1e-12);
%! assert (s.reachable(:)', [true false]);
%! assert (all (isnan (s.elbow_up(2, :))));
%!test
%! % both branches put the tip on the target (law of cosines, checked by forward kinematics)
%! s = ml_ik_halfangle(0.8, 0.5, [0.9 0.4]);
%! for q = [s.elbow_up; s.elbow_down]'
%!   tip = [0.8*cos(q(1)) + 0.5*cos(q(1)+q(2)), 0.8*sin(q(1)) + 0.5*sin(q(1)+q(2))];
%!   assert (tip, [0.9 0.4], 1e-12);
%! end
%!error id=motionlab:invalidArgument ml_ik_halfangle (-1, 1, [1 1])
%!error <^L1:> ml_ik_halfangle (-1, 1, [1 1])
%!error <ml_ik_halfangle: not enough input arguments> ml_ik_halfangle ()
%!test
%! % the arm form equals the lengths form with the arm's base and base angle
%! arm = ml_planar_arm([1 0.5], [1 2], 0.3);
%! a = ml_ik_halfangle(arm, [1.8 2.6]);
%! b = ml_ik_halfangle(1, 0.5, [1.8 2.6], 'base', [1 2], 'base_angle', 0.3);
%! assert (a.elbow_up, b.elbow_up, 0);
%! assert (a.elbow_down, b.elbow_down, 0);
%!error <arm: the half-angle IK is for a two-link arm> ml_ik_halfangle (ml_planar_arm ([1 1 1], [0 0], 0), [1 1])
