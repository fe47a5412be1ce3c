// Python bindings of the cubic-spline trajectories (docs/models/p001.md).
#include <sstream>

#include "convert.hpp"
#include "motionlab/spline.hpp"
#include "nogil.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab_py;
using motionlab::CubicSpline;
using motionlab::NloptStatus;
using motionlab::TimeOptimalResult;
using motionlab::TwoCubic;

namespace {

// Evaluations of this many times or more run without the GIL.
constexpr Eigen::Index kReleaseGil = 256;

// t as a scalar (0-d) or a 1-D array; `scalar` tells which.
Eigen::VectorXd times_arg(py::handle obj, bool& scalar) {
  auto a = as_array(obj, "t");
  if (a.ndim() > 1) throw py::value_error("t: expected a scalar or a 1-D array, got " +
                                          std::to_string(a.ndim()) + "-D");
  scalar = a.ndim() == 0;
  Eigen::VectorXd t = Eigen::Map<const Eigen::VectorXd>(a.data(), a.size());
  motionlab::require_finite(t, "t");
  return t;
}

// Node values: (N,) for one joint or (N, n).
Eigen::MatrixXd nodes_arg(py::handle obj) {
  auto a = as_array(obj, "Q_nodes");
  if (a.ndim() == 1) return to_matrix(a.reshape({a.shape(0), py::ssize_t(1)}), "Q_nodes");
  if (a.ndim() != 2) throw py::value_error("Q_nodes: expected shape (N,) or (N, n), got " +
                                           std::to_string(a.ndim()) + "-D");
  return to_matrix(a, "Q_nodes");
}

Eigen::VectorXd optional_vector(py::handle obj, const char* name) {
  if (obj.is_none()) return Eigen::VectorXd();
  return to_vector(obj, name);
}

std::string vec_str(const Eigen::VectorXd& v) {
  std::ostringstream s;
  s.precision(6);
  s << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v(i);
  s << "]";
  return s.str();
}

py::object eval_two_cubic(const TwoCubic& c, py::handle t_obj, int derivative) {
  bool scalar = false;
  const Eigen::VectorXd t = times_arg(t_obj, scalar);
  if (scalar) return py::float_(c(t(0), derivative));
  Eigen::VectorXd y;
  if (t.size() >= kReleaseGil) {
    ReleaseGil nogil;
    y = c.evaluate(t, derivative);
  } else {
    y = c.evaluate(t, derivative);
  }
  return to_numpy(y);
}

py::object eval_spline(const CubicSpline& s, py::handle t_obj, int derivative) {
  bool scalar = false;
  const Eigen::VectorXd t = times_arg(t_obj, scalar);
  if (derivative < 0 || derivative > 3)
    throw py::value_error("derivative: must be 0, 1, 2 or 3 (got " + std::to_string(derivative) + ")");
  // A Fortran-ordered result lets the core write straight into numpy memory.
  py::array_t<double, py::array::f_style> out({t.size(), Eigen::Index(s.n_joints())});
  Eigen::Map<Eigen::MatrixXd> y(out.mutable_data(), t.size(), s.n_joints());
  if (t.size() >= kReleaseGil) {
    ReleaseGil nogil;
    s.evaluate(t, derivative, y);
  } else {
    s.evaluate(t, derivative, y);
  }
  if (scalar) return out[py::int_(0)];
  return std::move(out);
}

py::array_t<double> spline_coefficients(const CubicSpline& s) {
  // coefficients() is 4 x (S n) column-major: exactly the (S, n, 4) C-order layout.
  const auto& c = s.coefficients();
  py::array_t<double> out({py::ssize_t(s.n_segments()), py::ssize_t(s.n_joints()), py::ssize_t(4)});
  std::copy(c.data(), c.data() + c.size(), out.mutable_data());
  return out;
}

}  // namespace

