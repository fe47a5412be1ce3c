#include "motionlab/ik.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace motionlab {

const char* to_string(IKStatus s) {
  switch (s) {
    case IKStatus::converged: return "converged";
    case IKStatus::max_iterations: return "max_iterations";
    case IKStatus::unreachable: return "unreachable";
    case IKStatus::singular: return "singular";
    case IKStatus::joint_limit: return "joint_limit";
  }
  return "unknown";
}

const OptionTable<IKOptions>& ik_option_table() {
  using O = IKOptions;
  // The upper bound keeps the count inside an int.
  static const OptionTable<O> t =
      OptionTable<O>("ik_jacobian")
          .add("tol", &O::tol, "stop when |target - fk(q)| <= tol", positive())
          .add("max_iterations", &O::max_iter, "update steps attempted", within(1, 1000000000))
          .add("damping", &O::damping, "fixed damping lambda of every step (0: pseudo-inverse)", non_negative(),
               "adaptive")
          .add("reshape_singular_start", &O::reshape_singular_start,
               "bend a singular start into the uniform curl first (adaptive damping, no limits)");
  return t;
}

void validate(const IKOptions& o) { ik_option_table().validate(o); }

namespace {

// True when some joint sits on a limit that the descent direction J^T e
// pushes outward (the joints the solver's step leaves out).
bool pushed_past_limit(const Jacobian& J, const Vec2& e, const VecX& q, const VecX& lo, const VecX& hi) {
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double g = J(0, i) * e[0] + J(1, i) * e[1];
    if ((q[i] >= hi[i] && g > 0.0) || (q[i] <= lo[i] && g < 0.0)) return true;
  }
  return false;
}

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = std::numeric_limits<double>::epsilon();
// sigma_min^2 / sigma_max^2 below this: J is treated as rank 1 (the small
// direction is dropped from the undamped pseudo-inverse, and a stall there
// is reported as "singular").
constexpr double kRankRatio = 1e-12;
// Trust region in joint space (radians, Euclidean norm of the step).
constexpr double kRadius0 = 0.5, kRadiusMax = 2.0, kRadiusMin = 1e-12;

// J J^T = [a b; b c] over the free joints, its eigen-decomposition and the
// projections c_k = v_k . e. Everything the 2x2 damped solve needs.
struct Normal2 {
  double s1 = 0, s2 = 0;  // eigenvalues, s1 >= s2 >= 0
  Vec2 v1, v2;            // orthonormal eigenvectors
  double c1 = 0, c2 = 0;  // e in the eigenbasis
  bool rank_deficient = false;
};

inline Normal2 normal_matrix(const double* J, const double* free_mask, Eigen::Index n, const Vec2& e) {
  double a = 0.0, b = 0.0, c = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double f = free_mask ? free_mask[i] : 1.0;
    const double jx = f * J[2 * i], jy = f * J[2 * i + 1];
    a += jx * jx;
    b += jx * jy;
    c += jy * jy;
  }
  Normal2 r;
  const double mean = 0.5 * (a + c), half = 0.5 * (a - c);
  const double disc = std::sqrt(half * half + b * b);
  r.s1 = mean + disc;
  // det / s1 keeps the small eigenvalue accurate (no cancellation).
  r.s2 = r.s1 > 0.0 ? std::max(0.0, (a * c - b * b) / r.s1) : 0.0;
  if (disc == 0.0) {
    r.v1 = Vec2(1.0, 0.0);
  } else if (half >= 0.0) {
    r.v1 = Vec2(half + disc, b).normalized();  // stable branch of (A - s2 I)
  } else {
    r.v1 = Vec2(b, disc - half).normalized();
  }
  r.v2 = Vec2(-r.v1[1], r.v1[0]);
  r.c1 = r.v1.dot(e);
  r.c2 = r.v2.dot(e);
  r.rank_deficient = r.s2 <= kRankRatio * r.s1;
  return r;
}

// Weights 1/(s_k + mu) of the damped pseudo-inverse (J J^T + mu I)^+, with
// the negligible direction truncated so mu = 0 is the Moore-Penrose step.
inline void inverse_weights(const Normal2& d, double mu, double& g1, double& g2) {
  const double d1 = d.s1 + mu, d2 = d.s2 + mu;
  g1 = d1 > 0.0 ? 1.0 / d1 : 0.0;
  g2 = (d2 > kRankRatio * d.s1 && d2 > 0.0) ? 1.0 / d2 : 0.0;
}

