function q = ml_cspace_axis(resolution)
% ML_CSPACE_AXIS  Joint values sampled by the C-space maps.
%   q = ml_cspace_axis(resolution)
%
%   The centres -pi + (k + 1/2)*2*pi/n, k = 0..n-1, of n equal cells that
%   cover [-pi, pi) (1 x n). Every map of ml_cspace_map, ml_cspace_potential
%   and ml_fitness_space is sampled at these values.
%
%   Example:
%     ml_cspace_axis(4) / pi     % [-0.75 -0.25 0.25 0.75]
  if nargin < 1
    q = motionlab_mex('cspace_axis');
  else
    q = motionlab_mex('cspace_axis', resolution);
  end
end

%!test
%! assert (ml_cspace_axis (4), pi * [-0.75 -0.25 0.25 0.75], 1e-12);
%! q = ml_cspace_axis(3);
%! assert (q, [-2*pi/3 0 2*pi/3], 1e-12);
%!error id=motionlab:invalidArgument ml_cspace_axis (0)
%!error <^resolution:> ml_cspace_axis (0)
%!error <called with too many inputs> ml_cspace_axis (8, 1)
