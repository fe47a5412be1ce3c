function text = ml_fuzzy_to_fll(fs)
% ML_FUZZY_TO_FLL  The fuzzy system as fuzzylite FLL text.
%   text = ml_fuzzy_to_fll(fs)
%
%   Shoulders are written as Ramp terms and numbers in their shortest exact
%   form, so ml_fuzzy_from_fll(text) gives back the same system.
%
%   Example:
%     text = ml_fuzzy_to_fll(ml_fuzzy_correction_unit());
%     disp(text(1:23))   % Engine: correction_unit
  if nargin < 1  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_fuzzy_to_fll: not enough input arguments (%d given, 1 needed); usage: text = ml_fuzzy_to_fll(fs)', nargin);
  end
  text = motionlab_mex('fuzzy_to_fll', fs);
end

%!test
%! % the text reads back into the same system (same answers on a grid of inputs)
%! fs = ml_fuzzy_correction_unit();
%! text = ml_fuzzy_to_fll(fs);
%! assert (strncmp (text, 'Engine: correction_unit', 23));
%! back = ml_fuzzy_from_fll(text);
%! [S, A, E] = ndgrid([-1 1], linspace(0, 1, 11), [0 0.01 0.5]);
%! X = [S(:) A(:) E(:)];
%! assert (ml_fuzzy_evaluate (back, X), ml_fuzzy_evaluate (fs, X), 1e-12);
%!error id=motionlab:invalidArgument ml_fuzzy_to_fll (struct ('name', 'x'))
%!error <^fs:> ml_fuzzy_to_fll (struct ('name', 'x'))
%!error <ml_fuzzy_to_fll: not enough input arguments> ml_fuzzy_to_fll ()
