// Cuckoo optimisers: the EMCOA motion coefficient (eq. 5-6), success over 30
// seeds on 10-D sphere and Rastrigin for COA, MCOA and EMCOA, determinism,
// bounds, the evaluation count, histories, no allocation in the loop, and
// validation.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "motionlab/cuckoo.hpp"
#include "motionlab/objectives.hpp"
#include "alloc_counter.hpp"
#include "support.hpp"

using namespace motionlab;
using namespace motionlab_test;

namespace {

const CuckooVariant kVariants[] = {CuckooVariant::coa, CuckooVariant::mcoa, CuckooVariant::emcoa};

VecX box(Eigen::Index n, double h) { return VecX::Constant(n, h); }

double success_rate(CuckooOptimizer& o, const Objective& f, double threshold) {
  int ok = 0;
  for (std::uint64_t s = 0; s < 30; ++s) ok += o.run(f, s).best_cost < threshold;
  return ok / 30.0;
}

// Counts candidates and how many lie outside [lo, hi]; the cost rewards
// large coordinates so the search presses against the upper bound.
class CountingBox : public Objective {
 public:
  CountingBox(const VecX& lo, const VecX& hi) : lo_(lo), hi_(hi) {}
  Eigen::Index dim() const override { return lo_.size(); }
  void evaluate(const Eigen::Ref<const MatX>& X, Eigen::Ref<VecX> c) const override {
    seen += X.cols();
    for (Eigen::Index j = 0; j < X.cols(); ++j) {
      for (Eigen::Index i = 0; i < X.rows(); ++i)
        if (X(i, j) < lo_[i] || X(i, j) > hi_[i]) ++outside;
      c[j] = -X.col(j).sum();
    }
  }
  mutable long seen = 0, outside = 0;

 private:
  VecX lo_, hi_;
};

}  // namespace

// ---- eq. 5-6 ----
TEST(Cuckoo, MotionCoefficientFormula) {
  // The paper's eq. 6: b = 1, U = 0.5 gives 0.5 inside and 4 outside.
  EXPECT_DOUBLE_EQ(emcoa_motion_coefficient(0.5, 1.0, true), 0.5);
  EXPECT_DOUBLE_EQ(emcoa_motion_coefficient(0.5, 1.0, false), 4.0);
  // b = 2, U = 0.5: |1 - 0.25|^2 = 0.5625 and 0.75^-3 = 64/27.
  EXPECT_DOUBLE_EQ(emcoa_motion_coefficient(0.5, 2.0, true), 0.5625);
  EXPECT_NEAR(emcoa_motion_coefficient(0.5, 2.0, false), 64.0 / 27.0, 1e-15);
  // U = 0: both are 1.
  EXPECT_DOUBLE_EQ(emcoa_motion_coefficient(0.0, 1.5, true), 1.0);
  EXPECT_DOUBLE_EQ(emcoa_motion_coefficient(0.0, 1.5, false), 1.0);
  // b = 0.75, U = 1: |1 - 4/3| = 1/3 -> (1/3)^0.75 inside, 3^1.75 outside.
  EXPECT_NEAR(emcoa_motion_coefficient(1.0, 0.75, true), std::pow(1.0 / 3.0, 0.75), 1e-15);
  EXPECT_NEAR(emcoa_motion_coefficient(1.0, 0.75, false), std::pow(3.0, 1.75), 1e-12);
  // Cap: b = 1, U = 1 would be infinite; U = 0.9 gives 100 -> capped.
  EXPECT_DOUBLE_EQ(emcoa_motion_coefficient(1.0, 1.0, false), 10.0);
  EXPECT_DOUBLE_EQ(emcoa_motion_coefficient(0.9, 1.0, false), 10.0);
  EXPECT_NEAR(emcoa_motion_coefficient(0.9, 1.0, false, 200.0), 100.0, 1e-9);
  // Inside is small (<= 1), outside large (>= 1) for b >= 1.
  for (double U = 0.0; U <= 1.0; U += 0.05) {
    EXPECT_LE(emcoa_motion_coefficient(U, 1.3, true), 1.0);
    EXPECT_GE(emcoa_motion_coefficient(U, 1.3, false), 1.0);
  }
  expect_invalid([] { emcoa_motion_coefficient(-0.1, 1.0, true); }, "U");
  expect_invalid([] { emcoa_motion_coefficient(1.1, 1.0, true); }, "U");
  expect_invalid([] { emcoa_motion_coefficient(kNaN, 1.0, true); }, "U");
  expect_invalid([] { emcoa_motion_coefficient(0.5, 0.0, true); }, "b");
  expect_invalid([] { emcoa_motion_coefficient(0.5, 1.0, true, -1.0); }, "cap");
}

