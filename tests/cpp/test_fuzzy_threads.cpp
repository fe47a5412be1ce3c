// Fuzzy engine, thread-safe evaluation: one const FuzzySystem evaluated from
// several threads, each with its own FuzzyScratch, gives bit for bit what
// one thread gets; a scratch holds the same state as the system's own; a
// scratch is resized when used with another system and then allocates
// nothing.
#include <gtest/gtest.h>

#include <random>
#include <thread>
#include <vector>

#include "motionlab/fuzzy.hpp"
#include "alloc_counter.hpp"

using namespace motionlab;

namespace {

std::vector<double> random_inputs(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> X(3 * n);
  for (int i = 0; i < n; ++i) {
    X[3 * i] = 2.0 * u(rng) - 1.0;
    X[3 * i + 1] = u(rng);
    X[3 * i + 2] = i % 4 == 0 ? 0.03 * u(rng) : u(rng);
  }
  return X;
}

}  // namespace

TEST(FuzzyThreads, ConcurrentEvaluationsOfOneSystemMatchOneThread) {
  const int n = 4000;
  const std::vector<double> X = random_inputs(n, 7);
  FuzzySystem reference = correction_unit();
  for (Defuzzifier d : {Defuzzifier::centre_of_sets, Defuzzifier::centroid}) {
    std::vector<double> expected(n);
    for (int i = 0; i < n; ++i) reference.evaluate(&X[3 * i], &expected[i], d);

    const FuzzySystem shared = correction_unit();
    constexpr int kThreads = 4;
    std::vector<std::vector<double>> got(kThreads, std::vector<double>(n, -99.0));
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
      threads.emplace_back([&, t] {
        FuzzyScratch scratch;
        // Every thread walks the inputs from a different offset, so the
        // threads are at different rules at any moment.
        for (int k = 0; k < n; ++k) {
          const int i = (k + t * n / kThreads) % n;
          shared.evaluate(&X[3 * i], &got[t][i], d, scratch);
        }
      });
    for (auto& th : threads) th.join();
    for (int t = 0; t < kThreads; ++t)
      for (int i = 0; i < n; ++i) ASSERT_EQ(got[t][i], expected[i]) << "thread " << t << " input " << i;
  }
}

TEST(FuzzyThreads, BatchWithScratchMatchesSingleEvaluations) {
  const int n = 500;
  const std::vector<double> X = random_inputs(n, 3);
  const FuzzySystem f = correction_unit();
  FuzzySystem g = correction_unit();
  std::vector<double> Y(n), y(n);
  FuzzyScratch s;
  f.evaluate_batch(X.data(), n, 3, 1, Y.data(), 1, 1, Defuzzifier::centroid, s);
  for (int i = 0; i < n; ++i) g.evaluate(&X[3 * i], &y[i], Defuzzifier::centroid);
  EXPECT_EQ(Y, y);
  // After the same last input, the scratch holds what the system's own state reports.
  ASSERT_EQ(s.activation.size(), g.activations().size());
  for (size_t r = 0; r < s.activation.size(); ++r) EXPECT_EQ(s.activation[r], g.activations()[r]);
  for (int i = 0; i < g.num_inputs(); ++i)
    for (size_t t = 0; t < g.inputs()[i].terms.size(); ++t)
      EXPECT_EQ(s.degree[g.term_offset(i) + t], g.degree(i, static_cast<int>(t)));
  for (size_t t = 0; t < g.outputs()[0].terms.size(); ++t)
    EXPECT_EQ(s.strength[g.output_offset(0) + t], g.strength(0, static_cast<int>(t)));
  EXPECT_EQ(s.fired[0] != 0, g.fired(0));
}

TEST(FuzzyThreads, ScratchFollowsTheSystemItIsUsedWith) {
  // A small one-input system and the correction unit share one scratch.
  FuzzySystem small("small");
  small.add_input("x", 0, 1);
  small.add_term("x", "lo", TermKind::left_shoulder, {0.0, 1.0});
  small.add_output("y", 0, 10);
  small.add_term("y", "a", TermKind::triangle, {0, 2, 4});
  small.add_rules("if x is lo then y is a");
  const FuzzySystem unit = correction_unit();
  FuzzyScratch s;
  const double xs = 0.25, xu[3] = {1.0, 0.8, 0.5};
  double ys = 0, yu = 0;
  small.evaluate(&xs, &ys, Defuzzifier::centre_of_sets, s);
  EXPECT_EQ(ys, 2.0);  // one term fired: its centre
  EXPECT_EQ(s.activation.size(), 1u);
  unit.evaluate(xu, &yu, Defuzzifier::centre_of_sets, s);
  EXPECT_NEAR(yu, 0.85, 1e-12);  // the value the unit's rules give (test_fuzzy.cpp)
  EXPECT_EQ(s.activation.size(), static_cast<size_t>(unit.num_rules()));
  // Now sized for the unit: further evaluations allocate nothing, and a
  // copy of the system accepts the scratch as it is.
  const FuzzySystem copy = unit;
  double yc = 0;
#if MOTIONLAB_COUNTS_ALLOCATIONS
  const long allocs = motionlab_test::allocations_in([&] {
    for (int k = 0; k < 100; ++k) unit.evaluate(xu, &yu, Defuzzifier::centroid, s);
    copy.evaluate(xu, &yc, Defuzzifier::centroid, s);
  });
  EXPECT_EQ(allocs, 0);
#else
  unit.evaluate(xu, &yu, Defuzzifier::centroid, s);
  copy.evaluate(xu, &yc, Defuzzifier::centroid, s);
#endif
  EXPECT_EQ(yc, yu);
  // Changing a system (a new rule) makes an old scratch resize again, correctly.
  FuzzySystem grown = unit;
  grown.add_rules("if apf is zero then correction is Z");
  double yg = 0, yg_own = 0;
  grown.evaluate(xu, &yg, Defuzzifier::centroid, s);
  EXPECT_EQ(s.activation.size(), static_cast<size_t>(grown.num_rules()));
  grown.evaluate(xu, &yg_own, Defuzzifier::centroid);
  EXPECT_EQ(yg, yg_own);
}
