function r = ml_mcoa(cost, lower, upper, varargin)
% ML_MCOA  Mutated cuckoo optimisation (fixed motion coefficient + Gaussian mutation).
%   r = ml_mcoa(cost, lower, upper)
%   r = ml_mcoa(cost, lower, upper, 'motion_coefficient', 0.8, 'sigma', 0.09, 'seed', 0, ...)
%
%   As ml_coa, with the fixed motion coefficient 'motion_coefficient' 0.8
%   (the paper's baseline) and, after the immigration, the mutation
%   x <- x + sigma*N(0,1) per coordinate ('sigma' 0.09, absolute). Other
%   options and the result struct as ml_coa. cost takes a dim x m matrix
%   (candidates in columns) and returns m costs, or names a test function.
%
%   Example:
%     r = ml_mcoa('rastrigin', -5.12 * ones(1, 10), 5.12 * ones(1, 10), 'seed', 3);
%     semilogy(r.history); xlabel('iteration'); ylabel('best cost')
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_mcoa: not enough input arguments (%d given, 3 needed); usage: r = ml_mcoa(cost, lower, upper)', nargin);
  end
  r = motionlab_mex('mcoa', cost, lower, upper, varargin{:});
end

%!test
%! % the result is a point of the box whose cost is the best cost, re-evaluated here
%! lo = -5 * ones(1, 3); hi = 5 * ones(1, 3);
%! r = ml_mcoa(@(X) sum(X.^2, 1), lo, hi, 'seed', 2, 'max_iterations', 30);
%! assert (all (r.best(:)' >= lo & r.best(:)' <= hi));
%! assert (r.best_cost, sum (r.best.^2), 1e-12);
%! assert (r.history(end), r.best_cost, 1e-12);
%! assert (all (diff (r.history) <= 0));
%! % the same seed gives the same run
%! s = ml_mcoa(@(X) sum(X.^2, 1), lo, hi, 'seed', 2, 'max_iterations', 30);
%! assert (s.best, r.best);
%!test
%! % a named test function: Rastrigin's 10 n + sum(x^2 - 10 cos(2 pi x)), minimum 0 at 0
%! r = ml_mcoa('rastrigin', -5.12 * ones(1, 2), 5.12 * ones(1, 2), 'seed', 1, 'max_iterations', 20);
%! x = r.best;
%! assert (r.best_cost, 20 + sum (x.^2 - 10 * cos (2*pi*x)), 1e-9);
%! assert (r.best_cost >= 0);
%!error id=motionlab:invalidArgument ml_mcoa ('sphere', [1 1], [0 0])
%!error <^lower:> ml_mcoa ('sphere', [1 1], [0 0])
%!error <ml_mcoa: not enough input arguments> ml_mcoa ()