// ---- success over 30 seeds with the paper's table 2 parameters ----
// Budget: N_pop 14, eggs 3..6, alpha 5, sigma 0.09, N_max 28, k-means k = 3,
// max_iter 100 (about 11 000 evaluations for MCOA/EMCOA; COA may stop
// earlier on its variance test), box [-5.12, 5.12]^10.
// Thresholds: sphere < 0.15 (a random point costs ~87; the mutation step
// sigma = 0.09 alone leaves about 10 * 0.09^2 = 0.08 of noise), Rastrigin
// < 60 (a random point costs ~190).
TEST(Cuckoo, Sphere10D) {
  for (CuckooVariant v : kVariants) {
    CuckooOptimizer o(box(10, -5.12), box(10, 5.12), v);
    EXPECT_GE(success_rate(o, Sphere(10), 0.15), 0.9) << static_cast<int>(v);
  }
}

TEST(Cuckoo, Rastrigin10D) {
  for (CuckooVariant v : kVariants) {
    CuckooOptimizer o(box(10, -5.12), box(10, 5.12), v);
    EXPECT_GE(success_rate(o, Rastrigin(10), 60.0), 0.9) << static_cast<int>(v);
  }
}

// ---- determinism ----
TEST(Cuckoo, SeededRunsAreBitIdenticalAndSeedsDiffer) {
  Rastrigin f(6);
  for (CuckooVariant v : kVariants) {
    CuckooOptimizer a(box(6, -4), box(6, 4), v), b(box(6, -4), box(6, 4), v);
    const CuckooResult ra = a.run(f, 9);
    const CuckooResult rb = b.run(f, 9);
    EXPECT_EQ(ra.history, rb.history);
    EXPECT_EQ(ra.mc_history, rb.mc_history);
    EXPECT_EQ(ra.evaluations, rb.evaluations);
    EXPECT_TRUE((ra.best.array() == rb.best.array()).all());
    EXPECT_EQ(a.run(f, 9).history, ra.history);  // a second run of the same object
    EXPECT_NE(a.run(f, 10).history, ra.history);
    const CuckooResult one = cuckoo_optimize(f, box(6, -4), box(6, 4), v, CuckooOptions{});
    EXPECT_EQ(one.history, a.run(f, 0).history);
  }
}

// ---- bounds ----
TEST(Cuckoo, BoundsAlwaysRespected) {
  const VecX lo = (VecX(4) << 1.0, -2.0, 0.0, 5.0).finished();
  const VecX hi = (VecX(4) << 2.0, -1.0, 0.5, 5.0).finished();  // last one degenerate
  for (CuckooVariant v : kVariants) {
    CuckooOptions opt;
    opt.max_iterations = 40;
    opt.sigma = 0.5;  // big mutations press hard against the box
    CuckooOptimizer o(lo, hi, v, opt);
    CountingBox f(lo, hi);
    for (std::uint64_t s = 0; s < 5; ++s) {
      const CuckooResult& r = o.run(f, s);
      EXPECT_TRUE((r.best.array() >= lo.array()).all() && (r.best.array() <= hi.array()).all());
    }
    EXPECT_EQ(f.outside, 0);
    EXPECT_GT(f.seen, 1000);
  }
}

