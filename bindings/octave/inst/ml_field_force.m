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
  F = motionlab_mex('field_force', f, P, varargin{:});
end
