// Python binding of the via-point path cost (pathcost.hpp).
//
// ViaPointCost derives from motionlab::Objective so the optimisers take it
// natively. The Objective base is registered by the evolution binding
// (priority 25); if a build lacks it, the class is registered on its own
// with the same methods, so the module still imports.
#include <sstream>

#include "convert.hpp"
#include "motionlab/pathcost.hpp"
#include "nogil.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using namespace motionlab_py;

namespace {

std::string cost_repr(const ViaPointCost& c) {
  std::ostringstream s;
  s << "ViaPointCost(k=" << c.k() << ", start=(" << c.start().x() << ", " << c.start().y() << "), goal=("
    << c.goal().x() << ", " << c.goal().y() << "), r_o=" << c.r_o() << ", gamma=" << c.gamma()
    << ", c_coll=" << c.c_coll() << ", inflate=" << c.inflate() << ")";
  return s.str();
}

std::string terms_repr(const PathCostTerms& t) {
  std::ostringstream s;
  s << "PathCostTerms(cost=" << t.cost << ", length=" << t.length << ", clearance=" << t.clearance
    << ", collisions=" << t.collisions << ", samples=" << t.samples << ")";
  return s.str();
}

// (2k,) -> float; (m, 2k) rows = candidates -> (m,). GIL released for the batch.
py::object cost_py(const ViaPointCost& c, py::handle X) {
  auto a = as_array(X, "x");
  if (a.ndim() == 1) return py::float_(c.evaluate_one(to_vector(X, "x", c.dim())));
  const MatX rows = to_matrix(X, "x", -1, c.dim());
  const MatX cols = rows.transpose();
  VecX out(cols.cols());
  {
    ReleaseGil nogil;
    c.evaluate(cols, out);
  }
  return to_numpy(out);
}

template <class Cls>
void define_methods(Cls& cls, bool define_call) {
  cls.def(py::init([](const GridMap& map, py::handle start, py::handle goal, int k, py::handle r_o, py::handle gamma,
                      py::handle c_coll, py::handle inflate) {
            const Vec2 s = to_vector(start, "start", 2), g = to_vector(goal, "goal", 2);
            ViaPointCost::require_free_endpoints(map, s, g);  // docs/models/conventions.md: invalid input for a user
            const double ro = to_scalar(r_o, "r_o"), ga = to_scalar(gamma, "gamma"), cc = to_scalar(c_coll, "c_coll"),
                         inf = to_scalar(inflate, "inflate");
            return without_gil([&] { return std::make_shared<ViaPointCost>(map, s, g, k, ro, ga, cc, inf); });  // inflation and distance transform
          }),
          py::arg("map"), py::arg("start"), py::arg("goal"), py::arg("k") = 6, py::arg("r_o") = 0.6,
          py::arg("gamma") = 1.0, py::arg("c_coll") = 1000.0, py::arg("inflate") = 0.2)
      .def("cost", &cost_py, py::arg("x"), R"doc(
Cost of one decision vector (2k,) -> float, or of m candidates given as the
rows of an (m, 2k) array -> (m,) (native batch, GIL released).

>>> import motionlab as ml, numpy as np
>>> c = ml.ViaPointCost(ml.GridMap(np.zeros((20, 20), bool), 0.5), (1, 1), (9, 1), k=1, r_o=0.0)
>>> c.cost([5, 1]), c.cost([[5, 1], [5, 4]]).tolist()
(8.0, [8.0, 10.0])
)doc")
      .def(
          "terms",
          [](const ViaPointCost& c, py::handle x) { return c.terms(to_vector(x, "x", c.dim())); }, py::arg("x"),
          R"doc(
The parts of the cost of one candidate: ``length``, ``clearance`` (sum of
max(0, r_o - d_j), before gamma), ``collisions`` (n_coll), ``samples`` and
``cost``.

>>> import motionlab as ml, numpy as np
>>> c = ml.ViaPointCost(ml.GridMap(np.zeros((20, 20), bool), 0.5), (1, 1), (9, 1), k=1)
>>> t = c.terms([5, 1]); t.length, t.collisions, t.samples
(8.0, 0, 17)
)doc")
      .def(
          "path", [](const ViaPointCost& c, py::handle x) { return to_numpy(c.path(to_vector(x, "x", c.dim()))); },
          py::arg("x"), R"doc(
The polyline (k + 2, 2): start, the k via points of x = (x1, y1, ..., xk, yk), goal.

>>> import motionlab as ml, numpy as np
>>> c = ml.ViaPointCost(ml.GridMap(np.zeros((8, 8), bool), 1.0), (1, 1), (7, 7), k=2)
>>> c.path([2, 3, 4, 5]).tolist()
[[1.0, 1.0], [2.0, 3.0], [4.0, 5.0], [7.0, 7.0]]
)doc")
      .def(
          "length", [](const ViaPointCost& c, py::handle x) { return c.length(to_vector(x, "x", c.dim())); },
          py::arg("x"), R"doc(
Length in metres of the polyline ``path(x)``.

>>> import motionlab as ml, numpy as np
>>> c = ml.ViaPointCost(ml.GridMap(np.zeros((8, 8), bool), 1.0), (0.5, 0.5), (6.5, 0.5), k=1)
>>> c.length([3.5, 4.5])      # two 3-4-5 triangles
10.0
)doc")
      .def(
          "collision_free",
          [](const ViaPointCost& c, py::handle x) {
            return !c.inflated().polyline_collides(c.path(to_vector(x, "x", c.dim())));
          },
          py::arg("x"), R"doc(
True when ``path(x)`` crosses no blocked cell of the inflated map (exact
cell traversal, stricter than the cost's sampling).

>>> import motionlab as ml, numpy as np
>>> occ = np.zeros((10, 10), bool); occ[:8, 5] = True
>>> c = ml.ViaPointCost(ml.GridMap(occ, 1.0), (1.5, 1.5), (8.5, 1.5), k=1, inflate=0.0)
>>> c.collision_free([5.5, 1.5]), c.collision_free([5.5, 9.5])
(False, True)
)doc")
      .def_property_readonly("lower", [](const ViaPointCost& c) { return to_numpy(c.lower()); },
                             "Lower bounds (2k,): the map's (xmin, ymin) repeated.\n\n"
                             ">>> import motionlab as ml, numpy as np\n"
                             ">>> ml.ViaPointCost(ml.GridMap(np.zeros((4, 4), bool), 1.0, origin=(-2, -1)),"
                             " (0, 0), (1, 1), k=2).lower.tolist()\n[-2.0, -1.0, -2.0, -1.0]")
      .def_property_readonly("upper", [](const ViaPointCost& c) { return to_numpy(c.upper()); },
                             "Upper bounds (2k,): the map's (xmax, ymax) repeated.\n\n"
                             ">>> import motionlab as ml, numpy as np\n"
                             ">>> ml.ViaPointCost(ml.GridMap(np.zeros((4, 4), bool), 1.0, origin=(-2, -1)),"
                             " (0, 0), (1, 1), k=1).upper.tolist()\n[2.0, 3.0]")
      .def_property_readonly("k", &ViaPointCost::k)
      .def_property_readonly("dim", [](const ViaPointCost& c) { return static_cast<int>(c.dim()); })
      .def_property_readonly("start", [](const ViaPointCost& c) { return to_numpy(VecX(c.start())); })
      .def_property_readonly("goal", [](const ViaPointCost& c) { return to_numpy(VecX(c.goal())); })
      .def_property_readonly("r_o", &ViaPointCost::r_o)
      .def_property_readonly("gamma", &ViaPointCost::gamma)
      .def_property_readonly("c_coll", &ViaPointCost::c_coll)
      .def_property_readonly("inflate", &ViaPointCost::inflate)
      .def_property_readonly("map", [](const ViaPointCost& c) { return c.map(); }, "The raw map (a copy).")
      .def_property_readonly("inflated_map", [](const ViaPointCost& c) { return c.inflated(); },
                             "The map inflated by ``inflate`` (a copy), used for the collision term.")
      .def("__repr__", &cost_repr);
  if (define_call) cls.def("__call__", &cost_py, py::arg("x"), "Same as ``cost``.");
}

}  // namespace

static void init_pathcost(py::module_& m) {
  py::class_<PathCostTerms>(m, "PathCostTerms", R"doc(
The parts of a via-point cost (see ``ViaPointCost.terms``):
cost = length + gamma * clearance + c_coll * collisions.

>>> import motionlab as ml, numpy as np
>>> c = ml.ViaPointCost(ml.GridMap(np.zeros((4, 4), bool), 1.0), (0.5, 0.5), (3.5, 0.5), k=0, r_o=0)
>>> c.terms(np.zeros(0)).cost
3.0
)doc")
      .def_readonly("length", &PathCostTerms::length)
      .def_readonly("clearance", &PathCostTerms::clearance)
      .def_readonly("collisions", &PathCostTerms::collisions)
      .def_readonly("samples", &PathCostTerms::samples)
      .def_readonly("cost", &PathCostTerms::cost)
      .def("__repr__", &terms_repr);

  const char* doc = R"doc(
Via-point path cost of docs/models/p003.md (paper eq. 7, sign corrected, minimised):
the path runs start -> k via points -> goal, x = (x1, y1, ..., xk, yk) lies
in the map's box [lower, upper], and

    cost = length + gamma * sum_j max(0, r_o - d_j) + c_coll * n_coll

over samples j taken every map cell along the path (each segment of length
L in ceil(L / resolution) equal steps, plus the goal): d_j is the clearance
(exact distance transform of the raw map) of the sample's cell, n_coll the
samples in a blocked cell of the map inflated by ``inflate`` (or outside
the map). It is an ``Objective``: the optimisers evaluate it natively on a
whole population.

>>> import motionlab as ml, numpy as np
>>> occ = np.zeros((10, 10), bool); occ[:8, 5] = True      # a wall with a gap at the top
>>> c = ml.ViaPointCost(ml.GridMap(occ, 1.0), (1.5, 1.5), (8.5, 1.5), k=1, r_o=0.0, inflate=0.0)
>>> c.cost([5.5, 1.5])          # straight through the wall: 7 m + 1000 per sample inside
1007.0
>>> c.cost([5.5, 9.5]) < 20     # over the top through the gap: 8.94 + 8.54 m
True
)doc";
  const bool have_base = py::detail::get_type_info(typeid(Objective)) != nullptr;
  if (have_base) {
    py::class_<ViaPointCost, Objective, std::shared_ptr<ViaPointCost>> cls(m, "ViaPointCost", doc);
    // Use the base's __call__ when it defines one (the common Objective interface).
    define_methods(cls, !m.attr("Objective").attr("__dict__").contains("__call__"));
  } else {
    py::class_<ViaPointCost, std::shared_ptr<ViaPointCost>> cls(m, "ViaPointCost", doc);
    define_methods(cls, true);
  }
}

