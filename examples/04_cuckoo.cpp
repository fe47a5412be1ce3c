// 04 - cuckoo optimisation: EMCOA (the motion coefficient that depends on
// where a coordinate lies in the best group's spread) against MCOA (a fixed
// coefficient) on the 5-D Rastrigin function, a bowl covered with local minima.
// Both take a seed; their random numbers come from the core's generator, so
// the C++, Python and Octave forms (04_cuckoo.cpp, .py, .m) print bit-identical
// runs. One seed decides little, so the last line compares 20 seeds.
// Lesson: lessons/04_mobile_evolutionary.ipynb; model: docs/models/p003.md
// ("Cuckoo optimisation").
#include <algorithm>
#include <cstdio>
#include <vector>

#include "motionlab/cuckoo.hpp"
#include "motionlab/objectives.hpp"

using namespace motionlab;

static double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int main() {
  const VecX lower = VecX::Constant(5, -5.12), upper = VecX::Constant(5, 5.12);
  const Rastrigin cost(5);
  const CuckooVariant variants[2] = {CuckooVariant::emcoa, CuckooVariant::mcoa};
  const char* names[2] = {"EMCOA", "MCOA"};

  for (int m = 0; m < 2; ++m) {
    CuckooOptions opt;  // defaults
    opt.seed = 1;
    const CuckooResult r = cuckoo_optimize(cost, lower, upper, variants[m], opt);
    std::printf("%s seed 1: status %s, best cost %.6f, evaluations %lld, iterations %d\n", names[m],
                to_string(r.status), r.best_cost, static_cast<long long>(r.evaluations), r.iterations);
  }

  std::vector<double> best[2];
  for (int m = 0; m < 2; ++m) {
    CuckooOptimizer opt(lower, upper, variants[m]);  // reused: buffers kept between runs
    for (int s = 0; s < 20; ++s) best[m].push_back(opt.run(cost, s).best_cost);
  }
  int wins = 0;
  for (int s = 0; s < 20; ++s) wins += best[0][s] < best[1][s];
  std::printf("seeds 0-19: median best cost EMCOA %.6f, MCOA %.6f; EMCOA lower on %d of 20\n",
              median(best[0]), median(best[1]), wins);
  return 0;
}
