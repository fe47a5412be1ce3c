function twist = ml_mecanum_forward(base, wheels)
% ML_MECANUM_FORWARD  Body twist [vx vy wz] of a mecanum base from wheel speeds.
%   twist = ml_mecanum_forward(base, wheels)
%   wheels: [w_fl w_fr w_rl w_rr] (1 x 3 result) or m x 4 rows (m x 3).
%   Inconsistent wheel speeds give the least-squares twist.
%
%   Example:
%     ml_mecanum_forward(ml_mecanum(0.05), [2 2 2 2])   % [0.1 0 0]
%
%   See also ml_mecanum, ml_mecanum_inverse.
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_mecanum_forward: not enough input arguments (%d given, 2 needed); usage: twist = ml_mecanum_forward(base, wheels)', nargin);
  end
  twist = motionlab_mex('mecanum_forward', base, wheels);
end

%!test
%! % equal wheel speeds drive straight ahead at r w; forward undoes inverse
%! assert (ml_mecanum_forward (ml_mecanum (0.05), [2 2 2 2]), [0.1 0 0], 1e-12);
%! base = ml_mecanum();
%! t = [0.2 -0.1 0.4; 0 0.3 0];
%! assert (ml_mecanum_forward (base, ml_mecanum_inverse (base, t)), t, 1e-12);
%!error id=motionlab:invalidArgument ml_mecanum_forward (ml_mecanum (), [1 2 3])
%!error <^wheels:> ml_mecanum_forward (ml_mecanum (), [1 2 3])
%!error <ml_mecanum_forward: not enough input arguments> ml_mecanum_forward ()
