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
  if nargin < 3  % a missing argument would call the function of that name
    print_usage();
  end
  r = motionlab_mex('emcoa', cost, lower, upper, varargin{:});
end
