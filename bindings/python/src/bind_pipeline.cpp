// Python binding of paper 001's pipeline (field path -> IK -> joint spline).
#include "convert.hpp"
#include "motionlab/pipeline.hpp"
#include "nogil.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using motionlab_py::to_numpy;

static void init_pipeline(py::module_& m) {
  const auto& t = arm_trajectory_option_table();
  motionlab_py::publish("plan_arm_trajectory", motionlab_py::specs_of(t));
  py::enum_<PipelineStatus>(m, "PipelineStatus",
                            R"doc(Outcome of plan_arm_trajectory: ok, path_failed or unreachable.

>>> import motionlab as ml
>>> [s.name for s in (ml.PipelineStatus.ok, ml.PipelineStatus.path_failed, ml.PipelineStatus.unreachable)]
['ok', 'path_failed', 'unreachable']
)doc")
      .value("ok", PipelineStatus::ok)
      .value("path_failed", PipelineStatus::path_failed)
      .value("unreachable", PipelineStatus::unreachable);

  py::class_<ArmTrajectory>(m, "ArmTrajectory",
                            R"doc(Result of plan_arm_trajectory: the end-effector path, the nodes, their
joint angles and times, and the joint spline.

>>> import motionlab as ml
>>> arm = ml.PlanarArm([60.0, 60.0], base=(100.0, 0.0))
>>> f = ml.PotentialField([100, 100], [[30, 10], [30, 50], [50, 10]])
>>> tr = ml.plan_arm_trajectory(arm, f, [0, 0], n_nodes=5)
>>> tr.nodes.shape, tr.t_nodes.shape, tr.path.status.name
((5, 2), (5,), 'reached')
)doc")
      .def_readonly("path", &ArmTrajectory::path, "GradientPath of the end effector")
      .def_property_readonly("nodes", [](const ArmTrajectory& r) { return to_numpy(r.nodes); },
                             "(k, 2) Cartesian nodes taken along the path")
      .def_property_readonly("node_index",
                             [](const ArmTrajectory& r) {
                               py::array_t<int> a(r.node_index.size());
                               std::copy(r.node_index.data(), r.node_index.data() + r.node_index.size(),
                                         a.mutable_data());
                               return a;
                             },
                             "row of path.path each node came from")
      .def_property_readonly("q_nodes", [](const ArmTrajectory& r) { return to_numpy(r.q_nodes); },
                             "(k, 2) joint angles at the nodes (continuous, not wrapped)")
      .def_property_readonly("t_nodes", [](const ArmTrajectory& r) { return to_numpy(r.t_nodes); },
                             "(k,) node times [s]")
      .def_readonly("ts", &ArmTrajectory::ts, "node spacing [s]")
      .def_readonly("spline", &ArmTrajectory::spline, "CubicSpline q(t) of both joints")
      .def_readonly("status", &ArmTrajectory::status)
      .def_readonly("unreachable_node", &ArmTrajectory::unreachable_node,
                    "index of the first unreachable node, or -1")
      .def("__repr__", [](const ArmTrajectory& r) {
        return "<ArmTrajectory status=" + std::string(to_string(r.status)) +
               " path_points=" + std::to_string(r.path.path.rows()) +
               " nodes=" + std::to_string(r.nodes.rows()) + " ts=" + std::to_string(r.ts) + ">";
      });

  m.def(
      "plan_arm_trajectory",
      [](const PlanarArm& arm, const PotentialField& field, py::handle start, py::handle n_nodes, py::handle elbow,
         py::handle v_max, py::handle step, py::handle goal_tol, py::handle max_iterations, py::handle escape,
         py::handle seed, py::handle n_walk, py::handle max_escapes, py::handle oscillation_lag,
         py::handle progress_window, py::handle max_iter) {
        using motionlab_py::set_option;
        const auto& t = arm_trajectory_option_table();
        const Vec2 s = motionlab_py::to_vector(start, "start", 2);
        ArmTrajectoryOptions o;
        set_option(t, o, "n_nodes", n_nodes);
        set_option(t, o, "elbow", elbow);
        set_option(t, o, "v_max", v_max);
        set_option(t, o, "step", step);
        set_option(t, o, "goal_tol", goal_tol);
        set_option(t, o, "max_iterations", motionlab_py::deprecated_max_iter(max_iter) ? max_iter : max_iterations);
        set_option(t, o, "escape", escape);
        set_option(t, o, "seed", seed);
        set_option(t, o, "n_walk", n_walk);
        set_option(t, o, "max_escapes", max_escapes);
        set_option(t, o, "oscillation_lag", oscillation_lag);
        set_option(t, o, "progress_window", progress_window);
        return motionlab_py::without_gil([&] { return plan_arm_trajectory(arm, field, s, o); });
      },
      py::arg("arm"), py::arg("field"), py::arg("start"), motionlab_py::option_arg(t, "n_nodes"),
      motionlab_py::option_arg(t, "elbow"), motionlab_py::option_arg(t, "v_max"), motionlab_py::option_arg(t, "step"),
      motionlab_py::option_arg(t, "goal_tol"), motionlab_py::option_arg(t, "max_iterations"),
      motionlab_py::option_arg(t, "escape"), motionlab_py::option_arg(t, "seed"), motionlab_py::option_arg(t, "n_walk"),
      motionlab_py::option_arg(t, "max_escapes"), motionlab_py::option_arg(t, "oscillation_lag"),
      motionlab_py::option_arg(t, "progress_window"), py::kw_only(), py::arg("max_iter") = py::none(),
      motionlab_py::with_options_doc(
      R"doc(Paper 001's pipeline in one call: field path -> IK at nodes -> joint splines.

The end effector's path comes from plan_gradient on ``field``; ``n_nodes``
points are taken along it at equal index spacing; the half-angle IK of the
2-link ``arm`` gives their joint angles on one elbow branch (``"up"`` or
``"down"``), unwrapped so they are continuous; a clamped cubic spline per
joint passes through them with the node spacing that makes the fastest joint
just reach ``v_max``. The planner options (``step`` ... ``progress_window``)
are those of plan_gradient (``max_iter`` is the deprecated spelling of
``max_iterations``).

>>> import motionlab as ml
>>> arm = ml.PlanarArm([60.0, 60.0], base=(100.0, 0.0))
>>> f = ml.PotentialField([100, 100], [[30, 10], [30, 50], [50, 10]])
>>> tr = ml.plan_arm_trajectory(arm, f, [0, 0], n_nodes=8, v_max=1.0)
>>> tr.status.name, tr.q_nodes.shape
('ok', (8, 2))
>>> round(float(tr.spline.max_velocity.max()), 9)   # the fastest joint just reaches v_max
1.0
)doc",
          motionlab_py::specs_of(t)));
}

MOTIONLAB_BIND(60, init_pipeline)
