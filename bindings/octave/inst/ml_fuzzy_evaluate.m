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
  [Y, fired, activations] = motionlab_mex('fuzzy_evaluate', fs, X, varargin{:});
end
