// Python bindings of the kinodynamic RRTs and the level expansion (docs/models/p004.md
// section 3). The planner keeps a reference to its robot (held by
// shared_ptr, as the contact bindings register it).
#include <memory>
#include <sstream>

#include "convert.hpp"
#include "motionlab/rrt.hpp"
#include "nogil.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using namespace motionlab_py;

namespace {

// Gains: None = identity, a number = that times identity, (dof,) = diagonal, (dof, dof) = full.
MatX gain_arg(py::handle obj, int dof, const char* name) {
  if (obj.is_none()) return MatX::Identity(dof, dof);
  auto a = as_array(obj, name);
  if (a.ndim() == 0) return to_scalar(obj, name) * MatX::Identity(dof, dof);
  if (a.ndim() == 1) return to_vector(obj, name, dof).asDiagonal();
  return to_matrix(obj, name, dof, dof);
}

// Symmetric actuator bounds |u_i| <= limit_i on (P_app + W p) / h; None = none.
void limit_arg(py::handle obj, int dof, StepOptions& s) {
  if (obj.is_none()) return;
  auto a = as_array(obj, "actuator_limit");
  VecX lim = a.ndim() == 0 ? VecX::Constant(dof, to_scalar(obj, "actuator_limit"))
                           : to_vector(obj, "actuator_limit", dof);
  s.set_symmetric_limit(lim);
}

std::shared_ptr<Robot> robot_arg(py::handle obj) {
  if (obj.is_none()) throw py::value_error("robot: must be a robot (ml.PointRobot or ml.TwoLinkDynamics), got None");
  try {
    return obj.cast<std::shared_ptr<Robot>>();
  } catch (const py::cast_error&) {
    throw py::value_error("robot: must be a robot (ml.PointRobot or ml.TwoLinkDynamics)");
  }
}

// The vector and matrix arguments shared by KinoRRT and level_expansion
// (the scalars go through the planner's option table).
void vector_options(const Robot& r, RRTOptions& o, py::handle Kp, py::handle Kd, py::handle actuator_limit,
                    py::handle input_signs) {
  const int dof = r.dof();
  if (!input_signs.is_none()) o.input_signs = to_vector(input_signs, "input_signs", dof);
  o.Kp = gain_arg(Kp, dof, "Kp");
  o.Kd = gain_arg(Kd, dof, "Kd");
  limit_arg(actuator_limit, dof, o.step);
}

VecX opt_vector(py::handle obj, const char* name, Eigen::Index n) {
  return obj.is_none() ? VecX() : to_vector(obj, name, n);
}

struct PyKinoRRT {
  std::shared_ptr<Robot> robot;
  std::unique_ptr<KinoRRT> planner;
};

py::list int_list(const std::vector<int>& v) {
  py::list l;
  for (int x : v) l.append(x);
  return l;
}

std::string result_repr(const RRTResult& r) {
  std::ostringstream s;
  s << "RRTResult(status=" << to_string(r.status) << ", propagation=" << to_string(r.propagation)
    << ", n_nodes=" << r.n_nodes << ", levels=" << r.levels << ", path_steps="
    << (r.path.rows() > 0 ? r.path.rows() - 1 : 0) << ", propagations=" << r.propagations
    << ", rejected=" << r.rejected << ")";
  return s.str();
}

}  // namespace

