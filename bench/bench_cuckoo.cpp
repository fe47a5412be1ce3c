// Benchmark (printed, never asserted): COA, MCOA and EMCOA with the paper's
// table 2 parameters on 10-D Rastrigin and sphere: median milliseconds per
// run, evaluations, and the best cost over 30 seeds (median, mean, best,
// worst), with a real-coded GA at a similar budget beside them.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numeric>
#include <vector>

#include "motionlab/cuckoo.hpp"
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

template <class Run>
static void bench(const char* name, Run run) {
  std::vector<double> ms, cpu, cost;
  double evals = 0, iters = 0;
  for (std::uint64_t s = 0; s < 30; ++s) {
    const auto t0 = Clock::now();
    const double c0 = cpu_us();
    double c, e, it;
    run(s, c, e, it);
    cpu.push_back((cpu_us() - c0) * 1e-3);
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    cost.push_back(c);
    evals += e;
    iters += it;
  }
  const double mean = std::accumulate(cost.begin(), cost.end(), 0.0) / cost.size();
  std::printf("%-22s %6.2f ms/run CPU (%6.2f wall) %6.0f evals %5.1f iters | best cost median "
              "%8.4g mean %8.4g min %8.4g max %8.4g\n",
              name, median(cpu), median(ms), evals / 30, iters / 30, median(cost), mean,
              *std::min_element(cost.begin(), cost.end()), *std::max_element(cost.begin(), cost.end()));
}

int main() {
  const Eigen::Index n = 10;
  const VecX lo = VecX::Constant(n, -5.12), hi = VecX::Constant(n, 5.12);
  Rastrigin ras(n);
  Sphere sph(n);
  const struct {
    const char* name;
    CuckooVariant v;
  } variants[] = {{"COA", CuckooVariant::coa}, {"MCOA", CuckooVariant::mcoa}, {"EMCOA", CuckooVariant::emcoa}};
  for (const Objective* f : {static_cast<const Objective*>(&ras), static_cast<const Objective*>(&sph)}) {
    std::printf("%s 10-D, box [-5.12, 5.12], table 2 parameters, max_iter 100, 30 seeds\n",
                f == &ras ? "Rastrigin" : "sphere");
    for (const auto& v : variants) {
      CuckooOptimizer opt(lo, hi, v.v);
      opt.run(*f, 0);
      bench(v.name, [&](std::uint64_t s, double& c, double& e, double& it) {
        const CuckooResult& r = opt.run(*f, s);
        c = r.best_cost;
        e = static_cast<double>(r.evaluations);
        it = r.iterations;
      });
    }
    // GA at about the same budget: 50 x 220 generations = 10 830 evaluations.
    GAOptions o;
    o.population = 50;
    o.generations = 220;
    auto ga = GeneticAlgorithm::real(lo, hi, o);
    bench("GA real blend 50x220", [&](std::uint64_t s, double& c, double& e, double& it) {
      const GAResult r = ga.run(*f, s);
      c = r.best_cost;
      e = static_cast<double>(r.evaluations);
      it = r.generations;
    });
    // EMCOA and MCOA at equal evaluations: both spend 14 + 100 x (eggs + 27),
    // compared above; here MCOA's MC raised to 2 (COA's) with mutation on.
    CuckooOptions m2;
    m2.motion_coefficient = 2.0;
    CuckooOptimizer mc2(lo, hi, CuckooVariant::mcoa, m2);
    bench("MCOA with MC = 2", [&](std::uint64_t s, double& c, double& e, double& it) {
      const CuckooResult& r = mc2.run(*f, s);
      c = r.best_cost;
      e = static_cast<double>(r.evaluations);
      it = r.iterations;
    });
  }
  return 0;
}
