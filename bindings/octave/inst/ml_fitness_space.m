function fs = ml_fitness_space(arm, f, goal, varargin)
% ML_FITNESS_SPACE  GA fitness 1/(Po + exp(error)) over the 2-dof C-space.
%   fs = ml_fitness_space(arm, f, goal)
%   fs = ml_fitness_space(arm, f, goal, 'resolution', n, 'samples_per_link', S)
%   (defaults and ranges: table fitness_space of docs/options.md)
%
%   error = |fk(q) - goal|, Po as in ml_cspace_potential. Returns a struct:
%     F, Po    n x n (rows q2, columns q1)
%     q1, q2   1 x n axes (cell centres)
%     maxima   k x 3 rows [q1 q2 value] of the local maxima, highest first
%              (a maximum dominates every cell within 2 cells; angles wrap).
%   Away from obstacles the two maxima are the two inverse-kinematics solutions.
%
%   Example:
%     arm = ml_planar_arm([1 1]);
%     f = ml_line_obstacle_field([], [0 0]);
%     fs = ml_fitness_space(arm, f, [1.7 0.5]);
%     fs.maxima(:, 1:2)     % close to ml_ik_halfangle(1, 1, [1.7 0.5])
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_fitness_space: not enough input arguments (%d given, 3 needed); usage: fs = ml_fitness_space(arm, f, goal)', nargin);
  end
  fs = motionlab_mex('fitness_space', arm, f, goal, varargin{:});
end

%!test
%! % no obstacles: F = 1 / exp(error) <= 1, with its two maxima next to the two IK
%! % solutions of (1.7, 0.5) (law of cosines, here by hand)
%! arm = ml_planar_arm([1 1]);
%! fs = ml_fitness_space(arm, ml_line_obstacle_field([], [0 0]), [1.7 0.5], 'resolution', 64);
%! assert (max (fs.F(:)) <= 1);
%! assert (fs.Po, zeros (64));
%! c2 = (1.7^2 + 0.5^2 - 2) / 2;
%! for q2 = [acos(c2), -acos(c2)]
%!   q1 = atan2 (0.5, 1.7) - atan2 (sin (q2), 1 + cos (q2));
%!   d = min (hypot (fs.maxima(1:2, 1) - q1, fs.maxima(1:2, 2) - q2));
%!   assert (d < 2*pi/64);
%! end
%!error id=motionlab:invalidArgument ml_fitness_space (ml_planar_arm ([1 1]), ml_line_obstacle_field ([], [0 0]), [1 NaN])
%!error <^goal:> ml_fitness_space (ml_planar_arm ([1 1]), ml_line_obstacle_field ([], [0 0]), [1 NaN])
%!error <ml_fitness_space: not enough input arguments> ml_fitness_space ()
