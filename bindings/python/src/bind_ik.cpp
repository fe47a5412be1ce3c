// Python binding of the IK solvers (ik.hpp): ik_jacobian, ik_halfangle.
#include <sstream>

#include "convert.hpp"
#include "motionlab/ik.hpp"
#include "nogil.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab_py;
using motionlab::IKResult;
using motionlab::IKStatus;
using motionlab::PlanarArm;

namespace {

// Result of ik_halfangle as numpy objects: (2,) arrays and a bool for one
// target, (m, 2) arrays and an (m,) bool array for a batch.
struct HalfAngleResult {
  py::object elbow_up, elbow_down, reachable;
};

std::string fmt_vec(const Eigen::VectorXd& v) {
  std::ostringstream s;
  s.precision(10);
  s << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  s << "]";
  return s.str();
}

}  // namespace

static void init_ik(py::module_& m) {
  py::enum_<IKStatus>(m, "IKStatus", R"doc(
Outcome of :func:`ik_jacobian`.

- ``converged``: reachable target and ``error <= tol``.
- ``max_iterations``: ``max_iter`` steps without reaching ``tol``, or a stall
  at a regular configuration (e.g. a joint limit blocks the way).
- ``unreachable``: the target lies outside the annulus
  ``inner_reach <= |target - base| <= reach``; ``q`` is the closest
  configuration found. Never reported as converged.
- ``singular``: reachable target, but the solver stalled at a configuration
  where the Jacobian lost rank (e.g. a stretched start with the error along the arm).

>>> ml.IKStatus.converged.name
'converged'
)doc")
      .value("converged", IKStatus::converged)
      .value("max_iterations", IKStatus::max_iterations)
      .value("unreachable", IKStatus::unreachable)
      .value("singular", IKStatus::singular);

  py::class_<IKResult>(m, "IKResult", R"doc(
Result of :func:`ik_jacobian` (read-only).

Attributes: ``q`` (n,) joint angles, ``status`` (:class:`IKStatus`),
``iterations`` (update steps attempted), ``error`` (final ``|target - fk(q)|``),
``limited`` (some joint sits on a joint limit).

>>> r = ml.ik_jacobian(ml.PlanarArm([1.0, 1.0]), (1.0, 1.0), (0.3, 0.3))
>>> r.status.name, r.error < 1e-10
('converged', True)
)doc")
      .def_property_readonly("q", [](const IKResult& r) { return to_numpy(r.q); })
      .def_readonly("status", &IKResult::status)
      .def_readonly("iterations", &IKResult::iterations)
      .def_readonly("error", &IKResult::error)
      .def_readonly("limited", &IKResult::limited)
      .def("__repr__", [](const IKResult& r) {
        std::ostringstream s;
        s << "IKResult(status=" << motionlab::to_string(r.status) << ", q=" << fmt_vec(r.q)
          << ", iterations=" << r.iterations << ", error=" << r.error
          << ", limited=" << (r.limited ? "True" : "False") << ")";
        return s.str();
      });

  m.def(
      "ik_jacobian",
      [](const PlanarArm& arm, py::object target, py::object q0, py::object tol, int max_iterations,
         py::object damping, py::object lower, py::object upper, py::handle max_iter) {
        motionlab::IKOptions o;
        const Eigen::VectorXd t = to_vector(target, "target", 2);
        const Eigen::VectorXd q = to_vector(q0, "q0", arm.n());
        o.tol = to_scalar(tol, "tol");
        o.max_iter = deprecated_max_iter(max_iter) ? to_int(max_iter, "max_iter") : max_iterations;
        if (!damping.is_none()) o.damping = to_scalar(damping, "damping");
        // Limits may be +-inf (one-sided); NaN is rejected by the core.
        if (!lower.is_none()) o.lower = to_vector(lower, "lower", arm.n(), false);
        if (!upper.is_none()) o.upper = to_vector(upper, "upper", arm.n(), false);
        return without_gil([&] { return motionlab::ik_jacobian(arm, motionlab::Vec2(t[0], t[1]), q, o); });
      },
      py::arg("arm"), py::arg("target"), py::arg("q0"), py::arg("tol") = 1e-10,
      py::arg("max_iterations") = 200, py::arg("damping") = py::none(), py::arg("lower") = py::none(),
      py::arg("upper") = py::none(), py::kw_only(), py::arg("max_iter") = py::none(), R"doc(
Iterative Jacobian IK of a planar chain by damped least squares.

Each step is ``q <- q + J^T (J J^T + lambda^2 I)^-1 e`` with ``e = target - fk(q)``.
With ``damping=None`` lambda adapts (Levenberg-Marquardt as a trust region
in joint space: steps that lower ``|e|`` are kept and widen the region,
others are rejected and shrink it). A number fixes lambda and takes every
step; ``damping=0`` is the plain pseudo-inverse, so ``max_iterations=1`` gives the
textbook single update. ``lower``/``upper`` (n,) clamp the joints (``+-inf``
allowed); joints on a limit that the descent direction pushes outward are
frozen for that step. ``max_iter`` is the deprecated spelling of
``max_iterations``.

Returns an :class:`IKResult`.

>>> arm = ml.PlanarArm([60.0, 60.0], base=(100.0, 0.0))
>>> r = ml.ik_jacobian(arm, (150.0, 50.0), (0.5, 0.5))
>>> r.status.name, bool(abs(arm.end_effector(r.q) - (150.0, 50.0)).max() < 1e-9)
('converged', True)
>>> ml.ik_jacobian(arm, (300.0, 0.0), (0.5, 0.5)).status.name
'unreachable'
)doc");

  py::class_<HalfAngleResult>(m, "HalfAngleIK", R"doc(
Result of :func:`ik_halfangle` (read-only): ``elbow_up`` and ``elbow_down``
hold ``(q1, q2)`` per target (q2 <= 0 resp. q2 >= 0), ``reachable`` flags
the targets inside the workspace; unreachable targets have NaN angles.

>>> s = ml.ik_halfangle(1.0, 1.0, (2.0, 0.0))
>>> s.reachable, s.elbow_up.tolist()
(True, [0.0, 0.0])
)doc")
      .def_property_readonly("elbow_up", [](const HalfAngleResult& r) { return r.elbow_up; })
      .def_property_readonly("elbow_down", [](const HalfAngleResult& r) { return r.elbow_down; })
      .def_property_readonly("reachable", [](const HalfAngleResult& r) { return r.reachable; })
      .def("__repr__", [](const HalfAngleResult& r) {
        return "HalfAngleIK(elbow_up=" + py::repr(r.elbow_up).cast<std::string>() +
               ", elbow_down=" + py::repr(r.elbow_down).cast<std::string>() +
               ", reachable=" + py::repr(r.reachable).cast<std::string>() + ")";
      });

  m.def(
      "ik_halfangle",
      [](py::object L1o, py::object L2o, py::object targets, py::object base,
         py::object base_angle) {
        const double L1 = to_scalar(L1o, "L1"), L2 = to_scalar(L2o, "L2");
        const Eigen::VectorXd b = to_vector(base, "base", 2);
        const double phi0 = to_scalar(base_angle, "base_angle");
        const motionlab::Vec2 bv(b[0], b[1]);
        auto arr = as_array(targets, "targets");
        HalfAngleResult out;
        if (arr.ndim() == 1) {
          const Eigen::VectorXd t = to_vector(targets, "targets", 2);
          const auto s = motionlab::ik_halfangle(L1, L2, motionlab::Vec2(t[0], t[1]), bv, phi0);
          out.elbow_up = to_numpy(Eigen::VectorXd(s.elbow_up));
          out.elbow_down = to_numpy(Eigen::VectorXd(s.elbow_down));
          out.reachable = py::bool_(s.reachable);
          return out;
        }
        const Eigen::MatrixXd T = to_matrix(targets, "targets", -1, 2);
        motionlab::HalfAngleBatch s;
        {
          ReleaseGil release;
          motionlab::ik_halfangle_batch(L1, L2, T, bv, phi0, s);
        }
        out.elbow_up = to_numpy(s.elbow_up);
        out.elbow_down = to_numpy(s.elbow_down);
        py::array_t<bool> reach(s.reachable.size());
        std::copy(s.reachable.data(), s.reachable.data() + s.reachable.size(), reach.mutable_data());
        out.reachable = reach;
        return out;
      },
      py::arg("L1"), py::arg("L2"), py::arg("targets"), py::arg("base") = py::make_tuple(0.0, 0.0),
      py::arg("base_angle") = 0.0, R"doc(
Closed-form IK of a 2-link arm in the half-angle form, both elbow branches.

``q2 = +-2 atan2(sqrt((L1+L2)^2 - r^2), sqrt(r^2 - (L1-L2)^2))`` keeps full
accuracy near the workspace boundary, where an ``acos`` form loses digits.
``targets`` is one point (2,) or many (m, 2). Boundary targets give
``q2 = 0`` (outer circle) or ``+-pi`` (inner circle) exactly; a target at the
base (only reachable when L1 == L2) gives ``q1 = 0``. ``q1`` is in (-pi, pi].

Returns a :class:`HalfAngleIK`.

>>> s = ml.ik_halfangle(1.0, 1.0, [[1.0, 1.0], [3.0, 0.0]])
>>> s.elbow_up.round(6).tolist()[0], s.reachable.tolist()
([1.570796, -1.570796], [True, False])
)doc");
}

MOTIONLAB_BIND(20, init_ik)
