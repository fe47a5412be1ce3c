// LCP solvers: the named problems of docs/models/p004.md with their known
// answers, random PD / PSD problems checked by the complementarity
// conditions, agreement of the three methods, and input validation.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>
#include <string>

#include "motionlab/lcp.hpp"
#include "support.hpp"

using namespace motionlab;

#include "alloc_counter.hpp"
using motionlab_test::expect_invalid;
using motionlab_test::kNaN;
using motionlab_test::vec;

namespace {

// Complementarity conditions, relative to the size of the data.
void expect_solves(const MatX& M, const VecX& q, const LcpResult& r, double rel = 1e-9) {
  ASSERT_EQ(r.status, LCPStatus::solved);
  ASSERT_EQ(r.z.size(), q.size());
  const VecX w = M * r.z + q;  // recomputed here, not taken from the solver
  const double scale = 1.0 + M.cwiseAbs().rowwise().sum().maxCoeff() * r.z.cwiseAbs().maxCoeff() +
                       q.cwiseAbs().maxCoeff();
  EXPECT_GE(r.z.minCoeff(), 0.0);
  EXPECT_GE(w.minCoeff(), -rel * scale);
  EXPECT_LE(r.z.cwiseMin(w).cwiseAbs().maxCoeff(), rel * scale);
  EXPECT_LE(std::abs(r.z.dot(w)), rel * scale * (1.0 + r.z.cwiseAbs().maxCoeff()));
  EXPECT_NEAR(r.residual, r.z.cwiseMin(w).cwiseAbs().maxCoeff(), 1e-12 * scale);
  EXPECT_NEAR(r.complementarity, std::abs(r.z.dot(w)), 1e-12 * scale * scale);
}

MatX random_pd(std::mt19937_64& rng, int n, bool symmetric) {
  std::normal_distribution<double> g;
  MatX B(n, n), S(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) B(i, j) = g(rng), S(i, j) = g(rng);
  MatX M = B * B.transpose() / n + 0.1 * MatX::Identity(n, n);
  if (!symmetric) M += S - S.transpose();  // a skew part keeps x^T M x > 0
  return M;
}

VecX random_vec(std::mt19937_64& rng, int n) {
  std::normal_distribution<double> g;
  VecX v(n);
  for (int i = 0; i < n; ++i) v[i] = g(rng);
  return v;
}

// Murty's exponential family in the upper triangular form (1 on the
// diagonal, 2 above) with q_i = -(2^i + ... + 2^n) (1-based): the index
// reversal of Murty's lower triangular example, so the same 2^n - 1
// complementary pivots follow the pivot that brings z0 in.
void murty(int n, MatX& M, VecX& q) {
  M = MatX::Identity(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) M(i, j) = 2.0;
  q.resize(n);
  for (int i = 1; i <= n; ++i) {
    double s = 0.0;
    for (int j = i; j <= n; ++j) s += std::ldexp(1.0, j);
    q[i - 1] = -s;
  }
}

}  // namespace

TEST(Lcp, MurtyTwoByTwo) {
  MatX M(2, 2);
  M << 2, 1, 1, 2;
  const VecX q = vec({-5, -6});
  for (const LcpResult& r : {lcp_lemke(M, q), lcp_pgs(M, q, 1.0, 1e-13), lcp_enum(M, q)}) {
    ASSERT_EQ(r.status, LCPStatus::solved);
    EXPECT_NEAR(r.z[0], 4.0 / 3.0, 1e-10);
    EXPECT_NEAR(r.z[1], 7.0 / 3.0, 1e-10);
    EXPECT_NEAR(r.w.cwiseAbs().maxCoeff(), 0.0, 1e-10);
  }
}

TEST(Lcp, TrivialWhenQNonnegative) {
  MatX M(3, 3);
  M << 1, -4, 0, 2, 3, 1, 0, 0, 5;
  const VecX q = vec({0.5, 0, 2});
  const LcpResult r = lcp_lemke(M, q);
  EXPECT_EQ(r.status, LCPStatus::solved);
  EXPECT_EQ(r.pivots, 0);
  EXPECT_EQ(r.z, VecX::Zero(3));
  EXPECT_EQ(r.w, q);
}

