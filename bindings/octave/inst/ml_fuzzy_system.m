function fs = ml_fuzzy_system(varargin)
% ML_FUZZY_SYSTEM  A Mamdani fuzzy system, from FLL text or from variables and rules.
%   fs = ml_fuzzy_system(fll_text)
%   fs = ml_fuzzy_system(inputs, outputs, rules)
%   fs = ml_fuzzy_system(inputs, outputs, rules, 'name', 'tipper')
%
%   fll_text  the system in fuzzylite's FLL format (e.g. fileread of
%             data/p000/correction_unit.fll).
%   inputs, outputs  struct arrays with fields name, range ([lo hi]) and
%             terms, a k x 3 cell {name, kind, params; ...} where kind is
%             'triangle' [l c r], 'trapezoid' [a b c d], 'left_shoulder'
%             [peak zero] or 'right_shoulder' [zero peak]; outputs may have
%             a field default (value when no rule fires, 0 if absent).
%   rules     text, one rule per line, e.g.
%             'if side is left and apf is big then correction is BN'
%             (and = min, or = max, not = 1 - x, parentheses, 'with 0.5').
%   Returns a struct whose field fll holds the system (the other fields,
%   name, inputs, outputs, rules, defuzzifier, are for reading); pass it to
%   ml_fuzzy_evaluate, ml_fuzzy_membership and ml_fuzzy_to_fll. An unknown
%   variable or term in a rule is an error naming 'rules'.
%
%   Example:
%     in = struct('name', 'service', 'range', [0 10], ...
%                 'terms', {{'poor', 'left_shoulder', [0 5]; 'good', 'right_shoulder', [5 10]}});
%     out = struct('name', 'tip', 'range', [0 30], ...
%                  'terms', {{'low', 'triangle', [0 5 10]; 'high', 'triangle', [20 25 30]}});
%     fs = ml_fuzzy_system(in, out, sprintf('if service is poor then tip is low\nif service is good then tip is high'));
%     ml_fuzzy_evaluate(fs, 7.5)   % 25: only 'good' (0.5) fires
  if nargin < 1  % else a missing argument reaches the gateway, which cannot name this wrapper
    error ('Octave:invalid-fun-call', 'ml_fuzzy_system: not enough input arguments (%d given, 1 needed); usage: fs = ml_fuzzy_system(fll_text)', nargin);
  end
  fs = motionlab_mex('fuzzy_system', varargin{:});
end

%!shared fs
%! in = struct('name', 'service', 'range', [0 10], ...
%!             'terms', {{'poor', 'left_shoulder', [0 5]; 'good', 'right_shoulder', [5 10]}});
%! out = struct('name', 'tip', 'range', [0 30], ...
%!              'terms', {{'low', 'triangle', [0 5 10]; 'high', 'triangle', [20 25 30]}});
%! fs = ml_fuzzy_system(in, out, sprintf('if service is poor then tip is low\nif service is good then tip is high'));
%!test
%! % one rule fires at 7.5 (good = 0.5) and at 2.5 (poor = 0.5): the centre of its term
%! assert (ml_fuzzy_evaluate (fs, [7.5; 2.5]), [25; 5], 1e-12);
%! assert (fs.name, 'fuzzy');
%!test
%! % at 5 no term is active: no rule fires and the output is its default 0
%! [y, fired] = ml_fuzzy_evaluate(fs, 5);
%! assert (y, 0);
%! assert (fired, false);
%!error id=motionlab:invalidArgument ml_fuzzy_system (struct ('name', 'service', 'range', [0 10], 'terms', {{'poor', 'left_shoulder', [0 5]}}), struct ('name', 'tip', 'range', [0 30], 'terms', {{'low', 'triangle', [0 5 10]}}), 'if service is great then tip is low')
%!error <^rules:> ml_fuzzy_system (struct ('name', 'service', 'range', [0 10], 'terms', {{'poor', 'left_shoulder', [0 5]}}), struct ('name', 'tip', 'range', [0 30], 'terms', {{'low', 'triangle', [0 5 10]}}), 'if service is great then tip is low')
%!error <ml_fuzzy_system: not enough input arguments> ml_fuzzy_system ()
