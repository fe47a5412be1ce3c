classdef MlCOA < MlOptimizer
% MLCOA  Cuckoo optimisation algorithm (Rajabioun's original), made once and run many times.
%   opt = MlCOA(lower, upper, options...)   the options of ml_coa
%   r = opt.run(cost)                        with the options' seed (0 unless given)
%   r = opt.run(cost, seed)                  the result struct of ml_coa
%
%   opt.run(cost, s) equals ml_coa(cost, lower, upper, options..., 'seed', s):
%   the box and options are parsed and checked once, by the code of ml_coa,
%   and the optimiser's buffers are reused by every run (see MlOptimizer).
%   Freed by delete(opt) or clear opt (see MlObject).
%
%   Example:
%     opt = MlCOA(-5.12 * ones(1, 3), 5.12 * ones(1, 3), 'max_iterations', 20);
%     r = arrayfun(@(s) opt.run('rastrigin', s), 1:10);   % ten seeds, one optimiser
%     median([r.best_cost])
  methods
    function obj = MlCOA(lower, upper, varargin)
      if nargin < 2
        error ('Octave:invalid-fun-call', 'MlCOA: not enough input arguments (%d given, 2 needed); usage: opt = MlCOA(lower, upper, ...)', nargin);
      end
      obj = obj@MlOptimizer('coa', lower, upper, varargin{:});
    end
  end
end

%!test
%! % the same seed gives the per-call function's run, whatever ran before
%! lo = -5.12 * ones(1, 3); hi = 5.12 * ones(1, 3);
%! opt = MlCOA(lo, hi, 'max_iterations', 20);
%! cost = @(X) sum(X.^2, 1);
%! a = opt.run(cost, 3);
%! b = opt.run('rastrigin', 7);
%! assert (opt.run(cost, 3), a);
%! assert (a, ml_coa(cost, lo, hi, 'max_iterations', 20, 'seed', 3));
%! assert (b, ml_coa('rastrigin', lo, hi, 'max_iterations', 20, 'seed', 7));
%! assert (a.best_cost, sum (a.best.^2), 1e-12);
%! assert (opt.run(cost), ml_coa(cost, lo, hi, 'max_iterations', 20));
%!error id=motionlab:invalidArgument MlCOA ([1 1], [0 0])
%!error <^lower:> MlCOA ([1 1], [0 0])
%!error <^population:> MlCOA ([0 0], [1 1], 'population', 0)
%!error <^nosuch:> MlCOA ([0 0], [1 1], 'nosuch', 1)
%!error <^cost:> MlCOA ([0 0], [1 1]).run (@(X) X)
%!error <MlCOA: not enough input arguments> MlCOA ()
