// Python bindings of the line-obstacle potential field (docs/models/p000.md).
#include <sstream>

#include "convert.hpp"
#include "motionlab/line_field.hpp"
#include "nogil.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using namespace motionlab_py;

namespace {

// (2,) -> one point (scalar result), (m, 2) -> m points.
py::object value_py(const LineObstacleField& f, py::handle obj, FieldPart part) {
  MatX P;
  const bool single = to_points(obj, "P", P);
  if (single) return py::float_(f.potential(Vec2(P(0, 0), P(0, 1)), part));
  py::array_t<double> out(P.rows());
  double* v = out.mutable_data();
  {
    ReleaseGil nogil;
    if (P.rows() > 0) f.evaluate(P.col(0).data(), P.col(1).data(), P.rows(), v, nullptr, nullptr, part);
  }
  return std::move(out);
}

py::object vector_py(const LineObstacleField& f, py::handle obj, bool gradient) {
  MatX P;
  const bool single = to_points(obj, "P", P);
  MatX V;
  {
    ReleaseGil nogil;
    V = gradient ? f.gradient_batch(P) : f.repulsive_vector_batch(P);
  }
  if (single) return to_numpy(VecX(V.row(0).transpose()));
  return to_numpy(V);
}

FieldPart part_arg(const std::string& p) {
  if (p == "total") return FieldPart::total;
  if (p == "attractive") return FieldPart::attractive;
  if (p == "repulsive") return FieldPart::repulsive;
  throw py::value_error("part: must be 'total', 'attractive' or 'repulsive' (got '" + p + "')");
}

std::string field_repr(const LineObstacleField& f) {
  std::ostringstream s;
  const auto& p = f.params();
  s << "LineObstacleField(" << f.num_segments() << " segment(s), goal=(" << f.goal().x() << ", " << f.goal().y()
    << "), s=" << p.s << ", r=" << p.r << ", beta=" << p.beta << ", m=" << p.m << ")";
  return s.str();
}

}  // namespace

