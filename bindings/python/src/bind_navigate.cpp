// Python bindings of the replanning loop (navigate) and its result types.
#include <sstream>

#include "convert.hpp"
#include "motionlab/navigate.hpp"
#include "nogil.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using namespace motionlab_py;

namespace {

// A Python callable (map, start, goal) -> (k, 2) path or None, as a
// GlobalPlanner. navigate() runs without the GIL; the callback takes it.
GlobalPlanner python_planner(py::object fn) {
  auto holder = std::make_shared<py::object>(std::move(fn));
  return [holder](const PlanRequest& rq, MatX& path) -> bool {
    AcquireGil gil;
    py::object out = (*holder)(rq.inflated, to_numpy(VecX(rq.start)), to_numpy(VecX(rq.goal)));
    if (out.is_none()) return false;
    path = to_matrix(out, "planner", -1, 2);
    return path.rows() > 0;
  };
}

std::string result_repr(const NavigationResult& r) {
  std::ostringstream s;
  s << "NavigationResult(status=" << to_string(r.status) << ", time=" << r.time << ", length=" << r.length
    << ", replans=" << r.replans << ", collided=" << (r.collided ? "True" : "False")
    << ", planning_time=" << r.planning_time << ")";
  return s.str();
}

}  // namespace

static void init_navigate(py::module_& m) {
  const auto& table = navigate_option_table();
  publish("navigate", specs_of(table));
  py::enum_<ReplanReason>(m, "ReplanReason", R"doc(
Why ``navigate`` called the global planner: ``initial`` (the first plan) or
``blocked`` (the rest of the plan crossed an obstacle the LiDAR had just seen).

>>> import motionlab as ml
>>> ml.ReplanReason.blocked.name
'blocked'
)doc")
      .value("initial", ReplanReason::initial)
      .value("blocked", ReplanReason::blocked);

  py::class_<ReplanEvent>(m, "ReplanEvent", R"doc(
One planner call of ``navigate``: simulated ``time`` (s), robot ``pose``
(x, y, heading), ``reason`` (``ReplanReason``), ``success``, the new
``path`` (k, 2; empty on failure), the call's ``cpu_time`` (s) and
``new_cells``, the cells the triggering scan added to the known map.

>>> import motionlab as ml
>>> ml.ReplanEvent.__name__
'ReplanEvent'
)doc")
      .def_readonly("time", &ReplanEvent::time)
      .def_property_readonly("pose", [](const ReplanEvent& e) { return to_numpy(VecX(e.pose)); })
      .def_readonly("reason", &ReplanEvent::reason)
      .def_readonly("success", &ReplanEvent::success)
      .def_property_readonly("path", [](const ReplanEvent& e) { return to_numpy(e.path.rows() ? e.path : MatX(0, 2)); })
      .def_readonly("cpu_time", &ReplanEvent::cpu_time)
      .def_readonly("new_cells", &ReplanEvent::new_cells)
      .def("__repr__", [](const ReplanEvent& e) {
        std::ostringstream s;
        s << "ReplanEvent(time=" << e.time << ", pose=(" << e.pose.x() << ", " << e.pose.y() << ", " << e.pose.z()
          << "), reason=" << to_string(e.reason) << ", success=" << (e.success ? "True" : "False")
          << ", points=" << e.path.rows() << ", cpu_time=" << e.cpu_time << ")";
        return s.str();
      });

  py::class_<NavigationResult>(m, "NavigationResult", R"doc(
Result of ``navigate``: ``status`` (``PlanStatus``: reached, no_path,
collision or max_iterations), ``trajectory`` (m, 4) rows (t, x, y, heading)
every dt, traversed ``time`` (s) and ``length`` (m), ``replans`` (planner
calls after the first), ``log`` (list of ``ReplanEvent``, the initial plan
first), ``collided`` (the robot's body entered an obstacle of the TRUE map),
``planning_time`` (total planner CPU seconds) and ``known`` (the robot's map
at the end, a ``GridMap``).

>>> import motionlab as ml
>>> ml.NavigationResult.__name__
'NavigationResult'
)doc")
      .def_readonly("status", &NavigationResult::status)
      .def_property_readonly("trajectory", [](const NavigationResult& r) { return to_numpy(r.trajectory); })
      .def_readonly("time", &NavigationResult::time)
      .def_readonly("length", &NavigationResult::length)
      .def_readonly("replans", &NavigationResult::replans)
      .def_readonly("log", &NavigationResult::log)
      .def_readonly("collided", &NavigationResult::collided)
      .def_readonly("planning_time", &NavigationResult::planning_time)
      .def_readonly("known", &NavigationResult::known)
      .def("__repr__", &result_repr);

  m.def(
      "navigate",
      [](const GridMap& world, const GridMap& known, py::handle start, py::handle goal, py::object planner,
         py::handle seed, py::handle robot_radius, py::handle body_radius, py::handle v_max, py::handle a_max,
         py::handle dt, py::handle goal_tol, py::handle max_time, py::handle max_replans, py::object lidar,
         const py::kwargs& kw) {
        const Vec2 s = to_vector(start, "start", 2), g = to_vector(goal, "goal", 2);
        const auto& t = navigate_option_table();
        NavigateOptions o;
        set_option(t, o, "seed", seed);
        set_option(t, o, "robot_radius", robot_radius);
        set_option(t, o, "body_radius", body_radius);
        set_option(t, o, "v_max", v_max);
        set_option(t, o, "a_max", a_max);
        set_option(t, o, "dt", dt);
        set_option(t, o, "goal_tol", goal_tol);
        set_option(t, o, "max_time", max_time);
        set_option(t, o, "max_replans", max_replans);
        o = options_from_kwargs(t, kw, o);  // any other name is the table's unknown-option error
        if (!lidar.is_none()) {
          if (!py::isinstance<Lidar>(lidar)) throw py::value_error("lidar: expected a motionlab.Lidar");
          o.lidar = lidar.cast<Lidar>();
        }
        GlobalPlanner p;
        if (py::isinstance<py::str>(planner)) {
          p = make_global_planner(planner.cast<std::string>());
        } else if (PyCallable_Check(planner.ptr())) {
          p = python_planner(planner);
        } else {
          throw py::value_error(
              "planner: expected 'astar', 'astar_length', 'ga', 'coa', 'mcoa', 'emcoa' or a callable");
        }
        return without_gil([&] { return navigate(world, known, s, g, p, o); });
      },
      py::arg("world_map"), py::arg("known_map"), py::arg("start"), py::arg("goal"), py::arg("planner") = "astar",
      option_arg(table, "seed"), py::kw_only(), option_arg(table, "robot_radius"), option_arg(table, "body_radius"),
      option_arg(table, "v_max"), option_arg(table, "a_max"), option_arg(table, "dt"), option_arg(table, "goal_tol"),
      option_arg(table, "max_time"), option_arg(table, "max_replans"), py::arg("lidar") = py::none(),
      with_options_doc(R"doc(
Drives the mobile robot from ``start`` to ``goal`` through ``world_map`` (the
truth) knowing only ``known_map`` at first. The robot follows the global
plan (speed <= v_max, acceleration <= a_max); every LiDAR period it scans
the world, adds what it sees to its map and, when the rest of its plan now
crosses a newly seen obstacle (on the map inflated by ``robot_radius``),
replans from where it is. Every move is checked against the true map with
the body radius ``body_radius``.

``planner`` is ``"astar"`` (the costmap A*: moves also pay the clearance
term of the via-point cost), ``"astar_length"`` (the textbook A*),
``"ga"``, ``"coa"``, ``"mcoa"``, ``"emcoa"`` (native, paper settings; seeds ``seed``, ``seed + 1``, ... for successive
calls) or a Python callable ``(map, start, goal) -> (k, 2) path or None``
that receives the known map already inflated by ``robot_radius``.
``lidar`` is a ``Lidar`` (default: the paper's scanner, noise-free); its
noise is seeded with ``seed``.

>>> import motionlab as ml, numpy as np
>>> w = ml.GridMap(np.zeros((40, 100), bool), 0.05)        # 5 m x 2 m, empty
>>> r = ml.navigate(w, w, (0.5, 1.0), (4.5, 1.0), planner=lambda m, s, g: np.array([s, g]))
>>> r.status.name, round(r.length, 6), r.replans, r.collided
('reached', 4.0, 0, False)
)doc", specs_of(table)));
}

MOTIONLAB_BIND(86, init_navigate)
