// Benchmark (printed, never asserted): one GA run of the docs/models/p000.md size
// (population 30 x 25 generations) on cheap objectives, binary and real
// coded: median microseconds per run and evaluations per second.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "motionlab/evolution.hpp"
#include "motionlab/objectives.hpp"
#include "bench_util.hpp"

using namespace motionlab;
using motionlab_bench::median;
using Clock = std::chrono::steady_clock;

// Thread CPU time: on this shared 2-core machine wall time swings with the
// other engineers' load, CPU time much less.
#include <ctime>
static double cpu_us() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e6 + t.tv_nsec * 1e-3;
}

static void bench(const char* name, const GeneticAlgorithm& ga, const Objective& f, int runs) {
  std::vector<double> us, cpu;
  double sink = 0.0;
  std::int64_t evals = 0;
  GAWorkspace ws;
  ga.run(f, 0, ws);  // warm-up: sizes the buffers
  for (int r = 0; r < runs; ++r) {
    const auto t0 = Clock::now();
    const double c0 = cpu_us();
    const GAResult res = ga.run(f, static_cast<std::uint64_t>(r), ws);
    cpu.push_back(cpu_us() - c0);
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    sink += res.best_cost;
    evals = res.evaluations;
  }
  const double m = median(cpu);
  std::printf("%-46s median %7.1f us/run CPU (%7.1f wall), %5lld evaluations, %5.2f M evaluations/s"
              "  (sink %g)\n",
              name, m, median(us), static_cast<long long>(evals), evals / m, sink);
}

int main() {
  GAOptions o;  // docs/models/p000.md defaults: population 30, 25 generations, tournament 2, elitism 1
  const int runs = 2001;
  auto bin7 = GeneticAlgorithm::binary(7, 5, VecX::Constant(7, 1.0 / 15.0), o);
  Sphere s7(7);
  bench("binary 7 x 5 bits, sphere 7-D", bin7, s7, runs);
  Rastrigin r7(7);
  bench("binary 7 x 5 bits, Rastrigin 7-D", bin7, r7, runs);
  // A cost that does nothing: the engine's own overhead.
  FunctionObjective zero(7, [](const Eigen::Ref<const MatX>&, Eigen::Ref<VecX> c) { c.setZero(); });
  bench("binary 7 x 5 bits, zero cost (engine only)", bin7, zero, runs);
  // 65 bits: one more than a packed word holds, so the byte-per-bit path.
  auto bin13 = GeneticAlgorithm::binary(13, 5, VecX::Constant(13, 1.0 / 15.0), o);
  FunctionObjective zero13(13, [](const Eigen::Ref<const MatX>&, Eigen::Ref<VecX> c) { c.setZero(); });
  bench("binary 13 x 5 bits (unpacked), zero cost", bin13, zero13, runs);
  GAOptions rb = o;  // real coding: blend crossover unless set
  auto real7 = GeneticAlgorithm::real(VecX::Constant(7, -1), VecX::Constant(7, 1), rb);
  bench("real 7-D blend, sphere 7-D", real7, s7, runs);
  bench("real 7-D blend, zero cost (engine only)", real7, zero, runs);
  GAOptions big = rb;
  big.population = 50;
  big.generations = 100;
  auto real10 = GeneticAlgorithm::real(VecX::Constant(10, -5.12), VecX::Constant(10, 5.12), big);
  Rastrigin r10(10);
  bench("real 10-D blend, pop 50 x 100 gens, Rastrigin", real10, r10, 201);
  return 0;
}