// |dq|^2 for damping mu: J^T v1 and J^T v2 are orthogonal with norms
// sqrt(s1), sqrt(s2), so no n-vector is needed.
inline double step_norm2(const Normal2& d, double mu) {
  double g1, g2;
  inverse_weights(d, mu, g1, g2);
  return d.s1 * d.c1 * d.c1 * g1 * g1 + d.s2 * d.c2 * d.c2 * g2 * g2;
}

// Smallest mu >= 0 whose step fits the radius (Levenberg-Marquardt as a
// trust-region method): Newton on 1/|dq(mu)| = 1/radius, which is close to
// linear in mu. Loose accuracy is enough for a trust region.
inline double damping_for_radius(const Normal2& d, double radius) {
  const double r2 = radius * radius;
  double phi = step_norm2(d, 0.0);
  if (phi <= r2) return 0.0;
  double mu = 0.0;
  for (int k = 0; k < 30 && phi > 1.21 * r2; ++k) {
    // d(phi)/d(mu) = -2 sum s_k c_k^2 / (s_k + mu)^3
    double g1, g2;
    inverse_weights(d, mu, g1, g2);
    const double dphi = -2.0 * (d.s1 * d.c1 * d.c1 * g1 * g1 * g1 + d.s2 * d.c2 * d.c2 * g2 * g2 * g2);
    if (!(dphi < 0.0)) break;
    const double sq = std::sqrt(phi);
    // psi(mu) = 1/sqrt(phi) - 1/radius, psi' = -phi'/(2 phi^1.5)
    const double psi = 1.0 / sq - 1.0 / radius;
    const double dpsi = -dphi / (2.0 * phi * sq);
    mu = std::max(mu - psi / dpsi, 0.0);
    phi = step_norm2(d, mu);
  }
  return mu;
}

// A start is singular for the reshape when sigma_min^2 <= this * sigma_max^2.
constexpr double kSingularStart = 1e-6;

inline double wrap_pi(double a) { return std::remainder(a, 2.0 * 3.14159265358979323846); }

// The uniform curl q = (theta, delta, ..., delta) of the chain whose end
// effector lies at distance `dist` from the base: in the first link's frame
// the end effector is S(delta) = sum_k L_k exp(i k delta), so delta solves
// |S(delta)|^2 = dist^2 (safeguarded Newton, |S| falls from the reach at
// delta = 0) and theta turns arg S onto the target's bearing. Of +-delta
// (mirror images) the curl nearer q0 is written into q, each joint within
// pi of q0's.
void curl_start(const PlanarArm& arm, const Vec2& target, const VecX& q0, VecX& q) {
  const Eigen::Index n = arm.n();
  const VecX& L = arm.lengths();
  const double d2 = (target - arm.base()).squaredNorm();
  // f(delta) = |S|^2 and f'(delta) = 2 Re(conj(S) S'), S' = i sum k L_k z^k.
  double Sr = 0.0, Si = 0.0;
  auto eval = [&](double delta, double& f, double& df) {
    const double c = std::cos(delta), s = std::sin(delta);
    double zr = 1.0, zi = 0.0, Dr = 0.0, Di = 0.0;
    Sr = Si = 0.0;
    for (Eigen::Index k = 0; k < n; ++k) {
      Sr += L[k] * zr;
      Si += L[k] * zi;
      Dr -= static_cast<double>(k) * L[k] * zi;
      Di += static_cast<double>(k) * L[k] * zr;
      const double t = zr * c - zi * s;
      zi = zr * s + zi * c;
      zr = t;
    }
    f = Sr * Sr + Si * Si;
    df = 2.0 * (Sr * Dr + Si * Di);
  };
  const double pi = 3.14159265358979323846;
  double f, df;
  // Bracket [lo, hi] with f(lo) >= d2 >= f(hi); for equal links the first
  // zero of |S| is at 2 pi / n.
  double lo = 0.0, hi = 2.0 * pi / static_cast<double>(n);
  eval(hi, f, df);
  // A target nearer the base than every curl: keep the tightest curl short
  // of pi (at delta = pi the chain is folded flat, singular again).
  double delta = hi, f_best = hi < pi ? f : kInf;
  while (f > d2 && hi < pi) {
    hi = std::min(pi, 1.5 * hi);
    eval(hi, f, df);
    if (hi < pi && f < f_best) {
      f_best = f;
      delta = hi;
    }
  }
  if (f <= d2) {
    // Start from the small-angle form f ~ R^2 - V delta^2, V = sum_jk L_j L_k (j-k)^2 / 2.
    double R = L.sum(), V = 0.0;
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index k = 0; k < j; ++k) V += L[j] * L[k] * static_cast<double>((j - k) * (j - k));
    delta = V > 0.0 ? std::sqrt(std::max(0.0, R * R - d2) / V) : 0.5 * hi;
    if (!(delta > lo && delta < hi)) delta = 0.5 * (lo + hi);
    for (int it = 0; it < 40; ++it) {
      eval(delta, f, df);
      const double g = f - d2;
      if (std::abs(g) <= 1e-14 * (d2 + R * R)) break;
      if (g > 0.0) lo = delta; else hi = delta;
      double next = df != 0.0 ? delta - g / df : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (hi - lo <= 1e-15 * hi) break;
      delta = next;
    }
  }
  eval(delta, f, df);
  const double argS = std::atan2(Si, Sr);
  const Vec2 rel = target - arm.base();
  const double bearing = std::atan2(rel[1], rel[0]) - arm.base_angle();
  double best = kInf;
  for (int sign = 1; sign >= -1; sign -= 2) {
    // S(-delta) = conj S(delta): the mirror image has arg -argS.
    const double theta = bearing - sign * argS;
    double dist = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double qi = i == 0 ? theta : sign * delta;
      const double w = wrap_pi(qi - q0[i]);
      dist += w * w;
    }
    if (dist < best) {
      best = dist;
      for (Eigen::Index i = 0; i < n; ++i) q[i] = q0[i] + wrap_pi((i == 0 ? theta : sign * delta) - q0[i]);
    }
  }
}

