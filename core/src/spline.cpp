// Two-cubic trajectory, minimum node spacing and the N-node clamped cubic
// spline (docs/models/p001.md). The time-optimal durations live in
// spline_time_optimal.cpp.
#include "motionlab/spline.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

namespace motionlab {

namespace {

void require_derivative(int k) {
  if (k < 0 || k > 3) invalid("derivative", "must be 0, 1, 2 or 3 (got " + fmt(k) + ")");
}

// d^k/dx^k of c0 + c1 x + c2 x^2 + c3 x^3 by Horner.
inline double poly3(double c0, double c1, double c2, double c3, double x, int k) {
  switch (k) {
    case 0: return c0 + x * (c1 + x * (c2 + x * c3));
    case 1: return c1 + x * (2.0 * c2 + x * (3.0 * c3));
    case 2: return 2.0 * c2 + x * (6.0 * c3);
    default: return 6.0 * c3;
  }
}

// Largest |b0 + b1 x + b2 x^2| on [lo, hi]: both ends plus the vertex of the
// parabola when it lies inside.
double max_abs_quadratic(double b0, double b1, double b2, double lo, double hi) {
  auto f = [&](double x) { return std::abs(b0 + x * (b1 + x * b2)); };
  double m = std::max(f(lo), f(hi));
  if (b2 != 0.0) {
    const double xv = -b1 / (2.0 * b2);
    if (xv > lo && xv < hi) m = std::max(m, f(xv));
  }
  return m;
}

}  // namespace

// ---------------------------------------------------------------------------
// TwoCubic
// ---------------------------------------------------------------------------

double TwoCubic::operator()(double t, int derivative) const {
  require_derivative(derivative);
  require_finite(t, "t");
  const int k = t < t_nodes(1) ? 0 : 1;
  return poly3(coeffs(k, 0), coeffs(k, 1), coeffs(k, 2), coeffs(k, 3), t, derivative);
}

Eigen::VectorXd TwoCubic::evaluate(const Eigen::VectorXd& t, int derivative) const {
  require_derivative(derivative);
  require_finite(t, "t");
  Eigen::VectorXd out(t.size());
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    const int k = t(i) < t_nodes(1) ? 0 : 1;
    out(i) = poly3(coeffs(k, 0), coeffs(k, 1), coeffs(k, 2), coeffs(k, 3), t(i), derivative);
  }
  return out;
}

TwoCubic two_cubic(double p0, double v0, double p1, double p2, double v2, double ts, double t0) {
  require_finite(p0, "p0");
  require_finite(v0, "v0");
  require_finite(p1, "p1");
  require_finite(p2, "p2");
  require_finite(v2, "v2");
  require_positive(ts, "ts");
  require_finite(t0, "t0");
  const double t1 = t0 + ts, t2 = t0 + 2.0 * ts;
  if (!(t1 > t0 && t2 > t1)) invalid("ts", "too small relative to t0 to separate the nodes");

  // Rows of the monomial basis and its derivatives at time t.
  auto pos = [](double t) { return Eigen::RowVector4d(1.0, t, t * t, t * t * t); };
  auto vel = [](double t) { return Eigen::RowVector4d(0.0, 1.0, 2.0 * t, 3.0 * t * t); };
  auto acc = [](double t) { return Eigen::RowVector4d(0.0, 0.0, 2.0, 6.0 * t); };

  // Unknowns x = [a10 a11 a12 a13 a20 a21 a22 a23]; one row per condition.
  Eigen::Matrix<double, 8, 8> A = Eigen::Matrix<double, 8, 8>::Zero();
  Eigen::Matrix<double, 8, 1> b;
  A.block<1, 4>(0, 0) = pos(t0);   b(0) = p0;   // q1(t0)  = p0
  A.block<1, 4>(1, 0) = vel(t0);   b(1) = v0;   // q1'(t0) = v0
  A.block<1, 4>(2, 0) = pos(t1);   b(2) = p1;   // q1(t1)  = p1
  A.block<1, 4>(3, 4) = pos(t1);   b(3) = p1;   // q2(t1)  = p1
  A.block<1, 4>(4, 0) = vel(t1);   A.block<1, 4>(4, 4) = -vel(t1);  b(4) = 0.0;  // C1
  A.block<1, 4>(5, 0) = acc(t1);   A.block<1, 4>(5, 4) = -acc(t1);  b(5) = 0.0;  // C2
  A.block<1, 4>(6, 4) = pos(t2);   b(6) = p2;   // q2(t2)  = p2
  A.block<1, 4>(7, 4) = vel(t2);   b(7) = v2;   // q2'(t2) = v2

  // Monomials of absolute time are badly scaled when |t| is far from 1;
  // scaling column t^k by 1/s^k (s = largest |t|) keeps the LU accurate
  // without changing the method.
  const double s = std::max({1.0, std::abs(t0), std::abs(t2)});
  Eigen::Matrix<double, 8, 1> colscale;
  for (int k = 0; k < 4; ++k) colscale(k) = colscale(k + 4) = std::pow(s, -k);
  const Eigen::Matrix<double, 8, 8> As = A * colscale.asDiagonal();
  const Eigen::Matrix<double, 8, 1> x = colscale.asDiagonal() * As.fullPivLu().solve(b);

  TwoCubic c;
  c.t_nodes << t0, t1, t2;
  for (int k = 0; k < 4; ++k) {
    c.coeffs(0, k) = x(k);
    c.coeffs(1, k) = x(k + 4);
  }
  c.via_velocity = poly3(x(0), x(1), x(2), x(3), t1, 1);
  // q' on each piece is the quadratic a1 + 2 a2 t + 3 a3 t^2.
  for (int k = 0; k < 2; ++k) {
    c.max_velocity = std::max(c.max_velocity,
                              max_abs_quadratic(c.coeffs(k, 1), 2.0 * c.coeffs(k, 2),
                                                3.0 * c.coeffs(k, 3), c.t_nodes(k), c.t_nodes(k + 1)));
  }
  return c;
}

