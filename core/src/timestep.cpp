// Complementarity time stepping and plain Euler propagation. See timestep.hpp.
#include "motionlab/timestep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace motionlab {

const char* to_string(StepStatus s) {
  switch (s) {
    case StepStatus::ok: return "ok";
    case StepStatus::blocked: return "blocked";
    case StepStatus::stuck: return "stuck";
    case StepStatus::infeasible_input: return "infeasible_input";
  }
  return "unknown";
}

// ---- InputLaw --------------------------------------------------------------

InputLaw InputLaw::constant(const VecX& u) {
  InputLaw in;
  in.kind = Kind::constant;
  in.u = u;
  return in;
}

InputLaw InputLaw::pd(const VecX& q_goal, const MatX& Kp, const MatX& Kd) {
  InputLaw in;
  in.kind = Kind::pd;
  in.q_goal = q_goal;
  in.Kp = Kp;
  in.Kd = Kd;
  return in;
}

void InputLaw::check(int dof, const char*) const {
  if (kind == Kind::constant) {
    if (u.size() != 0) {
      require_size(u, dof, "u");
      require_finite(u, "u");
    }
    return;
  }
  require_size(q_goal, dof, "q_goal");
  require_finite(q_goal, "q_goal");
  require_shape(Kp, dof, dof, "Kp");
  require_finite(Kp, "Kp");
  require_shape(Kd, dof, dof, "Kd");
  require_finite(Kd, "Kd");
}

void InputLaw::impulse(const VecX& q, const VecX& v, double h, VecX& out) const {
  const Eigen::Index n = q.size();
  if (out.size() != n) out.resize(n);
  if (kind == Kind::constant) {
    if (u.size() == 0) out.setZero();
    else out = h * u;
    return;
  }
  // Written as loops: the expression form would evaluate q - q_goal into a
  // temporary (an allocation per step).
  for (Eigen::Index i = 0; i < n; ++i) {
    double s = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) s += Kp(i, j) * (q[j] - q_goal[j]) + Kd(i, j) * v[j];
    out[i] = -h * s;
  }
}

// ---- StepOptions -----------------------------------------------------------

namespace {
OptionTable<StepOptions> make_step_table(const char* owner, bool margin) {
  using O = StepOptions;
  OptionTable<O> t(owner);
  t.add("h", &O::h, "step length, s", positive())
      .add("eps", &O::eps, "safety distance kept from obstacles (eq. 6)", non_negative())
      .add("activation_extra", &O::activation_extra,
           "a contact enters the LCP when psi < eps + 2 h norm(v) + activation_extra", non_negative())
      .choice("lcp", &O::method, {"lemke", "pgs"}, "solver of the contact LCP")
      .add("stuck_tol", &O::stuck_tol, "a step moving q and v by at most this is stuck", non_negative());
  if (margin)
    t.add("collision_margin", &O::collision_margin, "Euler: stop before a state with less clearance", any_value());
  else
    t.refuse("collision_margin", "Euler propagation only (a complementarity step keeps eps from obstacles)");
  return t;
}
}  // namespace

const OptionTable<StepOptions>& step_option_table() {
  static const OptionTable<StepOptions> t = make_step_table("StepOptions", true);
  return t;
}

const OptionTable<StepOptions>& complementarity_step_option_table() {
  static const OptionTable<StepOptions> t = make_step_table("complementarity_step", false);
  return t;
}

void StepOptions::set_symmetric_limit(const VecX& limit, const char* name) {
  require((limit.array() > 0.0).all(), name, "must be positive");
  u_max = limit;
  u_min = -limit;
}

void StepOptions::check(int dof) const {
  step_option_table().validate(*this);
  if (u_min.size() != 0) {
    require_size(u_min, dof, "u_min");
    require(!u_min.hasNaN(), "u_min", "must not contain NaN");
  }
  if (u_max.size() != 0) {
    require_size(u_max, dof, "u_max");
    require(!u_max.hasNaN(), "u_max", "must not contain NaN");
  }
  if (u_min.size() != 0 && u_max.size() != 0)
    for (int i = 0; i < dof; ++i)
      if (u_min[i] > u_max[i]) invalid("u_min", "must not exceed u_max (coordinate " + fmt(i) + ")");
}

namespace {

// Bounds hold within a relative slack: W p is computed, not exact.
bool within_bounds(const VecX& P, double h, const StepOptions& o) {
  for (Eigen::Index i = 0; i < P.size(); ++i) {
    const double u = P[i] / h;
    if (o.u_max.size() && u > o.u_max[i] + 1e-9 * (1.0 + std::abs(o.u_max[i]))) return false;
    if (o.u_min.size() && u < o.u_min[i] - 1e-9 * (1.0 + std::abs(o.u_min[i]))) return false;
  }
  return true;
}

double change(const VecX& a, const VecX& b) { return (a - b).cwiseAbs().maxCoeff(); }

}  // namespace

// ---- Stepper ---------------------------------------------------------------

