function r = ml_coa(cost, lower, upper, varargin)
% ML_COA  Cuckoo optimisation algorithm (Rajabioun's original), minimising a cost in a box.
%   r = ml_coa(cost, lower, upper)
%   r = ml_coa(cost, lower, upper, 'population', 14, 'max_iterations', 100, 'seed', 0, ...)
%
%   cost   function handle called with a dim x m matrix (one candidate per
%          COLUMN) and returning m costs, e.g. @(X) sum(X.^2, 1); or the name
%          of a test function: 'sphere', 'rastrigin', 'rosenbrock', 'ackley'.
%   lower, upper  bounds (vectors of length dim).
%   Options (defaults, the paper's table 2): 'population' 14, 'max_eggs' 6,
%   'min_eggs' 3, 'alpha' 5, 'motion_coefficient' 2 (each cuckoo flies
%   MC*U(0,1) of the way to the best), 'max_population' 2*population,
%   'clusters' 3, 'kmeans_iterations' 10, 'max_iterations' 100,
%   'variance_tol' 1e-12, 'target_cost' -Inf, 'seed' 0, 'immigration'
%   'direct' (default) or 'eq3' (the paper's eq. 3: the step is also
%   scaled by the distance to the nearer face of the box). No
%   mutation step (see ml_mcoa).
%   Result struct: best (dim x 1), best_cost, evaluations, iterations,
%   history (best cost so far, iterations+1 x 1), mc_history, status
%   ('completed': the iteration budget used, 'converged' or 'target_reached').
%
%   Example:
%     r = ml_coa(@(X) sum(X.^2, 1), -5 * ones(1, 3), 5 * ones(1, 3));
%     r.best_cost    % close to 0
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_coa: not enough input arguments (%d given, 3 needed); usage: r = ml_coa(cost, lower, upper)', nargin);
  end
  r = motionlab_mex('coa', cost, lower, upper, varargin{:});
end

%!test
%! % the result is a point of the box whose cost is the best cost, re-evaluated here
%! lo = -5 * ones(1, 3); hi = 5 * ones(1, 3);
%! r = ml_coa(@(X) sum(X.^2, 1), lo, hi, 'seed', 2, 'max_iterations', 30);
%! assert (all (r.best(:)' >= lo & r.best(:)' <= hi));
%! assert (r.best_cost, sum (r.best.^2), 1e-12);
%! assert (r.history(end), r.best_cost, 1e-12);
%! assert (all (diff (r.history) <= 0));
%! % the same seed gives the same run
%! s = ml_coa(@(X) sum(X.^2, 1), lo, hi, 'seed', 2, 'max_iterations', 30);
%! assert (s.best, r.best);
%!test
%! % a named test function: Rastrigin's 10 n + sum(x^2 - 10 cos(2 pi x)), minimum 0 at 0
%! r = ml_coa('rastrigin', -5.12 * ones(1, 2), 5.12 * ones(1, 2), 'seed', 1, 'max_iterations', 20);
%! x = r.best;
%! assert (r.best_cost, 20 + sum (x.^2 - 10 * cos (2*pi*x)), 1e-9);
%! assert (r.best_cost >= 0);
%!error id=motionlab:invalidArgument ml_coa ('sphere', [1 1], [0 0])
%!error <^lower:> ml_coa ('sphere', [1 1], [0 0])
%!error <ml_coa: not enough input arguments> ml_coa ()
