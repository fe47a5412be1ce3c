// What the two fuzzy harnesses check on a system that parsed: evaluation at
// a few points of every universe (and outside it) with both defuzzifiers
// gives finite outputs (NaN only where the default is NaN), finite
// non-negative activations (in [0, 1] on the fast path), the default value
// (clamped under lock-range) for an output no rule fired, and the FLL
// export reads back to a system with the same FLL text and the same outputs.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fuzz_common.hpp"
#include "motionlab/fuzzy.hpp"

namespace motionlab_fuzz {

using motionlab::Defuzzifier;
using motionlab::FuzzySystem;

// Inputs at fraction t of every universe (t outside [0, 1] leaves it; the
// engine clamps). Written as a convex combination so that huge universes
// do not overflow hi - lo.
inline std::vector<double> sample_inputs(const FuzzySystem& f, double t) {
  std::vector<double> x;
  for (const auto& v : f.inputs()) {
    double s = (1.0 - t) * v.lo + t * v.hi;
    if (!std::isfinite(s)) s = t < 0.5 ? v.lo : v.hi;
    x.push_back(s);
  }
  return x;
}

constexpr double kFractions[] = {-0.5, 0.0, 0.125, 0.3, 0.5, 0.77, 1.0, 1.5};

// Outputs at every sample point and defuzzifier, in one flat vector.
inline std::vector<double> evaluate_all(FuzzySystem& f, std::vector<char>* fired = nullptr) {
  std::vector<double> all, out(static_cast<size_t>(f.num_outputs()) + 1);
  for (Defuzzifier d : {Defuzzifier::centre_of_sets, Defuzzifier::centroid})
    for (double t : kFractions) {
      const std::vector<double> x = sample_inputs(f, t);
      const bool any = f.evaluate(x.data(), out.data(), d);
      bool some = false;
      for (double a : f.activations()) {
        FUZZ_CHECK(a >= 0.0 && std::isfinite(a));
        FUZZ_CHECK(!f.fast_path() || a <= 1.0);
        some = some || a > 0.0;
      }
      if (f.fast_path()) FUZZ_CHECK(any == some);  // (a hedge on a consequent can zero a degree)
      for (int o = 0; o < f.num_outputs(); ++o) {
        const auto& v = f.outputs()[o];
        FUZZ_CHECK(std::isfinite(out[o]) || (std::isnan(out[o]) && std::isnan(v.default_value)));
        if (!f.fired(o) && !v.lock_previous) {
          const double want = v.lock_range ? std::min(std::max(v.default_value, v.lo), v.hi) : v.default_value;
          FUZZ_CHECK(out[o] == want || (std::isnan(out[o]) && std::isnan(want)));
        }
        all.push_back(out[o]);
        if (fired) fired->push_back(f.fired(o) ? 1 : 0);
      }
    }
  return all;
}

inline void exercise(FuzzySystem& f) {
  std::vector<char> fired;
  const std::vector<double> y = evaluate_all(f, &fired);
  const std::string fll = f.to_fll();
  FuzzySystem g = FuzzySystem::from_fll(fll);  // our own export must read back
  FUZZ_CHECK(g.to_fll() == fll);
  FUZZ_CHECK(g.num_inputs() == f.num_inputs() && g.num_outputs() == f.num_outputs());
  FUZZ_CHECK(g.num_rules() == f.num_rules());
  std::vector<char> fired_g;
  const std::vector<double> z = evaluate_all(g, &fired_g);
  FUZZ_CHECK(z.size() == y.size());
  // The export prints rules canonically (a double "not" disappears, De
  // Morgan moves a "not" inwards), so degrees may differ in the last bits.
  for (size_t i = 0; i < y.size(); ++i) {
    if (fired[i] != fired_g[i]) continue;  // a degree of 1e-17 against 0
    if (std::isnan(y[i]) || std::isnan(z[i])) {
      FUZZ_CHECK(std::isnan(y[i]) && std::isnan(z[i]));
      continue;
    }
    const double scale = std::max({1.0, std::fabs(y[i]), std::fabs(z[i])});
    FUZZ_CHECK(std::fabs(y[i] - z[i]) <= 1e-9 * scale);
  }
}

}  // namespace motionlab_fuzz
