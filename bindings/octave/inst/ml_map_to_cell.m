function C = ml_map_to_cell(m, P)
% ML_MAP_TO_CELL  Cells [row col] (1-based) containing world points.
%   C = ml_map_to_cell(m, P)
%
%   P is n x 2 [x y]; C is n x 2, so m.occupied(C(i,1), C(i,2)) is the
%   state of point i. Points outside the map give indices outside
%   1..height, 1..width.
%
%   Example:
%     m = ml_grid_map(false(2, 3), 0.5, [-1 0]);
%     ml_map_to_cell(m, [-1 0; 0.49 0.99])   % [1 1; 2 3]
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_map_to_cell: not enough input arguments (%d given, 2 needed); usage: C = ml_map_to_cell(m, P)', nargin);
  end
  C = motionlab_mex('map_to_cell', m, P);
end

%!test
%! % column = floor((x - x0) / res) + 1, row = floor((y - y0) / res) + 1
%! m = ml_grid_map(false(2, 3), 0.5, [-1 0]);
%! assert (ml_map_to_cell (m, [-1 0; 0.49 0.99; -0.6 0.2]), [1 1; 2 3; 1 1]);
%!error id=motionlab:invalidArgument ml_map_to_cell (ml_grid_map (false (2), 1), [Inf 0])
%!error <^P:> ml_map_to_cell (ml_grid_map (false (2), 1), [Inf 0])
%!error <ml_map_to_cell: not enough input arguments> ml_map_to_cell ()