static void init_spline(py::module_& m) {
  const auto& tt = motionlab::time_optimal_option_table();
  publish("time_optimal_spline", specs_of(tt));
  py::enum_<NloptStatus>(m, "NloptStatus", R"doc(NLopt's result code for time_optimal_spline.

>>> import motionlab as ml
>>> ml.NloptStatus.ftol_reached.name
'ftol_reached'
)doc")
      .value("success", NloptStatus::success)
      .value("stopval_reached", NloptStatus::stopval_reached)
      .value("ftol_reached", NloptStatus::ftol_reached)
      .value("xtol_reached", NloptStatus::xtol_reached)
      .value("maxeval_reached", NloptStatus::maxeval_reached)
      .value("maxtime_reached", NloptStatus::maxtime_reached)
      .value("failure", NloptStatus::failure)
      .value("invalid_args", NloptStatus::invalid_args)
      .value("out_of_memory", NloptStatus::out_of_memory)
      .value("roundoff_limited", NloptStatus::roundoff_limited)
      .value("forced_stop", NloptStatus::forced_stop);

  // ---- TwoCubic ------------------------------------------------------------
  py::class_<TwoCubic>(m, "TwoCubic", R"doc(Two cubics through three equally spaced nodes.

Built by ``two_cubic``. ``coeffs[k]`` holds a_k0..a_k3 of piece k in absolute
time: q_k(t) = a_k0 + a_k1 t + a_k2 t^2 + a_k3 t^3.

>>> import motionlab as ml
>>> c = ml.two_cubic(0.0, 0.0, 0.5, 1.2, 0.0, 1.0)
>>> round(c.via_velocity, 12), round(c.max_velocity, 12)
(0.9, 0.96)
)doc")
      .def_property_readonly("coeffs",
                             [](const TwoCubic& c) { return to_numpy(Eigen::MatrixXd(c.coeffs)); },
                             "(2, 4) absolute-time coefficients, ascending powers.")
      .def_property_readonly("t_nodes", [](const TwoCubic& c) { return to_numpy(Eigen::VectorXd(c.t_nodes)); },
                             "(3,) node times t0, t0+ts, t0+2ts.")
      .def_readonly("via_velocity", &TwoCubic::via_velocity, "Velocity at the middle node.")
      .def_readonly("max_velocity", &TwoCubic::max_velocity,
                    "Exact maximum of |q'(t)| over [t0, t2] (interior extremes included).")
      .def("__call__", &eval_two_cubic, py::arg("t"), py::arg("derivative") = 0,
           R"doc(Position (derivative=0), velocity, acceleration or jerk (3) at t.

A scalar t gives a float, a 1-D array gives shape (len(t),). Times outside
[t0, t2] extrapolate the end cubics.

>>> import motionlab as ml
>>> c = ml.two_cubic(0.0, 0.0, 0.5, 1.2, 0.0, 1.0)
>>> c([0.0, 1.0, 2.0]).round(12).tolist()
[0.0, 0.5, 1.2]
)doc")
      .def("__repr__", [](const TwoCubic& c) {
        std::ostringstream s;
        s.precision(6);
        s << "TwoCubic(t_nodes=" << vec_str(c.t_nodes) << ", via_velocity=" << c.via_velocity
          << ", max_velocity=" << c.max_velocity << ")";
        return s.str();
      });

  m.def("two_cubic", &motionlab::two_cubic, py::arg("p0"), py::arg("v0"), py::arg("p1"), py::arg("p2"),
        py::arg("v2"), py::arg("ts"), py::arg("t0") = 0.0,
        R"doc(The paper's two cubics through (t0,p0), (t0+ts,p1), (t0+2ts,p2).

Clamped end velocities v0 and v2; position, velocity and acceleration are
continuous at the middle node. The eight conditions are solved as one 8x8
linear system for the absolute-time coefficients.

>>> import motionlab as ml
>>> c = ml.two_cubic(0.0, 0.0, 0.5, 1.2, 0.0, ts=1.0)
>>> c.coeffs.shape
(2, 4)
>>> round(c(1.2, derivative=1), 12)
0.96
)doc");

  m.def("min_node_spacing", &motionlab::min_node_spacing, py::arg("p0"), py::arg("v0"), py::arg("p1"),
        py::arg("p2"), py::arg("v2"), py::arg("v_max"),
        R"doc(Smallest node spacing ts with max_t |q'(t)| <= v_max for two_cubic.

Zero end velocities: exact closed form (velocities scale as 1/ts). Otherwise
a bracketed bisection on 1/ts, safe because the maximum speed is convex in
1/ts. Raises ValueError when |v0| or |v2| exceeds v_max.

>>> import motionlab as ml
>>> round(ml.min_node_spacing(0.0, 0.0, 0.5, 1.2, 0.0, v_max=1.0), 12)
0.96
)doc");

  // ---- CubicSpline ---------------------------------------------------------
  py::class_<CubicSpline>(m, "CubicSpline", R"doc(Clamped cubic spline, one per joint on shared knots.

Built by ``cubic_spline`` (or returned in a TimeOptimalResult).
``coefficients[i, j]`` holds c0..c3 of joint j on segment i in local time
tau = t - t_nodes[i]. Calling it returns shape (len(t), n_joints), or
(n_joints,) for a scalar t. Times outside the knots extrapolate the first or
last cubic.

>>> import motionlab as ml
>>> sp = ml.cubic_spline([0.0, 1.0, 2.0], [0.0, 0.5, 1.2])
>>> sp.n_joints, sp.coefficients.shape
(1, (2, 1, 4))
)doc")
      .def_property_readonly("t_nodes", [](const CubicSpline& s) { return to_numpy(s.t_nodes()); },
                             "(N,) knot times.")
      .def_property_readonly("n_joints", &CubicSpline::n_joints, "Number of joints n.")
      .def_property_readonly("n_segments", &CubicSpline::n_segments, "Number of segments N-1.")
      .def_property_readonly("coefficients", &spline_coefficients,
                             "(N-1, n, 4) local-time coefficients, ascending powers.")
      .def_property_readonly("max_velocity", [](const CubicSpline& s) { return to_numpy(s.max_velocity()); },
                             "(n,) exact max |q'| over the knot range.")
      .def_property_readonly("max_acceleration",
                             [](const CubicSpline& s) { return to_numpy(s.max_acceleration()); },
                             "(n,) exact max |q''| (attained at knots).")
      .def_property_readonly("max_jerk", [](const CubicSpline& s) { return to_numpy(s.max_jerk()); },
                             "(n,) max |q'''| (constant per segment).")
      .def("__call__", &eval_spline, py::arg("t"), py::arg("derivative") = 0,
           R"doc(Derivative 0..3 of every joint at t: shape (len(t), n), or (n,) for a scalar.

>>> import motionlab as ml
>>> sp = ml.cubic_spline([0.0, 1.0, 2.0], [[0.0, 1.0], [0.5, 1.0], [1.2, 1.0]])
>>> sp([0.0, 2.0]).round(12).tolist()
[[0.0, 1.0], [1.2, 1.0]]
>>> sp(1.0, derivative=1).round(12).tolist()
[0.9, 0.0]
)doc")
      .def("__repr__", [](const CubicSpline& s) {
        std::ostringstream o;
        o.precision(6);
        o << "CubicSpline(n_joints=" << s.n_joints() << ", n_segments=" << s.n_segments() << ", t=["
          << (s.t_nodes().size() ? s.t_nodes()(0) : 0.0) << ", "
          << (s.t_nodes().size() ? s.t_nodes()(s.t_nodes().size() - 1) : 0.0) << "])";
        return o.str();
      });

  m.def(
      "cubic_spline",
      [](py::handle t_nodes, py::handle Q_nodes, py::handle v_start, py::handle v_end) {
        const Eigen::VectorXd t = to_vector(t_nodes, "t_nodes");
        const Eigen::MatrixXd Q = nodes_arg(Q_nodes);
        return CubicSpline(t, Q, optional_vector(v_start, "v_start"), optional_vector(v_end, "v_end"));
      },
      py::arg("t_nodes"), py::arg("Q_nodes"), py::arg("v_start") = py::none(), py::arg("v_end") = py::none(),
      R"doc(Clamped cubic spline through Q_nodes at the knots t_nodes.

Q_nodes has shape (N, n) (one column per joint) or (N,) for one joint;
v_start and v_end are the clamped end velocities (n values, default 0).
Position, velocity and acceleration are continuous at every knot; the knot
velocities come from an O(N) tridiagonal solve per joint.

>>> import motionlab as ml
>>> sp = ml.cubic_spline([0.0, 1.0, 3.0], [0.0, 1.0, 0.0], v_start=0.5)
>>> round(float(sp(0.0, derivative=1)[0]), 12)
0.5
)doc");

  // ---- time-optimal ----------------------------------------------------------
  py::class_<TimeOptimalResult>(m, "TimeOptimalResult", R"doc(Result of time_optimal_spline.

durations (N-1,), knots (N,), spline (CubicSpline), total_time, initial_time
(the uniformly scaled starting guess), status (NloptStatus), evaluations,
and the achieved max_velocity / max_acceleration / max_jerk per joint.

>>> import motionlab as ml
>>> r = ml.time_optimal_spline([0.0, 2.0], v_max=1.0, a_max=100.0, j_max=1000.0)
>>> round(r.total_time, 9)   # rest-to-rest cubic: 1.5 * 2 / v_max
3.0
)doc")
      .def_property_readonly("durations", [](const TimeOptimalResult& r) { return to_numpy(r.durations); })
      .def_property_readonly("knots", [](const TimeOptimalResult& r) { return to_numpy(r.knots); })
      .def_readonly("spline", &TimeOptimalResult::spline)
      .def_readonly("total_time", &TimeOptimalResult::total_time)
      .def_readonly("initial_time", &TimeOptimalResult::initial_time)
      .def_readonly("status", &TimeOptimalResult::status)
      .def_readonly("evaluations", &TimeOptimalResult::evaluations)
      .def_property_readonly("max_velocity", [](const TimeOptimalResult& r) { return to_numpy(r.max_velocity); })
      .def_property_readonly("max_acceleration",
                             [](const TimeOptimalResult& r) { return to_numpy(r.max_acceleration); })
      .def_property_readonly("max_jerk", [](const TimeOptimalResult& r) { return to_numpy(r.max_jerk); })
      .def("__repr__", [](const TimeOptimalResult& r) {
        std::ostringstream o;
        o.precision(6);
        o << "TimeOptimalResult(status=" << motionlab::to_string(r.status) << ", total_time=" << r.total_time
          << ", initial_time=" << r.initial_time << ", durations=" << vec_str(r.durations) << ")";
        return o.str();
      });

  m.def(
      "time_optimal_spline",
      [](py::handle Q_nodes, py::handle v_max, py::handle a_max, py::handle j_max, py::handle v_start,
         py::handle v_end, py::handle xtol_rel, py::handle ftol_rel, py::handle max_evaluations) {
        const auto& t = motionlab::time_optimal_option_table();
        const Eigen::MatrixXd Q = nodes_arg(Q_nodes);
        const Eigen::VectorXd vm = to_vector(v_max, "v_max"), am = to_vector(a_max, "a_max"),
                              jm = to_vector(j_max, "j_max");
        const Eigen::VectorXd vs = optional_vector(v_start, "v_start"), ve = optional_vector(v_end, "v_end");
        motionlab::TimeOptimalOptions opt;
        set_option(t, opt, "xtol_rel", xtol_rel);
        set_option(t, opt, "ftol_rel", ftol_rel);
        set_option(t, opt, "max_evaluations", max_evaluations);
        return without_gil([&] { return motionlab::time_optimal_spline(Q, vm, am, jm, vs, ve, opt); });
      },
      py::arg("Q_nodes"), py::arg("v_max"), py::arg("a_max"), py::arg("j_max"), py::arg("v_start") = py::none(),
      py::arg("v_end") = py::none(), option_arg(tt, "xtol_rel"), option_arg(tt, "ftol_rel"),
      option_arg(tt, "max_evaluations"),
      with_options_doc(R"doc(Segment durations minimising the total time of a clamped cubic spline.

Subject to |q'| <= v_max, |q''| <= a_max and |q'''| <= j_max for every joint
(limits are scalars or one value per joint). Solved with NLopt's SLSQP using
analytic constraint gradients, then rescaled uniformly so the result is
feasible and meets at least one limit exactly.

>>> import motionlab as ml
>>> r = ml.time_optimal_spline([[0.0, 0.0], [1.0, 0.5], [1.5, 2.0]], 1.0, 2.0, 10.0)
>>> bool(r.max_velocity.max() <= 1.0 + 1e-9), r.durations.shape
(True, (2,))
)doc", specs_of(tt)));
}

MOTIONLAB_BIND(30, init_spline)
