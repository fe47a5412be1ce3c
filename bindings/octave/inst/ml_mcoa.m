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
  if nargin < 3  % a missing argument would call the function of that name
    print_usage();
  end
  r = motionlab_mex('mcoa', cost, lower, upper, varargin{:});
end
