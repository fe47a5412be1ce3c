// Time-optimal segment durations of a clamped cubic spline (the idea of
// Lin, Chang and Luh, 1983): minimise sum h_i subject to |q'| <= v_max,
// |q''| <= a_max, |q'''| <= j_max for every joint.
//
// Method: NLopt's SLSQP (LD_SLSQP). The objective is linear and the problem
// has few variables (N-1) but many inequality constraints (6N-4 per joint)
// that are smooth almost everywhere, which is what SLSQP handles well: it
// converges in a few dozen iterations, where COBYLA would need hundreds of
// evaluations and MMA's conservative steps are slow near the tight limits.
// The constraint Jacobian is analytic: the knot velocities come from the
// tridiagonal C2 system A(h) v = r(h), so dv/dh_k = A^{-1}(dr/dh_k - dA/dh_k v),
// one extra tridiagonal solve per duration with the same factorisation.
//
// The final answer is always passed through a uniform rescaling so that it
// is feasible and touches at least one limit, whatever status NLopt reports.
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <new>
#include <stdexcept>
#include <vector>

#include "motionlab/spline.hpp"

namespace motionlab {

std::string to_string(NloptStatus s) {
  switch (s) {
    case NloptStatus::success: return "success";
    case NloptStatus::stopval_reached: return "stopval_reached";
    case NloptStatus::ftol_reached: return "ftol_reached";
    case NloptStatus::xtol_reached: return "xtol_reached";
    case NloptStatus::maxeval_reached: return "maxeval_reached";
    case NloptStatus::maxtime_reached: return "maxtime_reached";
    case NloptStatus::failure: return "failure";
    case NloptStatus::invalid_args: return "invalid_args";
    case NloptStatus::out_of_memory: return "out_of_memory";
    case NloptStatus::roundoff_limited: return "roundoff_limited";
    case NloptStatus::forced_stop: return "forced_stop";
  }
  return "failure";
}

const OptionTable<TimeOptimalOptions>& time_optimal_option_table() {
  using O = TimeOptimalOptions;
  static const OptionTable<O> t =
      OptionTable<O>("time_optimal_spline")
          .add("xtol_rel", &O::xtol_rel, "NLopt's relative tolerance on the durations", positive())
          .add("ftol_rel", &O::ftol_rel, "NLopt's relative tolerance on the total time", positive())
          .add("max_evaluations", &O::max_evaluations, "NLopt's evaluation budget", within(1, 1000000000));
  return t;
}

void validate(const TimeOptimalOptions& o) { time_optimal_option_table().validate(o); }

namespace {

NloptStatus from_nlopt(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return NloptStatus::success;
    case nlopt::STOPVAL_REACHED: return NloptStatus::stopval_reached;
    case nlopt::FTOL_REACHED: return NloptStatus::ftol_reached;
    case nlopt::XTOL_REACHED: return NloptStatus::xtol_reached;
    case nlopt::MAXEVAL_REACHED: return NloptStatus::maxeval_reached;
    case nlopt::MAXTIME_REACHED: return NloptStatus::maxtime_reached;
    case nlopt::INVALID_ARGS: return NloptStatus::invalid_args;
    case nlopt::OUT_OF_MEMORY: return NloptStatus::out_of_memory;
    case nlopt::ROUNDOFF_LIMITED: return NloptStatus::roundoff_limited;
    case nlopt::FORCED_STOP: return NloptStatus::forced_stop;
    default: return NloptStatus::failure;
  }
}

// Tridiagonal system of the interior knot velocities (rows i = 1..N-2):
//   h_i v_{i-1} + 2(h_{i-1}+h_i) v_i + h_{i-1} v_{i+1} = rhs_i.
// Factorised once per h and reused for every right-hand side.
struct Tridiagonal {
  Eigen::VectorXd sub, cp, den;
  void factor(const Eigen::VectorXd& h) {
    const Eigen::Index m = h.size() - 1;
    sub.resize(m); cp.resize(m); den.resize(m);
    for (Eigen::Index r = 0; r < m; ++r) {
      const double s = h(r + 1), d = 2.0 * (h(r) + h(r + 1)), u = h(r);
      sub(r) = s;
      den(r) = r == 0 ? d : d - s * cp(r - 1);
      cp(r) = u / den(r);
    }
  }
  void solve(Eigen::Ref<Eigen::MatrixXd> rhs) const {
    const Eigen::Index m = den.size();
    for (Eigen::Index r = 0; r < m; ++r) {
      if (r > 0) rhs.row(r) -= sub(r) * rhs.row(r - 1);
      rhs.row(r) /= den(r);
    }
    for (Eigen::Index r = m - 2; r >= 0; --r) rhs.row(r) -= cp(r) * rhs.row(r + 1);
  }
};

Eigen::VectorXd knots_from(const Eigen::VectorXd& h) {
  Eigen::VectorXd t(h.size() + 1);
  t(0) = 0.0;
  for (Eigen::Index i = 0; i < h.size(); ++i) t(i + 1) = t(i) + h(i);
  return t;
}

Eigen::VectorXd expand_limit(const Eigen::VectorXd& v, Eigen::Index n, const char* name) {
  if (v.size() != 1 && v.size() != n)
    invalid(name, "expected 1 or " + fmt(n) + " values (one per joint), got " +
                      fmt(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) require_positive(v(i), name);
  return v.size() == 1 ? Eigen::VectorXd::Constant(n, v(0)) : v;
}

}  // namespace

namespace detail {

void time_optimal_constraints(const Eigen::MatrixXd& Q, const Eigen::VectorXd& h,
                              const Eigen::VectorXd& vs, const Eigen::VectorXd& ve,
                              const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax,
                              const Eigen::VectorXd& jmax, Eigen::VectorXd& g,
                              Eigen::MatrixXd* jac) {
  const Eigen::Index N = Q.rows(), n = Q.cols(), S = N - 1, m = N - 2;
  if (N < 2) invalid("Q_nodes", "need at least 2 nodes");
  require_size(h, S, "h");
  for (Eigen::Index i = 0; i < S; ++i) require_positive(h(i), "h");
  const Eigen::Index B = 6 * N - 4;  // constraints per joint
  g.resize(n * B);
  if (jac) jac->setZero(n * B, S);

  // Knot velocities.
  Eigen::MatrixXd V(N, n);
  V.row(0) = vs.transpose();
  V.row(N - 1) = ve.transpose();
  Tridiagonal T;
  std::vector<Eigen::MatrixXd> dV;  // dV[k] = dV/dh_k, N x n
  if (m > 0) {
    T.factor(h);
    Eigen::MatrixXd rhs(m, n);
    for (Eigen::Index r = 0; r < m; ++r) {
      const Eigen::Index i = r + 1;
      for (Eigen::Index j = 0; j < n; ++j)
        rhs(r, j) = 3.0 * (h(i) * (Q(i, j) - Q(i - 1, j)) / h(i - 1) +
                           h(i - 1) * (Q(i + 1, j) - Q(i, j)) / h(i));
    }
    rhs.row(0) -= h(1) * V.row(0);
    rhs.row(m - 1) -= h(N - 3) * V.row(N - 1);
    T.solve(rhs);
    V.middleRows(1, m) = rhs;
  }
  if (jac) {
    dV.assign(S, Eigen::MatrixXd::Zero(N, n));
    if (m > 0) {
      Eigen::MatrixXd rhs(m, n);
      for (Eigen::Index k = 0; k < S; ++k) {
        rhs.setZero();
        for (Eigen::Index j = 0; j < n; ++j) {
          // Residual R_i = A v - r of row i depends on h_{i-1} and h_i only.
          const Eigen::Index i1 = k;  // h_k is "h_i" of row k
          if (i1 >= 1 && i1 <= N - 2) {
            const double Dl = Q(i1, j) - Q(i1 - 1, j), Dr = Q(i1 + 1, j) - Q(i1, j);
            const double dR = V(i1 - 1, j) + 2.0 * V(i1, j) -
                              3.0 * (Dl / h(i1 - 1) - h(i1 - 1) * Dr / (h(i1) * h(i1)));
            rhs(i1 - 1, j) -= dR;
          }
          const Eigen::Index i2 = k + 1;  // h_k is "h_{i-1}" of row k+1
          if (i2 >= 1 && i2 <= N - 2) {
            const double Dl = Q(i2, j) - Q(i2 - 1, j), Dr = Q(i2 + 1, j) - Q(i2, j);
            const double dR = 2.0 * V(i2, j) + V(i2 + 1, j) -
                              3.0 * (-h(i2) * Dl / (h(i2 - 1) * h(i2 - 1)) + Dr / h(i2));
            rhs(i2 - 1, j) -= dR;
          }
        }
        T.solve(rhs);
        dV[k].middleRows(1, m) = rhs;
      }
    }
  }

  // One constraint value with partials (d/da, d/db, d/dH) of segment i,
  // joint j, written to row `row` with sign and limit applied.
  auto put = [&](Eigen::Index row, double value, double xa, double xb, double xh, Eigen::Index i,
                 Eigen::Index j, double sign, double limit) {
    g(row) = sign * value / limit - 1.0;
    if (!jac) return;
    const double w = sign / limit;
    for (Eigen::Index k = 0; k < S; ++k) {
      double d = xa * dV[k](i, j) + xb * dV[k](i + 1, j);
      if (k == i) d += xh;
      (*jac)(row, k) = w * d;
    }
  };

  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::Index base = j * B;
    for (Eigen::Index i = 0; i < S; ++i) {
      const double H = h(i), D = Q(i + 1, j) - Q(i, j), a = V(i, j), b = V(i + 1, j);
      const double c2 = 3.0 * D / (H * H) - (2.0 * a + b) / H;
      const double c3 = (a + b) / (H * H) - 2.0 * D / (H * H * H);
      const double c2a = -2.0 / H, c2b = -1.0 / H,
                   c2h = -6.0 * D / (H * H * H) + (2.0 * a + b) / (H * H);
      const double c3a = 1.0 / (H * H), c3b = 1.0 / (H * H),
                   c3h = -2.0 * (a + b) / (H * H * H) + 6.0 * D / (H * H * H * H);

      // Velocity: exact max and min over the segment. At an interior vertex
      // dq'/dtau = 0, so the derivative of the extreme value is the partial
      // derivative at fixed tau (envelope theorem).
      struct Cand { double v, xa, xb, xh; };
      Cand cands[3] = {{a, 1.0, 0.0, 0.0}, {b, 0.0, 1.0, 0.0}, {0, 0, 0, 0}};
      int nc = 2;
      if (c3 != 0.0) {
        const double tau = -c2 / (3.0 * c3);
        if (tau > 0.0 && tau < H) {
          cands[2] = {a + tau * (2.0 * c2 + 3.0 * c3 * tau), 1.0 + 2.0 * tau * c2a + 3.0 * tau * tau * c3a,
                      2.0 * tau * c2b + 3.0 * tau * tau * c3b, 2.0 * tau * c2h + 3.0 * tau * tau * c3h};
          nc = 3;
        }
      }
      int imax = 0, imin = 0;
      for (int c = 1; c < nc; ++c) {
        if (cands[c].v > cands[imax].v) imax = c;
        if (cands[c].v < cands[imin].v) imin = c;
      }
      const Cand& hi = cands[imax];
      const Cand& lo = cands[imin];
      put(base + 2 * i, hi.v, hi.xa, hi.xb, hi.xh, i, j, 1.0, vmax(j));
      put(base + 2 * i + 1, lo.v, lo.xa, lo.xb, lo.xh, i, j, -1.0, vmax(j));

      // Acceleration at knot i (start of segment i) and, on the last
      // segment, at the final knot; q'' is continuous so one side suffices.
      const Eigen::Index ra = base + 2 * S + 2 * i;
      put(ra, 2.0 * c2, 2.0 * c2a, 2.0 * c2b, 2.0 * c2h, i, j, 1.0, amax(j));
      put(ra + 1, 2.0 * c2, 2.0 * c2a, 2.0 * c2b, 2.0 * c2h, i, j, -1.0, amax(j));
      if (i == S - 1) {
        const double A1 = 2.0 * c2 + 6.0 * c3 * H;
        const double xa = 2.0 * c2a + 6.0 * H * c3a, xb = 2.0 * c2b + 6.0 * H * c3b,
                     xh = 2.0 * c2h + 6.0 * H * c3h + 6.0 * c3;
        put(ra + 2, A1, xa, xb, xh, i, j, 1.0, amax(j));
        put(ra + 3, A1, xa, xb, xh, i, j, -1.0, amax(j));
      }

      // Jerk, constant on the segment.
      const Eigen::Index rj = base + 2 * S + 2 * N + 2 * i;
      put(rj, 6.0 * c3, 6.0 * c3a, 6.0 * c3b, 6.0 * c3h, i, j, 1.0, jmax(j));
      put(rj + 1, 6.0 * c3, 6.0 * c3a, 6.0 * c3b, 6.0 * c3h, i, j, -1.0, jmax(j));
    }
  }
}

}  // namespace detail