Stepper::Stepper(const Robot& robot) : robot_(robot) {
  const int n = robot.dof(), m = std::max(1, robot.max_contacts());
  M_.resize(n, n);
  C_.resize(n, n);
  W_.resize(n, robot.max_contacts());
  MinvW_.resize(n, m);
  A_.resize(m, m);
  Cv_.resize(n);
  rhs_.resize(n);
  vfree_.resize(n);
  b_.resize(m);
  contacts_.reserve(m);
  lemke_.reserve(m);
  lcp_.z.resize(m);
  lcp_.w.resize(m);
}

void Stepper::step(const VecX& q, const VecX& v, const InputLaw& input, const StepOptions& opt, StepResult& out) {
  const int n = robot_.dof();
  const double h = opt.h;
  robot_.mass(q, M_);
  llt_.compute(M_);
  robot_.coriolis(q, v, Cv_);
  input.impulse(q, v, h, out.P_app);
  // Velocity without contact impulses: v + M^-1 (P_app - h C v).
  rhs_ = out.P_app - h * Cv_;
  llt_.solveInPlace(rhs_);
  vfree_ = v + rhs_;

  const double activation = opt.eps + 2.0 * h * v.norm() + opt.activation_extra;
  const int nc = robot_.contacts(q, activation, contacts_, W_);
  out.contacts = nc;
  out.pivots = 0;
  out.lcp_status = LCPStatus::solved;
  if (out.Wp.size() != n) out.Wp.resize(n);
  out.Wp.setZero();
  if (out.p.size() != nc) out.p.resize(nc);
  if (out.psi.size() != nc) out.psi.resize(nc);
  if (out.v.size() != n) out.v.resize(n);
  if (out.q.size() != n) out.q.resize(n);
  out.v = vfree_;
  if (nc > 0) {
    auto W = W_.leftCols(nc);
    auto MinvW = MinvW_.leftCols(nc);
    MinvW = W;
    llt_.solveInPlace(MinvW);
    auto A = A_.topLeftCorner(nc, nc);
    auto b = b_.head(nc);
    A.noalias() = h * W.transpose() * MinvW;
    for (int k = 0; k < nc; ++k) out.psi[k] = contacts_[k].psi;
    b.noalias() = h * W.transpose() * vfree_;
    b += out.psi;
    b.array() -= opt.eps;
    if (opt.method == LcpMethod::lemke) {
      lemke_.solve_unchecked(A, b, lcp_);
    } else {
      // In-place PGS (no allocation); a zero diagonal (a contact the robot
      // cannot move away from, e.g. at the base joint) keeps its impulse 0.
      lcp_.z.resize(nc);
      lcp_.z.setZero();
      lcp_.status = LCPStatus::max_iterations;
      const double tol = 1e-12 * (1.0 + b.cwiseAbs().maxCoeff());
      for (lcp_.pivots = 1; lcp_.pivots <= 10000; ++lcp_.pivots) {
        double worst = 0.0;
        for (int i = 0; i < nc; ++i) {
          const double wi = A.row(i).dot(lcp_.z) + b[i];
          if (A(i, i) > 0.0) lcp_.z[i] = std::max(0.0, lcp_.z[i] - wi / A(i, i));
          worst = std::max(worst, std::abs(std::min(lcp_.z[i], wi)));
        }
        if (worst <= tol) break;
      }
      lcp_measure(A, b, lcp_);
      lcp_.status = lcp_.residual <= 1e-9 * (1.0 + b.cwiseAbs().maxCoeff()) ? LCPStatus::solved
                                                                           : LCPStatus::max_iterations;
    }
    out.lcp_status = lcp_.status;
    out.pivots = lcp_.pivots;
    out.p = lcp_.z;
    if (lcp_.status != LCPStatus::solved) {
      out.q = q;
      out.v = v;
      out.status = StepStatus::blocked;
      return;
    }
    out.v.noalias() += MinvW * out.p;
    out.Wp.noalias() = W * out.p;
  }
  out.q = q + h * out.v;
  if ((opt.u_min.size() || opt.u_max.size()) && !within_bounds(out.P_app + out.Wp, h, opt)) {
    out.status = StepStatus::infeasible_input;
    return;
  }
  out.status = std::max(change(out.q, q), change(out.v, v)) <= opt.stuck_tol ? StepStatus::stuck : StepStatus::ok;
}

void Stepper::euler_step(const VecX& q, const VecX& v, const InputLaw& input, const StepOptions& opt,
                         StepResult& out) {
  const int n = robot_.dof();
  const double h = opt.h;
  robot_.mass(q, M_);
  llt_.compute(M_);
  robot_.coriolis(q, v, Cv_);
  input.impulse(q, v, h, out.P_app);
  rhs_ = out.P_app - h * Cv_;
  llt_.solveInPlace(rhs_);
  if (out.v.size() != n) out.v.resize(n);
  if (out.q.size() != n) out.q.resize(n);
  if (out.Wp.size() != n) out.Wp.resize(n);
  out.Wp.setZero();
  out.p.resize(0);
  out.psi.resize(0);
  out.contacts = 0;
  out.pivots = 0;
  out.lcp_status = LCPStatus::solved;
  out.v = v + rhs_;
  out.q = q + h * out.v;
  if ((opt.u_min.size() || opt.u_max.size()) && !within_bounds(out.P_app, h, opt)) {
    out.status = StepStatus::infeasible_input;
    return;
  }
  if (robot_.clearance(out.q) < opt.collision_margin) {
    out.q = q;
    out.v = v;
    out.status = StepStatus::blocked;
    return;
  }
  out.status = StepStatus::ok;
}