void validate(const PlanarArm& arm, const Vec2& target, const Eigen::Ref<const VecX>& q0,
              const IKOptions& o) {
  require_finite(target, "target");
  require_size(q0, arm.n(), "q0");
  require_finite(q0, "q0");
  validate(o);
  if (o.lower.size() != 0) {
    require_size(o.lower, arm.n(), "lower");
    if (o.lower.hasNaN()) invalid("lower", "must not contain NaN");
  }
  if (o.upper.size() != 0) {
    require_size(o.upper, arm.n(), "upper");
    if (o.upper.hasNaN()) invalid("upper", "must not contain NaN");
  }
  if (o.lower.size() != 0 && o.upper.size() != 0) {
    for (Eigen::Index i = 0; i < arm.n(); ++i)
      if (o.lower[i] > o.upper[i])
        invalid("lower", "lower[" + fmt(i) + "] exceeds upper[" + fmt(i) + "]");
  }
}

}  // namespace

void ik_jacobian(const PlanarArm& arm, const Vec2& target, const Eigen::Ref<const VecX>& q0,
                 const IKOptions& o, IKWorkspace& ws, IKResult& out) {
  validate(arm, target, q0, o);
  const Eigen::Index n = arm.n();
  const bool has_limits = o.lower.size() != 0 || o.upper.size() != 0;
  ws.lo.resize(n);
  ws.hi.resize(n);
  ws.free_mask.resize(n);
  if (o.lower.size() != 0) ws.lo = o.lower; else ws.lo.setConstant(-kInf);
  if (o.upper.size() != 0) ws.hi = o.upper; else ws.hi.setConstant(kInf);
  ws.q_trial.resize(n);
  ws.J.resize(2, n);
  ws.J_trial.resize(2, n);
  out.q.resize(n);

  // Reachability is a property of the target alone (annulus around the base).
  const double dist = (target - arm.base()).norm();
  const double margin = 1e-12 * (arm.reach() + arm.base().norm());
  const bool unreachable = dist > arm.reach() + margin || dist < arm.inner_reach() - margin;

  const bool adaptive = !o.damping.has_value();
  const double mu_fixed = adaptive ? 0.0 : *o.damping * *o.damping;
  double radius = kRadius0;

  out.q = q0;
  if (has_limits) out.q = out.q.cwiseMax(ws.lo).cwiseMin(ws.hi);
  Vec2 ee, ee_t;
  arm.jacobian_unchecked(out.q.data(), ws.J.data(), ee);
  Vec2 e = target - ee;
  double err = e.norm();

  // Singular start: see IKOptions::reshape_singular_start.
  if (adaptive && o.reshape_singular_start && !has_limits && !unreachable && err > o.tol && n >= 2) {
    const Normal2 d0 = normal_matrix(ws.J.data(), nullptr, n, e);
    if (d0.s2 <= kSingularStart * d0.s1) {
      curl_start(arm, target, out.q, ws.q_trial);
      arm.jacobian_unchecked(ws.q_trial.data(), ws.J_trial.data(), ee_t);
      const Vec2 e_t = target - ee_t;
      const double err_t = e_t.norm();
      // Kept if it lowers |e| and is not itself singular (or already solves).
      const Normal2 d1 = normal_matrix(ws.J_trial.data(), nullptr, n, e_t);
      if (err_t < err && (err_t <= o.tol || d1.s2 > kSingularStart * d1.s1)) {
        out.q.swap(ws.q_trial);
        ws.J.swap(ws.J_trial);
        e = e_t;
        err = err_t;
      }
    }
  }

  bool converged = false, stalled = false;
  int it = 0;
  for (;;) {
    if (!unreachable && err <= o.tol) {
      converged = true;
      break;
    }
    if (it >= o.max_iter) break;
    ++it;

    // Active set: a joint on a limit whose descent direction (J^T e)_i
    // points outward is frozen for this step, so the others take over.
    const double* mask = nullptr;
    if (has_limits) {
      for (Eigen::Index i = 0; i < n; ++i) {
        const double g = ws.J(0, i) * e[0] + ws.J(1, i) * e[1];
        const bool blocked = (out.q[i] >= ws.hi[i] && g > 0.0) || (out.q[i] <= ws.lo[i] && g < 0.0);
        ws.free_mask[i] = blocked ? 0.0 : 1.0;
      }
      mask = ws.free_mask.data();
    }
    const Normal2 d = normal_matrix(ws.J.data(), mask, n, e);
    const double mu = adaptive ? damping_for_radius(d, radius) : mu_fixed;
    double g1, g2;
    inverse_weights(d, mu, g1, g2);
    // Reduction of |e|^2 the linear model promises for this step.
    const double r1 = d.c1 * (g1 > 0.0 ? mu * g1 : 1.0), r2 = d.c2 * (g2 > 0.0 ? mu * g2 : 1.0);
    const double predicted = err * err - (r1 * r1 + r2 * r2);
    if (!(predicted > 4.0 * kEps * err * err)) {
      // J^T e = 0 (over the free joints): no damping gives a descent step.
      stalled = true;
      break;
    }
    // w = (J J^T + mu I)^+ e, dq = J^T w, written into the trial configuration.
    const Vec2 w = d.v1 * (d.c1 * g1) + d.v2 * (d.c2 * g2);
    double step2 = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double f = mask ? mask[i] : 1.0;
      const double dqi = f * (ws.J(0, i) * w[0] + ws.J(1, i) * w[1]);
      step2 += dqi * dqi;
      ws.q_trial[i] = out.q[i] + dqi;
    }
    if (has_limits) ws.q_trial = ws.q_trial.cwiseMax(ws.lo).cwiseMin(ws.hi);

    if (adaptive) {
      arm.jacobian_unchecked(ws.q_trial.data(), ws.J_trial.data(), ee_t);
      const Vec2 e_t = target - ee_t;
      const double err_t = e_t.norm();
      const double rho = (err * err - err_t * err_t) / predicted;
      const double step = std::sqrt(step2);
      if (rho < 0.25) {
        radius = 0.25 * step;
      } else if (rho > 0.75 && step >= 0.99 * radius) {
        radius = std::min(2.0 * radius, kRadiusMax);
      }
      if (err_t < err) {
        out.q.swap(ws.q_trial);
        ws.J.swap(ws.J_trial);
        e = e_t;
        err = err_t;
      } else if (radius < kRadiusMin) {
        stalled = true;
        break;
      }
    } else {
      const double moved = (ws.q_trial - out.q).cwiseAbs().maxCoeff();
      const double scale_q = 1.0 + out.q.cwiseAbs().maxCoeff();
      out.q.swap(ws.q_trial);
      arm.jacobian_unchecked(out.q.data(), ws.J.data(), ee);
      e = target - ee;
      err = e.norm();
      if (moved <= 4.0 * kEps * scale_q) {
        stalled = true;
        break;
      }
    }
  }

  out.iterations = it;
  out.error = err;
  if (converged) {
    out.status = IKStatus::converged;
  } else if (unreachable) {
    out.status = IKStatus::unreachable;
  } else if (stalled && has_limits && pushed_past_limit(ws.J, e, out.q, ws.lo, ws.hi)) {
    out.status = IKStatus::joint_limit;
  } else if (stalled && normal_matrix(ws.J.data(), nullptr, n, e).rank_deficient) {
    out.status = IKStatus::singular;
  } else {
    out.status = IKStatus::max_iterations;
  }
  out.limited = false;
  if (has_limits) {
    for (Eigen::Index i = 0; i < n; ++i)
      out.limited = out.limited || out.q[i] == ws.lo[i] || out.q[i] == ws.hi[i];
  }
}

