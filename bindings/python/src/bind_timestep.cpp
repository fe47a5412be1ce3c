// Python bindings of the complementarity time stepper and the Euler
// propagation (timestep.hpp).
#include <sstream>

#include "convert.hpp"
#include "motionlab/timestep.hpp"
#include "nogil.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using namespace motionlab_py;

namespace {

// u alone: constant force/torque; q_goal (with Kp, Kd, identity by default):
// the PD pull; neither: no input.
InputLaw input_arg(const Robot& r, py::handle u, py::handle q_goal, py::handle Kp, py::handle Kd) {
  const int n = r.dof();
  if (!q_goal.is_none()) {
    if (!u.is_none()) invalid("u", "give either u (constant input) or q_goal (PD input), not both");
    const VecX qg = to_vector(q_goal, "q_goal", n);
    const MatX P = Kp.is_none() ? MatX(MatX::Identity(n, n)) : to_matrix(Kp, "Kp", n, n);
    const MatX D = Kd.is_none() ? MatX(MatX::Identity(n, n)) : to_matrix(Kd, "Kd", n, n);
    return InputLaw::pd(qg, P, D);
  }
  if (!Kp.is_none()) invalid("Kp", "needs q_goal");
  if (!Kd.is_none()) invalid("Kd", "needs q_goal");
  return InputLaw::constant(u.is_none() ? VecX() : to_vector(u, "u", n));
}

// A scalar bound applies to every coordinate.
VecX bound_arg(py::handle b, int n, const char* name) {
  if (b.is_none()) return VecX();
  auto a = as_array(b, name);
  if (a.ndim() == 0 || a.size() == 1) {
    const double v = a.data()[0];
    if (std::isnan(v)) invalid(name, "must not be NaN");
    return VecX::Constant(n, v);
  }
  VecX v = to_vector(b, name, n, false);
  if (v.hasNaN()) invalid(name, "must not contain NaN");
  return v;
}

// The actuator bounds (vectors, outside the table); u_min defaults to -u_max.
void bounds_arg(const Robot& r, py::handle u_min, py::handle u_max, StepOptions& o) {
  o.u_max = bound_arg(u_max, r.dof(), "u_max");
  o.u_min = u_min.is_none() ? VecX(-o.u_max) : bound_arg(u_min, r.dof(), "u_min");
}

std::string step_repr(const StepResult& r) {
  std::ostringstream o;
  o << "StepResult(status=" << to_string(r.status) << ", contacts=" << r.contacts
    << ", lcp_status=" << to_string(r.lcp_status) << ")";
  return o.str();
}

std::string prop_repr(const Propagation& p) {
  std::ostringstream o;
  o.precision(6);
  o << "Propagation(status=" << to_string(p.status) << ", steps=" << p.steps << "/" << p.requested_steps
    << ", min_clearance=" << p.min_clearance << ", collision=" << (p.collision ? "True" : "False") << ")";
  return o.str();
}

}  // namespace

