classdef MlOptimizer < MlObject
% MLOPTIMIZER  Base of the optimiser classes MlCOA, MlMCOA, MlEMCOA and MlGA.
%   opt = MlOptimizer(kind, lower, upper, options...)   kind: 'coa', 'mcoa', 'emcoa' or 'ga'
%   r = opt.run(cost)          with the options' seed (0 unless given)
%   r = opt.run(cost, seed)
%
%   The optimiser is made once with its box and options (those of ml_coa,
%   ml_mcoa, ml_emcoa or ml_ga, parsed by the same code) and run many
%   times; it keeps its buffers between runs. cost is a function handle
%   taking a dim x m matrix (one candidate per column) and returning m
%   costs, or the name of a test function ('sphere', 'rastrigin',
%   'rosenbrock', 'ackley'). r is the result struct of the ml_* function:
%   opt.run(cost, s) equals ml_emcoa(cost, lower, upper, options..., 'seed', s).
%   Properties (read-only): kind, lower, upper.
%
%   Example:
%     opt = MlOptimizer('emcoa', -5 * ones(1, 4), 5 * ones(1, 4), 'max_iterations', 30);
%     costs = arrayfun(@(s) opt.run('sphere', s).best_cost, 1:5)
  properties (SetAccess = private)
    kind = '';
    lower = [];
    upper = [];
  end
  methods
    function obj = MlOptimizer(kind, lower, upper, varargin)
      if nargin < 3
        error ('Octave:invalid-fun-call', 'MlOptimizer: not enough input arguments (%d given, 3 needed); usage: opt = MlOptimizer(kind, lower, upper, ...)', nargin);
      end
      obj.handle_ = motionlab_mex('optimizer_object', kind, lower, upper, varargin{:});
      obj.kind = kind; obj.lower = lower(:)'; obj.upper = upper(:)';
    end
    function r = run(obj, cost, seed)
      if nargin < 2
        error ('Octave:invalid-fun-call', 'run: not enough input arguments; usage: r = opt.run(cost) or opt.run(cost, seed)');
      elseif nargin < 3
        r = motionlab_mex('optimizer_run', obj, cost);
      else
        r = motionlab_mex('optimizer_run', obj, cost, seed);
      end
    end
  end
end

%!test
%! opt = MlOptimizer('ga', [-1 -1], [1 1], 'generations', 5, 'seed', 4);
%! assert (opt.run('sphere'), ml_ga('sphere', [-1 -1], [1 1], 'generations', 5, 'seed', 4));
%! assert (opt.run('sphere', 9), ml_ga('sphere', [-1 -1], [1 1], 'generations', 5, 'seed', 9));
%!error <^kind:> MlOptimizer ('pso', [0 0], [1 1])
%!error <^seed:> MlOptimizer ('coa', [0 0], [1 1]).run ('sphere', -1)
%!error <^cost:> MlOptimizer ('coa', [0 0], [1 1]).run ('nosuch', 1)
%!error <MlOptimizer: not enough input arguments> MlOptimizer ()
