classdef MlMCOA < MlOptimizer
% MLMCOA  Modified cuckoo optimisation (k-means grouping, Gaussian egg laying), made once and run many times.
%   opt = MlMCOA(lower, upper, options...)   the options of ml_mcoa
%   r = opt.run(cost)                        with the options' seed (0 unless given)
%   r = opt.run(cost, seed)                  the result struct of ml_mcoa
%
%   opt.run(cost, s) equals ml_mcoa(cost, lower, upper, options..., 'seed', s):
%   the box and options are parsed and checked once, by the code of ml_mcoa,
%   and the optimiser's buffers are reused by every run (see MlOptimizer).
%   Freed by delete(opt) or clear opt (see MlObject).
%
%   Example:
%     opt = MlMCOA(-5.12 * ones(1, 3), 5.12 * ones(1, 3), 'max_iterations', 20);
%     r = arrayfun(@(s) opt.run('rastrigin', s), 1:10);   % ten seeds, one optimiser
%     median([r.best_cost])
  methods
    function obj = MlMCOA(lower, upper, varargin)
      if nargin < 2
        error ('Octave:invalid-fun-call', 'MlMCOA: not enough input arguments (%d given, 2 needed); usage: opt = MlMCOA(lower, upper, ...)', nargin);
      end
      obj = obj@MlOptimizer('mcoa', lower, upper, varargin{:});
    end
  end
end

%!test
%! % the same seed gives the per-call function's run, whatever ran before
%! lo = -5.12 * ones(1, 3); hi = 5.12 * ones(1, 3);
%! opt = MlMCOA(lo, hi, 'max_iterations', 20);
%! cost = @(X) sum(X.^2, 1);
%! a = opt.run(cost, 3);
%! b = opt.run('rastrigin', 7);
%! assert (opt.run(cost, 3), a);
%! assert (a, ml_mcoa(cost, lo, hi, 'max_iterations', 20, 'seed', 3));
%! assert (b, ml_mcoa('rastrigin', lo, hi, 'max_iterations', 20, 'seed', 7));
%! assert (a.best_cost, sum (a.best.^2), 1e-12);
%! assert (opt.run(cost), ml_mcoa(cost, lo, hi, 'max_iterations', 20));
%!error id=motionlab:invalidArgument MlMCOA ([1 1], [0 0])
%!error <^lower:> MlMCOA ([1 1], [0 0])
%!error <^population:> MlMCOA ([0 0], [1 1], 'population', 0)
%!error <^nosuch:> MlMCOA ([0 0], [1 1], 'nosuch', 1)
%!error <^cost:> MlMCOA ([0 0], [1 1]).run (@(X) X)
%!error <MlMCOA: not enough input arguments> MlMCOA ()
