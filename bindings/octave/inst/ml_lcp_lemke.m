function r = ml_lcp_lemke(M, q, varargin)
% ML_LCP_LEMKE  Lemke's method for the linear complementarity problem.
%   r = ml_lcp_lemke(M, q)
%   r = ml_lcp_lemke(M, q, 'max_pivots', 10000)
%
%   Finds z >= 0 with w = M*z + q >= 0 and z'*w = 0 by complementary
%   pivoting (covering vector of ones, lexicographic ratio test).
%   The result struct has fields
%     z, w             column vectors (w recomputed from z)
%     status           'solved', 'ray_termination' (no solution found, e.g.
%                      an infeasible problem) or 'max_iterations'
%     pivots           pivots made (the one bringing z0 in included)
%     residual         max(abs(min(z, w)))
%     complementarity  abs(z'*w)
%
%   Example:
%     r = ml_lcp_lemke([2 1; 1 2], [-5; -6]);
%     disp(r.z')      % 1.3333 2.3333
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_lcp_lemke: not enough input arguments (%d given, 2 needed); usage: r = ml_lcp_lemke(M, q)', nargin);
  end
  r = motionlab_mex('lcp_lemke', M, q, varargin{:});
end

%!test
%! % both z > 0: w = 0, so M z = -q: 2 z1 + z2 = 5, z1 + 2 z2 = 6
%! r = ml_lcp_lemke([2 1; 1 2], [-5; -6]);
%! assert (r.status, 'solved');
%! assert (r.z, [4/3; 7/3], 1e-12);
%! assert (r.w, [0; 0], 1e-12);
%!test
%! % M = I, q = (-1, 2): z = (1, 0), w = (0, 2)
%! r = ml_lcp_lemke(eye(2), [-1; 2]);
%! assert ([r.z r.w], [1 0; 0 2], 1e-12);
%! assert (r.complementarity, 0, 1e-12);
%!test
%! % no z >= 0 solves z1 - z2 = 1 and z2 - z1 = 1 (see ml_lcp_enum)
%! r = ml_lcp_lemke([1 -1; -1 1], [-1; -1]);
%! assert (r.status, 'ray_termination');
%!error id=motionlab:invalidArgument ml_lcp_lemke ([2 1; 1 2], [-5; -6; 1])
%!error <^q:> ml_lcp_lemke ([2 1; 1 2], [-5; -6; 1])
%!error <ml_lcp_lemke: not enough input arguments> ml_lcp_lemke ()
