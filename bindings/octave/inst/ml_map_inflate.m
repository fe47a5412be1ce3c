function m2 = ml_map_inflate(m, radius)
% ML_MAP_INFLATE  Grow the obstacles of a map by a robot radius.
%   m2 = ml_map_inflate(m, radius)
%
%   Every free cell whose centre lies within radius metres of a blocked
%   cell's centre becomes occupied (an exact disc, from the distance transform).
%
%   Example:
%     occ = false(5); occ(3, 3) = true;
%     nnz(ml_map_inflate(ml_grid_map(occ, 1), 1.5).occupied)   % 9
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_map_inflate: not enough input arguments (%d given, 2 needed); usage: m2 = ml_map_inflate(m, radius)', nargin);
  end
  m2 = motionlab_mex('map_inflate', m, radius);
end

%!test
%! % the cells whose centres lie within 1.5 of the centre cell: the 3 x 3 block;
%! % within 2 also the four at distance 2
%! occ = false(5); occ(3, 3) = true;
%! m = ml_grid_map(occ, 1);
%! assert (nnz (ml_map_inflate (m, 1.5).occupied), 9);
%! assert (nnz (ml_map_inflate (m, 2).occupied), 13);
%! assert (ml_map_inflate (m, 0).occupied, occ);
%!error id=motionlab:invalidArgument ml_map_inflate (ml_grid_map (false (2), 1), -1)
%!error <^radius:> ml_map_inflate (ml_grid_map (false (2), 1), -1)
%!error <ml_map_inflate: not enough input arguments> ml_map_inflate ()
