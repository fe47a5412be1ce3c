// Tests of the cubic-spline trajectories against independent derivations:
// the eight defining conditions, the hand-derived via velocity of a C2 pair
// of cubics, exact reproduction of a global cubic, a dense-matrix solve of the
// whole spline, finite differences, dense sampling and the closed-form
// optimum of a single rest-to-rest segment.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>

#include "motionlab/spline.hpp"

using namespace motionlab;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

// Checks that fn throws std::invalid_argument whose message starts with arg.
template <class F>
void expect_invalid(F fn, const std::string& arg) {
  try {
    fn();
    ADD_FAILURE() << "no exception, expected one naming " << arg;
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind(arg, 0), 0u) << e.what();
  }
}

double poly(const Eigen::Matrix<double, 2, 4>& c, int k, double t, int d) {
  double p[4] = {c(k, 0), c(k, 1), c(k, 2), c(k, 3)};
  double s = 0.0;
  for (int i = d; i < 4; ++i) {
    double f = 1.0;
    for (int j = 0; j < d; ++j) f *= (i - j);
    s += f * p[i] * std::pow(t, i - d);
  }
  return s;
}

// Dense sampling of |q'| on [t0, tN] for a lower bound of the exact maximum.
double sampled_max(const std::function<double(double)>& f, double a, double b, int n = 20001) {
  double m = 0.0;
  for (int i = 0; i < n; ++i) m = std::max(m, std::abs(f(a + (b - a) * i / (n - 1.0))));
  return m;
}

}  // namespace

// ---------------------------------------------------------------------------
// Two cubics
// ---------------------------------------------------------------------------

TEST(TwoCubic, EightConditionsHold) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-2.0, 2.0), T(0.2, 2.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double p0 = U(rng), v0 = U(rng), p1 = U(rng), p2 = U(rng), v2 = U(rng), ts = T(rng),
                 t0 = U(rng);
    const TwoCubic c = two_cubic(p0, v0, p1, p2, v2, ts, t0);
    const double t1 = t0 + ts, t2 = t0 + 2 * ts;
    EXPECT_NEAR(poly(c.coeffs, 0, t0, 0), p0, 1e-12);
    EXPECT_NEAR(poly(c.coeffs, 0, t0, 1), v0, 1e-12);
    EXPECT_NEAR(poly(c.coeffs, 0, t1, 0), p1, 1e-12);
    EXPECT_NEAR(poly(c.coeffs, 1, t1, 0), p1, 1e-12);
    EXPECT_NEAR(poly(c.coeffs, 0, t1, 1), poly(c.coeffs, 1, t1, 1), 1e-12);
    EXPECT_NEAR(poly(c.coeffs, 0, t1, 2), poly(c.coeffs, 1, t1, 2), 1e-12);
    EXPECT_NEAR(poly(c.coeffs, 1, t2, 0), p2, 1e-12);
    EXPECT_NEAR(poly(c.coeffs, 1, t2, 1), v2, 1e-12);
    EXPECT_DOUBLE_EQ(c.t_nodes(0), t0);
    EXPECT_NEAR(c.t_nodes(2), t2, 1e-15);
  }
}

// C2 at the via node of two Hermite cubics of equal length h gives
// 2 v0 + 4 v1 - 6 d1 = 6 d2 - 4 v1 - 2 v2, i.e. v1 = (3 (p2 - p0)/h - v0 - v2)/4.
TEST(TwoCubic, ViaVelocityMatchesHandDerivation) {
  const TwoCubic fig3 = two_cubic(0.0, 0.0, 0.5, 1.2, 0.0, 1.0);
  EXPECT_NEAR(fig3.via_velocity, 0.9, 1e-13);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-2.0, 2.0), T(0.1, 3.0);
  for (int trial = 0; trial < 10; ++trial) {
    const double p0 = U(rng), v0 = U(rng), p1 = U(rng), p2 = U(rng), v2 = U(rng), h = T(rng);
    const TwoCubic c = two_cubic(p0, v0, p1, p2, v2, h, U(rng));
    EXPECT_NEAR(c.via_velocity, (3.0 * (p2 - p0) / h - v0 - v2) / 4.0, 1e-11);
  }
}

