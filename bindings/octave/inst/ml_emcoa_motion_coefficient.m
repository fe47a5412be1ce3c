function mc = ml_emcoa_motion_coefficient(U, b, inside, cap)
% ML_EMCOA_MOTION_COEFFICIENT  EMCOA motion coefficient of eq. 5-6.
%   mc = ml_emcoa_motion_coefficient(U, b, inside)
%   mc = ml_emcoa_motion_coefficient(U, b, inside, cap)
%
%   |1 - U/b|^b when inside (a coordinate within the best group's fences),
%   min(|1 - U/b|^(-b-1), cap) otherwise; U in [0, 1], cap defaults to 10.
%
%   Example:
%     [ml_emcoa_motion_coefficient(0.5, 1, true), ml_emcoa_motion_coefficient(0.5, 1, false)]
%     % 0.5  4
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_emcoa_motion_coefficient: not enough input arguments (%d given, 3 needed); usage: mc = ml_emcoa_motion_coefficient(U, b, inside)', nargin);
  end
  if nargin < 4
    mc = motionlab_mex('emcoa_motion_coefficient', U, b, inside);
  else
    mc = motionlab_mex('emcoa_motion_coefficient', U, b, inside, cap);
  end
end

%!test
%! % |1 - U/b|^b inside, min(|1 - U/b|^(-b-1), cap) outside
%! assert (ml_emcoa_motion_coefficient (0.5, 1, true), 0.5, 1e-12);
%! assert (ml_emcoa_motion_coefficient (0.5, 1, false), 4, 1e-12);
%! assert (ml_emcoa_motion_coefficient (0.9, 1, false), 10, 1e-12);
%! assert (ml_emcoa_motion_coefficient (0.9, 1, false, 50), 50, 1e-12);
%! assert (ml_emcoa_motion_coefficient (0.3, 2, true), (1 - 0.15)^2, 1e-12);
%!error id=motionlab:invalidArgument ml_emcoa_motion_coefficient (1.5, 1, true)
%!error <^U:> ml_emcoa_motion_coefficient (1.5, 1, true)
%!error <ml_emcoa_motion_coefficient: not enough input arguments> ml_emcoa_motion_coefficient ()
