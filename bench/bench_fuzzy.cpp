// Benchmark (printed, never asserted): one evaluation of the docs/models/p000.md
// correction unit with each defuzzifier, median ns over random inputs,
// beside the target of 1 us.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "motionlab/fuzzy.hpp"
#include "bench_util.hpp"

using namespace motionlab;
using motionlab_bench::median;
using Clock = std::chrono::steady_clock;

int main() {
  FuzzySystem f = correction_unit();
  // Inputs as the planner produces them: side mostly +-1 (a sign), apf and
  // error spread over their universes (a quarter near a zero error).
  const int n = 10000;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> X(3 * n);
  for (int i = 0; i < n; ++i) {
    X[3 * i] = u(rng) < 0.5 ? -1.0 : 1.0;
    if (i % 10 == 0) X[3 * i] = 2 * u(rng) - 1;
    X[3 * i + 1] = u(rng);
    X[3 * i + 2] = i % 4 == 0 ? 0.03 * u(rng) : u(rng);
  }
  double sink = 0.0;
  for (Defuzzifier d : {Defuzzifier::centre_of_sets, Defuzzifier::centroid}) {
    // Median over short blocks of the mean time per evaluation: one
    // evaluation is below the clock's resolution, and short blocks (about
    // 0.1 ms) are rarely cut by the scheduler on a busy machine.
    constexpr int kBlock = 100;
    std::vector<double> per;
    for (int r = 0; r < 21; ++r) {
      for (int b = 0; b < n; b += kBlock) {
        const auto t0 = Clock::now();
        for (int i = b; i < b + kBlock; ++i) {
          double out;
          f.evaluate(&X[3 * i], &out, d);
          sink += out;
        }
        per.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / kBlock);
      }
    }
    std::printf("fuzzy correction unit, %-14s: median %.0f ns per evaluation (%d random inputs x 21 repeats, blocks of 100; target <= 1000 ns)\n",
                to_string(d), median(per), n);
  }
  std::printf("(checksum %.6f)\n", sink);
  return 0;
}