namespace {

struct Problem {
  Eigen::MatrixXd Q;
  Eigen::VectorXd vs, ve, vmax, amax, jmax;

  // Largest of |v|/v_max, |a|/a_max, |j|/j_max over all joints, exact.
  double worst_ratio(const Eigen::VectorXd& h) const {
    const CubicSpline sp(knots_from(h), Q, vs, ve);
    return std::max({sp.max_velocity().cwiseQuotient(vmax).maxCoeff(),
                     sp.max_acceleration().cwiseQuotient(amax).maxCoeff(),
                     sp.max_jerk().cwiseQuotient(jmax).maxCoeff()});
  }

  // Returns lambda*h with the smallest lambda found that makes every limit
  // hold: feasible and tight on at least one limit.
  Eigen::VectorXd scale_to_limits(const Eigen::VectorXd& h) const {
    const CubicSpline sp(knots_from(h), Q, vs, ve);
    const double rv = sp.max_velocity().cwiseQuotient(vmax).maxCoeff();
    const double ra = sp.max_acceleration().cwiseQuotient(amax).maxCoeff();
    const double rj = sp.max_jerk().cwiseQuotient(jmax).maxCoeff();
    // With zero end velocities, scaling every h by lambda divides v, a, j
    // exactly by lambda, lambda^2, lambda^3: closed form.
    double lambda = std::max({rv, std::sqrt(ra), std::cbrt(rj)});
    if (vs.isZero(0.0) && ve.isZero(0.0) && lambda > 0.0) {
      for (int it = 0; it < 60 && worst_ratio(lambda * h) > 1.0; ++it) lambda *= 1.0 + 1e-15 * (1 << std::min(it, 20));
      return lambda * h;
    }
    // Nonzero end velocities: the scaling is not exact, so bracket a
    // feasible/infeasible pair and bisect.
    double hi = lambda > 0.0 ? lambda : 1.0;
    int it = 0;
    while (worst_ratio(hi * h) > 1.0) {
      hi *= 2.0;
      if (++it > 200) invalid("v_start", "with these end velocities no durations meet v_max");
    }
    double lo = hi;
    for (it = 0; it < 200 && worst_ratio(lo * h) <= 1.0; ++it) { hi = lo; lo *= 0.5; }
    if (worst_ratio(lo * h) <= 1.0) return hi * h;
    for (it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (worst_ratio(mid * h) <= 1.0) hi = mid; else lo = mid;
    }
    return hi * h;
  }
};

struct NloptData {
  const Problem* p;
  Eigen::VectorXd h0;
  Eigen::VectorXd g;
  Eigen::MatrixXd jac;
  int evaluations = 0;
};

void nlopt_constraints(unsigned mcon, double* result, unsigned nx, const double* x, double* grad,
                       void* data) {
  auto* d = static_cast<NloptData*>(data);
  ++d->evaluations;
  const Eigen::VectorXd h = d->h0.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(x, nx));
  detail::time_optimal_constraints(d->p->Q, h, d->p->vs, d->p->ve, d->p->vmax, d->p->amax,
                                   d->p->jmax, d->g, grad ? &d->jac : nullptr);
  std::copy(d->g.data(), d->g.data() + mcon, result);
  if (grad) {
    // NLopt wants row-major m x n, derivative with respect to x = h/h0.
    for (unsigned r = 0; r < mcon; ++r)
      for (unsigned k = 0; k < nx; ++k) grad[r * nx + k] = d->jac(r, k) * d->h0(k);
  }
}