static void init_polyline_cost(py::module_& m) {
  m.def(
      "polyline_cost",
      [](const GridMap& map, py::handle path, py::handle r_o, py::handle gamma, py::handle c_coll,
         py::handle inflate) {
        const MatX P = to_matrix(path, "path", -1, 2);
        const double ro = to_scalar(r_o, "r_o"), ga = to_scalar(gamma, "gamma"), cc = to_scalar(c_coll, "c_coll"),
                     inf = to_scalar(inflate, "inflate");
        if (P.rows() < 2) throw py::value_error("path: needs at least 2 rows (start and goal)");
        return without_gil([&] { return polyline_cost(map, P, ro, ga, cc, inf); });
      },
      py::arg("map"), py::arg("path"), py::kw_only(), py::arg("r_o") = 0.6, py::arg("gamma") = 1.0,
      py::arg("c_coll") = 1000.0, py::arg("inflate") = 0.2, R"doc(
The via-point cost terms (``PathCostTerms``) of any polyline ``path``
(m, 2), rows from start to goal: the ``ViaPointCost`` with k = m - 2 via
points. One function scores every planner's path, A* cell paths included,
on the same objective.

>>> import motionlab as ml, numpy as np
>>> m = ml.GridMap(np.zeros((4, 4), bool), 1.0)
>>> ml.polyline_cost(m, [[0.5, 0.5], [3.5, 0.5], [3.5, 3.5]], r_o=0).cost
6.0
)doc");
}

MOTIONLAB_BIND(82, init_pathcost)
MOTIONLAB_BIND(83, init_polyline_cost)
