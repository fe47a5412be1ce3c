// Python binding of the IK solvers (ik.hpp): ik_jacobian, ik_halfangle.
#include <sstream>
#include <string>
#include <vector>

#include "convert.hpp"
#include "motionlab/ik.hpp"
#include "nogil.hpp"
#include "options.hpp"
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

// Byte range of an array's buffer (its elements span [lo, hi)).
struct Span {
  const char *lo, *hi;
};
Span span_of(const py::array& a) {
  const char* p = static_cast<const char*>(a.data());
  return {p, p + a.nbytes()};
}
bool overlap(const Span& a, const Span& b) { return a.lo < b.hi && b.lo < a.hi && a.lo != a.hi && b.lo != b.hi; }

// One array of out=: a numpy array of the given dtype and shape, C-contiguous,
// aligned and writeable; anything else is a ValueError naming out[i].
py::array check_out_array(py::handle obj, int i, const char* what, const py::dtype& dt,
                          const char* dt_name, std::vector<py::ssize_t> shape) {
  const std::string name = "out[" + std::to_string(i) + "] (" + what + ")";
  if (!py::isinstance<py::array>(obj))
    throw py::value_error(name + ": expected a numpy array, got " +
                          std::string(py::str(py::type::of(obj).attr("__name__"))));
  auto a = py::reinterpret_borrow<py::array>(obj);
  if (!a.dtype().equal(dt))
    throw py::value_error(name + ": dtype must be " + dt_name + ", got " + std::string(py::str(a.dtype())));
  bool same = a.ndim() == static_cast<py::ssize_t>(shape.size());
  for (size_t k = 0; same && k < shape.size(); ++k) same = a.shape(static_cast<py::ssize_t>(k)) == shape[k];
  if (!same) {
    auto txt = [](const std::vector<py::ssize_t>& v) {
      std::string t = "(";
      for (size_t k = 0; k < v.size(); ++k) t += (k ? ", " : "") + std::to_string(v[k]);
      return t + (v.size() == 1 ? ",)" : ")");
    };
    std::vector<py::ssize_t> got(a.shape(), a.shape() + a.ndim());
    throw py::value_error(name + ": expected shape " + txt(shape) + " (one row per target), got " + txt(got));
  }
  using api = py::detail::npy_api;
  if (!(a.flags() & api::NPY_ARRAY_C_CONTIGUOUS_))
    throw py::value_error(name + ": must be C-contiguous (e.g. from numpy.empty), not a strided view");
  if (!(a.flags() & api::NPY_ARRAY_ALIGNED_)) throw py::value_error(name + ": must be aligned");
  if (!a.writeable()) throw py::value_error(name + ": must be writeable");
  return a;
}

std::string fmt_vec(const Eigen::VectorXd& v) {
  std::ostringstream s;
  s.precision(10);
  s << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  s << "]";
  return s.str();
}

}  // namespace

// ik_halfangle for one target or a batch (both Python forms call it).
static HalfAngleResult halfangle(double L1, double L2, py::object targets, const motionlab::Vec2& bv, double phi0,
                    py::object out_obj) {
  auto arr = as_array(targets, "targets");
  HalfAngleResult out;
  if (arr.ndim() == 1) {
    if (!out_obj.is_none())
      throw py::value_error("out: only for a batch of targets (an (m, 2) array), not for one target");
    const Eigen::VectorXd t = to_vector(targets, "targets", 2);
    const auto s = motionlab::ik_halfangle(L1, L2, motionlab::Vec2(t[0], t[1]), bv, phi0);
    out.elbow_up = to_numpy(Eigen::VectorXd(s.elbow_up));
    out.elbow_down = to_numpy(Eigen::VectorXd(s.elbow_down));
    out.reachable = py::bool_(s.reachable);
    return out;
  }
  if (arr.ndim() != 2 || arr.shape(1) != 2) to_matrix(targets, "targets", -1, 2);  // raises
  // The batch works on the numpy buffers themselves: `arr` is the
  // caller's array when it is already C-ordered float64 (x, y per row),
  // and the results are written straight into the arrays returned, so
  // nothing is copied and no per-target Python work is done.
  const py::ssize_t m = arr.shape(0);
  py::array up, down, reach;
  if (out_obj.is_none()) {
    up = py::array_t<double>({m, py::ssize_t(2)});
    down = py::array_t<double>({m, py::ssize_t(2)});
    reach = py::array_t<bool>(m);
  } else {
    if (!py::isinstance<py::tuple>(out_obj) && !py::isinstance<py::list>(out_obj))
      throw py::value_error("out: expected a tuple (elbow_up, elbow_down, reachable) of numpy arrays, got " +
                            std::string(py::str(py::type::of(out_obj).attr("__name__"))));
    auto seq = py::reinterpret_borrow<py::sequence>(out_obj);
    if (py::len(seq) != 3)
      throw py::value_error("out: expected 3 arrays (elbow_up, elbow_down, reachable), got " +
                            std::to_string(py::len(seq)));
    const py::dtype f64 = py::dtype::of<double>(), b8 = py::dtype::of<bool>();
    up = check_out_array(seq[0], 0, "elbow_up", f64, "float64", {m, 2});
    down = check_out_array(seq[1], 1, "elbow_down", f64, "float64", {m, 2});
    reach = check_out_array(seq[2], 2, "reachable", b8, "bool", {m});
    const Span su = span_of(up), sd = span_of(down), sr = span_of(reach), st = span_of(arr);
    if (overlap(su, sd) || overlap(su, sr) || overlap(sd, sr))
      throw py::value_error("out: elbow_up, elbow_down and reachable must not share memory");
    // A target row is read before its own output rows are written, so an
    // output may be the targets' buffer itself, but not a shifted part of it.
    if ((overlap(su, st) && su.lo != st.lo) || (overlap(sd, st) && sd.lo != st.lo) || overlap(sr, st))
      throw py::value_error("out: the output arrays may not partly overlap targets");
  }
  const double* T = arr.data();
  double* pu = static_cast<double*>(up.mutable_data());
  double* pd = static_cast<double*>(down.mutable_data());
  bool* pr = static_cast<bool*>(reach.mutable_data());
  without_gil([&] { motionlab::ik_halfangle_batch(L1, L2, T, m, bv, phi0, pu, pd, pr); });
  out.elbow_up = up;
  out.elbow_down = down;
  out.reachable = reach;
  return out;
}

