% LCP solvers from Octave: known answers, Murty's exponential family,
% the cycling-prone tie problem, an infeasible problem, agreement of the
% three methods on a random symmetric PD problem, bad input.
r = ml_lcp_lemke([2 1; 1 2], [-5; -6]);
assert(strcmp(r.status, 'solved'));
assert(r.z, [4/3; 7/3], 1e-12);
assert(abs(r.w), [0; 0], 1e-12);
assert(r.residual < 1e-12 && r.complementarity < 1e-12);

r = ml_lcp_lemke(eye(2), [1; 2]);
assert(r.pivots, 0);
assert(r.z, [0; 0]);

r = ml_lcp_lemke([1 2 0; 0 1 2; 2 0 1], -ones(3, 1));
assert(r.z, ones(3, 1) / 3, 1e-12);

for n = 2:6
  M = eye(n) + 2 * triu(ones(n), 1);
  q = -arrayfun(@(i) sum(2 .^ (i:n)), (1:n)');
  r = ml_lcp_lemke(M, q);
  assert(strcmp(r.status, 'solved'));
  assert(r.pivots - 1, 2^n - 1);   % complementary pivots after z0 enters
  w = M * r.z + q;
  assert(min(r.z) >= 0 && min(w) >= -1e-9 && abs(r.z' * w) < 1e-9);
end

r = ml_lcp_lemke([1 -1; -1 1], [-1; -1]);
assert(strcmp(r.status, 'ray_termination'));
r = ml_lcp_enum([1 -1; -1 1], [-1; -1]);
assert(strcmp(r.status, 'no_solution'));

rand('seed', 4); randn('seed', 4);
B = randn(6); M = B * B' + 0.5 * eye(6); q = randn(6, 1);
a = ml_lcp_lemke(M, q);
b = ml_lcp_pgs(M, q, 'omega', 1.2, 'tol', 1e-13, 'max_iterations', 100000);
c = ml_lcp_enum(M, q);
assert(strcmp(b.status, 'solved'));
assert(a.z, c.z, 1e-9);
assert(b.z, c.z, 1e-8);
r = ml_lcp_pgs(M, q, 'max_iterations', 1);
assert(strcmp(r.status, 'max_iterations'));

ml_assert_error(@() ml_lcp_lemke([1 2 3; 4 5 6], [1; 1]), 'motionlab:invalidArgument', 'M');
ml_assert_error(@() ml_lcp_lemke([1 NaN; 0 1], [1; 1]), 'motionlab:invalidArgument', 'M');
ml_assert_error(@() ml_lcp_lemke(eye(2), [1; 2; 3]), 'motionlab:invalidArgument', 'q');
ml_assert_error(@() ml_lcp_pgs([0 1; 1 2], [-1; -1]), 'motionlab:invalidArgument', 'M');
ml_assert_error(@() ml_lcp_pgs(eye(2), [-1; -1], 'omega', 3), 'motionlab:invalidArgument', 'omega');
ml_assert_error(@() ml_lcp_pgs(eye(2), [-1; -1], 'bogus', 3), 'motionlab:invalidArgument', 'bogus');
ml_assert_error(@() ml_lcp_enum(eye(13), ones(13, 1)), 'motionlab:invalidArgument', 'M');
