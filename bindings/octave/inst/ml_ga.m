function r = ml_ga(cost, lower, upper, varargin)
% ML_GA  Real-coded genetic algorithm minimising a cost in a box.
%   r = ml_ga(cost, lower, upper)
%   r = ml_ga(cost, lower, upper, 'population', 30, 'generations', 25, 'seed', 0, ...)
%
%   cost   function handle called with a dim x m matrix (one candidate per
%          COLUMN) returning m costs, or 'sphere', 'rastrigin', 'rosenbrock',
%          'ackley'.
%   Options (defaults; the GA.real table of docs/options.md): 'population'
%   30, 'generations' 25, 'selection' 'tournament' or 'roulette',
%   'tournament_size' 2, 'crossover' 'blend' (BLX-alpha), 'uniform' or
%   'single_point', 'crossover_prob' 0.9, 'mutation_prob' (unset: 1/dim),
%   'mutation_sigma' 0.1 (fraction of upper - lower), 'blend_alpha' 0.5,
%   'elites' 1, 'target_cost' -Inf, 'seed' 0 (the binary coding, with
%   'cut_at_substring', is available from Python as ml.GA.binary).
%   Result struct: best (dim x 1), best_cost, history (best cost of each
%   generation, generations+1 x 1), evaluations (= population +
%   generations*(population - elites)), generations, status
%   ('completed': all generations ran, the normal end; or 'target_reached').
%
%   Example:
%     r = ml_ga('sphere', -5 * ones(1, 3), 5 * ones(1, 3), 'generations', 60);
%     r.evaluations   % 30 + 60*29 = 1770
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_ga: not enough input arguments (%d given, 3 needed); usage: r = ml_ga(cost, lower, upper)', nargin);
  end
  r = motionlab_mex('ga', cost, lower, upper, varargin{:});
end

%!test
%! % evaluations = population + generations (population - elites) = 30 + 60*29
%! r = ml_ga('sphere', -5 * ones(1, 3), 5 * ones(1, 3), 'generations', 60);
%! assert (r.evaluations, 1770);
%! assert (numel (r.history), 61);
%! assert (r.best_cost, sum (r.best.^2), 1e-12);
%! assert (all (abs (r.best) <= 5));
%! assert (all (diff (r.history) <= 0));
%!test
%! % a handle gets the candidates as columns
%! r = ml_ga(@(X) sum(abs(X - [1; 2]), 1), [-4 -4], [4 4], 'seed', 3, 'generations', 10);
%! assert (r.best_cost, sum (abs (r.best(:) - [1; 2])), 1e-12);
%!error id=motionlab:invalidArgument ml_ga ('sphere', [0 0], [1 1], 'population', 0)
%!error <^population:> ml_ga ('sphere', [0 0], [1 1], 'population', 0)
%!error <ml_ga: not enough input arguments> ml_ga ()
