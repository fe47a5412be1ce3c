function w = ml_mecanum_inverse(base, twist)
% ML_MECANUM_INVERSE  Wheel speeds (rad/s) of a mecanum base for a body twist.
%   w = ml_mecanum_inverse(base, twist)
%   twist: [vx vy wz] (1 x 4 result) or m x 3 rows (m x 4 result); with
%   k = half_wheelbase + half_track:
%     w_fl = (vx - vy - k wz)/r,  w_fr = (vx + vy + k wz)/r,
%     w_rl = (vx + vy - k wz)/r,  w_rr = (vx - vy + k wz)/r.
%
%   Example:
%     ml_mecanum_inverse(ml_mecanum(), [0 0.2 0]) * 0.0475   % [-0.2 0.2 0.2 -0.2]
%
%   See also ml_mecanum, ml_mecanum_forward.
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_mecanum_inverse: not enough input arguments (%d given, 2 needed); usage: w = ml_mecanum_inverse(base, twist)', nargin);
  end
  w = motionlab_mex('mecanum_inverse', base, twist);
end

%!test
%! % w_fl = (vx - vy - k wz)/r, w_fr = (vx + vy + k wz)/r, w_rl = (vx + vy - k wz)/r,
%! % w_rr = (vx - vy + k wz)/r with k = 0.2 + 0.1
%! base = ml_mecanum(0.05, 0.2, 0.1);
%! t = [0.1 -0.2 0.5];
%! k = 0.3;
%! w = [t(1) - t(2) - k*t(3), t(1) + t(2) + k*t(3), t(1) + t(2) - k*t(3), t(1) - t(2) + k*t(3)] / 0.05;
%! assert (ml_mecanum_inverse (base, t), w, 1e-12);
%! assert (ml_mecanum_inverse (base, [t; 2*t]), [w; 2*w], 1e-12);
%!error id=motionlab:invalidArgument ml_mecanum_inverse (ml_mecanum (), [1 2])
%!error <^twist:> ml_mecanum_inverse (ml_mecanum (), [1 2])
%!error <ml_mecanum_inverse: not enough input arguments> ml_mecanum_inverse ()
