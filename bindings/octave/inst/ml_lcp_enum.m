function r = ml_lcp_enum(M, q)
% ML_LCP_ENUM  Linear complementarity problem by enumerating index sets.
%   r = ml_lcp_enum(M, q)
%
%   Tries every set of indices allowed to have z(i) > 0, smallest sets
%   first, and returns the first that solves the problem; n <= 12. Status
%   'solved' or 'no_solution'; pivots counts the sets tried. Same result
%   struct as ml_lcp_lemke.
%
%   Example:
%     r = ml_lcp_enum([1 -1; -1 1], [-1; -1]);
%     disp(r.status)   % no_solution
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_lcp_enum: not enough input arguments (%d given, 2 needed); usage: r = ml_lcp_enum(M, q)', nargin);
  end
  r = motionlab_mex('lcp_enum', M, q);
end

%!test
%! % z = 0 leaves w = q < 0; z1 alone gives w2 = -z1 - 1 < 0 (z2 alone likewise);
%! % both need z1 - z2 = 1 = z2 - z1: no solution
%! r = ml_lcp_enum([1 -1; -1 1], [-1; -1]);
%! assert (r.status, 'no_solution');
%! s = ml_lcp_enum([2 1; 1 2], [-5; -6]);
%! assert (s.status, 'solved');
%! assert (s.z, [4/3; 7/3], 1e-12);
%! % q >= 0: z = 0 is the first set tried
%! t = ml_lcp_enum(eye(3), [1; 2; 3]);
%! assert ([t.z t.w], [0 1; 0 2; 0 3]);
%!error id=motionlab:invalidArgument ml_lcp_enum (eye (13), ones (13, 1))
%!error <^M:> ml_lcp_enum (eye (13), ones (13, 1))
%!error <ml_lcp_enum: not enough input arguments> ml_lcp_enum ()