// ---- evaluation count ----
TEST(Cuckoo, EvaluationCountFollowsTheSteps) {
  // With min_eggs = max_eggs = 2 every cuckoo lays exactly 2 eggs. Iteration
  // 1: 14 mothers lay 28 eggs, 28 survive, 27 move: 55 evaluations; later
  // iterations: 28 mothers lay 56 eggs, 28 survive, 27 move: 83.
  for (CuckooVariant v : kVariants) {
    CuckooOptions opt;
    opt.min_eggs = opt.max_eggs = 2;
    opt.variance_tol = 0.0;
    opt.max_iterations = 12;
    CuckooOptimizer o(box(3, -1), box(3, 1), v, opt);
    Sphere s(3);
    CountingBox f(box(3, -1), box(3, 1));
    const CuckooResult& r = o.run(f, 2);
    EXPECT_EQ(r.iterations, 12);
    EXPECT_EQ(r.evaluations, 14 + 55 + 83 * 11);
    EXPECT_EQ(r.evaluations, f.seen);
  }
  CuckooOptions opt;
  opt.max_iterations = 0;
  CuckooOptimizer o(box(2, -1), box(2, 1), CuckooVariant::mcoa, opt);
  const CuckooResult& r = o.run(Sphere(2), 1);
  EXPECT_EQ(r.evaluations, 14);
  EXPECT_EQ(r.history.size(), 1u);
}

// ---- histories and stops ----
TEST(Cuckoo, HistoriesAndStops) {
  Rastrigin f(5);
  for (CuckooVariant v : kVariants) {
    CuckooOptimizer o(box(5, -5.12), box(5, 5.12), v);
    const CuckooResult& r = o.run(f, 3);
    ASSERT_EQ(r.history.size(), static_cast<std::size_t>(r.iterations) + 1);
    ASSERT_EQ(r.mc_history.size(), static_cast<std::size_t>(r.iterations));
    for (std::size_t i = 1; i < r.history.size(); ++i) EXPECT_LE(r.history[i], r.history[i - 1]);
    EXPECT_EQ(r.history.back(), r.best_cost);
    EXPECT_DOUBLE_EQ(f.value(r.best.data()), r.best_cost);
    for (double mc : r.mc_history) {
      if (v == CuckooVariant::coa) EXPECT_EQ(mc, 2.0);
      if (v == CuckooVariant::mcoa) EXPECT_EQ(mc, 0.8);
      // Mean of per-coordinate coefficients, each in [0, cap].
      if (v == CuckooVariant::emcoa) EXPECT_TRUE(mc > 0.0 && mc <= 10.0) << mc;
    }
    if (r.status == CuckooStatus::completed) EXPECT_EQ(r.iterations, 100);
  }
  // The fixed coefficient is an option.
  CuckooOptions opt;
  opt.motion_coefficient = 1.3;
  opt.max_iterations = 3;
  CuckooOptimizer o(box(2, -1), box(2, 1), CuckooVariant::mcoa, opt);
  EXPECT_EQ(o.run(Sphere(2), 1).mc_history, std::vector<double>(3, 1.3));
  // target_cost
  CuckooOptions t;
  t.target_cost = 1.0;
  CuckooOptimizer ot(box(3, -5), box(3, 5), CuckooVariant::emcoa, t);
  const CuckooResult& rt = ot.run(Sphere(3), 4);
  EXPECT_EQ(rt.status, CuckooStatus::target_reached);
  EXPECT_LE(rt.best_cost, 1.0);
  EXPECT_LT(rt.iterations, 100);
  for (int i = 0; i < rt.iterations; ++i) EXPECT_GT(rt.history[i], 1.0);
  // Variance stop: COA (no mutation) collapses onto its best habitat on a
  // convex bowl; the status says so.
  CuckooOptimizer oc(box(3, -5), box(3, 5), CuckooVariant::coa);
  const CuckooResult& rc = oc.run(Sphere(3), 1);
  EXPECT_EQ(rc.status, CuckooStatus::converged);
  EXPECT_LT(rc.iterations, 100);
}