TEST(Lcp, DiagonalProblem) {
  // Decoupled rows: z_i = max(0, -q_i / d_i).
  const VecX d = vec({1, 2, 4, 0.5}), q = vec({-1, 3, -2, 0});
  const MatX M = d.asDiagonal();
  for (const LcpResult& r : {lcp_lemke(M, q), lcp_pgs(M, q), lcp_enum(M, q)}) {
    ASSERT_EQ(r.status, LCPStatus::solved);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.z[i], std::max(0.0, -q[i] / d[i]), 1e-12);
  }
}

TEST(Lcp, MurtyExponentialFamily) {
  for (int n = 2; n <= 8; ++n) {
    MatX M;
    VecX q;
    murty(n, M, q);
    const LcpResult r = lcp_lemke(M, q);
    expect_solves(M, q, r);
    // The counter includes the pivot that brings z0 in.
    EXPECT_EQ(r.pivots - 1, (1 << n) - 1) << "n = " << n;
    // M is a P-matrix (triangular, positive diagonal): the solution is unique.
    const LcpResult e = lcp_enum(M, q);
    ASSERT_EQ(e.status, LCPStatus::solved);
    EXPECT_LT((r.z - e.z).cwiseAbs().maxCoeff(), 1e-9 * std::ldexp(1.0, n + 1));
  }
}

TEST(Lcp, PivotBudget) {
  MatX M;
  VecX q;
  murty(8, M, q);
  const LcpResult r = lcp_lemke(M, q, 10);
  EXPECT_EQ(r.status, LCPStatus::max_iterations);
  EXPECT_EQ(r.pivots, 10);
}

TEST(Lcp, CyclingProneTieProblem) {
  MatX M(3, 3);
  M << 1, 2, 0, 0, 1, 2, 2, 0, 1;
  const VecX q = -VecX::Ones(3);
  const LcpResult r = lcp_lemke(M, q);
  expect_solves(M, q, r);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.z[i], 1.0 / 3.0, 1e-12);
  const LcpResult e = lcp_enum(M, q);
  ASSERT_EQ(e.status, LCPStatus::solved);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(e.z[i], 1.0 / 3.0, 1e-12);
}

TEST(Lcp, InfeasibleEndsInRayTermination) {
  // Row 0 + row 1 of w = M z + q gives w0 + w1 = -2 for every z: no w >= 0.
  MatX M(2, 2);
  M << 1, -1, -1, 1;
  const VecX q = vec({-1, -1});
  EXPECT_EQ(lcp_lemke(M, q).status, LCPStatus::ray_termination);
  EXPECT_EQ(lcp_enum(M, q).status, LCPStatus::no_solution);
  MatX N(1, 1);
  N << -1;  // w = -z - 1 < 0 for every z >= 0
  EXPECT_EQ(lcp_lemke(N, vec({-1})).status, LCPStatus::ray_termination);
}

TEST(Lcp, RandomPositiveDefinite) {
  std::mt19937_64 rng(7);
  LemkeSolver solver;  // reused across sizes: results must not depend on earlier calls
  for (int n : {1, 2, 3, 5, 10, 30, 50, 100, 200}) {
    for (bool sym : {true, false}) {
      const MatX M = random_pd(rng, n, sym);
      const VecX q = random_vec(rng, n);
      LcpResult r;
      solver.solve(M, q, r);
      expect_solves(M, q, r);
      const LcpResult fresh = lcp_lemke(M, q);
      EXPECT_EQ(fresh.pivots, r.pivots);
      EXPECT_LT((fresh.z - r.z).cwiseAbs().maxCoeff(), 1e-12 * (1 + r.z.cwiseAbs().maxCoeff()));
    }
  }
}