IKResult ik_jacobian(const PlanarArm& arm, const Vec2& target, const Eigen::Ref<const VecX>& q0,
                     const IKOptions& options) {
  IKWorkspace ws;
  IKResult r;
  ik_jacobian(arm, target, q0, options, ws, r);
  return r;
}

// ---------------------------------------------------------------------------
// half-angle IK
// ---------------------------------------------------------------------------
namespace {

// atan2 without a libm call, accurate to about 2 ulp and branch-free, so
// the batch form (three inverse tangents per target) stays cheap. Reduction:
// t = min/max in [0, 1], c = nearest multiple of 1/8, then
// atan t = atan c + atan z with z = (t - c) / (1 + t c), |z| <= 1/16, where
// the odd Taylor series through z^15 is exact to ~1e-21. Exact at the values
// the boundary cases rely on: atan2(0, x>0) = 0, atan2(y>0, 0) = pi/2,
// atan2(0, x<0) = pi; atan2(0, 0) = 0 and the range is (-pi, pi].
struct AtanTable {
  double v[9];
  AtanTable() {
    for (int k = 0; k <= 8; ++k) v[k] = std::atan(k / 8.0);
  }
};
const AtanTable kAtanTable;

inline double atan2_fast(double y, double x) noexcept {
  constexpr double pi = 3.14159265358979323846, half_pi = 1.57079632679489661923;
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = std::max(ax, ay), lo = std::min(ax, ay);
  const double t = lo / (hi > 0.0 ? hi : 1.0);
  // NaN or inf inputs make t NaN: keep the table index in range (the
  // result is NaN anyway) instead of casting NaN to int, which is undefined.
  const double tk = t * 8.0 + 0.5;
  const int k = tk >= 0.0 && tk < 9.0 ? static_cast<int>(tk) : 0;
  const double c = k * 0.125;
  const double z = (t - c) / (1.0 + t * c);
  const double z2 = z * z;
  double p = 1.0 / 15.0;
  p = p * z2 - 1.0 / 13.0;
  p = p * z2 + 1.0 / 11.0;
  p = p * z2 - 1.0 / 9.0;
  p = p * z2 + 1.0 / 7.0;
  p = p * z2 - 1.0 / 5.0;
  p = p * z2 + 1.0 / 3.0;
  double r = kAtanTable.v[k] + (z - z * z2 * p);
  r = ay > ax ? half_pi - r : r;
  r = x < 0.0 ? pi - r : r;
  return y < 0.0 ? -r : r;
}

struct HalfAngleKernel {
  double sum2, diff2, k, margin, c0, s0, bx, by;