static const char* const HALFANGLE_DOC = R"doc(
Closed-form IK of a 2-link arm in the half-angle form, both elbow branches.

``q2 = +-2 atan2(sqrt((L1+L2)^2 - r^2), sqrt(r^2 - (L1-L2)^2))`` keeps full
accuracy near the workspace boundary, where an ``acos`` form loses digits.
``targets`` is one point (2,) or many (m, 2). Boundary targets give
``q2 = 0`` (outer circle) or ``+-pi`` (inner circle) exactly; a target at the
base (only reachable when L1 == L2) gives ``q1 = 0``. ``q1`` is in (-pi, pi].

A batch runs without the GIL and without copies: C-ordered float64
targets are read in place and the results are written straight into their
arrays. ``out=(elbow_up, elbow_down, reachable)`` reuses preallocated arrays
(float64 ``(m, 2)``, float64 ``(m, 2)``, bool ``(m,)``, C-contiguous and
writeable; an (m, 2) output may be ``targets`` itself) and the result holds
those very arrays; ``out`` is for batches only.

Returns a :class:`HalfAngleIK`.

>>> s = ml.ik_halfangle(1.0, 1.0, [[1.0, 1.0], [3.0, 0.0]])
>>> s.elbow_up.round(6).tolist()[0], s.reachable.tolist()
([1.570796, -1.570796], [True, False])
>>> buf = (np.empty((2, 2)), np.empty((2, 2)), np.empty(2, dtype=bool))
>>> ml.ik_halfangle(1.0, 1.0, [[1.0, 1.0], [3.0, 0.0]], out=buf).elbow_up is buf[0]
True
)doc";

