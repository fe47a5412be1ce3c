classdef MlGA < MlOptimizer
% MLGA  Real-coded genetic algorithm, made once and run many times.
%   opt = MlGA(lower, upper, options...)   the options of ml_ga
%   r = opt.run(cost)                        with the options' seed (0 unless given)
%   r = opt.run(cost, seed)                  the result struct of ml_ga
%
%   opt.run(cost, s) equals ml_ga(cost, lower, upper, options..., 'seed', s):
%   the box and options are parsed and checked once, by the code of ml_ga,
%   and the optimiser's buffers are reused by every run (see MlOptimizer).
%   Freed by delete(opt) or clear opt (see MlObject).
%
%   Example:
%     opt = MlGA(-5.12 * ones(1, 3), 5.12 * ones(1, 3), 'generations', 15);
%     r = arrayfun(@(s) opt.run('rastrigin', s), 1:10);   % ten seeds, one optimiser
%     median([r.best_cost])
  methods
    function obj = MlGA(lower, upper, varargin)
      if nargin < 2
        error ('Octave:invalid-fun-call', 'MlGA: not enough input arguments (%d given, 2 needed); usage: opt = MlGA(lower, upper, ...)', nargin);
      end
      obj = obj@MlOptimizer('ga', lower, upper, varargin{:});
    end
  end
end

%!test
%! % the same seed gives the per-call function's run, whatever ran before
%! lo = -5.12 * ones(1, 3); hi = 5.12 * ones(1, 3);
%! opt = MlGA(lo, hi, 'generations', 15);
%! cost = @(X) sum(X.^2, 1);
%! a = opt.run(cost, 3);
%! b = opt.run('rastrigin', 7);
%! assert (opt.run(cost, 3), a);
%! assert (a, ml_ga(cost, lo, hi, 'generations', 15, 'seed', 3));
%! assert (b, ml_ga('rastrigin', lo, hi, 'generations', 15, 'seed', 7));
%! assert (a.best_cost, sum (a.best.^2), 1e-12);
%! assert (opt.run(cost), ml_ga(cost, lo, hi, 'generations', 15));
%!error id=motionlab:invalidArgument MlGA ([1 1], [0 0])
%!error <^lower:> MlGA ([1 1], [0 0])
%!error <^population:> MlGA ([0 0], [1 1], 'population', 0)
%!error <^nosuch:> MlGA ([0 0], [1 1], 'nosuch', 1)
%!error <^cost:> MlGA ([0 0], [1 1]).run (@(X) X)
%!error <MlGA: not enough input arguments> MlGA ()