  HalfAngleKernel(double L1, double L2, const Vec2& base, double base_angle) {
    require_positive(L1, "L1");
    require_positive(L2, "L2");
    require_finite(base, "base");
    require_finite(base_angle, "base_angle");
    sum2 = (L1 + L2) * (L1 + L2);
    diff2 = (L1 - L2) * (L1 - L2);
    k = L1 * L1 - L2 * L2;
    margin = 16.0 * std::numeric_limits<double>::epsilon() * (sum2 + base.squaredNorm());
    // Squares of huge lengths or base coordinates overflow to inf, and the
    // angles would silently become NaN on "reachable" targets.
    if (!std::isfinite(sum2)) invalid("L1", "too large: (L1 + L2)^2 overflows");
    if (!std::isfinite(margin)) invalid("base", "too large: its squared norm overflows");
    c0 = std::cos(base_angle);
    s0 = std::sin(base_angle);
    bx = base[0];
    by = base[1];
  }

  // Returns reachability; writes (q1, q2) of both branches.
  bool operator()(double x, double y, double& q1u, double& q2u, double& q1d,
                  double& q2d) const noexcept {
    const double dx = x - bx, dy = y - by;
    const double r2 = dx * dx + dy * dy;
    double A = sum2 - r2, B = r2 - diff2;
    if (A < -margin || B < -margin) {
      q1u = q2u = q1d = q2d = std::numeric_limits<double>::quiet_NaN();
      return false;
    }
    // Within the margin of a circle the target is taken as on it: rounding
    // of r2 would otherwise show up as sqrt(eps) ~ 1e-8 in q2.
    if (A < margin) A = 0.0;
    if (B < margin) B = 0.0;
    const double u = std::sqrt(A), v = std::sqrt(B);
    // tan(q2/2) = u / v: exactly 0 on the outer and pi on the inner circle.
    const double q2 = 2.0 * atan2_fast(u, v);
    // Target in the base frame, as the complex number (tx, ty).
    const double tx = c0 * dx + s0 * dy, ty = c0 * dy - s0 * dx;
    // psi = atan2(L2 sin q2, L1 + L2 cos q2) is the angle of (k + r2, u v):
    // sin q2 = uv / (2 L1 L2), cos q2 = (B - A) / (4 L1 L2), scaled by 4 L1.
    const double px = k + r2, py = u * v;
    // q1 = phi -+ psi as the angle of t * conj(p) resp. t * p: already in
    // (-pi, pi], and 0 for a target at the base (t = 0).
    q1d = atan2_fast(ty * px - tx * py, tx * px + ty * py);
    q1u = atan2_fast(ty * px + tx * py, tx * px - ty * py);
    q2d = q2;
    q2u = 0.0 - q2;  // +0 rather than -0 on the outer circle
    return true;
  }
};

}  // namespace

