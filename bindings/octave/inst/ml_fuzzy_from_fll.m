function fs = ml_fuzzy_from_fll(text)
% ML_FUZZY_FROM_FLL  A fuzzy system from fuzzylite's FLL text.
%   fs = ml_fuzzy_from_fll(text)
%
%   The same as ml_fuzzy_system(text). Supported: Triangle, Trapezoid and
%   Ramp terms, Minimum/Maximum operators, Centroid or WeightedAverage
%   (= centre of sets). Malformed text is an error whose message starts
%   with 'fll: line <k>:'.
%
%   Example:
%     fs = ml_fuzzy_from_fll(fileread('data/p000/correction_unit.fll'));
%     ml_fuzzy_evaluate(fs, [1 0.8 0.5])   % 0.85
  if nargin < 1  % a missing argument would call the function of that name
    print_usage();
  end
  fs = motionlab_mex('fuzzy_system', text);
end
