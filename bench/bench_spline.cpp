// Benchmark of the cubic-spline module (printed, never asserted):
//  * N = 1000 knots, 1 joint and 7 joints: spline solve, and evaluation at
//    10 000 times (position and velocity);
//  * time-optimal durations for N = 10 nodes, 6 joints.
#include <chrono>
#include <cstdio>
#include <random>

#include "motionlab/spline.hpp"

using namespace motionlab;
using Clock = std::chrono::steady_clock;

namespace {

template <class F>
double best_us(F&& f, int repeats) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    f();
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    best = std::min(best, us);
  }
  return best;
}

volatile double sink = 0.0;  // keeps results alive

}  // namespace

int main() {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> H(0.05, 0.2), U(-1.0, 1.0);
  const int N = 1000, M = 10000;
  Eigen::VectorXd t(N);
  t(0) = 0.0;
  for (int i = 1; i < N; ++i) t(i) = t(i - 1) + H(rng);
  const Eigen::VectorXd te = Eigen::VectorXd::LinSpaced(M, t(0), t(N - 1));

  std::printf("bench_spline (best of repeats, microseconds)\n");
  for (int n : {1, 7}) {
    Eigen::MatrixXd Q(N, n);
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < n; ++j) Q(i, j) = U(rng);
    const double solve = best_us([&] { sink = CubicSpline(t, Q).coefficient(N / 2, 0, 2); }, 50);
    const CubicSpline sp(t, Q);
    Eigen::MatrixXd out(M, n);
    const double eval0 = best_us([&] { sp.evaluate(te, 0, out); sink = out(M / 2, 0); }, 50);
    const double eval1 = best_us([&] { sp.evaluate(te, 1, out); sink = out(M / 2, 0); }, 50);
    std::printf("N=%d joints=%d: solve %.1f us (%.1f us/joint), eval %d times: position %.1f us, "
                "velocity %.1f us\n",
                N, n, solve, solve / n, M, eval0, eval1);
  }

  const int No = 10, no = 6;
  Eigen::MatrixXd Q(No, no);
  for (int i = 0; i < No; ++i)
    for (int j = 0; j < no; ++j) Q(i, j) = 1.5 * U(rng);
  Eigen::VectorXd vm(no), am(no), jm(no);
  vm << 2.0, 2.0, 2.5, 3.0, 3.0, 3.5;
  am << 5.0, 5.0, 6.0, 8.0, 8.0, 10.0;
  jm << 30.0, 30.0, 40.0, 50.0, 50.0, 60.0;
  TimeOptimalResult r;
  const double topt = best_us([&] { r = time_optimal_spline(Q, vm, am, jm); }, 5);
  std::printf("time-optimal N=%d joints=%d: %.1f us, status %s, %d constraint evaluations, "
              "total time %.4f s (uniformly scaled start %.4f s)\n",
              No, no, topt, to_string(r.status).c_str(), r.evaluations, r.total_time, r.initial_time);
  return 0;
}