HalfAngleIK ik_halfangle(double L1, double L2, const Vec2& target, const Vec2& base,
                         double base_angle) {
  const HalfAngleKernel ker(L1, L2, base, base_angle);
  require_finite(target, "target");
  HalfAngleIK r;
  r.reachable = ker(target[0], target[1], r.elbow_up[0], r.elbow_up[1], r.elbow_down[0],
                    r.elbow_down[1]);
  return r;
}

void ik_halfangle_batch(double L1, double L2, const Eigen::Ref<const MatX>& targets,
                        const Vec2& base, double base_angle, HalfAngleBatch& out) {
  const HalfAngleKernel ker(L1, L2, base, base_angle);
  require_shape(targets, -1, 2, "targets");
  require_finite(targets, "targets");
  const Eigen::Index m = targets.rows();
  out.elbow_up.resize(m, 2);
  out.elbow_down.resize(m, 2);
  out.reachable.resize(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    out.reachable[i] = ker(targets(i, 0), targets(i, 1), out.elbow_up(i, 0), out.elbow_up(i, 1),
                           out.elbow_down(i, 0), out.elbow_down(i, 1));
  }
}

void ik_halfangle_batch(double L1, double L2, const double* targets, Eigen::Index m,
                        const Vec2& base, double base_angle, double* elbow_up,
                        double* elbow_down, bool* reachable) {
  const HalfAngleKernel ker(L1, L2, base, base_angle);
  if (m < 0) invalid("targets", "negative number of rows (" + fmt(m) + ")");
  if (m > 0 && (targets == nullptr || elbow_up == nullptr || elbow_down == nullptr || reachable == nullptr))
    invalid("targets", "null buffer for " + fmt(m) + " rows");
  require_finite(Eigen::Map<const VecX>(targets, 2 * m), "targets");
  for (Eigen::Index i = 0; i < m; ++i) {
    const double x = targets[2 * i], y = targets[2 * i + 1];
    reachable[i] = ker(x, y, elbow_up[2 * i], elbow_up[2 * i + 1], elbow_down[2 * i],
                       elbow_down[2 * i + 1]);
  }
}

HalfAngleBatch ik_halfangle_batch(double L1, double L2, const Eigen::Ref<const MatX>& targets,
                                  const Vec2& base, double base_angle) {
  HalfAngleBatch out;
  ik_halfangle_batch(L1, L2, targets, base, base_angle, out);
  return out;
}

}  // namespace motionlab
