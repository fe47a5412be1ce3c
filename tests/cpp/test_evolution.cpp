// Generic GA: success rates over 30 seeds on sphere and Rastrigin (5-D),
// determinism, the evaluation-count formula, sign + magnitude decoding and
// its bound, elitism, operators' invariants, no allocation in the loop,
// benchmark functions at known points, and validation.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <thread>

#include "motionlab/evolution.hpp"
#include "motionlab/objectives.hpp"
#include "alloc_counter.hpp"
#include "support.hpp"

using namespace motionlab;
using namespace motionlab_test;

namespace {

VecX box(Eigen::Index n, double h) { return VecX::Constant(n, h); }

// Fraction of seeds 0..29 whose best cost is below threshold.
double success_rate(GeneticAlgorithm& ga, const Objective& f, double threshold) {
  int ok = 0;
  for (std::uint64_t s = 0; s < 30; ++s) ok += ga.run(f, s).best_cost < threshold;
  return ok / 30.0;
}

// Cost that counts how many candidates it saw and checks they are in a box.
class CountingBox : public Objective {
 public:
  CountingBox(Eigen::Index n, const VecX& lo, const VecX& hi) : n_(n), lo_(lo), hi_(hi) {}
  Eigen::Index dim() const override { return n_; }
  void evaluate(const Eigen::Ref<const MatX>& X, Eigen::Ref<VecX> c) const override {
    seen += X.cols();
    for (Eigen::Index j = 0; j < X.cols(); ++j) {
      for (Eigen::Index i = 0; i < n_; ++i)
        if (X(i, j) < lo_[i] || X(i, j) > hi_[i]) ++outside;
      c[j] = (X.col(j) - hi_).squaredNorm();
    }
  }
  mutable long seen = 0, outside = 0;

 private:
  Eigen::Index n_;
  VecX lo_, hi_;
};

}  // namespace

// ---- benchmark functions at known points (closed forms) ----
TEST(Objectives, KnownValues) {
  Sphere s(3);
  Rastrigin r(2);
  Rosenbrock rb(3);
  Ackley a(4);
  EXPECT_DOUBLE_EQ(s.value(vec({1, 2, 2}).data()), 9.0);
  // x = (0.5, 1): 0.25 - 10 cos(pi) + 1 - 10 cos(2 pi) + 20 = 0.25 + 10 + 1 - 10 + 20
  EXPECT_NEAR(r.value(vec({0.5, 1.0}).data()), 21.25, 1e-12);
  // (0,0,0): two terms (1-0)^2 = 2
  EXPECT_DOUBLE_EQ(rb.value(vec({0, 0, 0}).data()), 2.0);
  EXPECT_NEAR(a.value(VecX(VecX::Zero(4)).data()), 0.0, 1e-14);
  // Ackley at x = 1 (all coordinates): -20 exp(-0.2) - exp(1) + 20 + e
  EXPECT_NEAR(a.value(VecX(VecX::Ones(4)).data()), -20.0 * std::exp(-0.2) + 20.0, 1e-12);
  for (const TestObjective* f : std::initializer_list<const TestObjective*>{&s, &r, &rb, &a}) {
    VecX x = f->optimum();
    EXPECT_NEAR(f->value(x.data()), f->optimal_cost(), 1e-14);
  }
  EXPECT_DOUBLE_EQ(rb.optimum()[2], 1.0);
  // Batch form agrees with the pointwise one.
  MatX X(3, 2);
  X << 1, 0, 2, 1, 2, -1;
  VecX c(2);
  s.evaluate(X, c);
  EXPECT_DOUBLE_EQ(c[0], 9.0);
  EXPECT_DOUBLE_EQ(c[1], 2.0);
  expect_invalid([] { Sphere bad(0); }, "dim");
}

