// Python binding of A* on grid maps (astar.hpp).
#include <sstream>

#include "convert.hpp"
#include "motionlab/astar.hpp"
#include "nogil.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using namespace motionlab_py;

namespace {

std::string astar_repr(const AStarResult& r) {
  std::ostringstream s;
  s << "AStarResult(status=" << to_string(r.status) << ", cells=" << r.cells.rows() << ", length=" << r.length
    << ", expanded=" << r.expanded << ")";
  return s.str();
}

}  // namespace

static void init_astar(py::module_& m) {
  py::class_<AStarResult>(m, "AStarResult", R"doc(
Result of ``astar``: ``status`` (``PlanStatus.reached`` or ``no_path``),
``cells`` (k, 2) int (row, col) from the start cell to the goal cell,
``path`` (k, 2) their centres in metres, ``length`` in metres (moves of 1
and sqrt(2) cells) and ``expanded`` (nodes taken off the open list).

>>> import motionlab as ml, numpy as np
>>> r = ml.astar(ml.GridMap(np.zeros((5, 5), bool), 1.0), (0.5, 0.5), (4.5, 2.5))
>>> r.status.name, r.cells[0].tolist(), r.cells[-1].tolist()
('reached', [0, 0], [2, 4])
>>> round(r.length, 6)           # 2 diagonal + 2 straight moves: 2*sqrt(2) + 2
4.828427
)doc")
      .def_readonly("status", &AStarResult::status)
      .def_property_readonly("cells",
                             [](const AStarResult& r) {
                               py::array_t<long long> out({r.cells.rows(), Eigen::Index(2)});
                               auto o = out.mutable_unchecked<2>();
                               for (Eigen::Index i = 0; i < r.cells.rows(); ++i) {
                                 o(i, 0) = r.cells(i, 0);
                                 o(i, 1) = r.cells(i, 1);
                               }
                               return out;
                             })
      .def_property_readonly("path", [](const AStarResult& r) { return to_numpy(r.path); })
      .def_readonly("length", &AStarResult::length)
      .def_readonly("expanded", &AStarResult::expanded)
      .def("__repr__", &astar_repr);

  m.def(
      "astar",
      [](const GridMap& map, py::handle start, py::handle goal, py::handle inflate) {
        const Vec2 s = to_vector(start, "start", 2), g = to_vector(goal, "goal", 2);
        const double r = to_scalar(inflate, "inflate");
        return without_gil([&] { return astar(map, s, g, r); });
      },
      py::arg("map"), py::arg("start"), py::arg("goal"), py::arg("inflate") = 0.0, R"doc(
8-connected A* from the cell of ``start`` to the cell of ``goal`` (world
points) on ``map`` (first inflated by ``inflate`` metres when > 0). Moves
cost 1 or sqrt(2) cells; a diagonal needs both cells beside it free (no
corner cutting); Euclidean heuristic; binary heap; among equal f the larger
g is expanded first, then the smaller cell index. Start or goal outside the
map or in a blocked cell raises ValueError naming it; no route gives status
``no_path``.

>>> import motionlab as ml
>>> e = ml.scenarios.p003.env("u_shape")
>>> r = ml.astar(e.map, e.start, e.goal, inflate=e.inflate)
>>> r.status.name, r.length > 3.64          # longer than the straight line
('reached', True)
)doc");
}

MOTIONLAB_BIND(81, init_astar)
