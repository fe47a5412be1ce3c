function m = ml_grid_map(occupied, resolution, origin)
% ML_GRID_MAP  Occupancy grid map from a logical matrix.
%   m = ml_grid_map(occupied, resolution)
%   m = ml_grid_map(occupied, resolution, [x0 y0])
%
%   occupied    height x width logical; ROW 1 IS THE LOWEST y (flipud of an
%               image whose first row is the top).
%   resolution  cell side in metres.
%   origin      world position of the lower-left corner of cell (1, 1).
%   Returns a struct with fields occupied, unknown, resolution, origin,
%   width, height that the ml_map_* functions, ml_astar and
%   ml_via_point_cost accept. Cell (row, col) covers
%   x in origin(1) + [col-1, col)*resolution, y in origin(2) + [row-1, row)*resolution.
%
%   Example:
%     occ = false(4, 6); occ(1, 6) = true;
%     m = ml_grid_map(occ, 0.5, [-1 2]);
%     ml_map_is_occupied(m, [1.9 2.1])   % true: lowest row, last column
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_grid_map: not enough input arguments (%d given, 2 needed); usage: m = ml_grid_map(occupied, resolution)', nargin);
  end
  if nargin < 3
    m = motionlab_mex('grid_map', occupied, resolution);
  else
    m = motionlab_mex('grid_map', occupied, resolution, origin);
  end
end

%!test
%! % cell (1, 6) covers x in -1 + [2.5, 3) and y in 2 + [0, 0.5)
%! occ = false(4, 6); occ(1, 6) = true;
%! m = ml_grid_map(occ, 0.5, [-1 2]);
%! assert ([m.width m.height m.resolution], [6 4 0.5]);
%! assert (m.origin, [-1 2]);
%! assert (ml_map_is_occupied (m, [1.9 2.1; 1.4 2.1; 1.9 2.6]), [true; false; false]);
%!error id=motionlab:invalidArgument ml_grid_map (false (3), 0)
%!error <^resolution:> ml_grid_map (false (3), 0)
%!error <ml_grid_map: not enough input arguments> ml_grid_map ()
