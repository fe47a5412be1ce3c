function robot = ml_point_robot(polygons, circles, varargin)
% ML_POINT_ROBOT  Point-mass robot among convex polygons and circles.
%   robot = ml_point_robot(polygons, circles)
%   robot = ml_point_robot(polygons, circles, 'mass', 1)
%
%   polygons is a cell array of k x 2 vertex matrices of convex polygons
%   (either orientation; stored counter-clockwise), or {}; circles is a
%   k x 3 matrix of rows [x y r], or []. The result is a validated struct
%   (kind = 'point', polygons, circles, mass) for ml_complementarity_step and
%   ml_propagate.
%
%   Example:
%     floor = [-9 -1; 9 -1; 9 0; -9 0];
%     robot = ml_point_robot({floor}, [2 1 0.5]);
%     r = ml_complementarity_step(robot, [0 0.015], [0 -1]);
%     disp(r.q')   % 0 0.0100
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_point_robot: not enough input arguments (%d given, 2 needed); usage: robot = ml_point_robot(polygons, circles)', nargin);
  end
  robot = motionlab_mex('point_robot', polygons, circles, varargin{:});
end

%!test
%! % a clockwise square is stored counter-clockwise: positive shoelace area
%! robot = ml_point_robot({[0 0; 0 1; 1 1; 1 0]}, [2 1 0.5], 'mass', 2);
%! assert (robot.kind, 'point');
%! assert (robot.mass, 2);
%! V = robot.polygons{1};
%! area = sum (V(:, 1) .* V([2:end 1], 2) - V([2:end 1], 1) .* V(:, 2)) / 2;
%! assert (area, 1, 1e-12);
%! assert (robot.circles, [2 1 0.5]);
%!error id=motionlab:invalidArgument ml_point_robot ({}, [2 1 -0.5])
%!error <^circles:> ml_point_robot ({}, [2 1 -0.5])
%!error <ml_point_robot: not enough input arguments> ml_point_robot ()
