// IK benchmarks (printed, never asserted):
//  1. 7-link planar damped-least-squares IK, tol 1e-10, over 10 000 random
//     reachable targets (FK of uniform random q in [-pi, pi]^7, link lengths
//     drawn once in [0.5, 1.5]); starts: a fixed q0 = (0.3, ..., 0.3), a
//     random q0 per target, and the singular stretched start q0 = 0, with
//     the singular-start reshape (the default) and without it. Median
//     microseconds per solve, success rate.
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
                   const std::vector<VecX>& starts, bool reshape = true) {
  IKOptions opt;
  opt.tol = 1e-10;
  opt.reshape_singular_start = reshape;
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

  const std::vector<VecX> zero_start{VecX::Zero(7)};

  const Stats fixed = run_jacobian(arm, targets, fixed_start);
  const Stats random = run_jacobian(arm, targets, random_starts);
  const Stats zero = run_jacobian(arm, targets, zero_start);
  const Stats zero_plain = run_jacobian(arm, targets, zero_start, false);
  std::printf("ik_jacobian, 7 links, tol 1e-10, %d random reachable targets\n", n_targets);
  std::printf("  q0 = 0.3 rad each : median %.2f us  p90 %.2f us  mean %.2f us  converged %.2f %%  mean iterations %.1f\n",
              fixed.median_us, fixed.p90_us, fixed.mean_us, fixed.converged_pct, fixed.mean_iters);
  std::printf("  q0 random         : median %.2f us  p90 %.2f us  mean %.2f us  converged %.2f %%  mean iterations %.1f\n",
              random.median_us, random.p90_us, random.mean_us, random.converged_pct,
              random.mean_iters);
  std::printf("  q0 = 0 (singular): median %.2f us  p90 %.2f us  mean %.2f us  converged %.2f %%  mean iterations %.1f\n",
              zero.median_us, zero.p90_us, zero.mean_us, zero.converged_pct, zero.mean_iters);
  std::printf("  q0 = 0, no reshape: median %.2f us  p90 %.2f us  mean %.2f us  converged %.2f %%  mean iterations %.1f\n",
              zero_plain.median_us, zero_plain.p90_us, zero_plain.mean_us, zero_plain.converged_pct,
              zero_plain.mean_iters);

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
  // The raw row-major form (what the Python binding calls on numpy buffers).
  std::vector<double> Tr(2 * static_cast<size_t>(batch)), up(Tr.size()), down(Tr.size());
  std::vector<char> ok(batch);
  for (int i = 0; i < batch; ++i) {
    Tr[2 * i] = T(i, 0);
    Tr[2 * i + 1] = T(i, 1);
  }
  double best_raw = 1e300;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = Clock::now();
    ik_halfangle_batch(L1, L2, Tr.data(), batch, Vec2(100.0, 0.0), 0.0, up.data(), down.data(),
                       reinterpret_cast<bool*>(ok.data()));
    const auto t1 = Clock::now();
    best_raw = std::min(best_raw, std::chrono::duration<double, std::nano>(t1 - t0).count() / batch);
  }
  long reach = out.reachable.count();
  std::printf("ik_halfangle batch of %d targets: %.1f ns per target (best of 5), %ld reachable\n",
              batch, best, reach);
  std::printf("ik_halfangle batch, row-major buffers (the Python path): %.1f ns per target (best of 5)\n",
              best_raw);
  return 0;
}
