classdef MlEMCOA < MlOptimizer
% MLEMCOA  EMCOA: MCOA with the non-uniform (IQR-based) motion coefficient, made once and run many times.
%   opt = MlEMCOA(lower, upper, options...)   the options of ml_emcoa
%   r = opt.run(cost)                        with the options' seed (0 unless given)
%   r = opt.run(cost, seed)                  the result struct of ml_emcoa
%
%   opt.run(cost, s) equals ml_emcoa(cost, lower, upper, options..., 'seed', s):
%   the box and options are parsed and checked once, by the code of ml_emcoa,
%   and the optimiser's buffers are reused by every run (see MlOptimizer).
%   Freed by delete(opt) or clear opt (see MlObject).
%
%   Example:
%     opt = MlEMCOA(-5.12 * ones(1, 3), 5.12 * ones(1, 3), 'max_iterations', 20, 'b', 1.5);
%     r = arrayfun(@(s) opt.run('rastrigin', s), 1:10);   % ten seeds, one optimiser
%     median([r.best_cost])
  methods
    function obj = MlEMCOA(lower, upper, varargin)
      if nargin < 2
        error ('Octave:invalid-fun-call', 'MlEMCOA: not enough input arguments (%d given, 2 needed); usage: opt = MlEMCOA(lower, upper, ...)', nargin);
      end
      obj = obj@MlOptimizer('emcoa', lower, upper, varargin{:});
    end
  end
end

%!test
%! % the same seed gives the per-call function's run, whatever ran before
%! lo = -5.12 * ones(1, 3); hi = 5.12 * ones(1, 3);
%! opt = MlEMCOA(lo, hi, 'max_iterations', 20, 'b', 1.5);
%! cost = @(X) sum(X.^2, 1);
%! a = opt.run(cost, 3);
%! b = opt.run('rastrigin', 7);
%! assert (opt.run(cost, 3), a);
%! assert (a, ml_emcoa(cost, lo, hi, 'max_iterations', 20, 'b', 1.5, 'seed', 3));
%! assert (b, ml_emcoa('rastrigin', lo, hi, 'max_iterations', 20, 'b', 1.5, 'seed', 7));
%! assert (a.best_cost, sum (a.best.^2), 1e-12);
%! assert (opt.run(cost), ml_emcoa(cost, lo, hi, 'max_iterations', 20, 'b', 1.5));
%!error id=motionlab:invalidArgument MlEMCOA ([1 1], [0 0])
%!error <^lower:> MlEMCOA ([1 1], [0 0])
%!error <^population:> MlEMCOA ([0 0], [1 1], 'population', 0)
%!error <^nosuch:> MlEMCOA ([0 0], [1 1], 'nosuch', 1)
%!error <^cost:> MlEMCOA ([0 0], [1 1]).run (@(X) X)
%!error <MlEMCOA: not enough input arguments> MlEMCOA ()
