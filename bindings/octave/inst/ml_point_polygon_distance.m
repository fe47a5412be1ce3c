function d = ml_point_polygon_distance(p, vertices)
% ML_POINT_POLYGON_DISTANCE  Signed distance from a point to a convex polygon.
%   d = ml_point_polygon_distance(p, vertices)
%   vertices is k x 2 (either orientation; non-convex input is an error).
%   d.distance is negative inside; d.normal points from the polygon into
%   free space; d.witness_obstacle is the nearest boundary point.
%
%   Example:
%     d = ml_point_polygon_distance([2 0.5], [0 0; 1 0; 1 1; 0 1]);
%     d.distance      % 1
%
%   See also ml_point_robot, ml_complementarity_step.
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_point_polygon_distance: not enough input arguments (%d given, 2 needed); usage: d = ml_point_polygon_distance(p, vertices)', nargin);
  end
  d = motionlab_mex('point_polygon_distance', p, vertices);
end

%!test
%! d = ml_point_polygon_distance([2 0.5], [0 0; 1 0; 1 1; 0 1]);
%! assert (d.distance, 1, 1e-12);
%! assert (d.normal(:)', [1 0], 1e-12);
%! assert (d.witness_obstacle(:)', [1 0.5], 1e-12);
%! % inside: negative, the nearest side is y = 0
%! d = ml_point_polygon_distance([0.5 0.25], [0 0; 0 1; 1 1; 1 0]);
%! assert (d.distance, -0.25, 1e-12);
%! assert (d.normal(:)', [0 -1], 1e-12);
%!error id=motionlab:invalidArgument ml_point_polygon_distance ([2 0.5], [0 0; 2 0; 1 0.2; 2 2; 0 2])
%!error <^vertices:> ml_point_polygon_distance ([2 0.5], [0 0; 2 0; 1 0.2; 2 2; 0 2])
%!error <ml_point_polygon_distance: not enough input arguments> ml_point_polygon_distance ()
