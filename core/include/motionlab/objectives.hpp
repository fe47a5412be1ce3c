// Classic benchmark functions as batch Objectives (to minimise), for testing
// and teaching the GA and cuckoo optimisers. Each knows its global optimum:
//   Sphere      sum x_i^2                                    x* = 0,  f* = 0
//   Rastrigin   10 n + sum (x_i^2 - 10 cos(2 pi x_i))        x* = 0,  f* = 0
//   Rosenbrock  sum_{i<n-1} 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2
//                                                            x* = 1,  f* = 0
//   Ackley      -20 exp(-0.2 sqrt(mean x_i^2)) - exp(mean cos(2 pi x_i)) + 20 + e
//                                                            x* = 0,  f* = 0
// Usual search boxes: sphere [-5.12, 5.12], Rastrigin [-5.12, 5.12],
// Rosenbrock [-2.048, 2.048], Ackley [-32.768, 32.768].
#pragma once

#include <cmath>

#include "motionlab/objective.hpp"

namespace motionlab {

// Shared part: dimension check and a per-column loop (no allocation).
class TestObjective : public Objective {
 public:
  explicit TestObjective(Eigen::Index dim) : dim_(dim) {
    require(dim >= 1, "dim", "must be at least 1 (got " + fmt(dim) + ")");
  }
  Eigen::Index dim() const override { return dim_; }
  void evaluate(const Eigen::Ref<const MatX>& X, Eigen::Ref<VecX> cost) const override {
    for (Eigen::Index j = 0; j < X.cols(); ++j) cost[j] = value(X.col(j).data());
  }
  // One candidate (dim values).
  virtual double value(const double* x) const = 0;
  // The global minimiser and the minimum.
  virtual VecX optimum() const { return VecX::Zero(dim_); }
  double optimal_cost() const { return 0.0; }
  // Half-width of the usual symmetric search box.
  virtual double bound() const = 0;

 protected:
  Eigen::Index dim_;
};

class Sphere : public TestObjective {
 public:
  using TestObjective::TestObjective;
  double value(const double* x) const override {
    double s = 0.0;
    for (Eigen::Index i = 0; i < dim_; ++i) s += x[i] * x[i];
    return s;
  }
  double bound() const override { return 5.12; }
};

class Rastrigin : public TestObjective {
 public:
  using TestObjective::TestObjective;
  double value(const double* x) const override {
    double s = 10.0 * static_cast<double>(dim_);
    for (Eigen::Index i = 0; i < dim_; ++i) s += x[i] * x[i] - 10.0 * std::cos(kTwoPi * x[i]);
    return s;
  }
  double bound() const override { return 5.12; }
  static constexpr double kTwoPi = 6.283185307179586;
};

class Rosenbrock : public TestObjective {
 public:
  using TestObjective::TestObjective;
  double value(const double* x) const override {
    double s = 0.0;
    for (Eigen::Index i = 0; i + 1 < dim_; ++i) {
      const double a = x[i + 1] - x[i] * x[i], b = 1.0 - x[i];
      s += 100.0 * a * a + b * b;
    }
    return s;
  }
  VecX optimum() const override { return VecX::Ones(dim_); }
  double bound() const override { return 2.048; }
};

class Ackley : public TestObjective {
 public:
  using TestObjective::TestObjective;
  double value(const double* x) const override {
    double s2 = 0.0, sc = 0.0;
    for (Eigen::Index i = 0; i < dim_; ++i) {
      s2 += x[i] * x[i];
      sc += std::cos(Rastrigin::kTwoPi * x[i]);
    }
    const double n = static_cast<double>(dim_);
    // exp(1) written out: the optimum is exactly 0 up to rounding.
    return -20.0 * std::exp(-0.2 * std::sqrt(s2 / n)) - std::exp(sc / n) + 20.0 +
           2.718281828459045;
  }
  double bound() const override { return 32.768; }
};

}  // namespace motionlab
