// The project's random draws: every stochastic algorithm takes a uint64
// seed, seeds a std::mt19937_64 with it (its output sequence is fixed by the
// C++ standard) and turns the raw 64-bit outputs into numbers with the
// formulas below, never with std::*_distribution (whose algorithms are
// implementation-defined, so the same seed would give other numbers with
// another standard library).
//
//   uniform01  = (g() >> 11) * 2^-53           in [0, 1), one output per draw
//   uniform    = lo + (hi - lo) * uniform01
//   index(n)   = floor(g() * n / 2^64)         in [0, n)
//   normal     = Box-Muller on two uniform01 draws; NormalPairs: polar method
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace motionlab {

// Small portable random draws on a std::mt19937_64: the same numbers on every
// platform and standard library (std::*_distribution are implementation-defined).
namespace rnd {
inline double uniform01(std::mt19937_64& g) {  // [0, 1)
  return static_cast<double>(g() >> 11) * 0x1.0p-53;
}
inline double uniform(std::mt19937_64& g, double lo, double hi) {
  return lo + (hi - lo) * uniform01(g);
}
inline std::uint64_t index(std::mt19937_64& g, std::uint64_t n) {  // [0, n)
  return static_cast<std::uint64_t>((static_cast<unsigned __int128>(g()) * n) >> 64);
}
// Standard normal by the Box-Muller transform (one value per call).
inline double normal(std::mt19937_64& g) {
  const double u1 = 1.0 - uniform01(g);  // (0, 1]
  const double u2 = uniform01(g);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}
// Standard normals in pairs by Marsaglia's polar method (no trigonometry;
// the second value of each pair is kept for the next call). Create one per
// run so that a seeded run is reproducible.
struct NormalPairs {
  bool has = false;
  double spare = 0.0;
  double operator()(std::mt19937_64& g) {
    if (has) {
      has = false;
      return spare;
    }
    double u, v, s;
    do {
      u = 2.0 * uniform01(g) - 1.0;
      v = 2.0 * uniform01(g) - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare = v * f;
    has = true;
    return u * f;
  }
};
}  // namespace rnd

}  // namespace motionlab
