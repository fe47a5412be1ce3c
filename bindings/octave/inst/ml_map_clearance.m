function D = ml_map_clearance(m)
% ML_MAP_CLEARANCE  Exact Euclidean distance transform of a map, in metres.
%   D = ml_map_clearance(m)
%
%   D(row, col) is the distance from the cell's centre to the nearest
%   blocked cell's centre (0 on blocked cells, Inf when none is blocked);
%   same layout as m.occupied (row 1 = lowest y).
%
%   Example:
%     ml_map_clearance(ml_grid_map([true false false false], 0.5))   % [0 0.5 1 1.5]
  if nargin < 1  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_map_clearance: not enough input arguments (%d given, 1 needed); usage: D = ml_map_clearance(m)', nargin);
  end
  D = motionlab_mex('map_clearance', m);
end

%!test
%! assert (ml_map_clearance (ml_grid_map ([true false false false], 0.5)), [0 0.5 1 1.5], 1e-12);
%! % exact Euclidean: the diagonal neighbour is sqrt(2) cells away
%! D = ml_map_clearance(ml_grid_map(logical([1 0; 0 0]), 1));
%! assert (D, [0 1; 1 sqrt(2)], 1e-12);
%! assert (ml_map_clearance (ml_grid_map (false (2), 1)), Inf (2));
%!error id=motionlab:invalidArgument ml_map_clearance (struct ('occupied', true))
%!error <^m> ml_map_clearance (struct ('occupied', true))
%!error <ml_map_clearance: not enough input arguments> ml_map_clearance ()
