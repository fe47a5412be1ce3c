% Octave tests of the fuzzy wrappers: hand-computed outputs of the docs/models/p000.md
% correction unit, a system built from variables and rules text, the FLL
% round trip and file, and the error identifier on bad input.
id = 'motionlab:invalidArgument';
fs = ml_fuzzy_correction_unit();
assert(isstruct(fs) && ischar(fs.fll));
assert(isequal(fs.inputs, {'side', 'apf', 'error'}));
assert(isequal(fs.outputs, {'correction'}));
assert(numel(fs.rules) == 10 && strcmp(fs.defuzzifier, 'centre_of_sets'));

% Centre of sets at hand-computed inputs (steps in tests/cpp/test_fuzzy.cpp):
X = [-1 0.3 0.5; 1 0.8 0.5; -0.5 0.45 0.01; 0.25 0.02 1; -1 0.95 0.5; 0 0.5 0.5];
want = [-0.325 / 0.9; 0.85; -0.25; 0.025 / 0.7; -1; 0];
[Y, fired, act] = ml_fuzzy_evaluate(fs, X);
assert(isequal(size(Y), [6 1]) && isequal(size(fired), [6 1]) && isequal(size(act), [6 10]));
assert(max(abs(Y - want)) < 1e-14);
assert(isequal(fired, [true; true; true; true; true; false]));
assert(max(abs(act(1, :) - [0.5 0.4 zeros(1, 8)])) < 1e-15);
% Exact centroid: MBP clipped at 1/2 and BP at 1/3 -> 799/1044.
Yc = ml_fuzzy_evaluate(fs, [1 0.8 0.5], 'defuzzifier', 'centroid');
assert(abs(Yc - 799 / 1044) < 1e-14);

% Memberships at breakpoints and midpoints.
mu = ml_fuzzy_membership(fs, 'apf', 'med', [0.2 0.325 0.45 0.575 0.7]);
assert(max(abs(mu - [0 0.5 1 0.5 0])) < 1e-15);
mu = ml_fuzzy_membership(fs, 'side', 'left', [-2; -1; -0.5; 0]);
assert(isequal(size(mu), [4 1]) && max(abs(mu - [1; 1; 0.5; 0])) < 1e-15);

% A system from variables and rules text.
in = struct('name', 'service', 'range', [0 10], ...
            'terms', {{'poor', 'left_shoulder', [0 5]; 'good', 'right_shoulder', [5 10]}});
out = struct('name', 'tip', 'range', [0 30], 'default', 12, ...
             'terms', {{'low', 'triangle', [0 5 10]; 'high', 'triangle', [20 25 30]}});
rules = sprintf('if service is poor then tip is low\nif service is good then tip is high');
tipper = ml_fuzzy_system(in, out, rules, 'name', 'tipper');
assert(strcmp(tipper.name, 'tipper'));
% 0: poor alone -> 5; 7.5: good 0.5 -> 25; 5: nothing fires -> default 12.
[T, tf] = ml_fuzzy_evaluate(tipper, [0; 7.5; 5]);
assert(max(abs(T - [5; 25; 12])) < 1e-12 && isequal(tf, [true; true; false]));
T = ml_fuzzy_evaluate(tipper, [0; 7.5], 'defuzzifier', 'centroid');
assert(max(abs(T - [5; 25])) < 1e-12);

% FLL: round trip and the data file.
txt = ml_fuzzy_to_fll(fs);
assert(strncmp(txt, 'Engine: correction_unit', 23));
fs2 = ml_fuzzy_from_fll(txt);
assert(strcmp(ml_fuzzy_to_fll(fs2), txt));
R = rand(200, 3) * 2 - 1;
assert(isequal(ml_fuzzy_evaluate(fs2, R, 'defuzzifier', 'centroid'), ...
               ml_fuzzy_evaluate(fs, R, 'defuzzifier', 'centroid')));
root = fileparts(fileparts(fileparts(mfilename('fullpath'))));
ff = ml_fuzzy_system(fileread(fullfile(root, 'data', 'p000', 'correction_unit.fll')));
assert(strcmp(ml_fuzzy_to_fll(ff), txt));

% Errors.
ml_assert_error(@() ml_fuzzy_system(in, out, 'if service is superb then tip is high'), id, 'rules');
ml_assert_error(@() ml_fuzzy_system(in, out, 'if speed is poor then tip is high'), id, 'rules');
ml_assert_error(@() ml_fuzzy_system(in, out, 'if service is poor tip is high'), id, 'rules');
ml_assert_error(@() ml_fuzzy_system(sprintf('Engine: x\nbogus line')), id, 'fll');
ml_assert_error(@() ml_fuzzy_evaluate(fs, [0 NaN 0]), id, 'apf');
ml_assert_error(@() ml_fuzzy_evaluate(fs, [0 0]), id, 'X');
ml_assert_error(@() ml_fuzzy_evaluate(fs, [0 0 0], 'defuzzifier', 'mom'), id, 'defuzzifier');
ml_assert_error(@() ml_fuzzy_evaluate(fs, [0 0 0], 'defuzz', 'centroid'), id, 'defuzz');
ml_assert_error(@() ml_fuzzy_evaluate(struct('a', 1), [0 0 0]), id, 'fs');
ml_assert_error(@() ml_fuzzy_membership(fs, 'apf', 'huge', 0.5), id, 'term');
bad = in;
bad.terms = {'poor', 'circle', [0 5]};
ml_assert_error(@() ml_fuzzy_system(bad, out, rules), id, 'kind');
bad.terms = {'poor', 'triangle', [0 5]};
ml_assert_error(@() ml_fuzzy_system(bad, out, rules), id, 'params');
% FLL as fuzzylite writes it: a hedge, a Gaussian, a NaN default. WeightedSum
% over one Constant 1 gives the rule's degree: very(t(1.25)) = 0.75^2.
fl = ml_fuzzy_from_fll(sprintf(['Engine: h\nInputVariable: x\n  range: 0 2\n  term: t Triangle 0 1 2\n' ...
  '  term: g Gaussian 1 0.3\nOutputVariable: y\n  range: 0 2\n  default: nan\n  defuzzifier: WeightedSum\n' ...
  '  term: one Constant 1\nRuleBlock: b\n  rule: if x is very t then y is one\n']));
[Yh, fh] = ml_fuzzy_evaluate(fl, [1.25; 2]);
assert(abs(Yh(1) - 0.5625) < 1e-15 && fh(1));
assert(isnan(Yh(2)) && ~fh(2));  % t(2) = 0: nothing fired, the default is NaN
ml_assert_error(@() ml_fuzzy_from_fll(sprintf('Engine: x\nInputVariable: a\n  range: 0 1\n  term: l Linear 1 0\n')), id, 'fll');
disp('test_fuzzy: ok');