// Fig. 3 with ts = 1 by hand: piece 1 is q' = 1.2 tau - 0.3 tau^2 (max 0.9
// at tau = 1); piece 2 is q' = 0.9 + 0.6 tau - 1.5 tau^2, vertex tau = 0.2,
// value 0.96. So max |q'| = 0.96 and, with v_max = 1, ts_min = 0.96.
TEST(TwoCubic, PaperFig3MaxVelocityAndSpacing) {
  const TwoCubic c = two_cubic(0.0, 0.0, 0.5, 1.2, 0.0, 1.0);
  EXPECT_NEAR(c.max_velocity, 0.96, 1e-13);
  EXPECT_NEAR(c(1.2, 1), 0.96, 1e-13);
  EXPECT_NEAR(min_node_spacing(0.0, 0.0, 0.5, 1.2, 0.0, 1.0), 0.96, 1e-13);
  EXPECT_NEAR(min_node_spacing(0.0, 0.0, 0.5, 1.2, 0.0, 2.0), 0.48, 1e-13);
}

TEST(TwoCubic, EvaluationAndMaxVelocity) {
  const TwoCubic c = two_cubic(0.3, -0.4, 1.1, -0.2, 0.7, 0.8, 1.5);
  // Derivatives agree with central differences of the next lower one.
  const double eps = 1e-6;
  for (double t : {1.6, 2.0, 2.4, 2.9, 3.05}) {
    for (int k = 1; k <= 3; ++k)
      EXPECT_NEAR(c(t, k), (c(t + eps, k - 1) - c(t - eps, k - 1)) / (2 * eps), 1e-6);
  }
  const double sm = sampled_max([&](double t) { return c(t, 1); }, 1.5, 3.1);
  EXPECT_GE(c.max_velocity, sm - 1e-12);
  EXPECT_LE(c.max_velocity, sm + 1e-6);
  VectorXd t(3);
  t << 1.5, 2.3, 3.1;
  const VectorXd p = c.evaluate(t, 0);
  EXPECT_NEAR(p(0), 0.3, 1e-12);
  EXPECT_NEAR(p(1), 1.1, 1e-12);
  EXPECT_NEAR(p(2), -0.2, 1e-12);
}

TEST(TwoCubic, InvalidInput) {
  expect_invalid([] { two_cubic(0, 0, 1, 2, 0, 0.0); }, "ts");
  expect_invalid([] { two_cubic(0, 0, 1, 2, 0, -1.0); }, "ts");
  expect_invalid([] { two_cubic(NAN, 0, 1, 2, 0, 1.0); }, "p0");
  expect_invalid([] { two_cubic(0, INFINITY, 1, 2, 0, 1.0); }, "v0");
  expect_invalid([] { two_cubic(0, 0, 1, 2, NAN, 1.0); }, "v2");
  const TwoCubic c = two_cubic(0, 0, 1, 2, 0, 1.0);
  expect_invalid([&] { c(0.5, 4); }, "derivative");
  expect_invalid([&] { c(NAN, 0); }, "t");
}

// ---------------------------------------------------------------------------
// Minimum node spacing
// ---------------------------------------------------------------------------

TEST(MinNodeSpacing, TightAndMinimalZeroEndVelocities) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-2.0, 2.0), L(0.2, 3.0);
  for (int trial = 0; trial < 10; ++trial) {
    const double p0 = U(rng), p1 = U(rng), p2 = U(rng), vm = L(rng);
    const double ts = min_node_spacing(p0, 0.0, p1, p2, 0.0, vm);
    EXPECT_NEAR(two_cubic(p0, 0.0, p1, p2, 0.0, ts).max_velocity, vm, 1e-9 * vm);
    EXPECT_GT(two_cubic(p0, 0.0, p1, p2, 0.0, 0.99 * ts).max_velocity, vm);
  }
  EXPECT_EQ(min_node_spacing(0.4, 0.0, 0.4, 0.4, 0.0, 1.0), 0.0);
}