// ---- decoding: first bit sign, then magnitude MSB first ----
TEST(GA, BinaryDecodingSignMagnitude) {
  auto ga = GeneticAlgorithm::binary(3, 4, vec({1.0, 0.5, 2.0}));
  // +0b101 = 5, -0b011 = -3, -0b000 = 0 ("negative zero" is zero)
  std::vector<std::uint8_t> b = {0, 1, 0, 1, 1, 0, 1, 1, 1, 0, 0, 0};
  VecX v = ga.decode(b);
  EXPECT_DOUBLE_EQ(v[0], 5.0);
  EXPECT_DOUBLE_EQ(v[1], -1.5);
  EXPECT_DOUBLE_EQ(v[2], 0.0);
  // All ones: -(2^3 - 1) * scale = the bound.
  std::vector<std::uint8_t> ones(12, 1);
  VecX m = ga.decode(ones);
  EXPECT_DOUBLE_EQ(m[0], -7.0);
  EXPECT_DOUBLE_EQ(m[1], -3.5);
  EXPECT_DOUBLE_EQ(m[2], -14.0);
  EXPECT_TRUE(ga.max_abs().isApprox(vec({7.0, 3.5, 14.0})));
  expect_invalid([&] { ga.decode(std::vector<std::uint8_t>(11, 0)); }, "bits");
  expect_invalid([&] { ga.decode(std::vector<std::uint8_t>(12, 2)); }, "bits");
  auto real = GeneticAlgorithm::real(box(2, -1), box(2, 1));
  expect_invalid([&] { real.decode(b); }, "bits");
}

TEST(GA, BinaryValuesNeverExceedTheBoundAndAreMultiplesOfScale) {
  const VecX scale = vec({0.25, 1.0 / 3.0});
  auto ga = GeneticAlgorithm::binary(2, 5, scale);
  const VecX bound = (std::pow(2.0, 4) - 1.0) * scale;
  long bad = 0, seen = 0;
  FunctionObjective f(2, [&](const Eigen::Ref<const MatX>& X, Eigen::Ref<VecX> c) {
    for (Eigen::Index j = 0; j < X.cols(); ++j) {
      for (int i = 0; i < 2; ++i) {
        const double u = X(i, j) / scale[i];
        if (std::abs(X(i, j)) > bound[i] * (1 + 1e-15) || std::abs(u - std::round(u)) > 1e-9) ++bad;
        ++seen;
      }
      c[j] = -X.col(j).squaredNorm();  // push toward the bound
    }
  });
  const GAResult& r = ga.run(f, 7);
  EXPECT_EQ(bad, 0);
  EXPECT_GT(seen, 1000);
  // Maximising |x|: the optimum is the corner, reachable exactly.
  EXPECT_NEAR(r.best.cwiseAbs().maxCoeff(), bound.maxCoeff(), 1e-12);
}

// ---- success over 30 seeds (native path), stated thresholds and budget ----
// Budget: population 50, 100 generations (4 951 evaluations), box [-5.12, 5.12]^5.
TEST(GA, Sphere5DRealBlend) {
  GAOptions o;
  o.population = 50;
  o.generations = 100;
  o.crossover = Crossover::blend;
  auto ga = GeneticAlgorithm::real(box(5, -5.12), box(5, 5.12), o);
  // A random point of the box costs about 5 * 5.12^2 / 3 = 43.7.
  EXPECT_GE(success_rate(ga, Sphere(5), 0.05), 0.9);
}

TEST(GA, Sphere5DBinarySinglePoint) {
  GAOptions o;
  o.population = 50;
  o.generations = 100;
  // 12 bits: step 5.12/2047, the optimum 0 is representable.
  auto ga = GeneticAlgorithm::binary(5, 12, box(5, 5.12 / 2047), o);
  EXPECT_GE(success_rate(ga, Sphere(5), 1e-3), 0.9);
}

TEST(GA, Sphere5DRoulette) {
  GAOptions o;
  o.population = 50;
  o.generations = 100;
  o.crossover = Crossover::blend;
  o.selection = Selection::roulette;
  auto ga = GeneticAlgorithm::real(box(5, -5.12), box(5, 5.12), o);
  EXPECT_GE(success_rate(ga, Sphere(5), 0.25), 0.9);
}

