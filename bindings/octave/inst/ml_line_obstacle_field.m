function f = ml_line_obstacle_field(segments, goal, varargin)
% ML_LINE_OBSTACLE_FIELD  Potential field of straight-segment obstacles and a goal.
%   f = ml_line_obstacle_field(segments, goal)
%   f = ml_line_obstacle_field(segments, goal, 's', 2, 'r', 0.3, 'beta', 2, 'm', 10)
%
%   segments  kx4 rows [x0 y0 x1 y1], or [] for none.
%   goal      1x2 goal position.
%   Options: 's' distance of influence, 'r' distance of imminent contact
%   (0 < r < s), 'beta' slope in the influence zone, 'm' slope in the
%   contact zone (m > beta). For a point at distance DO from a segment:
%     Po = 0 (DO >= s), beta*(s - DO) (r <= DO < s), beta*(s - r) + m*(r - DO) (DO < r),
%   summed over the segments; the attractive part is |x - goal|.
%   Returns a struct (segments, goal, s, r, beta, m) for ml_lfield_potential,
%   ml_lfield_grid, ml_cspace_potential and ml_fitness_space.
%
%   Example:
%     f = ml_line_obstacle_field([3 7 7 3], [10 10]);
%     ml_lfield_potential(f, [5 5], 'part', 'repulsive')   % 6.4 = 2*(2-0.3) + 10*0.3
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_line_obstacle_field: not enough input arguments (%d given, 2 needed); usage: f = ml_line_obstacle_field(segments, goal)', nargin);
  end
  f = motionlab_mex('line_obstacle_field', segments, goal, varargin{:});
end

%!test
%! % on the segment (DO = 0): beta (s - r) + m r with the defaults s 2, r 0.3, beta 2, m 10
%! f = ml_line_obstacle_field([3 7 7 3], [10 10]);
%! assert (ml_lfield_potential (f, [5 5], 'part', 'repulsive'), 2*(2 - 0.3) + 10*0.3, 1e-12);
%! assert ([f.s f.r f.beta f.m], [2 0.3 2 10]);
%!error id=motionlab:invalidArgument ml_line_obstacle_field ([0 0 1 1], [5 5], 's', 1, 'r', 2)
%!error <^r:> ml_line_obstacle_field ([0 0 1 1], [5 5], 's', 1, 'r', 2)
%!error <ml_line_obstacle_field: not enough input arguments> ml_line_obstacle_field ()