double nlopt_objective(unsigned nx, const double* x, double* grad, void* data) {
  auto* d = static_cast<NloptData*>(data);
  const double T0 = d->h0.sum();
  double f = 0.0;
  for (unsigned k = 0; k < nx; ++k) {
    f += d->h0(k) * x[k] / T0;
    if (grad) grad[k] = d->h0(k) / T0;
  }
  return f;
}

}  // namespace

TimeOptimalResult time_optimal_spline(const Eigen::MatrixXd& Q_nodes, const Eigen::VectorXd& v_max,
                                      const Eigen::VectorXd& a_max, const Eigen::VectorXd& j_max,
                                      const Eigen::VectorXd& v_start, const Eigen::VectorXd& v_end,
                                      const TimeOptimalOptions& options) {
  const Eigen::Index N = Q_nodes.rows(), n = Q_nodes.cols();
  if (N < 2) invalid("Q_nodes", "need at least 2 nodes (rows), got " + fmt(N));
  if (n < 1) invalid("Q_nodes", "must have at least one column (joint)");
  require_finite(Q_nodes, "Q_nodes");
  Problem p;
  p.Q = Q_nodes;
  p.vmax = expand_limit(v_max, n, "v_max");
  p.amax = expand_limit(a_max, n, "a_max");
  p.jmax = expand_limit(j_max, n, "j_max");
  p.vs = Eigen::VectorXd::Zero(n);
  p.ve = Eigen::VectorXd::Zero(n);
  if (v_start.size()) { require_size(v_start, n, "v_start"); require_finite(v_start, "v_start"); p.vs = v_start; }
  if (v_end.size()) { require_size(v_end, n, "v_end"); require_finite(v_end, "v_end"); p.ve = v_end; }
  for (Eigen::Index j = 0; j < n; ++j) {
    if (std::abs(p.vs(j)) > p.vmax(j)) invalid("v_start", "exceeds v_max, so no durations can satisfy it");
    if (std::abs(p.ve(j)) > p.vmax(j)) invalid("v_end", "exceeds v_max, so no durations can satisfy it");
  }
  validate(options);
  const Eigen::MatrixXd dQ = Q_nodes.bottomRows(N - 1) - Q_nodes.topRows(N - 1);
  if (dQ.isZero(0.0) && p.vs.isZero(0.0) && p.ve.isZero(0.0))
    invalid("Q_nodes", "all nodes are equal and the end velocities are zero: nothing moves, so "
                       "the optimal durations are all zero");

  // Initial guess: each segment as long as its slowest joint needs at v_max
  // (segments where nothing moves get a tenth of the longest one), then
  // scaled uniformly onto the limits.
  Eigen::VectorXd h(N - 1);
  for (Eigen::Index i = 0; i < N - 1; ++i)
    h(i) = dQ.row(i).cwiseAbs().transpose().cwiseQuotient(p.vmax).maxCoeff();
  const double hmax = h.maxCoeff();
  for (Eigen::Index i = 0; i < N - 1; ++i)
    if (!(h(i) > 0.0)) h(i) = hmax > 0.0 ? 0.1 * hmax : 1.0;
  // tiny limits (e.g. v_max = 5e-324) make the durations overflow: an argument error, not a NaN later
  if (!std::isfinite(hmax)) invalid("v_max", "too small for these nodes: the segment durations overflow");
  // Nodes 1e-100 apart or less give durations whose cube (in the jerk)
  // underflows, so the spline's own checks would fail on internal arrays.
  if (!(h.minCoeff() > 1e-100))
    invalid("Q_nodes", "consecutive nodes are too close together for these limits (a segment would last under 1e-100 s)");
  const Eigen::VectorXd h0 = p.scale_to_limits(h);
  if (!h0.allFinite()) invalid("a_max", "too small (with j_max) for these nodes: the segment durations overflow");

  TimeOptimalResult res;
  res.initial_time = h0.sum();

  NloptData data;
  data.p = &p;
  data.h0 = h0;
  const unsigned nx = static_cast<unsigned>(N - 1);
  const unsigned mcon = static_cast<unsigned>(n * (6 * N - 4));
  std::vector<double> x(nx, 1.0);
  try {
    nlopt::opt opt(nlopt::LD_SLSQP, nx);
    opt.set_lower_bounds(std::vector<double>(nx, 1e-6));
    opt.set_upper_bounds(std::vector<double>(nx, 1e3));
    opt.set_min_objective(nlopt_objective, &data);
    opt.add_inequality_mconstraint(nlopt_constraints, &data, std::vector<double>(mcon, 1e-12));
    opt.set_xtol_rel(options.xtol_rel);
    opt.set_ftol_rel(options.ftol_rel);
    opt.set_maxeval(options.max_evaluations);
    double f = 0.0;
    res.status = from_nlopt(opt.optimize(x, f));
  } catch (const nlopt::roundoff_limited&) {
    res.status = NloptStatus::roundoff_limited;
  } catch (const nlopt::forced_stop&) {
    res.status = NloptStatus::forced_stop;
  } catch (const std::bad_alloc&) {
    res.status = NloptStatus::out_of_memory;
  } catch (const std::invalid_argument&) {
    res.status = NloptStatus::invalid_args;
  } catch (const std::runtime_error&) {
    res.status = NloptStatus::failure;
  }
  res.evaluations = data.evaluations;

  // Whatever NLopt returned, rescale it onto the limits and keep it only if
  // it beats the (already feasible) initial guess.
  Eigen::VectorXd best = h0;
  const Eigen::VectorXd hx = h0.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(x.data(), nx));
  if (hx.allFinite() && (hx.array() > 0.0).all()) {
    const Eigen::VectorXd hs = p.scale_to_limits(hx);
    if (hs.allFinite() && hs.sum() < best.sum()) best = hs;
  }

  res.durations = best;
  res.knots = knots_from(best);
  res.spline = CubicSpline(res.knots, Q_nodes, p.vs, p.ve);
  res.total_time = best.sum();
  res.max_velocity = res.spline.max_velocity();
  res.max_acceleration = res.spline.max_acceleration();
  res.max_jerk = res.spline.max_jerk();
  return res;
}

}  // namespace motionlab