TEST(MinNodeSpacing, TightAndMinimalNonzeroEndVelocities) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(-2.0, 2.0), F(-0.9, 0.9);
  for (int trial = 0; trial < 20; ++trial) {
    const double vm = 1.5;
    const double p0 = U(rng), p1 = U(rng), p2 = U(rng), v0 = vm * F(rng), v2 = vm * F(rng);
    const double ts = min_node_spacing(p0, v0, p1, p2, v2, vm);
    ASSERT_GT(ts, 0.0);
    EXPECT_NEAR(two_cubic(p0, v0, p1, p2, v2, ts).max_velocity, vm, 1e-9 * vm);
    EXPECT_GT(two_cubic(p0, v0, p1, p2, v2, 0.99 * ts).max_velocity, vm);
    // Feasible for every larger spacing (the sublevel set is one interval).
    for (double f : {1.01, 1.5, 3.0, 10.0})
      EXPECT_LE(two_cubic(p0, v0, p1, p2, v2, f * ts).max_velocity, vm * (1 + 1e-12));
  }
}

TEST(MinNodeSpacing, InvalidInput) {
  expect_invalid([] { min_node_spacing(0, 1.2, 1, 2, 0, 1.0); }, "v0");
  expect_invalid([] { min_node_spacing(0, 0, 1, 2, -1.1, 1.0); }, "v2");
  expect_invalid([] { min_node_spacing(0, 0, 1, 2, 0, 0.0); }, "v_max");
  expect_invalid([] { min_node_spacing(0, 0, 1, 2, 0, -1.0); }, "v_max");
  expect_invalid([] { min_node_spacing(0, 0, NAN, 2, 0, 1.0); }, "p1");
}

// ---------------------------------------------------------------------------
// N-node clamped spline
// ---------------------------------------------------------------------------

namespace {

VectorXd random_knots(std::mt19937_64& rng, int N) {
  std::uniform_real_distribution<double> H(0.1, 1.5);
  VectorXd t(N);
  t(0) = -0.7;
  for (int i = 1; i < N; ++i) t(i) = t(i - 1) + H(rng);
  return t;
}

MatrixXd random_matrix(std::mt19937_64& rng, int r, int c) {
  std::uniform_real_distribution<double> U(-2.0, 2.0);
  MatrixXd m(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) m(i, j) = U(rng);
  return m;
}

}  // namespace

