function [Y, fired, activations] = ml_fuzzy_evaluate(fs, X, varargin)
% ML_FUZZY_EVALUATE  Evaluates a fuzzy system on the rows of X.
%   Y = ml_fuzzy_evaluate(fs, X)
%   [Y, fired, activations] = ml_fuzzy_evaluate(fs, X, 'defuzzifier', 'centroid')
%
%   X is m x (number of inputs), columns in the order of fs.inputs; inputs
%   outside a universe are clamped to it. Y is m x (number of outputs).
%   fired (logical, m x outputs) tells whether some rule fired (if not, the
%   output is its default); activations (m x rules) are the rule activations.
%   'defuzzifier': 'centre_of_sets' (the paper's) or 'centroid' (exact);
%   also 'bisector', 'mean_of_maximum', 'smallest_of_maximum',
%   'largest_of_maximum', 'weighted_sum' (sampled as fuzzylite does);
%   default fs.defuzzifier (each output's own, for FLL files that differ).
%
%   Example:
%     fs = ml_fuzzy_correction_unit();
%     Y = ml_fuzzy_evaluate(fs, [1 0.8 0.5; 0 0.5 0.5])   % [0.85; 0]
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_fuzzy_evaluate: not enough input arguments (%d given, 2 needed); usage: Y = ml_fuzzy_evaluate(fs, X)', nargin);
  end
  [Y, fired, activations] = motionlab_mex('fuzzy_evaluate', fs, X, varargin{:});
end

%!test
%! % a one-input system whose answers follow from the term shapes alone
%! in = struct('name', 'x', 'range', [0 10], ...
%!             'terms', {{'lo', 'left_shoulder', [0 10]; 'hi', 'right_shoulder', [0 10]}});
%! out = struct('name', 'y', 'range', [0 10], ...
%!              'terms', {{'a', 'triangle', [0 2 4]; 'b', 'triangle', [6 8 10]}});
%! fs = ml_fuzzy_system(in, out, sprintf('if x is lo then y is a\nif x is hi then y is b'));
%! % x = 2.5: lo = 0.75, hi = 0.25; centre of sets (0.75*2 + 0.25*8) / 1 = 3.5
%! [y, fired, act] = ml_fuzzy_evaluate(fs, 2.5);
%! assert (y, 3.5, 1e-12);
%! assert (fired, true);
%! assert (act, [0.75 0.25], 1e-12);
%! % x outside the universe is clamped to it
%! assert (ml_fuzzy_evaluate (fs, [-5; 15]), [2; 8], 1e-12);
%!test
%! % the exact centroid of one clipped symmetric triangle is its centre
%! in = struct('name', 'x', 'range', [0 1], 'terms', {{'on', 'right_shoulder', [0 1]}});
%! out = struct('name', 'y', 'range', [0 10], 'terms', {{'t', 'triangle', [2 5 8]}});
%! fs = ml_fuzzy_system(in, out, 'if x is on then y is t');
%! assert (ml_fuzzy_evaluate (fs, 0.4, 'defuzzifier', 'centroid'), 5, 1e-9);
%!error id=motionlab:invalidArgument ml_fuzzy_evaluate (ml_fuzzy_correction_unit (), [1 2])
%!error <^X:> ml_fuzzy_evaluate (ml_fuzzy_correction_unit (), [1 2])
%!error <ml_fuzzy_evaluate: not enough input arguments> ml_fuzzy_evaluate ()