StepResult complementarity_step(const Robot& robot, const VecX& q, const VecX& v, const InputLaw& input,
                                const StepOptions& options) {
  robot.check_state(q, v);
  input.check(robot.dof());
  options.check(robot.dof());
  Stepper s(robot);
  StepResult r;
  s.step(q, v, input, options, r);
  return r;
}

// ---- Propagation -----------------------------------------------------------

void propagate_into(Stepper& stepper, const VecX& q0, const VecX& v0, const InputLaw& input, double duration,
                    const StepOptions& opt, bool euler, Propagation& out) {
  const Robot& robot = stepper.robot();
  const int n = robot.dof();
  const int N = std::max(1, static_cast<int>(std::ceil(duration / opt.h - 1e-9)));
  out.requested_steps = N;
  out.q.resize(N + 1, n);
  out.v.resize(N + 1, n);
  out.P_app.resize(N, n);
  out.Wp.resize(N, n);
  out.q.row(0) = q0.transpose();
  out.v.row(0) = v0.transpose();
  out.status = StepStatus::ok;
  out.stopped_early = false;
  out.collision = false;
  out.max_contacts = 0;
  out.min_clearance = robot.clearance(q0);
  VecX q = q0, v = v0;
  StepResult r;
  int k = 0;
  bool was_stuck = false;
  for (; k < N; ++k) {
    if (euler) stepper.euler_step(q, v, input, opt, r);
    else stepper.step(q, v, input, opt, r);
    out.max_contacts = std::max(out.max_contacts, r.contacts);
    if (r.status == StepStatus::blocked || r.status == StepStatus::infeasible_input) {
      out.status = r.status;
      out.collision = euler && r.status == StepStatus::blocked;
      out.stopped_early = true;
      break;
    }
    out.q.row(k + 1) = r.q.transpose();
    out.v.row(k + 1) = r.v.transpose();
    out.P_app.row(k) = r.P_app.transpose();
    out.Wp.row(k) = r.Wp.transpose();
    out.min_clearance = std::min(out.min_clearance, robot.clearance(r.q));
    q = r.q;
    v = r.v;
    const bool stuck = !euler && r.status == StepStatus::stuck;
    if (stuck && was_stuck) {
      ++k;
      out.status = StepStatus::stuck;
      out.stopped_early = k < N;
      break;
    }
    was_stuck = stuck;
  }
  out.steps = k;
  out.q.conservativeResize(k + 1, n);
  out.v.conservativeResize(k + 1, n);
  out.P_app.conservativeResize(k, n);
  out.Wp.conservativeResize(k, n);
  out.t = VecX::LinSpaced(k + 1, 0.0, k * opt.h);
}

namespace {
Propagation run(const Robot& robot, const VecX& q0, const VecX& v0, const InputLaw& input, double duration,
                const StepOptions& options, bool euler) {
  robot.check_state(q0, v0, "q0", "v0");
  input.check(robot.dof());
  options.check(robot.dof());
  require_positive(duration, "duration");
  // The whole trajectory is stored: cap it at 1e6 steps (4 x 16 MB for 2 dof).
  if (duration / options.h > 1e6) invalid("duration", "needs more than 1e6 steps of length h (got " + fmt(duration / options.h) + ")");
  Stepper s(robot);
  Propagation p;
  propagate_into(s, q0, v0, input, duration, options, euler, p);
  return p;
}
}  // namespace

Propagation propagate(const Robot& robot, const VecX& q0, const VecX& v0, const InputLaw& input, double duration,
                      const StepOptions& options) {
  return run(robot, q0, v0, input, duration, options, false);
}

Propagation propagate_euler(const Robot& robot, const VecX& q0, const VecX& v0, const InputLaw& input,
                            double duration, const StepOptions& options) {
  return run(robot, q0, v0, input, duration, options, true);
}

const char* to_string(PropagationMethod m) { return m == PropagationMethod::euler ? "euler" : "complementarity"; }

const OptionTable<PropagateOptions>& propagate_option_table() {
  using O = PropagateOptions;
  static const OptionTable<O> t =
      OptionTable<O>("propagate")
          .add("duration", &O::duration, "how long the input is applied, s", positive())
          .choice("method", &O::method, {"complementarity", "euler"},
                  "complementarity time stepping, or plain Euler stopping before a collision")
          .include(&O::step, step_option_table(),
                   {"h", "eps", "activation_extra", "lcp", "stuck_tol", "collision_margin"});
  return t;
}

Propagation propagate(const Robot& robot, const VecX& q0, const VecX& v0, const InputLaw& input,
                      const PropagateOptions& options) {
  propagate_option_table().validate(options);
  return run(robot, q0, v0, input, options.duration, options.step, options.method == PropagationMethod::euler);
}

}  // namespace motionlab
