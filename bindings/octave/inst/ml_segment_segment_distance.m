function r = ml_segment_segment_distance(p0, p1, q0, q1)
% ML_SEGMENT_SEGMENT_DISTANCE  Distance between segments [p0, p1] and [q0, q1].
%   r = ml_segment_segment_distance(p0, p1, q0, q1)
%   r.distance, witness points r.p (first segment, parameter r.s) and r.q
%   (second segment, parameter r.t), and r.direction, the unit vector from q
%   to p. Crossing segments give distance 0.
%
%   Example:
%     r = ml_segment_segment_distance([0 1], [2 1], [1 -1], [1 0]);
%     r.distance      % 1
%
%   See also ml_point_segment_distance.
  if nargin < 4  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_segment_segment_distance: not enough input arguments (%d given, 4 needed); usage: r = ml_segment_segment_distance(p0, p1, q0, q1)', nargin);
  end
  r = motionlab_mex('segment_segment_distance', p0, p1, q0, q1);
end

%!test
%! % the second segment ends one unit below the first
%! r = ml_segment_segment_distance([0 1], [2 1], [1 -1], [1 0]);
%! assert (r.distance, 1, 1e-12);
%! assert ([r.p(:)' r.q(:)'], [1 1 1 0], 1e-12);
%! assert ([r.s r.t], [0.5 1], 1e-12);
%! assert (r.direction(:)', [0 1], 1e-12);
%! assert (ml_segment_segment_distance ([0 0], [2 2], [0 2], [2 0]).distance, 0, 1e-12);
%!error id=motionlab:invalidArgument ml_segment_segment_distance ([0 0], [1 1 1], [0 1], [1 1])
%!error <^p1:> ml_segment_segment_distance ([0 0], [1 1 1], [0 1], [1 1])
%!error <ml_segment_segment_distance: not enough input arguments> ml_segment_segment_distance ()
