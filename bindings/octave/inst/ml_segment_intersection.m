function x = ml_segment_intersection(p0, p1, q0, q1)
% ML_SEGMENT_INTERSECTION  The single crossing point of two segments.
%   x = ml_segment_intersection(p0, p1, q0, q1)
%   x is 2 x 1, or [] when the segments are disjoint, parallel or collinear.
%
%   Example:
%     ml_segment_intersection([0 0], [2 2], [0 2], [2 0])   % [1; 1]
%
%   See also ml_segments_intersect, ml_segment_segment_distance.
  if nargin < 4  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_segment_intersection: not enough input arguments (%d given, 4 needed); usage: x = ml_segment_intersection(p0, p1, q0, q1)', nargin);
  end
  x = motionlab_mex('segment_intersection', p0, p1, q0, q1);
end

%!test
%! assert (ml_segment_intersection ([0 0], [2 2], [0 2], [2 0]), [1; 1], 1e-12);
%! assert (ml_segment_intersection ([0 0], [4 0], [1 -1], [1 3]), [1; 0], 1e-12);
%! assert (isempty (ml_segment_intersection ([0 0], [1 0], [0 1], [1 1])));
%! assert (isempty (ml_segment_intersection ([0 0], [1 1], [2 2], [3 0])));
%!error id=motionlab:invalidArgument ml_segment_intersection ([0 0], [1 1], [0 1], [1 Inf])
%!error <^q1:> ml_segment_intersection ([0 0], [1 1], [0 1], [1 Inf])
%!error <ml_segment_intersection: not enough input arguments> ml_segment_intersection ()