TEST(Lcp, RandomContactLikePsd) {
  // A = h W^T M^-1 W with more contacts than coordinates: singular PSD. b is
  // built from a complementary pair (z*, w*) so a solution exists.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const int dof = 2 + trial % 3, nc = dof + 1 + trial % 5;
    const MatX Mass = random_pd(rng, dof, true);
    MatX W(dof, nc);
    for (int j = 0; j < nc; ++j) W.col(j) = random_vec(rng, dof);
    const MatX A = 0.01 * W.transpose() * Mass.llt().solve(W);
    VecX zs = VecX::Zero(nc), ws = VecX::Zero(nc);
    for (int j = 0; j < nc; ++j) (u(rng) < 0.5 ? zs[j] : ws[j]) = u(rng);
    const VecX b = ws - A * zs;
    const LcpResult r = lcp_lemke(A, b);
    expect_solves(A, b, r);
    const LcpResult e = lcp_enum(A, b);
    expect_solves(A, b, e, 1e-8);
    // For symmetric PSD A every solution has the same w (convex QP).
    EXPECT_LT((r.w - e.w).cwiseAbs().maxCoeff(), 1e-8);
  }
  // Larger, strongly degenerate ones: 6 coordinates, up to 120 contacts.
  for (int nc : {12, 30, 60, 120}) {
    const int dof = 6;
    const MatX Mass = random_pd(rng, dof, true);
    MatX W(dof, nc);
    for (int j = 0; j < nc; ++j) W.col(j) = random_vec(rng, dof).normalized();
    const MatX A = 0.01 * W.transpose() * Mass.llt().solve(W);
    VecX zs = VecX::Zero(nc), ws = VecX::Zero(nc);
    for (int j = 0; j < nc; ++j) (u(rng) < 0.3 ? zs[j] : ws[j]) = u(rng);
    const VecX b = ws - A * zs;
    expect_solves(A, b, lcp_lemke(A, b));
  }
}

TEST(Lcp, MethodsAgreeWhereUnique) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 1 + trial % 10;
    const MatX M = random_pd(rng, n, true);  // symmetric PD: unique solution
    const VecX q = random_vec(rng, n);
    const LcpResult a = lcp_lemke(M, q), b = lcp_pgs(M, q, 1.0, 1e-13, 100000), c = lcp_enum(M, q);
    const LcpResult d = lcp_pgs(M, q, 1.3, 1e-13, 100000);
    expect_solves(M, q, a);
    ASSERT_EQ(b.status, LCPStatus::solved);
    ASSERT_EQ(c.status, LCPStatus::solved);
    ASSERT_EQ(d.status, LCPStatus::solved);
    EXPECT_LT((a.z - c.z).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((b.z - c.z).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT((d.z - c.z).cwiseAbs().maxCoeff(), 1e-8);
  }
}

TEST(Lcp, PgsReportsSweepsAndBudget) {
  std::mt19937_64 rng(5);
  const MatX M = random_pd(rng, 20, true);
  const VecX q = random_vec(rng, 20);
  const LcpResult r = lcp_pgs(M, q, 1.0, 1e-12, 2);
  EXPECT_EQ(r.status, LCPStatus::max_iterations);
  EXPECT_EQ(r.pivots, 2);
  EXPECT_GT(r.residual, 1e-12);
  const LcpResult s = lcp_pgs(M, q, 1.0, 1e-12, 100000);
  ASSERT_EQ(s.status, LCPStatus::solved);
  EXPECT_LE(s.residual, 1e-12);
  EXPECT_GT(s.pivots, 2);
}