static void init_ik(py::module_& m) {
  publish("ik_jacobian", specs_of(motionlab::ik_option_table()));
  py::enum_<IKStatus>(m, "IKStatus", R"doc(
Outcome of :func:`ik_jacobian`.

- ``converged``: reachable target and ``error <= tol``.
- ``max_iterations``: ``max_iter`` steps without reaching ``tol``, or a stall
  at a regular configuration away from the joint limits.
- ``joint_limit``: reachable target, but the solver stalled with a joint on a
  limit the descent pushes against: the limits block the way.
- ``unreachable``: the target lies outside the annulus
  ``inner_reach <= |target - base| <= reach``; ``q`` is the closest
  configuration found. Never reported as converged.
- ``singular``: reachable target, but the solver stalled at a configuration
  where the Jacobian lost rank (e.g. a stretched start with the error along
  the arm and a fixed ``damping``; with adaptive damping such a start is
  reshaped first, see :func:`ik_jacobian`).

>>> ml.IKStatus.converged.name
'converged'
)doc")
      .value("converged", IKStatus::converged)
      .value("max_iterations", IKStatus::max_iterations)
      .value("unreachable", IKStatus::unreachable)
      .value("singular", IKStatus::singular)
      .value("joint_limit", IKStatus::joint_limit);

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
      [](const PlanarArm& arm, py::object target, py::object q0, py::handle tol, py::handle max_iterations,
         py::handle damping, py::object lower, py::object upper, py::handle reshape_singular_start,
         py::handle max_iter) {
        const auto& table = motionlab::ik_option_table();
        motionlab::IKOptions o;
        const Eigen::VectorXd t = to_vector(target, "target", 2);
        const Eigen::VectorXd q = to_vector(q0, "q0", arm.n());
        set_option(table, o, "tol", tol);
        set_option(table, o, "max_iterations", deprecated_max_iter(max_iter) ? max_iter : max_iterations);
        set_option(table, o, "damping", damping);
        set_option(table, o, "reshape_singular_start", reshape_singular_start);
        // Limits may be +-inf (one-sided); NaN is rejected by the core.
        if (!lower.is_none()) o.lower = to_vector(lower, "lower", arm.n(), false);
        if (!upper.is_none()) o.upper = to_vector(upper, "upper", arm.n(), false);
        return without_gil([&] { return motionlab::ik_jacobian(arm, motionlab::Vec2(t[0], t[1]), q, o); });
      },
      py::arg("arm"), py::arg("target"), py::arg("q0"), option_arg(motionlab::ik_option_table(), "tol"),
      option_arg(motionlab::ik_option_table(), "max_iterations"), option_arg(motionlab::ik_option_table(), "damping"),
      py::arg("lower") = py::none(), py::arg("upper") = py::none(),
      option_arg(motionlab::ik_option_table(), "reshape_singular_start"), py::kw_only(),
      py::arg("max_iter") = py::none(), with_options_doc(R"doc(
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

With adaptive damping and no limits, a singular start (``J(q0)`` of rank
one: a stretched or folded chain, e.g. ``q0 = 0``) is first replaced by the
uniform curl ``(theta, delta, ..., delta)`` whose end effector lies at the
target's distance and bearing (of its two mirror images the one nearer
``q0``), kept when it lowers ``|e|``; the linear model of a stretched chain
sees only the error across the arm, so the plain iteration would spend its
first steps bending it. A fixed ``damping`` (or ``reshape_singular_start=False``)
iterates from ``q0`` as given.

Returns an :class:`IKResult`.

>>> arm = ml.PlanarArm([60.0, 60.0], base=(100.0, 0.0))
>>> r = ml.ik_jacobian(arm, (150.0, 50.0), (0.5, 0.5))
>>> r.status.name, bool(abs(arm.end_effector(r.q) - (150.0, 50.0)).max() < 1e-9)
('converged', True)
>>> ml.ik_jacobian(arm, (300.0, 0.0), (0.5, 0.5)).status.name
'unreachable'
>>> ml.ik_jacobian(arm, (180.0, 0.0), (0.0, 0.0)).status.name      # stretched start, reshaped
'converged'
>>> ml.ik_jacobian(arm, (180.0, 0.0), (0.0, 0.0), damping=0.0).status.name
'singular'
)doc", specs_of(motionlab::ik_option_table())));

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

  // The arm form first: pybind tries the overloads in order, and the generic
  // form takes any objects (its own checks name the argument), so a wrong
  // call never ends in pybind's list of signatures.
  m.def(
      "ik_halfangle",
      [](const PlanarArm& arm, py::object targets, py::object out_obj) {
        if (arm.n() != 2)
          throw py::value_error("arm: the half-angle IK is for a two-link arm (this one has " +
                                std::to_string(arm.n()) + " links); use ik_jacobian");
        return halfangle(arm.lengths()[0], arm.lengths()[1], targets, arm.base(), arm.base_angle(), out_obj);
      },
      py::arg("arm"), py::arg("targets"), py::kw_only(), py::arg("out") = py::none(),
      "The same for a two-link :class:`PlanarArm` (its lengths, base and base angle).\n\n"
      ">>> arm = ml.PlanarArm([1.0, 1.0], base=(1.0, 0.0))\n"
      ">>> ml.ik_halfangle(arm, (2.0, 1.0)).elbow_up.round(6).tolist()\n[1.570796, -1.570796]");

  m.def(
      "ik_halfangle",
      [](py::object L1o, py::object L2o, py::object targets, py::object base,
         py::object base_angle, py::object out_obj) {
        const double L1 = to_scalar(L1o, "L1"), L2 = to_scalar(L2o, "L2");
        const Eigen::VectorXd b = to_vector(base, "base", 2);
        const double phi0 = to_scalar(base_angle, "base_angle");
        return halfangle(L1, L2, targets, motionlab::Vec2(b[0], b[1]), phi0, out_obj);
      },
      py::arg("L1"), py::arg("L2"), py::arg("targets"), py::arg("base") = py::make_tuple(0.0, 0.0),
      py::arg("base_angle") = 0.0, py::kw_only(), py::arg("out") = py::none(), HALFANGLE_DOC);
}

MOTIONLAB_BIND(20, init_ik)
