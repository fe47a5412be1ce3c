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
  U = motionlab_mex('field_potential', f, P, varargin{:});
end