TEST(Lcp, BadInput) {
  MatX M(2, 2);
  M << 2, 1, 1, 2;
  const VecX q = vec({-1, -1});
  const MatX R(2, 3);
  expect_invalid([&] { lcp_lemke(R, q); }, "M");
  expect_invalid([&] { lcp_pgs(R, q); }, "M");
  expect_invalid([&] { lcp_enum(R, q); }, "M");
  expect_invalid([&] { lcp_lemke(MatX(0, 0), VecX(0)); }, "M");
  MatX Mn = M;
  Mn(1, 0) = kNaN;
  expect_invalid([&] { lcp_lemke(Mn, q); }, "M");
  expect_invalid([&] { lcp_pgs(Mn, q); }, "M");
  expect_invalid([&] { lcp_lemke(M, vec({1, 2, 3})); }, "q");
  expect_invalid([&] { lcp_enum(M, vec({1})); }, "q");
  expect_invalid([&] { lcp_lemke(M, vec({1, kNaN})); }, "q");
  expect_invalid([&] { lcp_lemke(M, q, 0); }, "max_pivots");
  MatX Z = M;
  Z(1, 1) = 0.0;
  expect_invalid([&] { lcp_pgs(Z, q); }, "M");
  expect_invalid([&] { lcp_pgs(M, q, 2.0); }, "omega");
  expect_invalid([&] { lcp_pgs(M, q, 0.0); }, "omega");
  expect_invalid([&] { lcp_pgs(M, q, 1.0, 0.0); }, "tol");
  expect_invalid([&] { lcp_pgs(M, q, 1.0, 1e-10, 0); }, "max_iterations");
  expect_invalid([&] { lcp_enum(MatX::Identity(13, 13), VecX::Ones(13)); }, "M");
}

namespace {

// Both forms of LemkeSolver on one problem: the product form must take the
// pivots the tableau takes and end with the same status and z. (It repeats
// the tableau's arithmetic, so in our builds z agrees bit for bit; the test
// leaves room for a last-bit difference under other compilers.)
void expect_forms_agree(const MatX& M, const VecX& q, int max_pivots = kLemkeMaxPivots) {
  LemkeSolver tab(0, LemkeForm::tableau), rev(0, LemkeForm::product);
  LcpResult a, b;
  tab.solve(M, q, a, max_pivots);
  rev.solve(M, q, b, max_pivots);
  ASSERT_EQ(a.status, b.status) << "n = " << q.size();
  EXPECT_EQ(a.pivots, b.pivots) << "n = " << q.size();
  EXPECT_LE((a.z - b.z).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + a.z.cwiseAbs().maxCoeff())) << "n = " << q.size();
  if (b.status == LCPStatus::solved) expect_solves(M, q, b);
}

// A = h W^T M^-1 W for nc unit contact normals in `dof` coordinates, with b
// from a complementary pair (z*, w*) where a fraction `zfrac` of z* is
// positive: singular PSD and degenerate (zero entries in z* and w*).
void contact_like(std::mt19937_64& rng, int dof, int nc, double zfrac, MatX& A, VecX& b) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const MatX Mass = random_pd(rng, dof, true);
  MatX W(dof, nc);
  for (int j = 0; j < nc; ++j) W.col(j) = random_vec(rng, dof).normalized();
  A = 0.01 * W.transpose() * Mass.llt().solve(W);
  VecX zs = VecX::Zero(nc), ws = VecX::Zero(nc);
  for (int j = 0; j < nc; ++j) (u(rng) < zfrac ? zs[j] : ws[j]) = u(rng);
  b = ws - A * zs;
}

}  // namespace

TEST(Lcp, ProductFormMatchesTableauOnRandomProblems) {
  // 50 random positive definite problems, n from 20 to 200, symmetric and not.
  std::mt19937_64 rng(31);
  std::uniform_int_distribution<int> size(20, 200);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = size(rng);
    const MatX M = random_pd(rng, n, trial % 2 == 0);
    const VecX q = random_vec(rng, n);
    expect_forms_agree(M, q);
  }
}