static void init_rrt(py::module_& m) {
  py::class_<RRTInputs>(m, "RRTInputs", R"doc(
The inputs along a solution path, one row per time step, as impulses over
one step h: ``applied`` (P_app, the input used in the simulation),
``contact`` (W p, the contact impulses mapped to the actuator space) and
``final`` (P_app + W p, the input that produces the collision-free motion).
Divide by h for forces / torques.

>>> import motionlab as ml
>>> robot = ml.PointRobot(polygons=[[(1, 1), (2, 1), (2, 2), (1, 2)]])
>>> r = ml.level_expansion(robot, (0, 0, 0, 0), (3, 0, 0, 0), dt=20.0, Kp=1, Kd=1, max_levels=1)
>>> r.inputs.final.shape == r.inputs.applied.shape == (len(r.path) - 1, 2)
True
)doc")
      .def_property_readonly("applied", [](const RRTInputs& i) { return to_numpy(i.applied); }, "P_app per step.")
      .def_property_readonly("contact", [](const RRTInputs& i) { return to_numpy(i.contact); }, "W p per step.")
      .def_property_readonly("final", [](const RRTInputs& i) { return to_numpy(i.final); }, "P_app + W p per step.")
      .def("__repr__", [](const RRTInputs& i) {
        return "RRTInputs(steps=" + std::to_string(i.applied.rows()) + ", dof=" + std::to_string(i.applied.cols()) + ")";
      });

  py::class_<RRTResult>(m, "RRTResult", R"doc(
Result of ``KinoRRT.plan`` and ``level_expansion``.

``status`` is a ``PlanStatus``: ``reached``, ``max_iterations`` (node,
sample or level budget spent) or ``no_path`` (level expansion: a level
produced no new node). The tree: ``nodes`` (n, 2 dof) states (q, v) with
the root (start) in row 0, ``parents`` (-1 for the root), ``depth``,
``input_index`` (0 = PD pull to the goal; then the coordinate inputs:
``input_set="one_sign"`` 1..dof = s_i u_max on coordinate i,
``"both_signs"`` 1..2 dof = +u_max / -u_max on each coordinate in turn; the
last index = the random input; -1 for the root),
``edge_u`` (the constant input of each edge; NaN for the PD input),
``edge_steps`` / ``edge_duration`` (segments can end early: stuck, blocked,
infeasible, or cut where they enter the goal region) and ``segments`` (the
dense states of each edge, row 0 its parent's state). The solution (empty
unless reached): ``path`` (steps + 1, 2 dof) dense states every h,
``path_t``, ``inputs`` (an ``RRTInputs``), ``path_nodes`` (node ids root to
goal) and ``path_node_rows`` (their rows in ``path``). Counters:
``n_nodes``, ``levels`` (level expansion: levels expanded; RRT: depth of
the goal node), ``iterations`` (RRT samples), ``propagations`` (inputs
applied) and ``rejected``.

>>> import motionlab as ml
>>> robot = ml.PointRobot(polygons=[[(1, -1), (2, -1), (2, 1), (1, 1)]])
>>> r = ml.level_expansion(robot, (0, 0, 0, 0), (3, 0, 0, 0), dt=2.0, max_levels=2)
>>> r.status.name, r.levels, r.propagations == r.n_nodes - 1 + r.rejected
('max_iterations', 2, True)
)doc")
      .def_readonly("status", &RRTResult::status)
      .def_property_readonly("propagation", [](const RRTResult& r) { return std::string(to_string(r.propagation)); })
      .def_property_readonly("nodes", [](const RRTResult& r) { return to_numpy(r.nodes); })
      .def_property_readonly("parents", [](const RRTResult& r) { return int_list(r.parents); })
      .def_property_readonly("depth", [](const RRTResult& r) { return int_list(r.depth); })
      .def_property_readonly("input_index", [](const RRTResult& r) { return int_list(r.input_index); })
      .def_property_readonly("edge_u", [](const RRTResult& r) { return to_numpy(r.edge_u); })
      .def_property_readonly("edge_duration", [](const RRTResult& r) { return to_numpy(r.edge_duration); })
      .def_property_readonly("edge_steps", [](const RRTResult& r) { return int_list(r.edge_steps); })
      .def_property_readonly("segments",
                             [](const RRTResult& r) {
                               py::list l;
                               for (const auto& s : r.segments) l.append(to_numpy(s));
                               return l;
                             })
      .def_property_readonly("path", [](const RRTResult& r) { return to_numpy(r.path); })
      .def_property_readonly("path_t", [](const RRTResult& r) { return to_numpy(r.path_t); })
      .def_readonly("inputs", &RRTResult::inputs)
      .def_property_readonly("path_nodes", [](const RRTResult& r) { return int_list(r.path_nodes); })
      .def_property_readonly("path_node_rows", [](const RRTResult& r) { return int_list(r.path_node_rows); })
      .def_readonly("goal_node", &RRTResult::goal_node)
      .def_readonly("n_nodes", &RRTResult::n_nodes)
      .def_readonly("levels", &RRTResult::levels)
      .def_readonly("iterations", &RRTResult::iterations)
      .def_readonly("propagations", &RRTResult::propagations)
      .def_readonly("rejected", &RRTResult::rejected)
      .def("__repr__", &result_repr);

  const auto& rrt = rrt_option_table(RRTPlanner::rrt);
  const auto& level = rrt_option_table(RRTPlanner::level_expansion);
  publish("KinoRRT", specs_of(rrt));
  publish("level_expansion", specs_of(level));
  py::class_<PyKinoRRT>(m, "KinoRRT", with_options_doc(R"doc(
Kinodynamic RRT (paper algorithm 1) from state ``start`` to the goal region
around state ``goal`` (states are (q, v), 2 dof values).

Each iteration samples a state (the goal with probability ``goal_bias``,
else uniformly in the box ``lower``..``upper``; default: the start/goal box
grown by max(1, |q_goal - q_start|) in q and +-1 in v), picks the nearest
node in the weighted metric sum w_i (x_i - y_i)^2 (``weights``; default 1
for q, 0.25 for v), applies every input of the set for ``dt`` seconds and
keeps the one whose end state is nearest the sample. The input set: the PD
pull to the goal (gains ``Kp``, ``Kd``: number, diagonal or matrix; default
identity), the maximum input ``u_max`` along each coordinate and
(``random_input``) one random input in [-u_max, u_max]^dof. With
``input_set="one_sign"`` (the paper's set, default) each coordinate gets one
input, of sign ``input_signs`` (dof values +1 / -1; default: the sign of
q_goal - q_start in that coordinate); ``"both_signs"`` uses +-u_max on
every coordinate.

``propagation="euler"`` is the basic planner: plain Euler steps, a segment
that reaches a collision is thrown away. ``"complementarity"`` propagates
with the complementarity time stepping (step ``h``, safety distance
``eps``), so every segment is collision-free and the stored input is
P_app + W p. A segment that gets stuck (state unchanged over two steps),
blocked or outside ``actuator_limit`` is rejected with
``stuck_rule="reject"`` (the paper's rule, default); ``"truncate"`` keeps it
up to where it stopped if it moved. The goal region: |q - q_goal| <=
goal_tol and |v - v_goal| <= goal_vel_tol.
Budgets: ``max_nodes`` (tree size) and ``max_iterations`` (samples).
Same seed, same result.

>>> import motionlab as ml
>>> robot = ml.PointRobot(polygons=[[(1, -1), (2, -1), (2, 1), (1, 1)]])
>>> rrt = ml.KinoRRT(robot, (0, 0, 0, 0), (3, 0, 0, 0), dt=2.0, seed=1)
>>> r = rrt.plan()
>>> r.status.name, r.path[0].tolist(), bool(abs(r.path[-1, 0] - 3) <= 0.05)
('reached', [0.0, 0.0, 0.0, 0.0], True)
)doc", specs_of(rrt)))
      .def(py::init([](py::handle robot, py::handle start, py::handle goal, py::handle propagation, py::handle dt,
                       py::handle h, py::handle eps, py::handle u_max, py::handle Kp, py::handle Kd,
                       py::handle goal_tol, py::handle goal_vel_tol, py::handle max_nodes, py::handle max_iterations,
                       py::handle seed, py::handle lower, py::handle upper, py::handle weights,
                       py::handle goal_bias, py::handle random_input, py::handle actuator_limit,
                       py::handle input_set, py::handle input_signs, py::handle stuck_rule, const py::kwargs& kw) {
             const auto& t = rrt_option_table(RRTPlanner::rrt);
             no_other_options(t, kw);
             auto r = robot_arg(robot);
             const int n = 2 * r->dof();
             const VecX s = to_vector(start, "start", n), g = to_vector(goal, "goal", n);
             RRTOptions o;
             set_options(t, o, {{"propagation", propagation}, {"dt", dt}, {"h", h}, {"eps", eps}, {"u_max", u_max},
                                {"goal_tol", goal_tol}, {"goal_vel_tol", goal_vel_tol}, {"max_nodes", max_nodes},
                                {"max_iterations", max_iterations}, {"seed", seed}, {"goal_bias", goal_bias},
                                {"random_input", random_input}, {"input_set", input_set}, {"stuck_rule", stuck_rule}});
             vector_options(*r, o, Kp, Kd, actuator_limit, input_signs);
             o.lower = opt_vector(lower, "lower", n);
             o.upper = opt_vector(upper, "upper", n);
             o.weights = opt_vector(weights, "weights", n);
             PyKinoRRT p;
             p.planner = std::make_unique<KinoRRT>(*r, s, g, o);
             p.robot = std::move(r);
             return p;
           }),
           py::arg("robot"), py::arg("start"), py::arg("goal"), option_arg(rrt, "propagation"), option_arg(rrt, "dt"),
           option_arg(rrt, "h"), option_arg(rrt, "eps"), option_arg(rrt, "u_max"), py::arg("Kp") = py::none(),
           py::arg("Kd") = py::none(), option_arg(rrt, "goal_tol"), option_arg(rrt, "goal_vel_tol"),
           option_arg(rrt, "max_nodes"), option_arg(rrt, "max_iterations"), option_arg(rrt, "seed"),
           py::arg("lower") = py::none(), py::arg("upper") = py::none(), py::arg("weights") = py::none(),
           option_arg(rrt, "goal_bias"), option_arg(rrt, "random_input"), py::arg("actuator_limit") = py::none(),
           option_arg(rrt, "input_set"), py::arg("input_signs") = py::none(), option_arg(rrt, "stuck_rule"))
      .def(
          "plan",
          [](const PyKinoRRT& p) {
            return without_gil([&] { return p.planner->plan(); });
          },
          R"doc(
Grows the tree until a segment enters the goal region or a budget is spent;
returns an ``RRTResult``.

>>> import motionlab as ml
>>> rrt = ml.KinoRRT(ml.PointRobot(), (0, 0, 0, 0), (1, 0, 0, 0), dt=10.0)
>>> r = rrt.plan()
>>> r.status.name, r.n_nodes, r.input_index[r.goal_node]    # the PD pull alone
('reached', 2, 0)
)doc")
      .def_property_readonly("robot", [](const PyKinoRRT& p) { return p.robot; }, "The robot.")
      .def_property_readonly("start", [](const PyKinoRRT& p) { return to_numpy(p.planner->start()); }, "Start state.")
      .def_property_readonly("goal", [](const PyKinoRRT& p) { return to_numpy(p.planner->goal()); }, "Goal state.")
      .def_property_readonly("propagation",
                             [](const PyKinoRRT& p) { return std::string(to_string(p.planner->options().propagation)); },
                             "'euler' or 'complementarity'.")
      .def_property_readonly("dt", [](const PyKinoRRT& p) { return p.planner->options().dt; }, "Input duration.")
      .def_property_readonly("input_set",
                             [](const PyKinoRRT& p) { return std::string(to_string(p.planner->options().input_set)); },
                             "'one_sign' or 'both_signs'.")
      .def_property_readonly("input_signs", [](const PyKinoRRT& p) { return to_numpy(p.planner->input_signs()); },
                             "Signs of the one_sign coordinate inputs (resolved).")
      .def_property_readonly("stuck_rule",
                             [](const PyKinoRRT& p) { return std::string(to_string(p.planner->options().stuck_rule)); },
                             "'reject' or 'truncate'.")
      .def_property_readonly("lower", [](const PyKinoRRT& p) { return to_numpy(p.planner->options().lower); },
                             "Sampling box, lower corner.")
      .def_property_readonly("upper", [](const PyKinoRRT& p) { return to_numpy(p.planner->options().upper); },
                             "Sampling box, upper corner.")
      .def_property_readonly(
          "options",
          [](const PyKinoRRT& p) { return options_dict(rrt_option_table(RRTPlanner::rrt), p.planner->options()); },
          "The named options as a dict (a copy, the budgets resolved).\n\n"
          ">>> import motionlab as ml\n>>> ml.KinoRRT(ml.PointRobot(), (0, 0, 0, 0), (1, 0, 0, 0)).options['max_iterations']\n"
          "20000")
      .def("__repr__", [](const PyKinoRRT& p) {
        const RRTOptions& o = p.planner->options();
        std::ostringstream s;
        s << "KinoRRT(propagation=" << to_string(o.propagation) << ", dt=" << o.dt << ", h=" << o.step.h
          << ", eps=" << o.step.eps << ", u_max=" << o.u_max << ", max_nodes=" << *o.max_nodes << ", seed=" << o.seed
          << ")";
        return s.str();
      });

  m.def(
      "level_expansion",
      [](py::handle robot, py::handle start, py::handle goal, py::handle dt, py::handle h, py::handle eps,
         py::handle u_max, py::handle Kp, py::handle Kd, py::handle goal_tol, py::handle goal_vel_tol,
         py::handle max_levels, py::handle max_nodes, py::handle propagation, py::handle actuator_limit,
         py::handle input_set, py::handle input_signs, py::handle stuck_rule, const py::kwargs& kw) {
        const auto& t = rrt_option_table(RRTPlanner::level_expansion);
        no_other_options(t, kw);
        auto r = robot_arg(robot);
        const int n = 2 * r->dof();
        const VecX s = to_vector(start, "start", n), g = to_vector(goal, "goal", n);
        RRTOptions o;
        set_options(t, o, {{"dt", dt}, {"h", h}, {"eps", eps}, {"u_max", u_max}, {"goal_tol", goal_tol},
                           {"goal_vel_tol", goal_vel_tol}, {"max_levels", max_levels}, {"max_nodes", max_nodes},
                           {"propagation", propagation}, {"input_set", input_set}, {"stuck_rule", stuck_rule}});
        vector_options(*r, o, Kp, Kd, actuator_limit, input_signs);
        o = resolved(o, RRTPlanner::level_expansion);
        {
          // Validate (start / goal in collision, options) before releasing the GIL.
          KinoRRT check(*r, s, g, o);
        }
        return without_gil([&] { return level_expansion(*r, s, g, o); });
      },
      py::arg("robot"), py::arg("start"), py::arg("goal"), option_arg(level, "dt"), option_arg(level, "h"),
      option_arg(level, "eps"), option_arg(level, "u_max"), py::arg("Kp") = py::none(), py::arg("Kd") = py::none(),
      option_arg(level, "goal_tol"), option_arg(level, "goal_vel_tol"), option_arg(level, "max_levels"),
      option_arg(level, "max_nodes"), option_arg(level, "propagation"), py::arg("actuator_limit") = py::none(),
      option_arg(level, "input_set"), py::arg("input_signs") = py::none(), option_arg(level, "stuck_rule"),
      with_options_doc(R"doc(
Level expansion (the "very basic RDT" of paper example 2): from the start,
apply every input of the set (the PD pull to the goal and the coordinate
inputs of ``input_set`` / ``input_signs``; no random input) for ``dt``
seconds to every node of the last level, until a segment enters the goal
region. With ``stuck_rule="reject"`` (default) an input whose propagation
gets stuck (state unchanged over two steps), blocked or infeasible is
rejected. Arguments as for ``KinoRRT``; ``max_levels`` and ``max_nodes``
bound the search. Returns an ``RRTResult`` whose ``levels`` is the depth of the goal
node (or the levels expanded when the goal was not reached).

>>> import motionlab as ml
>>> ex = ml.scenarios.p004.example(2)
>>> r = ml.level_expansion(ex["robot"], ex["start"], ex["goal"], dt=ex["dt"], Kp=ex["Kp"], Kd=ex["Kd"],
...                        input_signs=ex["input_signs"])
>>> r.status.name, r.levels, r.n_nodes <= 27
('reached', 3, True)
)doc", specs_of(level)));
}

MOTIONLAB_BIND(95, init_rrt)
