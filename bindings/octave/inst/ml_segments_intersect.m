function tf = ml_segments_intersect(p0, p1, q0, q1)
% ML_SEGMENTS_INTERSECT  True when two closed segments share a point.
%   tf = ml_segments_intersect(p0, p1, q0, q1)
%
%   Example:
%     ml_segments_intersect([0 0], [2 2], [0 2], [2 0])   % true
%
%   See also ml_segment_segment_distance.
  if nargin < 4  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_segments_intersect: not enough input arguments (%d given, 4 needed); usage: tf = ml_segments_intersect(p0, p1, q0, q1)', nargin);
  end
  tf = motionlab_mex('segments_intersect', p0, p1, q0, q1);
end

%!test
%! assert (ml_segments_intersect ([0 0], [2 2], [0 2], [2 0]), true);
%! assert (ml_segments_intersect ([0 0], [1 0], [0 1], [1 1]), false);
%! % closed segments: touching at an end point counts
%! assert (ml_segments_intersect ([0 0], [1 0], [1 0], [1 1]), true);
%!error id=motionlab:invalidArgument ml_segments_intersect ([0 0], [1 1], [0 1], [NaN 1])
%!error <^q1:> ml_segments_intersect ([0 0], [1 1], [0 1], [NaN 1])
%!error <ml_segments_intersect: not enough input arguments> ml_segments_intersect ()