// ---------------------------------------------------------------------------
// Minimum node spacing
// ---------------------------------------------------------------------------
//
// Write t = t0 + ts*s (s in [0, 2]). By linearity the curve splits into
// P(s), the two cubics through the nodes with zero end slopes (ts = 1), plus
// ts*W(s), the two cubics through zeros with end slopes v0 and v2. Then
//     q'(t) = P'(s)/ts + W'(s) = u P'(s) + W'(s),  u = 1/ts.
// f(u) = max_s |u P'(s) + W'(s)| is a maximum of absolute values of affine
// functions of u, hence convex; its sublevel set {f <= v_max} is one
// interval of u, i.e. the feasible spacings are one interval [ts_min, ...).
// So there is a single crossing and bisection on u between a feasible and an
// infeasible point cannot miss it. Newton or secant steps are unsafe
// because f has kinks wherever the location of the maximum jumps.
double min_node_spacing(double p0, double v0, double p1, double p2, double v2, double v_max) {
  require_finite(p0, "p0");
  require_finite(v0, "v0");
  require_finite(p1, "p1");
  require_finite(p2, "p2");
  require_finite(v2, "v2");
  require_positive(v_max, "v_max");
  if (std::abs(v0) > v_max) invalid("v0", "|v0| exceeds v_max, so no spacing can satisfy it");
  if (std::abs(v2) > v_max) invalid("v2", "|v2| exceeds v_max, so no spacing can satisfy it");

  const TwoCubic P = two_cubic(p0, 0.0, p1, p2, 0.0, 1.0, 0.0);
  const double MP = P.max_velocity;  // max |P'(s)|
  if (v0 == 0.0 && v2 == 0.0) {
    // Exact 1/ts scaling: max|q'|(ts) = MP/ts.
    return MP / v_max;
  }
  const TwoCubic W = two_cubic(0.0, v0, 0.0, 0.0, v2, 1.0, 0.0);

  auto f = [&](double u) {
    double m = 0.0;
    for (int k = 0; k < 2; ++k) {
      const double b0 = u * P.coeffs(k, 1) + W.coeffs(k, 1);
      const double b1 = 2.0 * (u * P.coeffs(k, 2) + W.coeffs(k, 2));
      const double b2 = 3.0 * (u * P.coeffs(k, 3) + W.coeffs(k, 3));
      m = std::max(m, max_abs_quadratic(b0, b1, b2, double(k), double(k + 1)));
    }
    return m;
  };

  const double MW = W.max_velocity;
  if (MP == 0.0) {
    // p0 = p1 = p2: the curve is ts*W(s), its velocity W'(s) does not depend on ts.
    if (MW <= v_max) return 0.0;
    invalid("v_max", "the end velocities overshoot v_max for every spacing");
  }
  // f(u) >= u*MP - MW, so every u beyond this bound is infeasible.
  double hi = 2.0 * (v_max + MW) / MP + 1.0;
  double lo = 0.0;
  if (f(0.0) > v_max) {
    // Convex f: golden-section search for its minimum, a feasible point if any exists.
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = 0.0, b = hi;
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = f(x1), f2 = f(x2);
    for (int it = 0; it < 200 && f1 > v_max && f2 > v_max && (b - a) > 1e-15 * b; ++it) {
      if (f1 < f2) {
        b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = f(x1);
      } else {
        a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = f(x2);
      }
    }
    if (f1 <= v_max) lo = x1;
    else if (f2 <= v_max) lo = x2;
    else invalid("v_max", "the end velocities overshoot v_max for every spacing");
  }
  // Bisection: f(lo) <= v_max < f(hi).
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (f(mid) <= v_max) lo = mid; else hi = mid;
  }
  return 1.0 / lo;  // feasible side of the bracket
}

