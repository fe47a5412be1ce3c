// Complementarity time stepping (docs/models/p004.md, section 2, paper eq. 4-7) and the
// plain semi-implicit Euler propagation the basic kinodynamic RRT uses.
//
// One complementarity step of length h:
//   M v+ = M v - h C(q, v) v + W p + P_app,   q+ = q + h v+,
//   0 <= p  _|_  psi(q) + h W^T v+ - eps >= 0,
// i.e. the LCP in the contact impulses p
//   A = h W^T M^-1 W,  b = psi - eps + h W^T (v + M^-1 (P_app - h C v)).
// The impulses mapped to joint space, W p, added to P_app give the input
// that produces the collision-free step; both are recorded.
#pragma once

#include <Eigen/Cholesky>
#include <vector>

#include "motionlab/common.hpp"
#include "motionlab/contact.hpp"
#include "motionlab/lcp.hpp"
#include "motionlab/option_table.hpp"

namespace motionlab {

// The applied input over a step: a constant force/torque u (impulse h u),
// or a PD pull toward q_goal, impulse -h (Kp (q - q_goal) + Kd v).
struct InputLaw {
  enum class Kind { constant, pd };
  Kind kind = Kind::constant;
  VecX u;        // constant: force / torque (dof); empty = zero
  VecX q_goal;   // pd
  MatX Kp, Kd;   // pd, dof x dof

  static InputLaw constant(const VecX& u);
  static InputLaw pd(const VecX& q_goal, const MatX& Kp, const MatX& Kd);
  // Validates sizes / finiteness for a robot with `dof` coordinates.
  void check(int dof, const char* name = "input") const;
  // P_app for state (q, v) and step h (no validation, no allocation once
  // `out` has the size).
  void impulse(const VecX& q, const VecX& v, double h, VecX& out) const;
};

enum class StepStatus {
  ok,                // step taken
  blocked,           // the contact LCP has no solution (e.g. a gap narrower than 2 eps), or
                     // (Euler) the step would enter an obstacle; the state is not advanced
  stuck,             // the step left the state unchanged (within stuck_tol)
  infeasible_input,  // (P_app + W p) / h is outside [u_min, u_max]
};

const char* to_string(StepStatus s);

struct StepOptions {
  double h = 0.01;                // step length, s
  double eps = 0.01;              // safety distance (paper eq. 6)
  // Contacts enter the LCP when psi < eps + 2 h |v| + activation_extra.
  double activation_extra = 0.05;
  // Actuator bounds on the force/torque (P_app + W p) / h; empty = none.
  VecX u_min, u_max;
  LcpMethod method = LcpMethod::lemke;
  // "State unchanged": max(|q+ - q|_inf, |v+ - v|_inf) <= stuck_tol.
  double stuck_tol = 1e-9;
  // Euler: reject a step whose end state has clearance < collision_margin.
  double collision_margin = 0.0;

  // The table's ranges, then the actuator bounds' sizes and order.
  void check(int dof) const;
  // Symmetric bounds -limit <= u <= limit (the planners' actuator_limit);
  // every limit must be positive, an error naming `name`.
  void set_symmetric_limit(const VecX& limit, const char* name = "actuator_limit");
};

// The scalar options of the time stepping (h, eps, activation_extra, lcp =
// method, stuck_tol, collision_margin), one contract for every front end.
const OptionTable<StepOptions>& step_option_table();
// complementarity_step's: the same, with collision_margin refused (Euler only).
const OptionTable<StepOptions>& complementarity_step_option_table();

struct StepResult {
  VecX q, v;        // state after the step (the input state when blocked)
  VecX p;           // contact impulses (nc)
  VecX psi;         // signed distances of the active contacts at the start (nc)
  VecX Wp;          // W p, joint-space image of the impulses (dof)
  VecX P_app;       // applied impulse (dof)
  StepStatus status = StepStatus::ok;
  LCPStatus lcp_status = LCPStatus::solved;  // solved when there were no contacts
  int contacts = 0; // nc
  int pivots = 0;
};

// Reusable stepper: holds every buffer, so repeated steps of a robot
// allocate nothing once sizes have settled. Not thread-safe; one per thread.
class Stepper {
 public:
  explicit Stepper(const Robot& robot);
  // Unvalidated step (q, v sizes dof; options checked by the caller).
  void step(const VecX& q, const VecX& v, const InputLaw& input, const StepOptions& opt, StepResult& out);
  // Plain semi-implicit Euler step with no contact forces: v+ = v + M^-1 (P_app - h C v),
  // q+ = q + h v+; blocked when the clearance at q+ is below opt.collision_margin.
  void euler_step(const VecX& q, const VecX& v, const InputLaw& input, const StepOptions& opt, StepResult& out);
  const Robot& robot() const { return robot_; }
  const std::vector<ContactPoint>& last_contacts() const { return contacts_; }

