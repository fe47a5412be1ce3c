function U = ml_field_potential(f, P, varargin)
% ML_FIELD_POTENTIAL  Potential U of a field at the rows of P.
%   U = ml_field_potential(f, P)               % total potential, mx1
%   U = ml_field_potential(f, P, 'part', 'attractive')   % or 'repulsive'
%
%   f  struct from ml_potential_field;  P  mx2 points [x y].
%   Inside an obstacle U is Inf.
%
%   Example:
%     f = ml_potential_field([0 0], []);
%     ml_field_potential(f, [3 4; 0 0])   % [12.5; 0]
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_field_potential: not enough input arguments (%d given, 2 needed); usage: U = ml_field_potential(f, P)', nargin);
  end
  U = motionlab_mex('field_potential', f, P, varargin{:});
end

%!test
%! f = ml_potential_field([0 0], []);
%! assert (ml_field_potential (f, [3 4; 0 0]), [12.5; 0], 1e-12);
%! % beyond d = 20 the cone: zeta d |x - goal| - zeta d^2 / 2
%! assert (ml_field_potential (f, [30 40]), 20 * 50 - 200, 1e-9);
%!test
%! % repulsion of a point at distance 10 < rho0 = 15: eta / 2 (1/10 - 1/15)^2
%! f = ml_potential_field([100 100], [0 0], 'eta', 2e4, 'rho0', 15);
%! assert (ml_field_potential (f, [10 0], 'part', 'repulsive'), 1e4 * (1/10 - 1/15)^2, 1e-9);
%! assert (ml_field_potential (f, [20 0], 'part', 'repulsive'), 0);
%! g = ml_potential_field([100 100], [10 10 2]);
%! assert (ml_field_potential (g, [10 10]), Inf);
%!error id=motionlab:invalidArgument ml_field_potential (ml_potential_field ([0 0], []), [1 2], 'part', 'both')
%!error <^part:> ml_field_potential (ml_potential_field ([0 0], []), [1 2], 'part', 'both')
%!error <ml_field_potential: not enough input arguments> ml_field_potential ()
