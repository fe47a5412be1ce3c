function b = ml_map_polyline_collides(m, P)
% ML_MAP_POLYLINE_COLLIDES  Does a polyline cross a blocked cell?
%   b = ml_map_polyline_collides(m, P)
%
%   P is n x 2 vertices. Exact cell traversal of every segment; leaving the
%   map counts as a collision. Inflate the map first (ml_map_inflate) to
%   check a robot of non-zero radius.
%
%   Example:
%     m = ml_grid_map(logical([0 0 0; 0 1 0; 0 0 0]), 1);
%     ml_map_polyline_collides(m, [0.5 0.5; 2.5 0.5; 2.5 2.5])   % false
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_map_polyline_collides: not enough input arguments (%d given, 2 needed); usage: b = ml_map_polyline_collides(m, P)', nargin);
  end
  b = motionlab_mex('map_polyline_collides', m, P);
end

%!test
%! % around the blocked centre cell, through it, and out of the map
%! m = ml_grid_map(logical([0 0 0; 0 1 0; 0 0 0]), 1);
%! assert (ml_map_polyline_collides (m, [0.5 0.5; 2.5 0.5; 2.5 2.5]), false);
%! assert (ml_map_polyline_collides (m, [0.5 1.5; 2.5 1.5]), true);
%! assert (ml_map_polyline_collides (m, [0.5 0.5; 0.5 4]), true);
%!error id=motionlab:invalidArgument ml_map_polyline_collides (ml_grid_map (false (3), 1), [0 0 0])
%!error <^P:> ml_map_polyline_collides (ml_grid_map (false (3), 1), [0 0 0])
%!error <ml_map_polyline_collides: not enough input arguments> ml_map_polyline_collides ()
