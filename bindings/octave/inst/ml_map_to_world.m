function P = ml_map_to_world(m, C)
% ML_MAP_TO_WORLD  World centres of cells [row col] (1-based).
%   P = ml_map_to_world(m, C)
%
%   Example:
%     m = ml_grid_map(false(2, 3), 0.5, [-1 0]);
%     ml_map_to_world(m, [2 3])   % [0.25 0.75]
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_map_to_world: not enough input arguments (%d given, 2 needed); usage: P = ml_map_to_world(m, C)', nargin);
  end
  P = motionlab_mex('map_to_world', m, C);
end

%!test
%! % the centre of cell (row, col) is origin + ([col row] - 0.5) * res
%! m = ml_grid_map(false(2, 3), 0.5, [-1 0]);
%! assert (ml_map_to_world (m, [2 3; 1 1]), [0.25 0.75; -0.75 0.25], 1e-12);
%! assert (ml_map_to_cell (m, ml_map_to_world (m, [2 2])), [2 2]);
%!error id=motionlab:invalidArgument ml_map_to_world (ml_grid_map (false (2), 1), [1 NaN])
%!error <^C:> ml_map_to_world (ml_grid_map (false (2), 1), [1 NaN])
%!error <ml_map_to_world: not enough input arguments> ml_map_to_world ()