// ---------------------------------------------------------------------------
// CubicSpline
// ---------------------------------------------------------------------------

namespace {

void validate_knots(const Eigen::VectorXd& t, const char* name) {
  if (t.size() < 2) invalid(name, "need at least 2 nodes (got " + fmt(t.size()) + ")");
  require_finite(t, name);
  for (Eigen::Index i = 0; i + 1 < t.size(); ++i)
    if (!(t(i + 1) > t(i))) invalid(name, "must be strictly increasing (entry " + fmt(i + 1) + ")");
}

}  // namespace

CubicSpline::CubicSpline(const Eigen::VectorXd& t_nodes, const Eigen::MatrixXd& Q_nodes,
                         const Eigen::VectorXd& v_start, const Eigen::VectorXd& v_end) {
  validate_knots(t_nodes, "t_nodes");
  const Eigen::Index N = t_nodes.size();
  if (Q_nodes.rows() != N)
    invalid("Q_nodes", "expected " + fmt(N) + " rows (one per node), got " +
                           fmt(Q_nodes.rows()));
  if (Q_nodes.cols() < 1) invalid("Q_nodes", "must have at least one column (joint)");
  require_finite(Q_nodes, "Q_nodes");
  const Eigen::Index n = Q_nodes.cols();
  if (v_start.size() != 0) { require_size(v_start, n, "v_start"); require_finite(v_start, "v_start"); }
  if (v_end.size() != 0) { require_size(v_end, n, "v_end"); require_finite(v_end, "v_end"); }

  t_ = t_nodes;
  n_ = static_cast<int>(n);
  const Eigen::Index S = N - 1;
  const Eigen::VectorXd h = t_.tail(S) - t_.head(S);

  // Knot velocities V (N x n); ends clamped.
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(N, n);
  if (v_start.size()) V.row(0) = v_start.transpose();
  if (v_end.size()) V.row(N - 1) = v_end.transpose();

  // C2 at interior knot i (slope form):
  //   h_i v_{i-1} + 2(h_{i-1}+h_i) v_i + h_{i-1} v_{i+1} = 3(h_i d_{i-1} + h_{i-1} d_i),
  // d_i = (p_{i+1}-p_i)/h_i. Strictly diagonally dominant, so the Thomas
  // algorithm needs no pivoting; the matrix is shared by all joints.
  const Eigen::Index m = N - 2;
  if (m > 0) {
    Eigen::VectorXd cp(m);         // modified super-diagonal
    Eigen::MatrixXd rhs(m, n);
    for (Eigen::Index r = 0; r < m; ++r) {
      const Eigen::Index i = r + 1;
      for (Eigen::Index j = 0; j < n; ++j) {
        const double dl = (Q_nodes(i, j) - Q_nodes(i - 1, j)) / h(i - 1);
        const double dr = (Q_nodes(i + 1, j) - Q_nodes(i, j)) / h(i);
        rhs(r, j) = 3.0 * (h(i) * dl + h(i - 1) * dr);
      }
    }
    rhs.row(0) -= h(1) * V.row(0);
    rhs.row(m - 1) -= h(N - 3) * V.row(N - 1);
    // Forward sweep.
    for (Eigen::Index r = 0; r < m; ++r) {
      const Eigen::Index i = r + 1;
      const double sub = h(i), diag = 2.0 * (h(i - 1) + h(i)), sup = h(i - 1);
      const double denom = r == 0 ? diag : diag - sub * cp(r - 1);
      cp(r) = sup / denom;
      if (r == 0) rhs.row(r) /= denom;
      else rhs.row(r) = (rhs.row(r) - sub * rhs.row(r - 1)) / denom;
    }
    // Back substitution.
    for (Eigen::Index r = m - 2; r >= 0; --r) rhs.row(r) -= cp(r) * rhs.row(r + 1);
    V.middleRows(1, m) = rhs;
  }

  // Hermite form of each piece in local time tau = t - t_i.
  c_.resize(4, S * n);
  for (Eigen::Index i = 0; i < S; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const double d = (Q_nodes(i + 1, j) - Q_nodes(i, j)) / h(i);
      const double a = V(i, j), b = V(i + 1, j);
      auto col = c_.col(i * n + j);
      col(0) = Q_nodes(i, j);
      col(1) = a;
      col(2) = (3.0 * d - 2.0 * a - b) / h(i);
      col(3) = (a + b - 2.0 * d) / (h(i) * h(i));
    }
  }
}

