function mu = ml_fuzzy_membership(fs, variable, term, x)
% ML_FUZZY_MEMBERSHIP  Membership degree of a term of a fuzzy variable.
%   mu = ml_fuzzy_membership(fs, variable, term, x)
%
%   x is a matrix of any size (no clamping to the universe); mu has its size.
%
%   Example:
%     fs = ml_fuzzy_correction_unit();
%     ml_fuzzy_membership(fs, 'apf', 'med', [0.2 0.325 0.45 0.7])   % [0 0.5 1 0]
  if nargin < 4  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_fuzzy_membership: not enough input arguments (%d given, 4 needed); usage: mu = ml_fuzzy_membership(fs, variable, term, x)', nargin);
  end
  mu = motionlab_mex('fuzzy_membership', fs, variable, term, x);
end

%!test
%! % triangle [0.2 0.45 0.7] of 'med'; shoulders are 1 beyond their peak (no clamping)
%! fs = ml_fuzzy_correction_unit();
%! assert (ml_fuzzy_membership (fs, 'apf', 'med', [0.2 0.325 0.45 0.7]), [0 0.5 1 0], 1e-12);
%! assert (ml_fuzzy_membership (fs, 'apf', 'zero', [0 0.025 0.05 2]), [1 0.5 0 0], 1e-12);
%! assert (ml_fuzzy_membership (fs, 'side', 'right', [-3 0.5; 1 3]), [0 0.5; 1 1], 1e-12);
%!error id=motionlab:invalidArgument ml_fuzzy_membership (ml_fuzzy_correction_unit (), 'apf', 'huge', 0.5)
%!error <^term:> ml_fuzzy_membership (ml_fuzzy_correction_unit (), 'apf', 'huge', 0.5)
%!error <ml_fuzzy_membership: not enough input arguments> ml_fuzzy_membership ()
