function s = ml_ik_halfangle(L1, L2, targets, varargin)
% ML_IK_HALFANGLE  Closed-form IK of a 2-link arm (half-angle form), both branches.
%   s = ml_ik_halfangle(L1, L2, targets)
%   s = ml_ik_halfangle(L1, L2, targets, 'base', [x0 y0], 'base_angle', phi0)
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
  s = motionlab_mex('ik_halfangle', L1, L2, targets, varargin{:});
end
