function r = ml_emcoa(cost, lower, upper, varargin)
% ML_EMCOA  MCOA with the non-uniform (IQR-based) motion coefficient of eq. 5-6.
%   r = ml_emcoa(cost, lower, upper)
%   r = ml_emcoa(cost, lower, upper, 'b', 1, 'mc_cap', 10, 'sigma', 0.09, 'seed', 0, ...)
%
%   As ml_mcoa, but per coordinate the motion coefficient is |1 - U/b|^b
%   inside the fences [Q1 - 1.5 IQR, Q3 + 1.5 IQR] of the best k-means group
%   and min(|1 - U/b|^(-b-1), mc_cap) outside ('b' 1, 'mc_cap' 10; no
%   'motion_coefficient' option). Other options and the result struct as
%   ml_coa; r.mc_history holds the mean coefficient of each iteration.
%
%   Example:
%     r = ml_emcoa(@(X) sum(X.^2, 1), -5 * ones(1, 4), 5 * ones(1, 4), 'b', 1.5);
%     [r.best_cost, r.evaluations]
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_emcoa: not enough input arguments (%d given, 3 needed); usage: r = ml_emcoa(cost, lower, upper)', nargin);
  end
  r = motionlab_mex('emcoa', cost, lower, upper, varargin{:});
end

%!test
%! % the result is a point of the box whose cost is the best cost, re-evaluated here
%! lo = -5 * ones(1, 3); hi = 5 * ones(1, 3);
%! r = ml_emcoa(@(X) sum(X.^2, 1), lo, hi, 'seed', 2, 'max_iterations', 30);
%! assert (all (r.best(:)' >= lo & r.best(:)' <= hi));
%! assert (r.best_cost, sum (r.best.^2), 1e-12);
%! assert (r.history(end), r.best_cost, 1e-12);
%! assert (all (diff (r.history) <= 0));
%! % the same seed gives the same run
%! s = ml_emcoa(@(X) sum(X.^2, 1), lo, hi, 'seed', 2, 'max_iterations', 30);
%! assert (s.best, r.best);
%!test
%! % a named test function: Rastrigin's 10 n + sum(x^2 - 10 cos(2 pi x)), minimum 0 at 0
%! r = ml_emcoa('rastrigin', -5.12 * ones(1, 2), 5.12 * ones(1, 2), 'seed', 1, 'max_iterations', 20);
%! x = r.best;
%! assert (r.best_cost, 20 + sum (x.^2 - 10 * cos (2*pi*x)), 1e-9);
%! assert (r.best_cost >= 0);
%!error id=motionlab:invalidArgument ml_emcoa ('sphere', [1 1], [0 0])
%!error <^lower:> ml_emcoa ('sphere', [1 1], [0 0])
%!error <ml_emcoa: not enough input arguments> ml_emcoa ()
