// Python bindings of the fuzzy-GA planner for two arms (docs/models/p000.md sections 3-5).
#include <pybind11/stl.h>

#include <sstream>

#include "convert.hpp"
#include "motionlab/fugatp.hpp"
#include "nogil.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using namespace motionlab_py;

namespace {

// Reads a field of a case given as a dict or as an object with attributes.
py::object case_field(py::handle c, const char* key) {
  if (py::isinstance<py::dict>(c)) {
    py::dict d = py::reinterpret_borrow<py::dict>(c);
    if (!d.contains(key)) throw py::value_error(std::string("case: missing '") + key + "'");
    return d[key];
  }
  if (!py::hasattr(c, key)) throw py::value_error(std::string("case: missing '") + key + "'");
  return c.attr(key);
}

bool case_dynamic(py::handle c) {
  const bool has = py::isinstance<py::dict>(c) ? py::reinterpret_borrow<py::dict>(c).contains("mode")
                                               : py::hasattr(c, "mode");
  if (!has) return false;
  const std::string mode = py::str(case_field(c, "mode"));
  if (mode == "static") return false;
  if (mode == "dynamic") return true;
  throw py::value_error("case.mode: must be 'static' or 'dynamic', got '" + mode + "'");
}

FugatpCase case_arg(const TwoArmCell& cell, py::handle c) {
  FugatpCase p;
  p.start_a = to_vector(case_field(c, "start_a"), "start_a", cell.arm_a().n());
  p.start_b = to_vector(case_field(c, "start_b"), "start_b", cell.arm_b().n());
  p.goal_a = to_vector(case_field(c, "goal_a"), "goal_a", 2);
  p.goal_b = to_vector(case_field(c, "goal_b"), "goal_b", 2);
  p.dynamic = case_dynamic(c);
  return p;
}

// The variant first: it selects the defaults (fugatp_options) that the
// other options then override.
FugatpOptions base_options(const py::kwargs& kw) {
  FugatpOptions o;
  if (kw.contains("variant")) {
    set_option(fugatp_option_table(), o, "variant", kw["variant"]);
    o = fugatp_options(o.variant);
  }
  return o;
}

std::string result_repr(const FugatpResult& r) {
  std::ostringstream s;
  s << "FugatpResult(status=" << to_string(r.status) << ", segments=" << r.segments
    << ", mode=" << (r.dynamic ? "dynamic" : "static") << ", error_a=" << r.a.error[r.a.error.size() - 1]
    << ", error_b=" << r.b.error[r.b.error.size() - 1]
    << ", min_distance=" << (r.min_distance.size() ? r.min_distance.minCoeff() : r.start_distance) << ")";
  return s.str();
}

}  // namespace