CubicSpline CubicSpline::from_coefficients(const Eigen::VectorXd& t_nodes,
                                           const Eigen::MatrixXd& local_coeffs, int n_joints) {
  validate_knots(t_nodes, "t_nodes");
  if (n_joints < 1) invalid("n_joints", "must be at least 1");
  require_shape(local_coeffs, 4, (t_nodes.size() - 1) * n_joints, "coefficients");
  require_finite(local_coeffs, "coefficients");
  CubicSpline s;
  s.t_ = t_nodes;
  s.c_ = local_coeffs;
  s.n_ = n_joints;
  return s;
}

int CubicSpline::segment(double t) const {
  const Eigen::Index N = t_.size();
  if (N < 2) return 0;
  // First knot greater than t, minus one: right-continuous at interior knots.
  const double* it = std::upper_bound(t_.data(), t_.data() + N, t);
  Eigen::Index k = (it - t_.data()) - 1;
  return static_cast<int>(std::clamp<Eigen::Index>(k, 0, N - 2));
}

void CubicSpline::evaluate(const Eigen::Ref<const Eigen::VectorXd>& t, int derivative,
                           Eigen::Ref<Eigen::MatrixXd> out) const {
  require_derivative(derivative);
  require_finite(t, "t");
  if (t_.size() < 2) invalid("spline", "is empty");
  if (out.rows() != t.size() || out.cols() != n_)
    invalid("out", "expected shape (" + fmt(t.size()) + ", " + fmt(n_) + ")");
  const Eigen::Index S = t_.size() - 1;
  int k = 0;
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    // Sorted times (the usual case for plots) mostly stay in the previous
    // segment or move to the next one: check those before a binary search.
    const double ti = t(i);
    const bool in_k = (k == 0 || ti >= t_(k)) && (k == S - 1 || ti < t_(k + 1));
    if (!in_k) {
      const bool in_next = k + 1 < S && ti >= t_(k + 1) && (k + 1 == S - 1 || ti < t_(k + 2));
      k = in_next ? k + 1 : segment(ti);
    }
    const double tau = t(i) - t_(k);
    const double* c = c_.data() + 4 * static_cast<Eigen::Index>(k) * n_;
    for (int j = 0; j < n_; ++j, c += 4) out(i, j) = poly3(c[0], c[1], c[2], c[3], tau, derivative);
  }
}

Eigen::MatrixXd CubicSpline::evaluate(const Eigen::VectorXd& t, int derivative) const {
  require_derivative(derivative);
  Eigen::MatrixXd out(t.size(), n_);
  evaluate(t, derivative, out);
  return out;
}

Eigen::VectorXd CubicSpline::evaluate(double t, int derivative) const {
  Eigen::VectorXd tt(1);
  tt(0) = t;
  Eigen::MatrixXd out(1, n_);
  evaluate(tt, derivative, out);
  return out.row(0).transpose();
}

Eigen::VectorXd CubicSpline::max_velocity() const {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(n_);
  for (int i = 0; i < n_segments(); ++i) {
    const double h = t_(i + 1) - t_(i);
    for (int j = 0; j < n_; ++j) {
      const auto c = c_.col(i * n_ + j);
      m(j) = std::max(m(j), max_abs_quadratic(c(1), 2.0 * c(2), 3.0 * c(3), 0.0, h));
    }
  }
  return m;
}

Eigen::VectorXd CubicSpline::max_acceleration() const {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(n_);
  for (int i = 0; i < n_segments(); ++i) {
    const double h = t_(i + 1) - t_(i);
    for (int j = 0; j < n_; ++j) {
      const auto c = c_.col(i * n_ + j);
      m(j) = std::max({m(j), std::abs(2.0 * c(2)), std::abs(2.0 * c(2) + 6.0 * c(3) * h)});
    }
  }
  return m;
}

Eigen::VectorXd CubicSpline::max_jerk() const {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(n_);
  for (int i = 0; i < n_segments(); ++i)
    for (int j = 0; j < n_; ++j) m(j) = std::max(m(j), std::abs(6.0 * c_(3, i * n_ + j)));
  return m;
}

}  // namespace motionlab