TEST(GA, Rastrigin5D) {
  // Below 2: every coordinate but at most one or two sits in the global
  // well (each neighbouring well adds about 1). A random point costs ~ 90.
  GAOptions o;
  o.population = 50;
  o.generations = 100;
  o.crossover = Crossover::uniform;
  auto real = GeneticAlgorithm::real(box(5, -5.12), box(5, 5.12), o);
  EXPECT_GE(success_rate(real, Rastrigin(5), 2.0), 0.9);
  GAOptions b;
  b.population = 50;
  b.generations = 100;
  auto bin = GeneticAlgorithm::binary(5, 12, box(5, 5.12 / 2047), b);
  EXPECT_GE(success_rate(bin, Rastrigin(5), 4.0), 0.9);
  // With 200 generations the real GA puts every coordinate in the global
  // well: any coordinate in another well alone costs >= 0.99.
  real.options().generations = 200;
  EXPECT_GE(success_rate(real, Rastrigin(5), 0.99), 0.9);
}

// ---- determinism ----
TEST(GA, SeededRunsAreBitIdenticalAndSeedsDiffer) {
  for (Crossover cx : {Crossover::single_point, Crossover::uniform, Crossover::blend}) {
    GAOptions o;
    o.crossover = cx;
    o.selection = cx == Crossover::uniform ? Selection::roulette : Selection::tournament;
    auto ga = GeneticAlgorithm::real(box(4, -3), box(4, 3), o);
    Rastrigin f(4);
    const GAResult a = ga.run(f, 11);
    auto other = GeneticAlgorithm::real(box(4, -3), box(4, 3), o);  // a fresh object too
    const GAResult b = other.run(f, 11);
    EXPECT_EQ(a.best_cost, b.best_cost);
    EXPECT_EQ(a.history, b.history);
    EXPECT_TRUE((a.best.array() == b.best.array()).all());
    const GAResult c = ga.run(f, 12);
    EXPECT_NE(a.history, c.history);
  }
  auto bin = GeneticAlgorithm::binary(3, 6, box(3, 0.1));
  const GAResult a = bin.run(Sphere(3), 5);
  const GAResult b = bin.run(Sphere(3), 5);
  EXPECT_EQ(a.history, b.history);
  bin.options().seed = 5;
  EXPECT_EQ(bin.run(Sphere(3)).history, a.history);
}

// ---- evaluation count: population + generations * (population - elites) ----
TEST(GA, EvaluationCountFormula) {
  for (int P : {2, 7, 30})
    for (int G : {0, 1, 25})
      for (int E : {0, 1, 2}) {
        if (E >= P) continue;
        GAOptions o;
        o.population = P;
        o.generations = G;
        o.elites = E;
        auto ga = GeneticAlgorithm::real(box(3, -1), box(3, 1), o);
        CountingBox f(3, box(3, -1), box(3, 1));
        const GAResult& r = ga.run(f, 3);
        EXPECT_EQ(r.evaluations, static_cast<std::int64_t>(P) + G * (P - E));
        EXPECT_EQ(r.evaluations, f.seen);  // the counter counts what the cost saw
        EXPECT_EQ(r.generations, G);
        EXPECT_EQ(r.history.size(), static_cast<std::size_t>(G) + 1);
        EXPECT_EQ(f.outside, 0);  // real coding respects the bounds
      }
}

TEST(GA, TargetCostStopsEarly) {
  GAOptions o;
  o.generations = 500;
  o.target_cost = 0.5;
  auto ga = GeneticAlgorithm::real(box(2, -5), box(2, 5), o);
  const GAResult& r = ga.run(Sphere(2), 1);
  EXPECT_EQ(r.status, GAStatus::target_reached);
  EXPECT_LE(r.best_cost, 0.5);
  EXPECT_LT(r.generations, 500);
  EXPECT_EQ(r.evaluations, 30 + r.generations * 29);
  // The stop happens at the first generation whose best reaches the target.
  for (int g = 0; g < r.generations; ++g) EXPECT_GT(r.history[g], 0.5);
}

