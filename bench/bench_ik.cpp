// IK benchmarks (printed, never asserted):
//  1. 7-link planar damped-least-squares IK, tol 1e-10, over 10 000 random
//     reachable targets (FK of uniform random q in [-pi, pi]^7, link lengths
//     drawn once in [0.5, 1.5]); two starts: a fixed q0 = (0.3, ..., 0.3)
//     and a random q0 per target. Median microseconds per solve, success rate.
//  2. Half-angle analytic IK of a 2-link arm: nanoseconds per target for a
//     batch of 10^6 targets (best of 5 runs).
// Usage: bench_ik [n_targets] [batch_size]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "motionlab/ik.hpp"

using namespace motionlab;
using Clock = std::chrono::steady_clock;

namespace {

struct Stats {
  double median_us, p90_us, mean_us, converged_pct, mean_iters;
};

Stats run_jacobian(const PlanarArm& arm, const std::vector<Vec2>& targets,
                   const std::vector<VecX>& starts) {
  IKOptions opt;
  opt.tol = 1e-10;
  IKWorkspace ws;
  IKResult r;
  std::vector<double> times;
  times.reserve(targets.size());
  long conv = 0, iters = 0;
  // warm-up so the workspace is sized and caches are hot
  ik_jacobian(arm, targets[0], starts[0], opt, ws, r);
  for (size_t i = 0; i < targets.size(); ++i) {
    const auto t0 = Clock::now();
    ik_jacobian(arm, targets[i], starts[i % starts.size()], opt, ws, r);
    const auto t1 = Clock::now();
    times.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    conv += r.status == IKStatus::converged;
    iters += r.iterations;
  }
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  double sum = 0.0;
  for (double t : times) sum += t;
  const double n = static_cast<double>(times.size());
  return {sorted[sorted.size() / 2], sorted[sorted.size() * 9 / 10], sum / n, 100.0 * conv / n,
          iters / n};
}

}  // namespace

int main(int argc, char** argv) {
  const int n_targets = argc > 1 ? std::atoi(argv[1]) : 10000;
  const int batch = argc > 2 ? std::atoi(argv[2]) : 1000000;
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> ang(-3.14159265358979, 3.14159265358979);
  std::uniform_real_distribution<double> len(0.5, 1.5);

  // ---- 1. Jacobian IK, 7 links --------------------------------------------
  VecX L(7);
  for (int i = 0; i < 7; ++i) L[i] = len(rng);
  const PlanarArm arm(L, Vec2(0.1, -0.2), 0.3);
  std::vector<Vec2> targets(n_targets);
  std::vector<VecX> random_starts(n_targets);
  for (int i = 0; i < n_targets; ++i) {
    VecX q(7);
    for (int j = 0; j < 7; ++j) q[j] = ang(rng);
    targets[i] = arm.end_effector(q);
    for (int j = 0; j < 7; ++j) q[j] = ang(rng);
    random_starts[i] = q;
  }
  const std::vector<VecX> fixed_start{VecX::Constant(7, 0.3)};

  const Stats fixed = run_jacobian(arm, targets, fixed_start);
  const Stats random = run_jacobian(arm, targets, random_starts);
  std::printf("ik_jacobian, 7 links, tol 1e-10, %d random reachable targets\n", n_targets);
  std::printf("  q0 = 0.3 rad each : median %.2f us  p90 %.2f us  mean %.2f us  converged %.2f %%  mean iterations %.1f\n",
              fixed.median_us, fixed.p90_us, fixed.mean_us, fixed.converged_pct, fixed.mean_iters);
  std::printf("  q0 random         : median %.2f us  p90 %.2f us  mean %.2f us  converged %.2f %%  mean iterations %.1f\n",
              random.median_us, random.p90_us, random.mean_us, random.converged_pct,
              random.mean_iters);

  // ---- 2. half-angle IK batch ---------------------------------------------
  const double L1 = 60.0, L2 = 45.0;
  MatX T(batch, 2);
  std::uniform_real_distribution<double> radius(L1 - L2, L1 + L2);
  for (int i = 0; i < batch; ++i) {
    const double r = radius(rng), a = ang(rng);
    T(i, 0) = 100.0 + r * std::cos(a);
    T(i, 1) = r * std::sin(a);
  }
  HalfAngleBatch out;
  ik_halfangle_batch(L1, L2, T, Vec2(100.0, 0.0), 0.0, out);  // sizes the buffers
  double best = 1e300;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = Clock::now();
    ik_halfangle_batch(L1, L2, T, Vec2(100.0, 0.0), 0.0, out);
    const auto t1 = Clock::now();
    best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count() / batch);
  }
  long reach = out.reachable.count();
  std::printf("ik_halfangle batch of %d targets: %.1f ns per target (best of 5), %ld reachable\n",
              batch, best, reach);
  return 0;
}
