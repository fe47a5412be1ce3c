function F = ml_field_force(f, P, varargin)
% ML_FIELD_FORCE  Force F = -grad U of a field at the rows of P.
%   F = ml_field_force(f, P)                   % mx2, [Fx Fy] per row
%   F = ml_field_force(f, P, 'part', 'repulsive')        % or 'attractive'
%
%   f  struct from ml_potential_field;  P  mx2 points [x y].
%   Inside an obstacle the force is finite and points out of it.
%
%   Example:
%     f = ml_potential_field([0 0], []);
%     ml_field_force(f, [3 4])   % [-3 -4]
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_field_force: not enough input arguments (%d given, 2 needed); usage: F = ml_field_force(f, P)', nargin);
  end
  F = motionlab_mex('field_force', f, P, varargin{:});
end

%!test
%! f = ml_potential_field([0 0], []);
%! assert (ml_field_force (f, [3 4]), [-3 -4], 1e-12);
%! % in the cone the pull has the constant size zeta d = 20
%! assert (ml_field_force (f, [30 40]), -20 * [0.6 0.8], 1e-9);
%!test
%! % F = -grad U, checked by central differences of the potential
%! f = ml_potential_field([100 100], [30 10; 30 50; 50 10]);
%! P = [35 12; 20 40; 60 30]; h = 1e-5;
%! F = ml_field_force(f, P);
%! dUx = (ml_field_potential (f, P + [h 0]) - ml_field_potential (f, P - [h 0])) / (2*h);
%! dUy = (ml_field_potential (f, P + [0 h]) - ml_field_potential (f, P - [0 h])) / (2*h);
%! assert (F, -[dUx dUy], 1e-5 * max (1, max (abs (F(:)))));
%!error id=motionlab:invalidArgument ml_field_force (ml_potential_field ([0 0], []), [1 2 3])
%!error <^P:> ml_field_force (ml_potential_field ([0 0], []), [1 2 3])
%!error <ml_field_force: not enough input arguments> ml_field_force ()