// ---- elitism ----
TEST(GA, ElitismKeepsTheBestCostNonIncreasing) {
  for (Selection sel : {Selection::tournament, Selection::roulette}) {
    GAOptions o;
    o.selection = sel;
    o.generations = 60;
    o.elites = 2;
    auto ga = GeneticAlgorithm::binary(4, 8, box(4, 0.04), o);
    for (std::uint64_t s = 0; s < 5; ++s) {
      const GAResult& r = ga.run(Rastrigin(4), s);
      for (std::size_t g = 1; g < r.history.size(); ++g) EXPECT_LE(r.history[g], r.history[g - 1]);
      EXPECT_EQ(r.best_cost, r.history.back());
      // best is consistent with best_cost
      EXPECT_DOUBLE_EQ(Rastrigin(4).value(r.best.data()), r.best_cost);
    }
  }
  // Without elites the population best may rise, but best/best_cost is the best ever seen.
  GAOptions o;
  o.elites = 0;
  o.generations = 40;
  auto ga = GeneticAlgorithm::real(box(3, -5), box(3, 5), o);
  const GAResult& r = ga.run(Rastrigin(3), 2);
  double lo = r.history[0];
  for (double h : r.history) lo = std::min(lo, h);
  EXPECT_EQ(r.best_cost, lo);
}

// ---- operators ----
TEST(GA, NoCrossoverNoMutationOnlyCopiesParents) {
  // With crossover_prob = 0 and mutation_prob = 0 every child is a copy of
  // an initial individual: the set of costs can only shrink.
  GAOptions o;
  o.crossover_prob = 0.0;
  o.mutation_prob = 0.0;
  o.population = 10;
  o.generations = 5;
  std::vector<double> costs;
  FunctionObjective f(2, [&](const Eigen::Ref<const MatX>& X, Eigen::Ref<VecX> c) {
    for (Eigen::Index j = 0; j < X.cols(); ++j) {
      c[j] = X(0, j) + 10 * X(1, j);
      costs.push_back(c[j]);
    }
  });
  auto ga = GeneticAlgorithm::real(box(2, 0), box(2, 1), o);
  ga.run(f, 1);
  std::vector<double> initial(costs.begin(), costs.begin() + 10);
  for (std::size_t k = 10; k < costs.size(); ++k)
    EXPECT_NE(std::find(initial.begin(), initial.end(), costs[k]), initial.end());
}

TEST(GA, SinglePointAtSubstringBoundariesKeepsSubstringsWhole) {
  // Two variables of 6 bits; parents' substrings are never split when
  // cut_at_substring is set and mutation is off: each child's substring
  // equals one parent's substring, so decoded values stay in the initial set
  // of values per variable.
  GAOptions o;
  o.mutation_prob = 0.0;
  o.crossover_prob = 1.0;
  o.population = 8;
  o.generations = 10;
  std::vector<std::vector<double>> vals(2);
  long evals = 0;
  long foreign = 0;
  FunctionObjective f(2, [&](const Eigen::Ref<const MatX>& X, Eigen::Ref<VecX> c) {
    for (Eigen::Index j = 0; j < X.cols(); ++j) {
      for (int i = 0; i < 2; ++i) {
        if (evals < 8) vals[i].push_back(X(i, j));
        else if (std::find(vals[i].begin(), vals[i].end(), X(i, j)) == vals[i].end()) ++foreign;
      }
      ++evals;
      c[j] = X.col(j).sum();
    }
  });
  auto ga = GeneticAlgorithm::binary(2, 6, box(2, 1.0), o);
  ga.run(f, 4);
  EXPECT_EQ(foreign, 0);
  // With cuts anywhere, new values appear.
  o.cut_at_substring = false;
  auto any = GeneticAlgorithm::binary(2, 6, box(2, 1.0), o);
  vals[0].clear();
  vals[1].clear();
  evals = 0;
  any.run(f, 4);
  EXPECT_GT(foreign, 0);
}