TEST(Cuckoo, EmcoaUsesBothCoefficientsEarlyOn) {
  // Inside the fences the coefficient is |1 - U| (b = 1; mean 0.5), outside
  // min(1/(1-U)^2, 10) >= 1. In the first iteration the survivors are spread
  // over the box while the fences come from one k-means group, so some
  // coordinates are outside: the mean over the 27 x 10 coefficients is
  // clearly above 0.5 (an inside-only mean would be 0.5 +- 0.02).
  CuckooOptimizer o(box(10, -5.12), box(10, 5.12), CuckooVariant::emcoa);
  for (std::uint64_t s = 0; s < 10; ++s) {
    const double mc = o.run(Rastrigin(10), s).mc_history[0];
    EXPECT_GT(mc, 0.55);
    EXPECT_LT(mc, 10.0);
  }
}

// ---- no allocation in the iteration loop ----
#if MOTIONLAB_COUNTS_ALLOCATIONS
TEST(Cuckoo, SecondRunAllocatesNothingInTheLoop) {
  for (CuckooVariant v : kVariants) {
    CuckooOptions opt;
    opt.variance_tol = 0.0;
    opt.max_iterations = 50;
    CuckooOptimizer o(box(4, -2), box(4, 2), v, opt);
    Rastrigin f(4);
    o.run(f, 1);
    auto count = [&](int iters) {
      o.options().max_iterations = iters;
      return allocations_in([&] { o.run(f, 2); });
    };
    const long a5 = count(5), a50 = count(50);
    EXPECT_EQ(a5, a50);
  }
}
#endif

// ---- validation ----
TEST(Cuckoo, Validation) {
  const auto v = CuckooVariant::emcoa;
  expect_invalid([&] { CuckooOptimizer(VecX(0), VecX(0), v); }, "lower");
  expect_invalid([&] { CuckooOptimizer(vec({0, 2}), vec({1, 1}), v); }, "lower");
  expect_invalid([&] { CuckooOptimizer(vec({0, kNaN}), vec({1, 1}), v); }, "lower");
  expect_invalid([&] { CuckooOptimizer(vec({0, 0}), vec({1, kInf}), v); }, "upper");
  expect_invalid([&] { CuckooOptimizer(vec({0, 0}), vec({1}), v); }, "upper");
  auto bad = [&](auto edit, const char* name) {
    CuckooOptions o;
    edit(o);
    expect_invalid([&] { CuckooOptimizer(box(2, 0), box(2, 1), v, o); }, name);
  };
  bad([](CuckooOptions& o) { o.population = 1; }, "population");
  bad([](CuckooOptions& o) { o.min_eggs = 0; }, "min_eggs");
  bad([](CuckooOptions& o) { o.max_eggs = 2; }, "max_eggs");
  bad([](CuckooOptions& o) { o.alpha = 0; }, "alpha");
  bad([](CuckooOptions& o) { o.sigma = -1; }, "sigma");
  bad([](CuckooOptions& o) { o.sigma = kNaN; }, "sigma");
  bad([](CuckooOptions& o) { o.b = 0; }, "b");
  // EMCOA has no motion_coefficient (its table refuses it): MCOA checks it.
  expect_invalid([] {
    CuckooOptions o;
    o.motion_coefficient = kInf;
    CuckooOptimizer(box(2, 0), box(2, 1), CuckooVariant::mcoa, o);
  }, "motion_coefficient");
  bad([](CuckooOptions& o) { o.mc_cap = 0; }, "mc_cap");
  bad([](CuckooOptions& o) { o.max_population = 1; }, "max_population");
  bad([](CuckooOptions& o) { o.clusters = 0; }, "clusters");
  bad([](CuckooOptions& o) { o.kmeans_iterations = 0; }, "kmeans_iterations");
  bad([](CuckooOptions& o) { o.max_iterations = -1; }, "max_iterations");
  bad([](CuckooOptions& o) { o.variance_tol = -1; }, "variance_tol");
  bad([](CuckooOptions& o) { o.target_cost = kNaN; }, "target_cost");
  CuckooOptimizer o(box(2, 0), box(2, 1), v);
  expect_invalid([&] { o.run(Sphere(3)); }, "cost");
  FunctionObjective nan(2, [](const Eigen::Ref<const MatX>& X, Eigen::Ref<VecX> c) {
    for (Eigen::Index j = 0; j < X.cols(); ++j) c[j] = X(0, j) > 0.5 ? kNaN : 1.0;
  });
  expect_invalid([&] { o.run(nan); }, "cost");
  o.options().clusters = -3;
  expect_invalid([&] { o.run(Sphere(2)); }, "clusters");
  o.options().clusters = 3;
  // After the failed runs the object gives what a fresh one gives.
  CuckooOptimizer fresh(box(2, 0), box(2, 1), v);
  EXPECT_EQ(o.run(Sphere(2), 1).history, fresh.run(Sphere(2), 1).history);
  // Small populations and more clusters than habitats still work.
  CuckooOptions tiny;
  tiny.population = 2;
  tiny.max_population = 2;
  tiny.clusters = 5;
  CuckooOptimizer t(box(2, -1), box(2, 1), v, tiny);
  EXPECT_TRUE(std::isfinite(t.run(Sphere(2), 3).best_cost));
}