static void init_timestep(py::module_& m) {
  py::enum_<StepStatus>(m, "StepStatus",
                        "Outcome of a time step or propagation: ``ok``, ``blocked`` (the contact\n"
                        "LCP has no solution, e.g. a gap narrower than 2 eps; for Euler: the step\n"
                        "would collide), ``stuck`` (the state stopped changing), ``infeasible_input``\n"
                        "(applied plus contact force outside the actuator bounds).\n\n"
                        ">>> import motionlab as ml\n"
                        ">>> ml.StepStatus.infeasible_input.name\n"
                        "'infeasible_input'")
      .value("ok", StepStatus::ok)
      .value("blocked", StepStatus::blocked)
      .value("stuck", StepStatus::stuck)
      .value("infeasible_input", StepStatus::infeasible_input);

  py::class_<StepResult>(m, "StepResult", R"doc(
One complementarity step: the new state ``q``, ``v``; the contact impulses
``p`` and the signed distances ``psi`` of the active contacts; ``Wp``, the
impulses in joint space; ``P_app``, the applied impulse; ``status``
(``StepStatus``), ``lcp_status`` (``LCPStatus``), ``contacts`` (number of
active contacts) and ``pivots``. ``P_app + Wp`` is the input that gives the
same step without contacts.

>>> import motionlab as ml
>>> floor = ml.PointRobot(polygons=[[(-9, -1), (9, -1), (9, 0), (-9, 0)]])
>>> r = ml.complementarity_step(floor, (0, 0.015), (0, -1))
>>> r.status.name, float(round(r.q[1], 12)), r.p.round(6).tolist()
('ok', 0.01, [0.5])
)doc")
      .def_property_readonly("q", [](const StepResult& r) { return to_numpy(r.q); },
                             "Position after the step.\n\n>>> ml.complementarity_step(ml.PointRobot(), (0, 0), (1, 0)).q.tolist()\n"
                             "[0.01, 0.0]")
      .def_property_readonly("v", [](const StepResult& r) { return to_numpy(r.v); },
                             "Velocity after the step.\n\n>>> ml.complementarity_step(ml.PointRobot(), (0, 0), (1, 0)).v.tolist()\n"
                             "[1.0, 0.0]")
      .def_property_readonly("p", [](const StepResult& r) { return to_numpy(r.p); },
                             "Contact impulses.\n\n>>> ml.complementarity_step(ml.PointRobot(), (0, 0), (1, 0)).p.tolist()\n[]")
      .def_property_readonly("psi", [](const StepResult& r) { return to_numpy(r.psi); },
                             "Signed distances of the active contacts at the start.\n\n"
                             ">>> ml.complementarity_step(ml.PointRobot(circles=[(0, 1, 0.95)]), (0, 0), (0, 0)).psi.round(6).tolist()\n"
                             "[0.05]")
      .def_property_readonly("Wp", [](const StepResult& r) { return to_numpy(r.Wp); },
                             "W p in joint space.\n\n>>> ml.complementarity_step(ml.PointRobot(), (0, 0), (1, 0)).Wp.tolist()\n"
                             "[0.0, 0.0]")
      .def_property_readonly("P_app", [](const StepResult& r) { return to_numpy(r.P_app); },
                             "Applied impulse (h u or the PD law).\n\n"
                             ">>> ml.complementarity_step(ml.PointRobot(), (0, 0), (0, 0), u=(1, 2)).P_app.tolist()\n"
                             "[0.01, 0.02]")
      .def_readonly("status", &StepResult::status,
                    "A ``StepStatus``.\n\n>>> ml.complementarity_step(ml.PointRobot(), (0, 0), (0, 0)).status.name\n'stuck'")
      .def_readonly("lcp_status", &StepResult::lcp_status,
                    "``LCPStatus`` of the contact LCP (``solved`` without contacts).\n\n"
                    ">>> ml.complementarity_step(ml.PointRobot(), (0, 0), (0, 0)).lcp_status.name\n'solved'")
      .def_readonly("contacts", &StepResult::contacts,
                    "Number of active contacts.\n\n>>> ml.complementarity_step(ml.PointRobot(), (0, 0), (0, 0)).contacts\n0")
      .def_readonly("pivots", &StepResult::pivots,
                    "Pivots (or PGS sweeps) of the contact LCP.\n\n"
                    ">>> ml.complementarity_step(ml.PointRobot(), (0, 0), (0, 0)).pivots\n0")
      .def("__repr__", &step_repr);

  py::class_<Propagation>(m, "Propagation", R"doc(
A propagation over a duration: states ``q``, ``v`` (steps + 1 rows, row 0 the
start), per-step ``P_app`` and ``Wp`` (steps rows), times ``t``, ``status``
(``StepStatus``; ``ok`` when the whole duration was covered), ``steps``
taken of ``requested_steps``, ``stopped_early``, ``collision`` (Euler
stopped before an obstacle), ``min_clearance`` over the stored states and
``max_contacts`` active in one step.

>>> import motionlab as ml
>>> p = ml.propagate(ml.PointRobot(), (0, 0), (0, 0), q_goal=(1, 0), duration=1.0)
>>> p.status.name, p.steps, p.q.shape
('ok', 100, (101, 2))
)doc")
      .def_property_readonly("q", [](const Propagation& p) { return to_numpy(p.q); },
                             "Positions (steps + 1, dof).\n\n"
                             ">>> ml.propagate(ml.PointRobot(), (0, 0), (1, 0), duration=0.02).q.tolist()\n"
                             "[[0.0, 0.0], [0.01, 0.0], [0.02, 0.0]]")
      .def_property_readonly("v", [](const Propagation& p) { return to_numpy(p.v); },
                             "Velocities (steps + 1, dof).\n\n"
                             ">>> ml.propagate(ml.PointRobot(), (0, 0), (1, 0), duration=0.01).v.tolist()\n"
                             "[[1.0, 0.0], [1.0, 0.0]]")
      .def_property_readonly("P_app", [](const Propagation& p) { return to_numpy(p.P_app); },
                             "Applied impulses (steps, dof).\n\n"
                             ">>> ml.propagate(ml.PointRobot(), (0, 0), (0, 0), u=(1, 0), duration=0.01).P_app.tolist()\n"
                             "[[0.01, 0.0]]")
      .def_property_readonly("Wp", [](const Propagation& p) { return to_numpy(p.Wp); },
                             "Contact impulses in joint space (steps, dof).\n\n"
                             ">>> ml.propagate(ml.PointRobot(), (0, 0), (1, 0), duration=0.01).Wp.tolist()\n"
                             "[[0.0, 0.0]]")
      .def_property_readonly("t", [](const Propagation& p) { return to_numpy(p.t); },
                             "Times of the states.\n\n"
                             ">>> ml.propagate(ml.PointRobot(), (0, 0), (1, 0), duration=0.02).t.round(12).tolist()\n"
                             "[0.0, 0.01, 0.02]")
      .def_readonly("status", &Propagation::status,
                    "A ``StepStatus``.\n\n>>> ml.propagate(ml.PointRobot(), (0, 0), (1, 0), duration=0.1).status.name\n'ok'")
      .def_readonly("steps", &Propagation::steps,
                    "Steps taken.\n\n>>> ml.propagate(ml.PointRobot(), (0, 0), (1, 0), duration=0.1).steps\n10")
      .def_readonly("requested_steps", &Propagation::requested_steps,
                    "ceil(duration / h).\n\n>>> ml.propagate(ml.PointRobot(), (0, 0), (1, 0), duration=0.1).requested_steps\n10")
      .def_readonly("stopped_early", &Propagation::stopped_early,
                    "Whether an early stop ended it.\n\n"
                    ">>> ml.propagate(ml.PointRobot(), (0, 0), (0, 0), duration=1).stopped_early\nTrue")
      .def_readonly("collision", &Propagation::collision,
                    "Euler only: stopped before entering an obstacle.\n\n"
                    ">>> ml.propagate(ml.PointRobot(circles=[(1, 0, 0.5)]), (0, 0), (1, 0), duration=1,\n"
                    "...              method='euler').collision\nTrue")
      .def_readonly("min_clearance", &Propagation::min_clearance,
                    "Smallest clearance over the stored states.\n\n"
                    ">>> ml.propagate(ml.PointRobot(circles=[(0, 3, 1)]), (0, 0), (0, 0), duration=0.1).min_clearance\n2.0")
      .def_readonly("max_contacts", &Propagation::max_contacts,
                    "Largest number of active contacts in one step.\n\n"
                    ">>> ml.propagate(ml.PointRobot(), (0, 0), (1, 0), duration=0.1).max_contacts\n0")
      .def("__repr__", &prop_repr);

  const auto& step_table = complementarity_step_option_table();
  publish("complementarity_step", specs_of(step_table));
  m.def(
      "complementarity_step",
      [](const Robot& robot, py::handle q, py::handle v, py::handle u, py::handle q_goal, py::handle Kp, py::handle Kd,
         py::handle h, py::handle eps, py::handle activation_extra, py::handle u_min, py::handle u_max, py::handle lcp,
         py::handle stuck_tol, const py::kwargs& kw) {
        const auto& t = complementarity_step_option_table();
        no_other_options(t, kw);
        const VecX qq = to_vector(q, "q", robot.dof()), vv = to_vector(v, "v", robot.dof());
        // docs/models/conventions.md: a state inside an obstacle is invalid input, as for the planners' start
        if (robot.clearance(qq) < 0.0) invalid("q", "is in collision (clearance " + fmt(robot.clearance(qq)) + ")");
        const InputLaw in = input_arg(robot, u, q_goal, Kp, Kd);
        StepOptions o;
        set_options(t, o, {{"h", h}, {"eps", eps}, {"activation_extra", activation_extra}, {"lcp", lcp},
                           {"stuck_tol", stuck_tol}});
        bounds_arg(robot, u_min, u_max, o);
        o.check(robot.dof());
        return complementarity_step(robot, qq, vv, in, o);
      },
      py::arg("robot"), py::arg("q"), py::arg("v"), py::arg("u") = py::none(), py::arg("q_goal") = py::none(),
      py::arg("Kp") = py::none(), py::arg("Kd") = py::none(), option_arg(step_table, "h"),
      option_arg(step_table, "eps"), option_arg(step_table, "activation_extra"), py::arg("u_min") = py::none(),
      py::arg("u_max") = py::none(), option_arg(step_table, "lcp"), option_arg(step_table, "stuck_tol"),
      with_options_doc(R"doc(
One complementarity time step of length ``h`` with safety distance ``eps``:
``M v+ = M v - h C v + W p + P_app``, ``q+ = q + h v+``, with the contact
impulses ``p`` from the LCP ``0 <= p  _|_  psi + h W^T v+ - eps >= 0``.
The input is a constant force ``u`` (``P_app = h u``), or a PD pull to
``q_goal`` (``P_app = -h (Kp (q - q_goal) + Kd v)``, gains identity by
default), or nothing. ``u_max`` / ``u_min`` (scalar or per coordinate;
``u_min`` defaults to ``-u_max``) bound ``(P_app + W p) / h``. ``lcp`` is
``"lemke"`` or ``"pgs"``. Contacts enter when
``psi < eps + 2 h |v| + activation_extra``.

>>> import motionlab as ml
>>> gap = ml.PointRobot(polygons=[[(-1, -1), (0, -1), (0, 1), (-1, 1)],
...                               [(0.015, -1), (1, -1), (1, 1), (0.015, 1)]])
>>> ml.complementarity_step(gap, (0.0075, 0), (0, 1)).status.name
'blocked'
)doc", specs_of(step_table)));

  const auto& prop_table = propagate_option_table();
  publish("propagate", specs_of(prop_table));
  m.def(
      "propagate",
      [](const Robot& robot, py::handle q0, py::handle v0, py::handle u, py::handle q_goal, py::handle Kp,
         py::handle Kd, py::handle duration, py::handle h, py::handle eps, py::handle activation_extra,
         py::handle u_min, py::handle u_max, py::handle method, py::handle lcp, py::handle stuck_tol,
         py::handle collision_margin, const py::kwargs& kw) {
        const auto& t = propagate_option_table();
        no_other_options(t, kw);
        const VecX q = to_vector(q0, "q0", robot.dof()), v = to_vector(v0, "v0", robot.dof());
        if (robot.clearance(q) < 0.0) invalid("q0", "is in collision (clearance " + fmt(robot.clearance(q)) + ")");
        const InputLaw in = input_arg(robot, u, q_goal, Kp, Kd);
        PropagateOptions o;
        set_options(t, o, {{"duration", duration}, {"h", h}, {"eps", eps}, {"activation_extra", activation_extra},
                           {"method", method}, {"lcp", lcp}, {"stuck_tol", stuck_tol},
                           {"collision_margin", collision_margin}});
        bounds_arg(robot, u_min, u_max, o.step);
        o.step.check(robot.dof());
        return without_gil([&] { return propagate(robot, q, v, in, o); });
      },
      py::arg("robot"), py::arg("q0"), py::arg("v0"), py::arg("u") = py::none(), py::arg("q_goal") = py::none(),
      py::arg("Kp") = py::none(), py::arg("Kd") = py::none(), option_arg(prop_table, "duration"),
      option_arg(prop_table, "h"), option_arg(prop_table, "eps"), option_arg(prop_table, "activation_extra"),
      py::arg("u_min") = py::none(), py::arg("u_max") = py::none(), option_arg(prop_table, "method"),
      option_arg(prop_table, "lcp"), option_arg(prop_table, "stuck_tol"), option_arg(prop_table, "collision_margin"),
      with_options_doc(R"doc(
Applies one input (as in ``complementarity_step``) for ``duration``
seconds, ``ceil(duration / h)`` steps. ``method="complementarity"`` steps
through contacts and stops early when blocked, stuck over two steps, or
outside the actuator bounds; ``method="euler"`` integrates without contact
forces and stops before the first state with clearance below
``collision_margin`` (status ``blocked``, ``collision`` True).

>>> import motionlab as ml
>>> wall = ml.PointRobot(polygons=[[(1, -5), (2, -5), (2, 5), (1, 5)]])
>>> p = ml.propagate(wall, (0, 0), (0, 0), q_goal=(3, 1), duration=10.0)
>>> p.status.name, round(p.min_clearance, 9), bool(p.q[-1, 0] <= 0.99)
('ok', 0.01, True)
>>> ml.propagate(wall, (0, 0), (0, 0), q_goal=(3, 1), duration=10.0, method="euler").collision
True
)doc", specs_of(prop_table)));
}

MOTIONLAB_BIND(93, init_timestep)