// ---- no allocation in the generation loop ----
#if MOTIONLAB_COUNTS_ALLOCATIONS
TEST(GA, SecondRunAllocatesNothingInTheLoop) {
  GAOptions o;
  o.generations = 50;
  auto ga = GeneticAlgorithm::binary(4, 6, box(4, 0.1), o);
  Sphere f(4);
  ga.run(f, 1);  // sizes the buffers
  auto count = [&](int G) {
    ga.options().generations = G;
    return motionlab_test::allocations_in([&] { ga.run(f, 2); });
  };
  const long a5 = count(5), a50 = count(50);
  EXPECT_EQ(a5, a50);  // validation may allocate messages; the loop adds nothing
  auto real = GeneticAlgorithm::real(box(3, -1), box(3, 1), o);
  Sphere f3(3);
  real.run(f3, 1);
  real.options().generations = 5;
  const long r5 = motionlab_test::allocations_in([&] { real.run(f3, 2); });
  real.options().generations = 50;
  EXPECT_EQ(motionlab_test::allocations_in([&] { real.run(f3, 2); }), r5);
}
#endif

// ---- validation ----
TEST(GA, Validation) {
  expect_invalid([] { GeneticAlgorithm::binary(0, 5, VecX(0)); }, "n_vars");
  expect_invalid([] { GeneticAlgorithm::binary(2, 1, box(2, 1)); }, "bits");
  expect_invalid([] { GeneticAlgorithm::binary(2, 5, box(3, 1)); }, "scale");
  expect_invalid([] { GeneticAlgorithm::binary(2, 5, vec({1, -1})); }, "scale");
  expect_invalid([] { GeneticAlgorithm::binary(2, 5, vec({1, kNaN})); }, "scale");
  expect_invalid([] { GeneticAlgorithm::real(VecX(0), VecX(0)); }, "lower");
  expect_invalid([] { GeneticAlgorithm::real(vec({0, 1}), vec({1, 0})); }, "lower");
  expect_invalid([] { GeneticAlgorithm::real(vec({0, kNaN}), vec({1, 1})); }, "lower");
  expect_invalid([] { GeneticAlgorithm::real(vec({0, 0}), vec({1, kInf})); }, "upper");
  expect_invalid([] { GeneticAlgorithm::real(vec({0, 0}), vec({1})); }, "upper");
  auto bad = [](auto edit, const char* name) {
    GAOptions o;
    edit(o);
    expect_invalid([&] { GeneticAlgorithm::real(box(2, 0), box(2, 1), o); }, name);
  };
  bad([](GAOptions& o) { o.population = 1; }, "population");
  bad([](GAOptions& o) { o.generations = -1; }, "generations");
  bad([](GAOptions& o) { o.tournament_size = 0; }, "tournament_size");
  bad([](GAOptions& o) { o.crossover_prob = 1.5; }, "crossover_prob");
  bad([](GAOptions& o) { o.crossover_prob = kNaN; }, "crossover_prob");
  bad([](GAOptions& o) { o.mutation_prob = 2; }, "mutation_prob");
  bad([](GAOptions& o) { o.mutation_sigma = -1; }, "mutation_sigma");
  bad([](GAOptions& o) { o.blend_alpha = kInf; }, "blend_alpha");
  bad([](GAOptions& o) { o.elites = 30; }, "elites");
  bad([](GAOptions& o) { o.target_cost = kNaN; }, "target_cost");
  GAOptions blend;
  blend.crossover = Crossover::blend;
  expect_invalid([&] { GeneticAlgorithm::binary(2, 5, box(2, 1), blend); }, "crossover");
  // Options edited after construction are checked by run.
  auto ga = GeneticAlgorithm::real(box(2, 0), box(2, 1));
  ga.options().population = 0;
  expect_invalid([&] { ga.run(Sphere(2)); }, "population");
  ga.options().population = 30;
  expect_invalid([&] { ga.run(Sphere(3)); }, "cost");
  FunctionObjective nan(2, [](const Eigen::Ref<const MatX>&, Eigen::Ref<VecX> c) { c.setConstant(kNaN); });
  expect_invalid([&] { ga.run(nan); }, "cost");
  // The object still works after a failed run.
  EXPECT_EQ(ga.run(Sphere(2), 1).evaluations, 30 + 25 * 29);
}