static void init_line_field(py::module_& m) {
  const auto& t = line_field_option_table();
  publish("LineObstacleField", specs_of(t));
  py::class_<LineObstacleField>(m, "LineObstacleField", with_options_doc(R"doc(
Potential field of straight-segment obstacles and a goal (paper 000, eq. 1-2
as reconstructed in docs/models/p000.md).

For a point at distance DO from a segment the repulsive magnitude is

* ``0`` when DO >= s (outside the zone of influence),
* ``beta * (s - DO)`` when r <= DO < s,
* ``beta * (s - r) + m * (r - DO)`` when DO < r (imminent contact),

summed over the segments; the attractive part is the Euclidean distance to
the goal, and ``potential = attractive + repulsive``.

``segments``: (k, 4) rows ``(x0, y0, x1, y1)``, a list of ``ml.Segment``, or
``[]``.

>>> import motionlab as ml
>>> f = ml.LineObstacleField([(3, 7, 7, 3)], goal=(10, 10))
>>> f.repulsive((5, 5))             # on the segment: 2*(2 - 0.3) + 10*0.3
6.4
>>> round(f.repulsive((5.5, 5.5)), 6)     # 0.7071 away: 2*(2 - 0.7071)
2.585786
>>> f.attractive((10, 13))
3.0
)doc", specs_of(t)))
      .def(py::init([](py::handle segments, py::handle goal, py::handle s, py::handle r, py::handle beta,
                       py::handle mm) {
             const auto& t = line_field_option_table();
             const MatX seg = to_segments(segments, "segments");
             const Vec2 g = to_vector(goal, "goal", 2);
             LineFieldParams p;
             set_option(t, p, "s", s);
             set_option(t, p, "r", r);
             set_option(t, p, "beta", beta);
             set_option(t, p, "m", mm);
             LineObstacleField f(seg, g, p);  // validates the parameters first, as Octave does
             require_goal_off_segments(f);
             return f;
           }),
           py::arg("segments"), py::arg("goal"), option_arg(t, "s"), option_arg(t, "r"), option_arg(t, "beta"),
           option_arg(t, "m"))
      .def_property_readonly("segments", [](const LineObstacleField& f) { return to_numpy(f.segments_matrix()); },
                             "The obstacles as (k, 4) rows (x0, y0, x1, y1).")
      .def_property_readonly("goal", [](const LineObstacleField& f) { return to_numpy(VecX(f.goal())); },
                             "Goal position (2,).")
      .def_property_readonly("s", [](const LineObstacleField& f) { return f.params().s; }, "Distance of influence.")
      .def_property_readonly("r", [](const LineObstacleField& f) { return f.params().r; },
                             "Distance of imminent contact.")
      .def_property_readonly("beta", [](const LineObstacleField& f) { return f.params().beta; },
                             "Slope of Po in the influence zone.")
      .def_property_readonly("m", [](const LineObstacleField& f) { return f.params().m; },
                             "Slope of Po in the contact zone.")
      .def_property_readonly(
          "options", [](const LineObstacleField& f) { return options_dict(line_field_option_table(), f.params()); },
          "The parameters as a dict (a copy).\n\n"
          ">>> ml.LineObstacleField([], (0, 0), m=12.0).options['m']\n12.0")
      .def_property_readonly(
          "contact_value", [](const LineObstacleField& f) { return line_obstacle_contact_value(f.params()); },
          "Po on a segment itself (DO = 0): beta (s - r) + m r.\n\n"
          ">>> ml.LineObstacleField([], (0, 0)).contact_value\n6.4")
      .def(
          "potential", [](const LineObstacleField& f, py::handle P) { return value_py(f, P, FieldPart::total); },
          py::arg("P"), R"doc(
Total P = Pa + Po at a point (2,) -> float, or at m points (m, 2) -> (m,).

>>> import motionlab as ml
>>> f = ml.LineObstacleField([(0, 0, 0, 4)], goal=(3, 0))
>>> f.potential([[1, 2], [3, 0]]).tolist()     # [sqrt(8) + 2*(2 - 1), 0 + 0]
[4.82842712474619, 0.0]
)doc")
      .def(
          "attractive", [](const LineObstacleField& f, py::handle P) { return value_py(f, P, FieldPart::attractive); },
          py::arg("P"), R"doc(
Attractive part Pa = |x - goal| (same shapes as ``potential``).

>>> import motionlab as ml
>>> ml.LineObstacleField([], goal=(0, 0)).attractive((3, 4))
5.0
)doc")
      .def(
          "repulsive", [](const LineObstacleField& f, py::handle P) { return value_py(f, P, FieldPart::repulsive); },
          py::arg("P"), R"doc(
Repulsive magnitude Po summed over the segments (same shapes as ``potential``).

>>> import motionlab as ml
>>> f = ml.LineObstacleField([(0, 0, 0, 4)], goal=(9, 9))
>>> f.repulsive([[1, 2], [0.1, 2], [5, 2]]).round(12).tolist()   # influence, contact, outside
[2.0, 5.4, 0.0]
)doc")
      .def(
          "repulsive_vector", [](const LineObstacleField& f, py::handle P) { return vector_py(f, P, false); },
          py::arg("P"), R"doc(
The paper's vector form Po (cos phi, sin phi), phi pointing away from each
segment, summed: (2,) -> (2,), (m, 2) -> (m, 2).

>>> import motionlab as ml
>>> f = ml.LineObstacleField([(0, 0, 0, 4)], goal=(9, 9))
>>> f.repulsive_vector((-1, 2)).tolist()
[-2.0, 0.0]
)doc")
      .def(
          "gradient", [](const LineObstacleField& f, py::handle P) { return vector_py(f, P, true); },
          py::arg("P"), R"doc(
Gradient of the scalar P = Pa + Po: (2,) -> (2,), (m, 2) -> (m, 2). A descent
moves along ``-gradient``. Po is a magnitude, so its gradient is
``-beta`` (influence zone) or ``-m`` (contact zone) times the unit
away-direction, not the paper's vector ``repulsive_vector``.

>>> import motionlab as ml
>>> f = ml.LineObstacleField([(0, 0, 0, 4)], goal=(1, 5))
>>> f.gradient((1, 2)).tolist()     # (0, -1) from Pa plus (-2, 0) from Po
[-2.0, -1.0]
)doc")
      .def(
          "grid",
          [](const LineObstacleField& f, py::handle xs_obj, py::handle ys_obj, const std::string& part) {
            const FieldPart pt = part_arg(part);
            VecX xs = to_vector(xs_obj, "xs"), ys = to_vector(ys_obj, "ys");
            require_nonempty(xs, "xs");
            require_nonempty(ys, "ys");
            const Eigen::Index nx = xs.size(), ny = ys.size();
            py::array_t<double> out({ny, nx});
            double* o = out.mutable_data();
            {
              ReleaseGil nogil;
              f.grid(xs.data(), nx, ys.data(), ny, o, true, pt);
            }
            return out;
          },
          py::arg("xs"), py::arg("ys"), py::arg("part") = "total", R"doc(
The potential (``part`` = 'total', 'attractive' or 'repulsive') on the mesh
xs x ys, shape (len(ys), len(xs)); row i is y = ys[i] (numpy.meshgrid 'xy').

>>> import motionlab as ml, numpy as np
>>> f = ml.LineObstacleField([(0, 0, 0, 4)], goal=(3, 0))
>>> f.grid(np.array([1.0, 3.0]), np.array([0.0, 2.0]), part="repulsive").tolist()
[[2.0, 0.0], [2.0, 0.0]]
)doc")
      .def("__repr__", &field_repr);
}

MOTIONLAB_BIND(45, init_line_field)
