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
  if nargin < 1  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_fuzzy_from_fll: not enough input arguments (%d given, 1 needed); usage: fs = ml_fuzzy_from_fll(text)', nargin);
  end
  fs = motionlab_mex('fuzzy_system', text);
end

%!shared fll
%! fll = sprintf(['Engine: tipper\n' ...
%!   'InputVariable: service\n  enabled: true\n  range: 0 10\n' ...
%!   '  term: poor Ramp 5 0\n  term: good Ramp 5 10\n' ...
%!   'OutputVariable: tip\n  enabled: true\n  range: 0 30\n  aggregation: Maximum\n' ...
%!   '  defuzzifier: WeightedAverage\n  default: 0\n' ...
%!   '  term: low Constant 5\n  term: high Constant 25\n' ...
%!   'RuleBlock: rules\n  enabled: true\n  conjunction: Minimum\n  disjunction: Maximum\n' ...
%!   '  implication: Minimum\n' ...
%!   '  rule: if service is poor then tip is low\n  rule: if service is good then tip is high\n']);
%!test
%! % poor = good = 0 at 5 (nothing fires: default); 7.5 fires good only; at 10 only good
%! fs = ml_fuzzy_from_fll(fll);
%! assert (fs.name, 'tipper');
%! assert (ml_fuzzy_evaluate (fs, [7.5; 10; 2.5]), [25; 25; 5], 1e-12);
%!error id=motionlab:invalidArgument ml_fuzzy_from_fll (strrep (fll, 'Ramp 5 0', 'Blob 5 0'))
%!error <^fll: line 5:> ml_fuzzy_from_fll (strrep (fll, 'Ramp 5 0', 'Blob 5 0'))
%!error <ml_fuzzy_from_fll: not enough input arguments> ml_fuzzy_from_fll ()
