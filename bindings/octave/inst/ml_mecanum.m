function base = ml_mecanum(varargin)
% ML_MECANUM  A four-mecanum-wheel base (KUKA youBot defaults), as a struct.
%   base = ml_mecanum()
%   base = ml_mecanum(r, half_wheelbase, half_track)
%   base = ml_mecanum('r', 0.0475, 'half_wheelbase', 0.228, 'half_track', 0.158)
%   (values first, in that order, then name/value pairs, as Python's Mecanum)
%   r: wheel radius (m); half_wheelbase: half the front-rear wheel distance;
%   half_track: half the left-right distance (the defaults above; ranges in
%   docs/options.md). Body frame x forward, y left; wheel order front-left,
%   front-right, rear-left, rear-right; a positive wheel speed rolls that
%   wheel forward.
%
%   Example:
%     base = ml_mecanum();
%     ml_mecanum_inverse(base, [0.3 0 0])   % all four wheels at 0.3/0.0475 rad/s
%
%   See also ml_mecanum_inverse, ml_mecanum_forward, ml_follow_path.
  base = motionlab_mex('mecanum', varargin{:});
end

%!test
%! base = ml_mecanum();
%! assert ([base.r base.half_wheelbase base.half_track], [0.0475 0.228 0.158]);
%! b = ml_mecanum(0.05, 0.2, 0.1);
%! assert ([b.r b.half_wheelbase b.half_track], [0.05 0.2 0.1]);
%!error id=motionlab:invalidArgument ml_mecanum (0)
%!error <^r:> ml_mecanum (0)
%!error <^r:> ml_mecanum ('r', 0)
%!test
%! b = ml_mecanum('half_track', 0.1);
%! assert ([b.r b.half_wheelbase b.half_track], [0.0475 0.228 0.1]);
%!error id=motionlab:invalidArgument ml_mecanum (1, 2, 3, 4)
