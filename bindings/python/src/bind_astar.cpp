// Python binding of A* on grid maps (astar.hpp).
#include <sstream>

#include "convert.hpp"
#include "motionlab/astar.hpp"
#include "nogil.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using namespace motionlab_py;

namespace {

std::string astar_repr(const AStarResult& r) {
  std::ostringstream s;
  s << "AStarResult(status=" << to_string(r.status) << ", cells=" << r.cells.rows() << ", length=" << r.length
    << ", cost=" << r.cost << ", expanded=" << r.expanded << ")";
  return s.str();
}

}  // namespace

static void init_astar(py::module_& m) {
  py::class_<AStarResult>(m, "AStarResult", R"doc(
Result of ``astar``: ``status`` (``PlanStatus.reached`` or ``no_path``),
``cells`` (k, 2) int (row, col) from the start cell to the goal cell,
``path`` (k, 2) their centres in metres, ``length`` in metres (moves of 1
and sqrt(2) cells), ``clearance`` (sum of ``max(0, r_o - d)`` over the
entered cells; 0 for the length variant), ``cost`` (the searched
objective, ``length + gamma * clearance``) and ``expanded`` (nodes taken
off the open list).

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
      .def_readonly("clearance", &AStarResult::clearance)
      .def_readonly("cost", &AStarResult::cost)
      .def_readonly("expanded", &AStarResult::expanded)
      .def("__repr__", &astar_repr);

  const auto& table = astar_option_table();
  publish("astar", specs_of(table));
  m.def(
      "astar",
      [](const GridMap& map, py::handle start, py::handle goal, py::handle inflate, py::handle variant,
         py::handle r_o, py::handle gamma, const py::kwargs& kw) {
        const auto& t = astar_option_table();
        no_other_options(t, kw);
        const Vec2 s = to_vector(start, "start", 2), g = to_vector(goal, "goal", 2);
        const double r = to_scalar(inflate, "inflate");
        AStarOptions o;
        set_options(t, o, {{"variant", variant}, {"r_o", r_o}, {"gamma", gamma}});
        return without_gil([&] { return astar(map, s, g, r, o); });
      },
      py::arg("map"), py::arg("start"), py::arg("goal"), py::arg("inflate") = 0.0, py::kw_only(),
      option_arg(table, "variant"), option_arg(table, "r_o"), option_arg(table, "gamma"),
      with_options_doc(R"doc(
8-connected A* from the cell of ``start`` to the cell of ``goal`` (world
points) on ``map`` (first inflated by ``inflate`` metres when > 0). Moves
cost 1 or sqrt(2) cells; a diagonal needs both cells beside it free (no
corner cutting); Euclidean heuristic; binary heap; among equal f the larger
g is expanded first, then the smaller cell index.

``variant="length"`` is the textbook A* (moves cost their length only);
``variant="costmap"`` is the paper's global planner on its inflated
costmap: each move also pays ``gamma * max(0, r_o - d)`` metres, ``d`` the
clearance of the entered cell on ``map`` (before inflation) - the
clearance term of ``ViaPointCost``. The Euclidean heuristic stays
admissible since that term is never negative. An unknown ``variant``, a
negative ``r_o`` or ``gamma``, start or goal outside the map or in a
blocked cell raise ValueError naming the argument; no route gives status
``no_path``.

>>> import motionlab as ml, numpy as np
>>> occ = np.zeros((20, 20), bool); occ[:, 0] = True        # a wall along x = 0
>>> m = ml.GridMap(occ, 0.1)
>>> a = ml.astar(m, (0.15, 0.15), (0.15, 1.85))                       # hugs the wall
>>> c = ml.astar(m, (0.15, 0.15), (0.15, 1.85), variant="costmap")    # keeps off it
>>> round(a.length, 6), c.length > a.length, c.cost < a.length + 0.6 * 18
(1.7, True, True)

>>> import motionlab as ml
>>> e = ml.scenarios.p003.env("u_shape")
>>> r = ml.astar(e.map, e.start, e.goal, inflate=e.inflate)
>>> r.status.name, r.length > 3.64          # longer than the straight line
('reached', True)
)doc", specs_of(table)));
}

MOTIONLAB_BIND(81, init_astar)
