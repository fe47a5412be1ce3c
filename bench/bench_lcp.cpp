// Benchmark (printed, never asserted): Lemke (product form, the default, and
// the dense tableau it replaced; same pivots) on the 6-contact LCP of a 2R
// arm step and on random PD problems n = 10, 50, 100, 200; PGS sweeps and
// time on the same problems.
#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "motionlab/contact.hpp"
#include "motionlab/lcp.hpp"
#include "bench_util.hpp"

using namespace motionlab;
using motionlab_bench::median;
using motionlab_bench::time_us;
using Clock = std::chrono::steady_clock;

static void bench_problem(const char* label, const MatX& M, const VecX& q, int reps, int inner, bool pgs = true) {
  LemkeSolver s, st(0, LemkeForm::tableau);
  LcpResult r;
  double sink = 0;
  const double tt = time_us([&] { st.solve_unchecked(M, q, r); sink += r.z[0]; }, reps, inner);
  const double tl = time_us([&] { s.solve_unchecked(M, q, r); sink += r.z[0]; }, reps, inner);
  const int piv = r.pivots;
  const double res = r.residual;
  std::printf("%-34s Lemke tableau %9.2f us | product form (default) %9.2f us: %.1fx\n", label, tt, tl, tt / tl);
  if (!pgs) {
    std::printf("%-34s Lemke %9.2f us (%4d pivots, residual %.1e) | PGS not applicable (zero diagonal)\n", label, tl, piv,
                res);
    return;
  }
  LcpResult g;
  const double tp = time_us([&] { g = lcp_pgs(M, q, 1.0, 1e-10, 100000); sink += g.z[0]; }, reps, 1);
  std::printf("%-34s Lemke %9.2f us (%4d pivots, residual %.1e) | PGS %9.2f us (%6d sweeps, %s)\n", label, tl, piv, res,
              tp, g.pivots, to_string(g.status));
  if (sink == 12345.678) std::printf(" ");
}

int main() {
  // The 2R arm of docs/models/p004.md example 2 touching three circles with both links:
  // W is 2 x 6, A = h W^T M^-1 W has rank 2; b from the distances and a push
  // into the obstacles so that contacts bind.
  const TwoLinkDynamics arm({{Vec2(1.2, 0.9), 0.3}, {Vec2(-0.5, 1.0), 0.25}, {Vec2(0.4, -1.3), 0.35}});
  const VecX q0 = Vec2(0.5, 0.6);
  std::vector<ContactPoint> cps;
  MatX Wall, M;
  const int nall = arm.contacts(q0, 1e9, cps, Wall);
  const std::vector<ContactPoint> all = cps;
  // A witness at the base gives a zero column of W (that contact cannot be
  // pushed) and a zero diagonal in A, which PGS refuses: leave those out.
  std::vector<ContactPoint> kept;
  MatX W(2, nall);
  int nc = 0;
  for (int k = 0; k < nall; ++k)
    if (Wall.col(k).norm() > 1e-9) {
      W.col(nc++) = Wall.col(k);
      kept.push_back(cps[k]);
    }
  cps = kept;
  {
    MatX Mq;
    arm.mass(q0, Mq);
    const MatX A6 = 0.01 * Wall.transpose() * Mq.llt().solve(Wall);
    VecX b6(nall);
    for (int k = 0; k < nall; ++k)
      b6[k] = std::min(all[k].psi, 0.02) - 0.01 + 0.01 * Wall.col(k).dot(Vec2(-3.0, 2.0));
    bench_problem("2R step, all 6 contacts", A6, b6, 51, 20000, false);
  }
  arm.mass(q0, M);
  const double h = 0.01;
  const MatX A = h * W.leftCols(nc).transpose() * M.llt().solve(W.leftCols(nc));
  VecX b(nc);
  const VecX vpush = Vec2(-3.0, 2.0);
  for (int k = 0; k < nc; ++k) b[k] = std::min(cps[k].psi, 0.02) - 0.01 + h * W.col(k).dot(vpush);
  char lab[64];
  std::snprintf(lab, sizeof lab, "2R step, %d of %d contacts (rank 2)", nc, nall);
  bench_problem(lab, A, b, 51, 20000);

  std::mt19937_64 rng(1);
  std::normal_distribution<double> g;
  std::mt19937_64 rng100(100);  // n = 100 from its own stream: the other problems stay as before
  for (int n : {10, 50, 100, 200}) {
    std::mt19937_64& rng_n = n == 100 ? rng100 : rng;
    MatX B(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) B(i, j) = g(rng_n);
    const MatX P = B * B.transpose() / n + 0.1 * MatX::Identity(n, n);
    VecX q(n);
    for (int i = 0; i < n; ++i) q[i] = g(rng_n);
    char label[64];
    std::snprintf(label, sizeof label, "random symmetric PD, n = %d", n);
    bench_problem(label, P, q, n >= 200 ? 11 : 31, n >= 200 ? 1 : (n >= 50 ? 20 : 2000));
  }
  return 0;
}