// ---- eq. 3 immigration ----
TEST(Cuckoo, Eq3ImmigrationHandExample) {
  // Box [0, 10], mc = 0.8, u = 0.5, so mc * u = 0.4.
  // x = 4, best = 1: the nearer face is 4 away -> 4 + 0.4 * 4 * (1 - 4) = -0.8.
  EXPECT_NEAR(cuckoo_immigrate(4, 1, 0, 10, 0.8, 0.5, CuckooImmigration::eq3), -0.8, 1e-12);
  EXPECT_NEAR(cuckoo_immigrate(4, 1, 0, 10, 0.8, 0.5, CuckooImmigration::direct), 2.8, 1e-12);
  // x = 8.5, best = 9.5: the nearer face (10) is 1.5 away -> 8.5 + 0.4 * 1.5 * 1 = 9.1.
  EXPECT_NEAR(cuckoo_immigrate(8.5, 9.5, 0, 10, 0.8, 0.5, CuckooImmigration::eq3), 9.1, 1e-12);
  // On a face the factor is 0: the habitat stays put.
  EXPECT_EQ(cuckoo_immigrate(10, 3, 0, 10, 2.0, 1.0, CuckooImmigration::eq3), 10.0);
  // A box of unit width halves the step at its middle (factor 0.5).
  EXPECT_NEAR(cuckoo_immigrate(0.5, 1.0, 0, 1, 1.0, 1.0, CuckooImmigration::eq3), 0.75, 1e-12);
  EXPECT_EQ(parse_cuckoo_immigration("eq3"), CuckooImmigration::eq3);
  EXPECT_EQ(parse_cuckoo_immigration("direct"), CuckooImmigration::direct);
  EXPECT_TRUE(starts_with(error_of([] { parse_cuckoo_immigration("paper"); }), "immigration"));
  EXPECT_TRUE(starts_with(error_of([] { cuckoo_immigrate(0, 0, 0, 1, 0.5, 1.5, CuckooImmigration::eq3); }), "u"));
}

TEST(Cuckoo, ImmigrationFormsDifferAndBothStayInBounds) {
  // The same seed with the two forms: different runs, both inside the box.
  const VecX lo = box(4, -1.0), hi = box(4, 3.0);
  for (CuckooVariant v : kVariants) {
    CuckooOptions o;
    o.max_iterations = 20;
    o.immigration = CuckooImmigration::eq3;
    CountingBox f3(lo, hi), fd(lo, hi);
    const CuckooResult a = cuckoo_optimize(f3, lo, hi, v, o);
    o.immigration = CuckooImmigration::direct;
    const CuckooResult b = cuckoo_optimize(fd, lo, hi, v, o);
    EXPECT_EQ(f3.outside, 0);
    EXPECT_EQ(fd.outside, 0);
    // On the sphere (minimum inside the box) the two forms take different paths.
    const Sphere sphere(4);
    o.immigration = CuckooImmigration::eq3;
    const CuckooResult c = cuckoo_optimize(sphere, lo, hi, v, o);
    o.immigration = CuckooImmigration::direct;
    const CuckooResult d = cuckoo_optimize(sphere, lo, hi, v, o);
    EXPECT_NE(c.history, d.history);
    (void)a;
    (void)b;
  }
}
