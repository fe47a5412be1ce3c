function r = ml_follow_path(path, varargin)
% ML_FOLLOW_PATH  Drive a holonomic base along a polyline with speed and acceleration limits.
%   r = ml_follow_path(path)
%   r = ml_follow_path(path, 'v_max', 0.3, 'a_max', 0.5, 'dt', 0.05, 'v0', 0)
%   path: k x 2 vertices. The speed is at most v_max (m/s), the tangential
%   acceleration at most a_max (m/s^2); at a vertex turning by theta the
%   speed is capped at v_max*(1 + cos(theta))/2. Returns a struct with time
%   and length (traversed), trajectory (rows t, x, y every dt) and velocity
%   (rows vx, vy).
%
%   Example:
%     r = ml_follow_path([0 0; 3 0]);
%     r.time                 % 10.6 s: 0.6 s up, 9.4 s cruise, 0.6 s down
%
%   See also ml_mecanum_inverse.
  if nargin < 1  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_follow_path: not enough input arguments (%d given, 1 needed); usage: r = ml_follow_path(path)', nargin);
  end
  r = motionlab_mex('follow_path', path, varargin{:});
end

%!test
%! % 0.6 s up to 0.3 m/s over 0.09 m, 2.82 m cruising (9.4 s), 0.6 s down
%! r = ml_follow_path([0 0; 3 0]);
%! assert (r.length, 3, 1e-9);
%! assert (r.time, 10.6, 0.05);
%! assert (all (abs (r.trajectory(:, 3)) < 1e-12));
%! assert (max (hypot (r.velocity(:, 1), r.velocity(:, 2))) <= 0.3 + 1e-12);
%!error id=motionlab:invalidArgument ml_follow_path ([0 0; 3 0], 'v_max', 0)
%!error <^v_max:> ml_follow_path ([0 0; 3 0], 'v_max', 0)
%!error <ml_follow_path: not enough input arguments> ml_follow_path ()