 private:
  const Robot& robot_;
  MatX M_, C_, W_, MinvW_, A_;
  Eigen::LLT<MatX> llt_;
  VecX Cv_, rhs_, vfree_, b_;
  std::vector<ContactPoint> contacts_;
  LemkeSolver lemke_;
  LcpResult lcp_;
};

StepResult complementarity_step(const Robot& robot, const VecX& q, const VecX& v, const InputLaw& input,
                                const StepOptions& options = StepOptions());

// A propagation over a duration: rows 0..steps of q and v are the states
// (row 0 the start), rows 0..steps-1 of P_app and Wp the per-step applied
// impulse and contact impulse image. Only accepted steps are stored.
struct Propagation {
  MatX q, v;             // (steps + 1) x dof
  MatX P_app, Wp;        // steps x dof
  VecX t;                // (steps + 1) times, t[0] = 0
  StepStatus status = StepStatus::ok;  // ok when the whole duration was covered
  int steps = 0;         // accepted steps
  int requested_steps = 0;  // ceil(duration / h - 1e-9)
  bool stopped_early = false;
  bool collision = false;   // Euler: stopped because the next step entered an obstacle
  double min_clearance = 0.0;  // over the stored states
  int max_contacts = 0;     // largest active-contact count in a step
};

// Complementarity propagation. Early stops: the LCP has no solution
// (blocked; the blocked step is not stored), the state is unchanged over two
// consecutive steps (stuck; both steps are stored), or (P_app + W p)/h
// leaves the actuator bounds (infeasible_input; that step is not stored).
Propagation propagate(const Robot& robot, const VecX& q0, const VecX& v0, const InputLaw& input,
                      double duration, const StepOptions& options = StepOptions());
// Plain semi-implicit Euler, stopping before the first state whose
// clearance is below options.collision_margin (status blocked, collision =
// true); also stops when P_app / h leaves the actuator bounds.
Propagation propagate_euler(const Robot& robot, const VecX& q0, const VecX& v0, const InputLaw& input,
                            double duration, const StepOptions& options = StepOptions());

// propagate / propagate_euler chosen by name, with the duration: the
// options of the front ends' one propagate call.
enum class PropagationMethod { complementarity, euler };
const char* to_string(PropagationMethod m);
struct PropagateOptions {
  double duration = 1.0;  // s
  PropagationMethod method = PropagationMethod::complementarity;
  StepOptions step;
};
const OptionTable<PropagateOptions>& propagate_option_table();
Propagation propagate(const Robot& robot, const VecX& q0, const VecX& v0, const InputLaw& input,
                      const PropagateOptions& options);

// The same with a caller-owned stepper (no allocation per call beyond the
// output), for planners that propagate many times.
void propagate_into(Stepper& stepper, const VecX& q0, const VecX& v0, const InputLaw& input, double duration,
                    const StepOptions& options, bool euler, Propagation& out);

}  // namespace motionlab