TEST(Lcp, ProductFormMatchesTableauOnDegenerateAndSpecialProblems) {
  // Murty's family: 2^n pivots, so the product form hands over to the
  // tableau after 2n+2 of them; budgets that end before and after that.
  for (int n = 2; n <= 11; ++n) {
    MatX M;
    VecX q;
    murty(n, M, q);
    expect_forms_agree(M, q);
    expect_forms_agree(M, q, 5);
    expect_forms_agree(M, q, 37);
  }
  // Singular PSD contact problems with many ties, from few to many contacts.
  std::mt19937_64 rng(41);
  for (int nc : {4, 12, 30, 60, 120})
    for (double zfrac : {0.1, 0.3, 0.7}) {
      MatX A;
      VecX b;
      contact_like(rng, 6, nc, zfrac, A, b);
      expect_forms_agree(A, b);
    }
  // The cycling-prone 3 x 3 problem (ties in the first ratio tests).
  MatX C(3, 3);
  C << 1, 2, 0, 0, 1, 2, 2, 0, 1;
  expect_forms_agree(C, -VecX::Ones(3));
  // Infeasible: both end in a secondary ray, after the same pivots.
  MatX I(2, 2);
  I << 1, -1, -1, 1;
  expect_forms_agree(I, vec({-1, -1}));
  const MatX N = -MatX::Identity(30, 30);
  expect_forms_agree(N, -VecX::Ones(30));
  // Equal entries of q: the first pivot's tie rule.
  expect_forms_agree(random_pd(rng, 25, true), -VecX::Ones(25));
}

TEST(Lcp, RowMajorInputReadInPlace) {
  // A non-symmetric M, so that reading it transposed would change the answer.
  using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  std::mt19937_64 rng(51);
  for (int n : {3, 9, 10, 40, 120}) {
    const MatX M = random_pd(rng, n, false);
    const VecX q = random_vec(rng, n);
    const RowMat R = M;
    LemkeSolver s;
    LcpResult a, b;
    s.solve(M, q, a);
    s.solve_row_major(R, q, b);
    ASSERT_EQ(b.status, LCPStatus::solved);
    EXPECT_EQ(a.pivots, b.pivots);
    EXPECT_LE((a.z - b.z).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + a.z.cwiseAbs().maxCoeff()));
    expect_solves(M, q, b);
  }
  LemkeSolver s;
  LcpResult r;
  RowMat R(2, 2);
  R << 2, 1, 1, 2;
  expect_invalid([&] { s.solve_row_major(RowMat(2, 3), vec({1, 1}), r); }, "M");
  expect_invalid([&] { s.solve_row_major(R, vec({1, 1, 1}), r); }, "q");
  expect_invalid([&] { s.solve_row_major(R, vec({1, kNaN}), r); }, "q");
  expect_invalid([&] { s.solve_row_major(R, vec({-1, -1}), r, 0); }, "max_pivots");
  R(0, 1) = kNaN;
  expect_invalid([&] { s.solve_row_major(R, vec({1, 1}), r); }, "M");
}

#ifdef MOTIONLAB_COUNTS_ALLOCATIONS
TEST(Lcp, LemkePivotLoopAllocatesNothingAfterSetUp) {
  std::mt19937_64 rng(21);
  const MatX M = random_pd(rng, 60, false);
  const VecX q = random_vec(rng, 60);
  LemkeSolver s(60);
  LcpResult r;
  s.solve_unchecked(M, q, r);  // sizes the result vectors
  ASSERT_GT(r.pivots, 10);
  const long n = motionlab_test::allocations_in([&] {
    s.solve_unchecked(M, q, r);
    s.solve_unchecked(M.topLeftCorner(30, 30), q.head(30), r);  // smaller problems reuse the buffers
  });
  // the second call resizes z and w to 30 (2 allocations), nothing else
  EXPECT_LE(n, 2);
  // A run long enough to hand over to the tableau (Murty, 2^8 pivots) uses
  // the tableau the constructor reserved.
  MatX Mm;
  VecX qm;
  murty(8, Mm, qm);
  s.solve_unchecked(Mm, qm, r);
  const long m = motionlab_test::allocations_in([&] { s.solve_unchecked(Mm, qm, r); });
  EXPECT_EQ(m, 0);
  EXPECT_EQ(r.pivots, 1 << 8);
  LemkeSolver t(60, LemkeForm::tableau);
  t.solve_unchecked(M, q, r);
  EXPECT_EQ(motionlab_test::allocations_in([&] { t.solve_unchecked(M, q, r); }), 0);
}
#endif
