% 08 - fuzzy inference: a three-rule Mamdani system built from terms and rule
% text, evaluated at a few inputs with the two defuzzifiers (centre of sets,
% the paper's; the exact centroid), then the correction unit of the two-arm
% planner, and a rule naming an unknown term, which is an error naming 'rules'.
% The same program in C++ and Python (08_fuzzy.cpp, .py) prints the same lines.
% Lesson: lessons/03_fuzzy_ga_planner.ipynb; model: docs/models/p000.md
% ("The pieces").
in = struct('name', 'service', 'range', [0 10], 'terms', {{ ...
    'poor', 'left_shoulder', [0 4];      % 1 at 0, falling to 0 at 4
    'fair', 'triangle', [2 5 8];
    'good', 'right_shoulder', [6 10]}});
out = struct('name', 'tip', 'range', [0 30], 'terms', {{ ...
    'low', 'triangle', [0 5 10];
    'medium', 'triangle', [10 15 20];
    'high', 'triangle', [20 25 30]}});
rules = sprintf(['if service is poor then tip is low\n' ...
                 'if service is fair then tip is medium\n' ...
                 'if service is good then tip is high']);
fs = ml_fuzzy_system(in, out, rules, 'name', 'tipper');

for service = [1 3 5 7 9.5]
  cos_tip = ml_fuzzy_evaluate(fs, service);                  % centre of sets
  cen_tip = ml_fuzzy_evaluate(fs, service, 'defuzzifier', 'centroid');
  fprintf('service %.1f: tip %.4f (centre of sets), %.4f (centroid)\n', service, cos_tip, cen_tip);
end

unit = ml_fuzzy_correction_unit();  % inputs side, apf, error; output correction
X = [-1 0.3 0.5; 1 0.8 0.5; 0.5 0.6 0];
Y = ml_fuzzy_evaluate(unit, X);     % one row per evaluation
for i = 1:size(X, 1)
  fprintf('correction unit (%.1f, %.1f, %.1f): %.4f\n', X(i, 1), X(i, 2), X(i, 3), Y(i));
end

try
  ml_fuzzy_system(in, out, 'if service is great then tip is high', 'name', 'tipper');
catch err
  fprintf('bad input: %s\n', err.message);
end
