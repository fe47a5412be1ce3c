% 04 - cuckoo optimisation: EMCOA (the motion coefficient that depends on
% where a coordinate lies in the best group's spread) against MCOA (a fixed
% coefficient) on the 5-D Rastrigin function, a bowl covered with local minima.
% Both take a seed; their random numbers come from the core's generator, so
% the C++, Python and Octave forms (04_cuckoo.cpp, .py, .m) print bit-identical
% runs. One seed decides little, so the last line compares 20 seeds.
% Lesson: lessons/04_mobile_evolutionary.ipynb; model: docs/models/p003.md
% ("Cuckoo optimisation").
lower = -5.12 * ones(1, 5);  upper = 5.12 * ones(1, 5);
names = {'EMCOA', 'MCOA'};
solver = {@ml_emcoa, @ml_mcoa};  % 'rastrigin' names the core's own test function

for m = 1:2
  r = solver{m}('rastrigin', lower, upper, 'seed', 1);  % other options at their defaults
  fprintf('%s seed 1: status %s, best cost %.6f, evaluations %d, iterations %d\n', ...
          names{m}, r.status, r.best_cost, r.evaluations, r.iterations);
end

best = zeros(20, 2);
for m = 1:2
  for s = 0:19
    r = solver{m}('rastrigin', lower, upper, 'seed', s);
    best(s + 1, m) = r.best_cost;
  end
end
fprintf('seeds 0-19: median best cost EMCOA %.6f, MCOA %.6f; EMCOA lower on %d of 20\n', ...
        median(best(:, 1)), median(best(:, 2)), sum(best(:, 1) < best(:, 2)));