TEST(CubicSpline, ContinuityInterpolationClampedEnds) {
  std::mt19937_64 rng(21);
  const int N = 20, n = 3;
  const VectorXd t = random_knots(rng, N);
  const MatrixXd Q = random_matrix(rng, N, n);
  const VectorXd vs = random_matrix(rng, n, 1), ve = random_matrix(rng, n, 1);
  const CubicSpline sp(t, Q, vs, ve);
  ASSERT_EQ(sp.n_joints(), n);
  ASSERT_EQ(sp.n_segments(), N - 1);
  // Interpolation at every knot.
  EXPECT_LT((sp.evaluate(t, 0) - Q).cwiseAbs().maxCoeff(), 1e-12);
  // Clamped ends.
  EXPECT_LT((sp.evaluate(t(0), 1) - vs).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((sp.evaluate(t(N - 1), 1) - ve).cwiseAbs().maxCoeff(), 1e-12);
  // Left piece at its end equals right piece at its start, for d = 0, 1, 2.
  for (int i = 1; i < N - 1; ++i) {
    const double h = t(i) - t(i - 1);
    for (int j = 0; j < n; ++j) {
      const double c0 = sp.coefficient(i - 1, j, 0), c1 = sp.coefficient(i - 1, j, 1),
                   c2 = sp.coefficient(i - 1, j, 2), c3 = sp.coefficient(i - 1, j, 3);
      EXPECT_NEAR(c0 + c1 * h + c2 * h * h + c3 * h * h * h, sp.coefficient(i, j, 0), 1e-9);
      EXPECT_NEAR(c1 + 2 * c2 * h + 3 * c3 * h * h, sp.coefficient(i, j, 1), 1e-9);
      EXPECT_NEAR(2 * c2 + 6 * c3 * h, 2 * sp.coefficient(i, j, 2), 1e-9);
      // The evaluator near the knot from both sides agrees too.
      for (int d = 0; d < 3; ++d)
        EXPECT_NEAR(sp.evaluate(t(i) - 1e-10, d)(j), sp.evaluate(t(i), d)(j), 1e-7);
    }
  }
}

// Assembles the full 4(N-1) x 4(N-1) system of local coefficients and solves
// it densely: an independent route to the same spline.
TEST(CubicSpline, AgreesWithDenseSolve) {
  std::mt19937_64 rng(99);
  const int N = 20, S = N - 1;
  const VectorXd t = random_knots(rng, N);
  const MatrixXd Q = random_matrix(rng, N, 1);
  const double vs = 0.3, ve = -1.2;
  MatrixXd A = MatrixXd::Zero(4 * S, 4 * S);
  VectorXd b = VectorXd::Zero(4 * S);
  int r = 0;
  for (int i = 0; i < S; ++i) {
    const double h = t(i + 1) - t(i);
    A(r, 4 * i) = 1; b(r++) = Q(i, 0);
    A(r, 4 * i) = 1; A(r, 4 * i + 1) = h; A(r, 4 * i + 2) = h * h; A(r, 4 * i + 3) = h * h * h;
    b(r++) = Q(i + 1, 0);
    if (i + 1 < S) {
      A(r, 4 * i + 1) = 1; A(r, 4 * i + 2) = 2 * h; A(r, 4 * i + 3) = 3 * h * h; A(r, 4 * i + 5) = -1;
      ++r;
      A(r, 4 * i + 2) = 2; A(r, 4 * i + 3) = 6 * h; A(r, 4 * i + 6) = -2;
      ++r;
    }
  }
  A(r, 1) = 1; b(r++) = vs;
  const double h = t(N - 1) - t(N - 2);
  A(r, 4 * (S - 1) + 1) = 1; A(r, 4 * (S - 1) + 2) = 2 * h; A(r, 4 * (S - 1) + 3) = 3 * h * h;
  b(r++) = ve;
  ASSERT_EQ(r, 4 * S);
  const VectorXd x = A.fullPivLu().solve(b);
  VectorXd vsv(1), vev(1);
  vsv << vs;
  vev << ve;
  const CubicSpline sp(t, Q, vsv, vev);
  for (int i = 0; i < S; ++i)
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(sp.coefficient(i, 0, k), x(4 * i + k), 1e-9);
}

// A single cubic polynomial is its own clamped C2 spline, so the spline must
// reproduce it exactly, inside and (by extrapolation) outside the knots.
TEST(CubicSpline, ReproducesCubicAndExtrapolates) {
  auto p = [](double t, int d) {
    const double c[4] = {0.5, -1.0, 0.7, 0.25};
    double s = 0;
    for (int i = d; i < 4; ++i) {
      double f = 1;
      for (int j = 0; j < d; ++j) f *= i - j;
      s += f * c[i] * std::pow(t, i - d);
    }
    return s;
  };
  VectorXd t(6);
  t << -1.0, -0.2, 0.1, 0.9, 1.4, 2.5;
  MatrixXd Q(6, 1);
  for (int i = 0; i < 6; ++i) Q(i, 0) = p(t(i), 0);
  VectorXd vs(1), ve(1);
  vs << p(t(0), 1);
  ve << p(t(5), 1);
  const CubicSpline sp(t, Q, vs, ve);
  VectorXd te(7);
  te << -2.0, -1.0, -0.5, 0.1, 1.0, 2.5, 3.5;  // includes points outside [t0, tN]
  for (int d = 0; d <= 3; ++d) {
    const MatrixXd y = sp.evaluate(te, d);
    for (int i = 0; i < te.size(); ++i) EXPECT_NEAR(y(i, 0), p(te(i), d), 1e-10) << d << " " << te(i);
  }
}

// Vector evaluation tracks the segment from one time to the next; unsorted
// and repeated times, knots themselves and points outside must still land in
// the segment a fresh binary search gives.
TEST(CubicSpline, UnsortedTimesMatchPointwise) {
  std::mt19937_64 rng(31);
  const int N = 9;
  const VectorXd t = random_knots(rng, N);
  const CubicSpline sp(t, random_matrix(rng, N, 2));
  std::uniform_real_distribution<double> U(t(0) - 1.0, t(N - 1) + 1.0);
  VectorXd te(300);
  for (int i = 0; i < 300; ++i) te(i) = i % 7 == 0 ? t(i % N) : U(rng);
  te(5) = te(4);
  for (int d = 0; d <= 3; ++d) {
    const MatrixXd y = sp.evaluate(te, d);
    for (int i = 0; i < te.size(); ++i) {
      const int k = sp.segment(te(i));
      const double tau = te(i) - t(k);
      for (int j = 0; j < 2; ++j) {
        double c[4];
        for (int p = 0; p < 4; ++p) c[p] = sp.coefficient(k, j, p);
        const double ref = d == 0   ? c[0] + tau * (c[1] + tau * (c[2] + tau * c[3]))
                           : d == 1 ? c[1] + tau * (2 * c[2] + 3 * c[3] * tau)
                           : d == 2 ? 2 * c[2] + 6 * c[3] * tau
                                    : 6 * c[3];
        EXPECT_DOUBLE_EQ(y(i, j), ref);
      }
    }
  }
  // segment() itself: right-continuous at interior knots, clamped outside.
  EXPECT_EQ(sp.segment(t(0) - 5.0), 0);
  EXPECT_EQ(sp.segment(t(3)), 3);
  EXPECT_EQ(sp.segment(std::nextafter(t(3), -1e9)), 2);
  EXPECT_EQ(sp.segment(t(N - 1)), N - 2);
  EXPECT_EQ(sp.segment(t(N - 1) + 5.0), N - 2);
}

TEST(CubicSpline, ThreeNodesEqualTwoCubic) {
  const double p0 = 0.2, v0 = -0.5, p1 = 1.3, p2 = 0.4, v2 = 0.8, ts = 0.7, t0 = 0.5;
  const TwoCubic c = two_cubic(p0, v0, p1, p2, v2, ts, t0);
  VectorXd t(3);
  t << t0, t0 + ts, t0 + 2 * ts;
  MatrixXd Q(3, 1);
  Q << p0, p1, p2;
  VectorXd vs(1), ve(1);
  vs << v0;
  ve << v2;
  const CubicSpline sp(t, Q, vs, ve);
  VectorXd te = VectorXd::LinSpaced(101, t0, t0 + 2 * ts);
  for (int d = 0; d <= 3; ++d) {
    const MatrixXd a = sp.evaluate(te, d);
    const VectorXd b = c.evaluate(te, d);
    EXPECT_LT((a.col(0) - b).cwiseAbs().maxCoeff(), 1e-10) << d;
  }
  EXPECT_NEAR(sp.evaluate(t0 + ts, 1)(0), c.via_velocity, 1e-12);
  EXPECT_NEAR(sp.max_velocity()(0), c.max_velocity, 1e-12);
}

TEST(CubicSpline, TwoNodesIsHermiteCubic) {
  // Rest-to-rest cubic p0 + D (3 s^2 - 2 s^3), s = t/h.
  VectorXd t(2);
  t << 0.0, 2.0;
  MatrixXd Q(2, 1);
  Q << 1.0, 4.0;
  const CubicSpline sp(t, Q);
  EXPECT_NEAR(sp.evaluate(0.5, 0)(0), 1.0 + 3.0 * (3 * 0.0625 - 2 * 0.015625), 1e-13);
  EXPECT_NEAR(sp.max_velocity()(0), 1.5 * 3.0 / 2.0, 1e-13);
  EXPECT_NEAR(sp.max_acceleration()(0), 6.0 * 3.0 / 4.0, 1e-13);
  EXPECT_NEAR(sp.max_jerk()(0), 12.0 * 3.0 / 8.0, 1e-13);
}

TEST(CubicSpline, DerivativesAndExtremesBySampling) {
  std::mt19937_64 rng(4);
  const int N = 8, n = 2;
  const VectorXd t = random_knots(rng, N);
  const CubicSpline sp(t, random_matrix(rng, N, n));
  const double eps = 1e-6;
  for (int i = 0; i < N - 1; ++i) {
    const double tm = 0.5 * (t(i) + t(i + 1));
    for (int d = 1; d <= 3; ++d) {
      const VectorXd fd = (sp.evaluate(tm + eps, d - 1) - sp.evaluate(tm - eps, d - 1)) / (2 * eps);
      EXPECT_LT((sp.evaluate(tm, d) - fd).cwiseAbs().maxCoeff(), 1e-5);
    }
  }
  const VectorXd ts = VectorXd::LinSpaced(40001, t(0), t(N - 1));
  const MatrixXd v = sp.evaluate(ts, 1), a = sp.evaluate(ts, 2), j = sp.evaluate(ts, 3);
  for (int k = 0; k < n; ++k) {
    const double sv = v.col(k).cwiseAbs().maxCoeff();
    EXPECT_GE(sp.max_velocity()(k), sv - 1e-12);
    EXPECT_LE(sp.max_velocity()(k), sv + 1e-5);
    const double sa = a.col(k).cwiseAbs().maxCoeff();
    EXPECT_GE(sp.max_acceleration()(k), sa - 1e-12);
    // q'' is linear between knots, so the sampled max misses at most jerk * spacing.
    EXPECT_LE(sp.max_acceleration()(k), sa + sp.max_jerk()(k) * (ts(1) - ts(0)) + 1e-12);
    EXPECT_NEAR(sp.max_jerk()(k), j.col(k).cwiseAbs().maxCoeff(), 1e-12);
  }
  // The no-allocation form writes the same values.
  MatrixXd out(ts.size(), n);
  sp.evaluate(ts, 1, out);
  EXPECT_EQ((out - v).cwiseAbs().maxCoeff(), 0.0);
}

TEST(CubicSpline, FromCoefficientsRoundTrip) {
  std::mt19937_64 rng(8);
  const VectorXd t = random_knots(rng, 5);
  const CubicSpline sp(t, random_matrix(rng, 5, 2));
  const CubicSpline sq = CubicSpline::from_coefficients(t, sp.coefficients(), 2);
  const VectorXd te = VectorXd::LinSpaced(50, t(0) - 0.1, t(4) + 0.1);
  EXPECT_EQ((sp.evaluate(te, 2) - sq.evaluate(te, 2)).cwiseAbs().maxCoeff(), 0.0);
  expect_invalid([&] { CubicSpline::from_coefficients(t, sp.coefficients(), 3); }, "coefficients");
  expect_invalid([&] { CubicSpline::from_coefficients(t, sp.coefficients(), 0); }, "n_joints");
}

TEST(CubicSpline, InvalidInput) {
  VectorXd t(3);
  t << 0.0, 1.0, 2.0;
  MatrixXd Q = MatrixXd::Ones(3, 2);
  expect_invalid([&] { CubicSpline(VectorXd::Zero(1), MatrixXd::Ones(1, 2)); }, "t_nodes");
  VectorXd tb(3);
  tb << 0.0, 1.0, 1.0;
  expect_invalid([&] { CubicSpline(tb, Q); }, "t_nodes");
  tb << 0.0, NAN, 2.0;
  expect_invalid([&] { CubicSpline(tb, Q); }, "t_nodes");
  expect_invalid([&] { CubicSpline(t, MatrixXd::Ones(4, 2)); }, "Q_nodes");
  MatrixXd Qn = Q;
  Qn(1, 1) = NAN;
  expect_invalid([&] { CubicSpline(t, Qn); }, "Q_nodes");
  expect_invalid([&] { CubicSpline(t, Q, VectorXd::Zero(3)); }, "v_start");
  expect_invalid([&] { CubicSpline(t, Q, VectorXd(), VectorXd::Constant(2, NAN)); }, "v_end");
  const CubicSpline sp(t, Q);
  expect_invalid([&] { sp.evaluate(0.5, -1); }, "derivative");
  expect_invalid([&] { sp.evaluate(0.5, 4); }, "derivative");
  MatrixXd wrong(2, 2);
  expect_invalid([&] { sp.evaluate(VectorXd::Zero(3), 0, wrong); }, "out");
}

// ---------------------------------------------------------------------------
// Time-optimal durations
// ---------------------------------------------------------------------------

namespace {

// Feasibility by dense sampling (independent of the exact-extreme code) and
// tightness of the best limit.
void check_feasible_and_tight(const TimeOptimalResult& r, const VectorXd& vm, const VectorXd& am,
                              const VectorXd& jm) {
  const int n = r.spline.n_joints();
  for (int j = 0; j < n; ++j) {
    EXPECT_LE(r.max_velocity(j), vm(j) * (1 + 1e-9));
    EXPECT_LE(r.max_acceleration(j), am(j) * (1 + 1e-9));
    EXPECT_LE(r.max_jerk(j), jm(j) * (1 + 1e-9));
  }
  const VectorXd ts = VectorXd::LinSpaced(20001, r.knots(0), r.knots(r.knots.size() - 1));
  const MatrixXd v = r.spline.evaluate(ts, 1), a = r.spline.evaluate(ts, 2);
  for (int j = 0; j < n; ++j) {
    EXPECT_LE(v.col(j).cwiseAbs().maxCoeff(), vm(j) * (1 + 1e-9));
    EXPECT_LE(a.col(j).cwiseAbs().maxCoeff(), am(j) * (1 + 1e-9));
  }
  const double tight = std::max({r.max_velocity.cwiseQuotient(vm).maxCoeff(),
                                 r.max_acceleration.cwiseQuotient(am).maxCoeff(),
                                 r.max_jerk.cwiseQuotient(jm).maxCoeff()});
  EXPECT_GE(tight, 1.0 - 1e-6);
  EXPECT_NEAR(r.total_time, r.durations.sum(), 1e-12);
  EXPECT_NEAR(r.knots(r.knots.size() - 1), r.total_time, 1e-12);
}

// Uniform knots, scaled by the closed-form factor (zero end velocities):
// the simple feasible baseline.
double uniform_baseline(const MatrixXd& Q, const VectorXd& vm, const VectorXd& am,
                        const VectorXd& jm) {
  const int N = Q.rows();
  const CubicSpline sp(VectorXd::LinSpaced(N, 0.0, N - 1.0), Q);
  const double rv = sp.max_velocity().cwiseQuotient(vm).maxCoeff();
  const double ra = sp.max_acceleration().cwiseQuotient(am).maxCoeff();
  const double rj = sp.max_jerk().cwiseQuotient(jm).maxCoeff();
  return (N - 1) * std::max({rv, std::sqrt(ra), std::cbrt(rj)});
}

bool success(NloptStatus s) {
  return s == NloptStatus::success || s == NloptStatus::ftol_reached ||
         s == NloptStatus::xtol_reached || s == NloptStatus::stopval_reached;
}

}  // namespace

// One rest-to-rest segment of travel D: max v = 1.5 D/h, max a = 6 D/h^2,
// jerk 12 D/h^3, so h* = max(1.5 D/v, sqrt(6 D/a), cbrt(12 D/j)).
TEST(TimeOptimal, SingleSegmentClosedForm) {
  MatrixXd Q(2, 1);
  Q << 0.0, 2.0;
  for (auto lim : {std::array<double, 3>{1.0, 100.0, 1000.0}, std::array<double, 3>{10.0, 1.0, 1000.0},
                   std::array<double, 3>{10.0, 100.0, 0.5}}) {
    const VectorXd vm = VectorXd::Constant(1, lim[0]), am = VectorXd::Constant(1, lim[1]),
                   jm = VectorXd::Constant(1, lim[2]);
    const TimeOptimalResult r = time_optimal_spline(Q, vm, am, jm);
    const double h = std::max({1.5 * 2.0 / lim[0], std::sqrt(12.0 / lim[1]), std::cbrt(24.0 / lim[2])});
    EXPECT_NEAR(r.total_time, h, 1e-9 * h);
    check_feasible_and_tight(r, vm, am, jm);
  }
}

TEST(TimeOptimal, SeveralJointsPerJointLimits) {
  MatrixXd Q(7, 3);
  Q << 0.0, 0.0, 0.0,
       0.2, 1.0, -0.5,
       0.3, 1.8, -0.4,
       1.5, 2.0, 0.3,
       1.6, 1.0, 0.9,
       2.4, 0.2, 1.0,
       2.5, 0.0, 0.2;
  VectorXd vm(3), am(3), jm(3);
  vm << 1.0, 1.5, 0.8;
  am << 2.0, 3.0, 1.5;
  jm << 10.0, 12.0, 6.0;
  const TimeOptimalResult r = time_optimal_spline(Q, vm, am, jm);
  EXPECT_TRUE(success(r.status)) << to_string(r.status);
  check_feasible_and_tight(r, vm, am, jm);
  ASSERT_EQ(r.durations.size(), 6);
  EXPECT_TRUE((r.durations.array() > 0).all());
  EXPECT_LT((r.spline.evaluate(r.knots, 0) - Q).cwiseAbs().maxCoeff(), 1e-12);
  const double base = uniform_baseline(Q, vm, am, jm);
  EXPECT_LE(r.total_time, base * (1 + 1e-12));
  EXPECT_LT(r.total_time, 0.95 * base);  // uneven nodes: optimising the durations pays
  EXPECT_LE(r.total_time, r.initial_time * (1 + 1e-12));
}

TEST(TimeOptimal, ScalarLimitsAndEndVelocities) {
  MatrixXd Q(5, 2);
  Q << 0.0, 1.0,
       0.5, 0.8,
       1.5, 0.2,
       1.8, -0.6,
       2.0, -1.0;
  const VectorXd vm = VectorXd::Constant(1, 1.2), am = VectorXd::Constant(1, 2.5),
                 jm = VectorXd::Constant(1, 8.0);
  VectorXd vs(2), ve(2);
  vs << 0.3, -0.2;
  ve << 0.5, -0.4;
  const TimeOptimalResult r = time_optimal_spline(Q, vm, am, jm, vs, ve);
  check_feasible_and_tight(r, VectorXd::Constant(2, 1.2), VectorXd::Constant(2, 2.5),
                           VectorXd::Constant(2, 8.0));
  EXPECT_LT((r.spline.evaluate(0.0, 1) - vs).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.spline.evaluate(r.total_time, 1) - ve).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE(r.total_time, r.initial_time * (1 + 1e-12));
}

TEST(TimeOptimal, ConstraintJacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(17);
  const int N = 6, n = 2;
  const MatrixXd Q = random_matrix(rng, N, n);
  VectorXd h(N - 1);
  h << 0.7, 1.1, 0.5, 0.9, 1.3;
  VectorXd vs(2), ve(2), vm(2), am(2), jm(2);
  vs << 0.2, -0.1;
  ve << 0.0, 0.3;
  vm << 1.0, 2.0;
  am << 3.0, 4.0;
  jm << 5.0, 6.0;
  VectorXd g, gp, gm;
  MatrixXd J;
  detail::time_optimal_constraints(Q, h, vs, ve, vm, am, jm, g, &J);
  ASSERT_EQ(g.size(), n * (6 * N - 4));
  for (int k = 0; k < N - 1; ++k) {
    const double eps = 1e-6 * h(k);
    VectorXd hp = h, hm = h;
    hp(k) += eps;
    hm(k) -= eps;
    detail::time_optimal_constraints(Q, hp, vs, ve, vm, am, jm, gp, nullptr);
    detail::time_optimal_constraints(Q, hm, vs, ve, vm, am, jm, gm, nullptr);
    const VectorXd fd = (gp - gm) / (2 * eps);
    for (int r = 0; r < g.size(); ++r)
      EXPECT_NEAR(J(r, k), fd(r), 1e-6 * (1 + std::abs(fd(r)))) << "row " << r << " col " << k;
  }
}

TEST(TimeOptimal, InvalidInput) {
  MatrixXd Q(3, 2);
  Q << 0, 0, 1, 1, 2, 0;
  const VectorXd one = VectorXd::Ones(1);
  expect_invalid([&] { time_optimal_spline(MatrixXd::Ones(1, 2), one, one, one); }, "Q_nodes");
  MatrixXd Qn = Q;
  Qn(2, 0) = NAN;
  expect_invalid([&] { time_optimal_spline(Qn, one, one, one); }, "Q_nodes");
  expect_invalid([&] { time_optimal_spline(MatrixXd::Ones(3, 2), one, one, one); }, "Q_nodes");
  expect_invalid([&] { time_optimal_spline(Q, VectorXd::Zero(1), one, one); }, "v_max");
  expect_invalid([&] { time_optimal_spline(Q, VectorXd::Ones(3), one, one); }, "v_max");
  expect_invalid([&] { time_optimal_spline(Q, one, -one, one); }, "a_max");
  expect_invalid([&] { time_optimal_spline(Q, one, one, VectorXd::Constant(1, NAN)); }, "j_max");
  expect_invalid([&] { time_optimal_spline(Q, one, one, one, VectorXd::Constant(2, 1.5)); }, "v_start");
  expect_invalid([&] { time_optimal_spline(Q, one, one, one, VectorXd(), VectorXd::Ones(3)); }, "v_end");
}