static void init_fugatp(py::module_& m) {
  const auto& table = fugatp_option_table();
  publish("plan_fugatp", specs_of(table));
  py::class_<TwoArmCell>(m, "TwoArmCell", R"doc(
Two planar arms sharing one workspace (docs/models/p000.md). Each arm sees the
other's links as moving segment obstacles.

``TwoArmCell.paper(3)`` / ``TwoArmCell.paper(7)`` build the cells of the
paper's tables (A at the origin, B mirrored at ``(x_B, 0)``).

>>> import motionlab as ml
>>> cell = ml.TwoArmCell.paper(3)
>>> cell.arm_b.base.tolist(), cell.arm_b.n
([3.6, 0.0], 3)
>>> round(cell.min_distance([0, 0, 0], [0, 0, 0]), 6)   # tips 2.1 and 1.5 overlap
0.0
)doc")
      .def(py::init<const PlanarArm&, const PlanarArm&>(), py::arg("arm_a"), py::arg("arm_b"))
      .def_static("paper", &two_arm_cell_paper, py::arg("dof"),
                  "The cell of docs/models/p000.md for dof 3 (links 0.7, x_B = 3.6) or 7 (links 0.6, x_B = 5.95).\n\n"
                  ">>> import motionlab as ml\n>>> round(ml.TwoArmCell.paper(7).arm_a.reach, 12)\n4.2")
      .def_property_readonly("arm_a", &TwoArmCell::arm_a, "Arm A (a PlanarArm).")
      .def_property_readonly("arm_b", &TwoArmCell::arm_b, "Arm B (a PlanarArm).")
      .def(
          "min_distance",
          [](const TwoArmCell& c, py::handle qa, py::handle qb) {
            return c.min_distance(to_vector(qa, "q_a", c.arm_a().n()), to_vector(qb, "q_b", c.arm_b().n()));
          },
          py::arg("q_a"), py::arg("q_b"),
          "Smallest link-link distance between A at q_a and B at q_b.\n\n"
          ">>> import motionlab as ml\n>>> round(ml.TwoArmCell.paper(3).min_distance([1.5708, 0, 0], [0, 0, 0]), 3)\n1.5")
      .def("__repr__", [](const TwoArmCell& c) {
        std::ostringstream s;
        s << "TwoArmCell(arm_a: " << c.arm_a().n() << " links at (" << c.arm_a().base().x() << ", "
          << c.arm_a().base().y() << "), arm_b: " << c.arm_b().n() << " links at (" << c.arm_b().base().x()
          << ", " << c.arm_b().base().y() << "))";
        return s.str();
      });

  py::class_<FugatpTrajectory>(m, "FugatpTrajectory", R"doc(
Joint positions, velocities and accelerations at the segment boundaries
``t_k = k dt`` (columns: A's joints, then B's). The arms rest before the
start and after the end; central differences give ``qd`` and ``qdd``.

>>> import motionlab as ml
>>> case = ml.scenarios.p000.case("3dof", "static", "I")
>>> tr = ml.plan_fugatp(case.cell, case).trajectory(dt=0.05)
>>> tr.q.shape[1], float(tr.qd[:, 3:].max())    # 3 + 3 joints; B (frozen) never moves
(6, 0.0)
)doc")
      .def_property_readonly("times", [](const FugatpTrajectory& t) { return to_numpy(t.times); })
      .def_property_readonly("q", [](const FugatpTrajectory& t) { return to_numpy(t.q); })
      .def_property_readonly("qd", [](const FugatpTrajectory& t) { return to_numpy(t.qd); })
      .def_property_readonly("qdd", [](const FugatpTrajectory& t) { return to_numpy(t.qdd); })
      .def("__repr__", [](const FugatpTrajectory& t) {
        std::ostringstream s;
        s << "FugatpTrajectory(samples=" << t.times.size() << ", joints=" << t.q.cols() << ")";
        return s.str();
      });

  py::class_<FugatpResult>(m, "FugatpResult", R"doc(
Result of ``plan_fugatp``. ``status`` is a PlanStatus (reached, collision,
oscillation, local_minimum or max_iterations). Per segment k (rows) and
joint (columns): ``dq_ga_a`` the GA increment, ``dq_fuzzy_a`` the fuzzy
correction (radians, after distal propagation), ``dq_a`` the increment
applied; the same for arm B (zeros when B is frozen). ``q_a`` has
``segments + 1`` rows (row 0 = start); ``error_a`` too. ``min_distance[k]``
is the smallest link-link distance after segment k.

>>> import motionlab as ml
>>> case = ml.scenarios.p000.case("3dof", "static", "I")
>>> r = ml.plan_fugatp(case.cell, case, seed=1)
>>> r.status.name, bool(r.error_a[-1] < 0.01), r.q_a.shape == (r.segments + 1, 3)
('reached', True, True)
)doc")
      .def_readonly("status", &FugatpResult::status)
      .def_readonly("segments", &FugatpResult::segments)
      .def_readonly("dynamic", &FugatpResult::dynamic)
      .def_readonly("evaluations", &FugatpResult::evaluations, "GA fitness evaluations over the run.")
      .def_readonly("start_distance", &FugatpResult::start_distance)
      .def_readonly("goal_tol", &FugatpResult::goal_tol)
      .def_readonly("r", &FugatpResult::r)
      .def_property_readonly("q_a", [](const FugatpResult& r) { return to_numpy(r.a.q); })
      .def_property_readonly("q_b", [](const FugatpResult& r) { return to_numpy(r.b.q); })
      .def_property_readonly("dq_ga_a", [](const FugatpResult& r) { return to_numpy(r.a.dq_ga); })
      .def_property_readonly("dq_ga_b", [](const FugatpResult& r) { return to_numpy(r.b.dq_ga); })
      .def_property_readonly("dq_fuzzy_a", [](const FugatpResult& r) { return to_numpy(r.a.dq_fuzzy); })
      .def_property_readonly("dq_fuzzy_b", [](const FugatpResult& r) { return to_numpy(r.b.dq_fuzzy); })
      .def_property_readonly("dq_a", [](const FugatpResult& r) { return to_numpy(r.a.dq); })
      .def_property_readonly("dq_b", [](const FugatpResult& r) { return to_numpy(r.b.dq); })
      .def_property_readonly("error_a", [](const FugatpResult& r) { return to_numpy(r.a.error); })
      .def_property_readonly("error_b", [](const FugatpResult& r) { return to_numpy(r.b.error); })
      .def_property_readonly("min_distance", [](const FugatpResult& r) { return to_numpy(r.min_distance); })
      .def("trajectory", &FugatpResult::trajectory, py::arg("dt") = 0.05,
           "Positions, velocities and accelerations for segment duration dt (a FugatpTrajectory).\n\n"
           ">>> import motionlab as ml\n>>> c = ml.scenarios.p000.case('3dof', 'static', 'I')\n"
           ">>> float(ml.plan_fugatp(c.cell, c).trajectory(0.1).times[1])\n0.1")
      .def("__repr__", &result_repr);

  m.def(
      "plan_fugatp",
      [](const TwoArmCell& cell, py::handle c, Seed seed, py::handle fuzzy, py::handle ga, py::handle max_segments,
         py::kwargs kw) {
        FugatpCase p = case_arg(cell, c);
        const auto& t = fugatp_option_table();
        FugatpOptions o = base_options(kw);
        set_option(t, o, "fuzzy", fuzzy);
        set_option(t, o, "ga", ga);
        set_option(t, o, "max_segments", max_segments);
        o = options_from_kwargs(t, kw, o);
        return without_gil([&] { return plan_fugatp(cell, p, o, seed); });
      },
      py::arg("cell"), py::arg("case"), py::arg("seed") = 0, option_arg(table, "fuzzy"), option_arg(table, "ga"),
      option_arg(table, "max_segments"), with_options_doc(R"doc(
Plans both arms of ``cell`` with the fuzzy-GA planner (docs/models/p000.md sections 3-5).

``case`` is a dict or an object with ``start_a``, ``goal_a``, ``start_b``,
``goal_b`` (radians, end-effector goals) and ``mode`` ("static": B frozen,
"dynamic": both arms move); ``ml.scenarios.p000.case(...)`` gives the
paper's. ``fuzzy=False`` removes the correction units (and the contact
guard), ``ga=False`` removes the GA (the units alone have no goal).
``variant="paper"`` runs the paper's structure (the GA on eq. 4 alone plus
the fuzzy units, with kappa 1, correction_gain 4 and s 0.35 unless given);
``"enhanced"`` (the default) adds our GA obstacle term, detour, gate, fade,
escape and contact guard. An unknown variant is a ValueError naming it.
The further keyword options are listed below (``docs/options.md``). A goal
out of reach is a ValueError naming ``goal_a`` / ``goal_b``.

>>> import motionlab as ml
>>> case = ml.scenarios.p000.case("3dof", "static", "II")
>>> r = ml.plan_fugatp(case.cell, case, seed=0)
>>> r.status.name, bool(r.min_distance.min() > 0.1)
('reached', True)
>>> ml.plan_fugatp(case.cell, case, seed=0, variant="paper").status.name
'reached'
)doc", specs_of(table)));

  m.def(
      "fugatp_fitness",
      [](const PlanarArm& arm, py::handle q, py::handle goal, double lambda_ext) {
        return fugatp_fitness(arm, to_vector(q, "q", arm.n()), to_vector(goal, "goal", 2), lambda_ext);
      },
      py::arg("arm"), py::arg("q"), py::arg("goal"), py::arg("lambda_ext") = 0.05, R"doc(
Fitness of one pose in the simple-GA step (eq. 4, reconstructed):
``1 / (1 + error + lambda_ext (1 - R / R_max))``.

>>> import motionlab as ml
>>> arm = ml.PlanarArm([0.7, 0.7, 0.7])
>>> round(ml.fugatp_fitness(arm, [0, 0, 0], (2.1, 0.0)), 12)   # at the goal, fully stretched
1.0
)doc");

  m.def(
      "fugatp_link_apf",
      [](const PlanarArm& arm, py::handle q, const PlanarArm& other, py::handle q_other, py::kwargs kw) {
        const FugatpOptions o = options_from_kwargs(fugatp_option_table(), kw, base_options(kw));
        return to_numpy(fugatp_link_apf(arm, to_vector(q, "q", arm.n()), other,
                                        to_vector(q_other, "q_other", other.n()), o));
      },
      py::arg("arm"), py::arg("q"), py::arg("other"), py::arg("q_other"), R"doc(
Potential of the other arm's links on links i..n-1 of ``arm`` (entry i):
the largest line-obstacle potential of a link-pair distance (links i..n-1 of ``arm`` against every link of ``other``)
(options s, r, beta, m as keywords).

>>> import motionlab as ml
>>> cell = ml.TwoArmCell.paper(3)
>>> ml.fugatp_link_apf(cell.arm_a, [1.5708, 0, 0], cell.arm_b, [0, 0, 0]).tolist()   # far apart
[0.0, 0.0, 0.0]
)doc");

  m.def(
      "fugatp_correction",
      [](const PlanarArm& arm, py::handle q, py::handle goal, double start_error, const PlanarArm& other,
         py::handle q_other, py::kwargs kw) {
        const FugatpOptions o = options_from_kwargs(fugatp_option_table(), kw, base_options(kw));
        VecX qq = to_vector(q, "q", arm.n()), qo = to_vector(q_other, "q_other", other.n());
        Vec2 g = to_vector(goal, "goal", 2);
        MatX inputs;
        VecX dq = fugatp_correction(arm, qq, g, start_error, other, qo, o, &inputs);
        return py::make_tuple(to_numpy(dq), to_numpy(inputs));
      },
      py::arg("arm"), py::arg("q"), py::arg("goal"), py::arg("start_error"), py::arg("other"),
      py::arg("q_other"), R"doc(
Fuzzy correction of ``arm`` at its proposed pose ``q``: returns
``(dq_fuzzy, inputs)``, the correction in radians after distal propagation
and an (n, 3) array with each unit's inputs (side, apf, error).

>>> import motionlab as ml
>>> cell = ml.TwoArmCell.paper(3)
>>> dq, inputs = ml.fugatp_correction(cell.arm_a, [0.3, -0.1, -0.1], (1.9, -0.5), 2.0,
...                                   cell.arm_b, [0, 0, 0])
>>> inputs.shape, bool(dq[0] > 0)    # A lies just above B: turned further up
((3, 3), True)
)doc");
}

MOTIONLAB_BIND(75, init_fugatp)