// ---- the option tables ----
TEST(GA, OptionTablesPerCoding) {
  // Each coding refuses the other's options, with the reason.
  GAOptions o;
  const auto& real = ga_option_table(Coding::real);
  const auto& bin = ga_option_table(Coding::binary);
  expect_invalid([&] { bin.set(o, "mutation_sigma", OptionValue{0.2}); }, "mutation_sigma");
  expect_invalid([&] { bin.set(o, "blend_alpha", OptionValue{0.2}); }, "blend_alpha");
  expect_invalid([&] { real.set(o, "cut_at_substring", OptionValue{false}); }, "cut_at_substring");
  bin.set(o, "cut_at_substring", OptionValue{false});
  EXPECT_FALSE(o.cut_at_substring);
  // Unset optionals mean the coding's defaults: blend (real) or single_point
  // (binary) crossover, mutation 1 / genes.
  EXPECT_EQ(*GeneticAlgorithm::real(box(4, 0), box(4, 1)).resolved_options().crossover, Crossover::blend);
  const GeneticAlgorithm b = GeneticAlgorithm::binary(3, 5, box(3, 1));
  EXPECT_EQ(*b.resolved_options().crossover, Crossover::single_point);
  EXPECT_DOUBLE_EQ(*b.resolved_options().mutation_prob, 1.0 / 15.0);
  // An unset option runs as its resolved value, bit for bit.
  GAOptions blend;
  blend.crossover = Crossover::blend;
  blend.mutation_prob = 0.25;
  const GAResult d = GeneticAlgorithm::real(box(4, -2), box(4, 2)).run(Rastrigin(4), 9);
  const GAResult e = GeneticAlgorithm::real(box(4, -2), box(4, 2), blend).run(Rastrigin(4), 9);
  EXPECT_EQ(d.history, e.history);
  // Rules: elites below population; binary coding has no blend crossover.
  o = GAOptions();
  o.elites = o.population;
  expect_invalid([&] { validate(o, Coding::real); }, "elites");
  expect_invalid([&] { GeneticAlgorithm::binary(2, 5, box(2, 1), blend); }, "crossover");
}

// run() is const: one GA runs in two threads at once, each as it runs alone.
TEST(GA, ConstRunIsReentrant) {
  GAOptions o;
  o.generations = 40;
  const GeneticAlgorithm ga = GeneticAlgorithm::binary(5, 6, box(5, 0.1), o);
  const GeneticAlgorithm real = GeneticAlgorithm::real(box(3, -1), box(3, 1), o);
  std::vector<double> want_a, want_b;
  for (std::uint64_t s = 0; s < 8; ++s) {
    want_a.push_back(ga.run(Rastrigin(5), s).best_cost);
    want_b.push_back(real.run(Sphere(3), s).best_cost);
  }
  std::vector<double> got_a(8), got_b(8);
  std::thread t1([&] { for (std::uint64_t s = 0; s < 8; ++s) got_a[s] = ga.run(Rastrigin(5), s).best_cost; });
  std::thread t2([&] { for (std::uint64_t s = 0; s < 8; ++s) got_b[s] = real.run(Sphere(3), s).best_cost; });
  t1.join();
  t2.join();
  EXPECT_EQ(got_a, want_a);
  EXPECT_EQ(got_b, want_b);
  // A cost that runs the same GA itself (a nested run uses its own workspace).
  FunctionObjective nested(3, [&](const Eigen::Ref<const MatX>&, Eigen::Ref<VecX> c) {
    c.setConstant(real.run(Sphere(3), 1).best_cost);
  });
  GAOptions small;
  small.generations = 2;
  EXPECT_EQ(GeneticAlgorithm::real(box(3, -1), box(3, 1), small).run(nested, 0).best_cost, want_b[1]);
}

