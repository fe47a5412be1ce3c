function f = ml_fugatp_fitness(arm, q, goal, lambda_ext)
% ML_FUGATP_FITNESS  Fitness of one pose in the simple-GA step (eq. 4, reconstructed).
%   f = ml_fugatp_fitness(arm, q, goal)
%   f = ml_fugatp_fitness(arm, q, goal, lambda_ext)     (default 0.05)
%   f = 1 / (1 + error + lambda_ext (1 - R / R_max)).
%
%   Example:
%     arm = ml_planar_arm([0.7 0.7 0.7]);
%     ml_fugatp_fitness(arm, [0 0 0], [2.1 0])   % 1: at the goal, fully stretched
%
%   See also ml_plan_fugatp, ml_fugatp_link_apf.
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_fugatp_fitness: not enough input arguments (%d given, 3 needed); usage: f = ml_fugatp_fitness(arm, q, goal)', nargin);
  end
  if nargin < 4
    f = motionlab_mex('fugatp_fitness', arm, q, goal);
  else
    f = motionlab_mex('fugatp_fitness', arm, q, goal, lambda_ext);
  end
end

%!test
%! % f = 1 / (1 + error + lambda (1 - R / R_max)), R the base-to-tip distance
%! arm = ml_planar_arm([0.7 0.7 0.7]);
%! assert (ml_fugatp_fitness (arm, [0 0 0], [2.1 0]), 1, 1e-12);
%! assert (ml_fugatp_fitness (arm, [0 0 0], [1.1 0]), 1/2, 1e-12);
%! % folded back to (-0.7, 0): R = 0.7 of 2.1
%! assert (ml_fugatp_fitness (arm, [0 pi 0], [-0.7 0], 0.3), 1 / (1 + 0.3 * (1 - 1/3)), 1e-12);
%!error id=motionlab:invalidArgument ml_fugatp_fitness (ml_planar_arm ([1 1]), [0 0], [1 1], -1)
%!error <^lambda_ext:> ml_fugatp_fitness (ml_planar_arm ([1 1]), [0 0], [1 1], -1)
%!error <ml_fugatp_fitness: not enough input arguments> ml_fugatp_fitness ()
