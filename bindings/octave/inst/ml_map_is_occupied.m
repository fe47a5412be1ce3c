function b = ml_map_is_occupied(m, P)
% ML_MAP_IS_OCCUPIED  True where the cell holding a point is not known free.
%   b = ml_map_is_occupied(m, P)
%
%   P is n x 2 [x y]; b is n x 1 logical. Unknown cells and points outside
%   the map count as occupied.
%
%   Example:
%     m = ml_grid_map([false true], 1);
%     ml_map_is_occupied(m, [0.5 0.5; 1.5 0.5; 5 5])   % [false; true; true]
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_map_is_occupied: not enough input arguments (%d given, 2 needed); usage: b = ml_map_is_occupied(m, P)', nargin);
  end
  b = motionlab_mex('map_is_occupied', m, P);
end

%!test
%! m = ml_grid_map([false true], 1);
%! assert (ml_map_is_occupied (m, [0.5 0.5; 1.5 0.5; 5 5; -0.1 0.5]), [false; true; true; true]);
%!error id=motionlab:invalidArgument ml_map_is_occupied (ml_grid_map ([false true], 1), [0 NaN])
%!error <^P:> ml_map_is_occupied (ml_grid_map ([false true], 1), [0 NaN])
%!error <ml_map_is_occupied: not enough input arguments> ml_map_is_occupied ()
