function r = ml_lcp_pgs(M, q, varargin)
% ML_LCP_PGS  Projected Gauss-Seidel for the linear complementarity problem.
%   r = ml_lcp_pgs(M, q)
%   r = ml_lcp_pgs(M, q, 'omega', 1, 'tol', 1e-10, 'max_iterations', 10000)
%   (the defaults; the lcp_pgs table of docs/options.md gives the ranges)
%
%   Sweeps z(i) <- max(0, z(i) - omega*(M(i,:)*z + q(i))/M(i,i)) until
%   max(abs(min(z, w))) <= tol. For symmetric positive semidefinite M with a
%   positive diagonal (a zero diagonal is an error); omega in (0, 2).
%   Same result struct as ml_lcp_lemke; pivots counts the sweeps.
%
%   'max_iter', the old spelling of 'max_iterations', is still accepted for one
%   release (warning motionlab:deprecated).
%
%   Example:
%     r = ml_lcp_pgs([2 1; 1 2], [-5; -6], 'tol', 1e-12);
%     disp(r.status)   % solved
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_lcp_pgs: not enough input arguments (%d given, 2 needed); usage: r = ml_lcp_pgs(M, q)', nargin);
  end
  r = motionlab_mex('lcp_pgs', M, q, varargin{:});
end

%!test
%! r = ml_lcp_pgs([2 1; 1 2], [-5; -6], 'tol', 1e-12);
%! assert (r.status, 'solved');
%! assert (r.z, [4/3; 7/3], 1e-10);
%! % an active bound: z2 = 0 with w2 = z1 + 2 > 0
%! s = ml_lcp_pgs([2 1; 1 2], [-2; 2], 'tol', 1e-12);
%! assert ([s.z s.w], [1 0; 0 3], 1e-10);
%!error id=motionlab:invalidArgument ml_lcp_pgs ([0 1; 1 2], [-1; -1])
%!error <^M:> ml_lcp_pgs ([0 1; 1 2], [-1; -1])
%!error <^omega:> ml_lcp_pgs ([2 1; 1 2], [-5; -6], 'omega', 2)
%!error <ml_lcp_pgs: not enough input arguments> ml_lcp_pgs ()