// ---- mutation statistics against the Binomial closed form ----
// Population 2, elitism 1, no crossover and a tournament of 50: the single
// child's parent is the elite except with probability 2^-50, so the Hamming
// distance child-elite is the number of flipped bits, which must follow
// Binomial(L, pm) for independent per-bit flips. Covers the packed path
// (L <= 64) and the byte path (L > 64), at the default rate and at a high
// rate (drawn via the complement set in the packed path).
namespace {

struct FlipStats {
  double mean = 0, var = 0, p0 = 0;
};

FlipStats flip_stats(int n_vars, int bits, double pm, int generations, std::uint64_t seed) {
  GAOptions o;
  o.population = 2;
  o.elites = 1;
  o.crossover_prob = 0.0;
  o.tournament_size = 50;
  o.mutation_prob = pm;
  o.generations = generations;
  // Chromosome of a decoded column (scale 1: magnitudes are exact integers).
  auto chrom = [&](const Eigen::Ref<const MatX>& X, Eigen::Index j) {
    std::vector<std::uint64_t> c(static_cast<std::size_t>(n_vars));
    for (int i = 0; i < n_vars; ++i) {
      const double v = X(i, j);
      c[static_cast<std::size_t>(i)] =
          (static_cast<std::uint64_t>(std::signbit(v)) << (bits - 1)) |
          static_cast<std::uint64_t>(std::llround(std::abs(v)));
    }
    return c;
  };
  // Distinct pseudo-random costs per chromosome (hash), so ties never occur.
  auto hash_cost = [](const std::vector<std::uint64_t>& c) {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (std::uint64_t x : c) {
      h ^= x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h *= 0xbf58476d1ce4e5b9ull;
      h ^= h >> 31;
    }
    return static_cast<double>(h >> 11);
  };
  std::vector<std::vector<std::uint64_t>> pop;
  std::vector<double> pcost;
  std::vector<int> flips;
  FunctionObjective f(n_vars, [&](const Eigen::Ref<const MatX>& X, Eigen::Ref<VecX> c) {
    if (X.cols() == 2) {  // initial population
      for (Eigen::Index j = 0; j < 2; ++j) {
        pop.push_back(chrom(X, j));
        pcost.push_back(c[j] = hash_cost(pop.back()));
      }
      return;
    }
    const std::size_t e = pcost[0] <= pcost[1] ? 0 : 1;  // the elite
    const auto child = chrom(X, 0);
    int d = 0;
    for (int i = 0; i < n_vars; ++i)
      d += __builtin_popcountll(child[static_cast<std::size_t>(i)] ^ pop[e][static_cast<std::size_t>(i)]);
    flips.push_back(d);
    c[0] = hash_cost(child);
    pop = {pop[e], child};
    pcost = {pcost[e], c[0]};
  });
  auto ga = GeneticAlgorithm::binary(n_vars, bits, VecX::Ones(n_vars), o);
  ga.run(f, seed);
  FlipStats s;
  for (int d : flips) {
    s.mean += d;
    s.p0 += d == 0;
  }
  s.mean /= flips.size();
  s.p0 /= flips.size();
  for (int d : flips) s.var += (d - s.mean) * (d - s.mean);
  s.var /= flips.size() - 1;
  return s;
}

void expect_binomial(int n_vars, int bits, double pm) {
  const int G = 4000;
  const double L = n_vars * bits;
  const FlipStats s = flip_stats(n_vars, bits, pm, G, 11);
  const double mean = L * pm, var = L * pm * (1 - pm), p0 = std::pow(1 - pm, L);
  // About 5 standard errors of each estimate.
  EXPECT_NEAR(s.mean, mean, 5 * std::sqrt(var / G)) << "L=" << L << " pm=" << pm;
  EXPECT_NEAR(s.var, var, 5 * var * std::sqrt(2.0 / G) + 0.01) << "L=" << L << " pm=" << pm;
  EXPECT_NEAR(s.p0, p0, 5 * std::sqrt(p0 * (1 - p0) / G) + 1e-3) << "L=" << L << " pm=" << pm;
}

}  // namespace

TEST(GA, BitFlipCountIsBinomialPackedPath) {
  expect_binomial(7, 5, 1.0 / 35);  // docs/models/p000.md size: 35 bits, the default rate
  expect_binomial(7, 5, 0.7);       // most bits flip
  expect_binomial(8, 8, 0.1);       // exactly 64 bits
}

TEST(GA, BitFlipCountIsBinomialBytePath) {
  expect_binomial(13, 5, 1.0 / 65);
  expect_binomial(13, 5, 0.7);
}
