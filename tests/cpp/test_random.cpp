// The project's draws (random.hpp) are fixed formulas on the raw 64-bit
// outputs of std::mt19937_64, whose sequence the C++ standard fixes. Checked
// against a second, independent MT19937-64 (the published reference
// algorithm of Nishimura and Matsumoto, written out below) and against the
// standard's own check value, then through the planners that draw.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "motionlab/field.hpp"
#include "motionlab/random.hpp"
#include "motionlab/rrt.hpp"

using namespace motionlab;

namespace {

// Reference MT19937-64: init_genrand64 and genrand64_int64.
class RefMt64 {
 public:
  explicit RefMt64(std::uint64_t seed) {
    mt_[0] = seed;
    for (i_ = 1; i_ < kN; ++i_) mt_[i_] = 6364136223846793005ULL * (mt_[i_ - 1] ^ (mt_[i_ - 1] >> 62)) + i_;
  }
  std::uint64_t next() {
    constexpr std::uint64_t kUpper = 0xFFFFFFFF80000000ULL, kLower = 0x7FFFFFFFULL;
    constexpr std::uint64_t kMag[2] = {0ULL, 0xB5026F5AA96619E9ULL};
    if (i_ >= kN) {
      int k = 0;
      for (; k < kN - kM; ++k) {
        const std::uint64_t x = (mt_[k] & kUpper) | (mt_[k + 1] & kLower);
        mt_[k] = mt_[k + kM] ^ (x >> 1) ^ kMag[x & 1ULL];
      }
      for (; k < kN - 1; ++k) {
        const std::uint64_t x = (mt_[k] & kUpper) | (mt_[k + 1] & kLower);
        mt_[k] = mt_[k + (kM - kN)] ^ (x >> 1) ^ kMag[x & 1ULL];
      }
      const std::uint64_t x = (mt_[kN - 1] & kUpper) | (mt_[0] & kLower);
      mt_[kN - 1] = mt_[kM - 1] ^ (x >> 1) ^ kMag[x & 1ULL];
      i_ = 0;
    }
    std::uint64_t x = mt_[i_++];
    x ^= (x >> 29) & 0x5555555555555555ULL;
    x ^= (x << 17) & 0x71D67FFFEDA60000ULL;
    x ^= (x << 37) & 0xFFF7EEE000000000ULL;
    x ^= x >> 43;
    return x;
  }

 private:
  static constexpr int kN = 312, kM = 156;
  std::uint64_t mt_[kN];
  int i_;
};

double unit_of(std::uint64_t raw) { return static_cast<double>(raw >> 11) / 9007199254740992.0; }  // / 2^53

}  // namespace

TEST(Random, StdMt64IsTheReferenceGenerator) {
  // The standard's check value: the 10000th output of a default-seeded engine.
  std::mt19937_64 d;
  d.discard(9999);
  EXPECT_EQ(d(), 9981545732273789042ULL);
  for (std::uint64_t seed : {0ULL, 1ULL, 5489ULL, 0xFFFFFFFFFFFFFFFFULL}) {
    std::mt19937_64 g(seed);
    RefMt64 r(seed);
    for (int i = 0; i < 700; ++i) ASSERT_EQ(g(), r.next()) << "seed " << seed << " output " << i;
  }
}

TEST(Random, FirstDrawsOfSeedOneAreTheFormula) {
  std::mt19937_64 g(1);
  RefMt64 r(1);
  for (int i = 0; i < 3; ++i) {
    const std::uint64_t raw = r.next();
    const double u = rnd::uniform01(g);
    EXPECT_EQ(u, unit_of(raw)) << i;  // (raw >> 11) * 2^-53, exactly
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
  std::mt19937_64 h(1);
  RefMt64 s(1);
  EXPECT_EQ(rnd::uniform(h, -2.0, 3.0), -2.0 + 5.0 * unit_of(s.next()));
  EXPECT_EQ(rnd::index(h, 10), static_cast<std::uint64_t>((static_cast<unsigned __int128>(s.next()) * 10) >> 64));
}

TEST(Random, FieldWalkDirectionsAreTheFormula) {
  // One point obstacle on the diagonal: the descent stops in front of it and
  // the walk starts. Far from the point every first try is free, so walk step
  // j goes in the direction 2 pi * u_j of the j-th draw of mt19937_64(seed).
  MatX o(1, 2);
  o << 50, 50;
  PotentialField f(Vec2(100, 100), o, 1.0, 20.0, 2e4, 15.0);
  GradientOptions opt;
  opt.escape = true;
  for (std::uint64_t seed : {1ULL, 2ULL, 77ULL}) {
    opt.seed = seed;
    GradientPath p = plan_gradient(f, Vec2(0, 0), opt);
    ASSERT_FALSE(p.walk_segments.empty());
    const auto [b, e] = p.walk_segments.front();
    ASSERT_GE(e - b, 4);
    RefMt64 r(seed);
    for (int j = 0; j < 3; ++j) {
      const Vec2 x = p.path.row(b + j).transpose();
      const double a = 0.0 + 6.283185307179586 * unit_of(r.next());
      const Vec2 want = x + opt.step * Vec2(std::cos(a), std::sin(a));
      EXPECT_EQ(p.path(b + j + 1, 0), want.x()) << "seed " << seed << " step " << j;
      EXPECT_EQ(p.path(b + j + 1, 1), want.y()) << "seed " << seed << " step " << j;
    }
  }
}

TEST(Random, RrtRandomInputIsTheFormula) {
  // With goal_bias 0 every iteration draws 1 (goal test) + 2 dof (sample) +
  // dof (random input) numbers. One iteration: when the random input (index
  // 1 + dof after the PD pull and the one-sign inputs) wins, its stored
  // force is u_max * (2 u - 1) of draws 2 dof + 2 .. 3 dof + 1, as the
  // shared helper writes it: -u_max + 2 u_max * u.
  const P004Example ex = p004_example(2);
  RRTOptions o = ex.options;
  o.dt = 0.5;
  o.goal_bias = 0.0;
  o.max_iterations = 1;
  o.max_nodes = 2;
  const int dof = ex.robot->dof();
  const int random_index = 1 + dof;
  int checked = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    o.seed = seed;
    const RRTResult r = KinoRRT(*ex.robot, ex.start, ex.goal, o).plan();
    if (r.n_nodes != 2 || r.input_index[1] != random_index) continue;
    RefMt64 g(seed);
    for (int i = 0; i < 1 + 2 * dof; ++i) g.next();
    for (int i = 0; i < dof; ++i)
      EXPECT_EQ(r.edge_u(1, i), -o.u_max + (o.u_max - -o.u_max) * unit_of(g.next())) << "seed " << seed;
    ++checked;
  }
  EXPECT_GE(checked, 3);  // the random input wins often enough to be seen
}
