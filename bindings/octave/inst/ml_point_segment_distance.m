function r = ml_point_segment_distance(p, a, b)
% ML_POINT_SEGMENT_DISTANCE  Distance from a point to the segment [a, b].
%   r = ml_point_segment_distance(p, a, b)
%   r.distance, r.closest (nearest point of the segment), r.t (closest =
%   a + t (b - a)), r.direction (unit vector from closest toward p; the left
%   normal of a -> b when p lies on the segment).
%
%   Example:
%     r = ml_point_segment_distance([1 1], [0 0], [2 0]);
%     r.distance      % 1
%
%   See also ml_segment_segment_distance, ml_segments_intersect.
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_point_segment_distance: not enough input arguments (%d given, 3 needed); usage: r = ml_point_segment_distance(p, a, b)', nargin);
  end
  r = motionlab_mex('point_segment_distance', p, a, b);
end

%!test
%! r = ml_point_segment_distance([1 1], [0 0], [2 0]);
%! assert ([r.distance r.t], [1 0.5], 1e-12);
%! assert (r.closest(:)', [1 0], 1e-12);
%! assert (r.direction(:)', [0 1], 1e-12);
%! % beyond the end b the nearest point is b
%! r = ml_point_segment_distance([3 1], [0 0], [2 0]);
%! assert ([r.distance r.t], [sqrt(2) 1], 1e-12);
%!error id=motionlab:invalidArgument ml_point_segment_distance ([1 NaN], [0 0], [2 0])
%!error <^p:> ml_point_segment_distance ([1 NaN], [0 0], [2 0])
%!error <ml_point_segment_distance: not enough input arguments> ml_point_segment_distance ()
