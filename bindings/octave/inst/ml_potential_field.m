function f = ml_potential_field(goal, obstacles, varargin)
% ML_POTENTIAL_FIELD  Artificial potential field of a point robot (goal + obstacles).
%   f = ml_potential_field(goal, obstacles)
%   f = ml_potential_field(goal, obstacles, 'zeta', 1, 'd', 20, 'eta', 2e4, 'rho0', 15)
%
%   goal       1x2 goal position.
%   obstacles  kx2 points [x y], kx3 circles [x y R], or [] for none.
%   Options: 'zeta' attractive gain, 'd' distance where the parabolic bowl
%   becomes a cone, 'eta' repulsive gain, 'rho0' distance of influence
%   (measured from a circle's rim); all positive (table PotentialField of
%   docs/options.md).
%   Returns a struct with fields goal, obstacles, zeta, d, eta, rho0 that the
%   ml_field_* functions and ml_plan_gradient accept. The goal must lie
%   outside every obstacle.
%
%   Example:
%     f = ml_potential_field([100 100], [30 10; 30 50; 50 10]);
%     ml_field_potential(f, [103 104])   % 12.5 = 0.5*zeta*5^2
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_potential_field: not enough input arguments (%d given, 2 needed); usage: f = ml_potential_field(goal, obstacles)', nargin);
  end
  f = motionlab_mex('potential_field', goal, obstacles, varargin{:});
end

%!test
%! % inside distance d of the goal the bowl is 0.5 zeta |x - goal|^2
%! f = ml_potential_field([100 100], [30 10; 30 50; 50 10]);
%! assert (ml_field_potential (f, [103 104]), 12.5, 1e-12);
%! assert (f.goal, [100 100]);
%! assert (size (f.obstacles), [3 2]);
%!error id=motionlab:invalidArgument ml_potential_field ([30 10], [30 10 5])
%!error <^goal:> ml_potential_field ([30 10], [30 10 5])
%!error <ml_potential_field: not enough input arguments> ml_potential_field ()
