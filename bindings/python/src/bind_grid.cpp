// Python binding of the occupancy grid maps (grid.hpp).
#include <sstream>

#include "convert.hpp"
#include "motionlab/grid.hpp"
#include "nogil.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using namespace motionlab_py;

namespace motionlab_py {

// (2,) -> one point (returns true), (m, 2) -> m points.
bool grid_points_arg(py::handle obj, const char* name, MatX& P) {
  auto a = as_array(obj, name);
  if (a.ndim() == 1) {
    P = to_vector(obj, name, 2).transpose();
    return true;
  }
  P = to_matrix(obj, name, -1, 2);
  return false;
}

// Integer cells (row, col): (2,) or (m, 2), any integer dtype; floats must be whole numbers.
bool grid_cells_arg(py::handle obj, const char* name, CellMat& C) {
  auto a = as_array(obj, name);
  MatX M;
  bool single = false;
  if (a.ndim() == 1) {
    M = to_vector(obj, name, 2).transpose();
    single = true;
  } else {
    M = to_matrix(obj, name, -1, 2);
  }
  if (!(M.array() == M.array().floor()).all() || (M.array().abs() > 2e9).any())
    invalid(name, "cells must be integer (row, col) pairs");
  C = M.cast<int>();
  return single;
}

py::array_t<bool> bool_image(const BoolArray& b) {
  py::array_t<bool> out({b.rows(), b.cols()});
  auto o = out.mutable_unchecked<2>();
  for (Eigen::Index r = 0; r < b.rows(); ++r)
    for (Eigen::Index c = 0; c < b.cols(); ++c) o(r, c) = b(r, c);
  return out;
}

py::array_t<long long> cells_to_numpy(const CellMat& C) {
  py::array_t<long long> out({C.rows(), Eigen::Index(2)});
  auto o = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < C.rows(); ++i) {
    o(i, 0) = C(i, 0);
    o(i, 1) = C(i, 1);
  }
  return out;
}

// str or os.PathLike -> std::string.
std::string path_arg(py::handle obj) {
  try {
    return py::module_::import("os").attr("fspath")(obj).cast<std::string>();
  } catch (const py::error_already_set&) {
    invalid("path", "expected a str or os.PathLike");
  } catch (const py::cast_error&) {
    invalid("path", "expected a text path (str), not bytes");
  }
}

std::string grid_repr(const GridMap& g) {
  std::ostringstream s;
  long long occ = 0, unk = 0;
  for (auto v : g.states()) {
    occ += v == static_cast<std::uint8_t>(CellState::occupied);
    unk += v == static_cast<std::uint8_t>(CellState::unknown);
  }
  s << "GridMap(" << g.width() << "x" << g.height() << " cells, resolution=" << g.resolution() << ", origin=("
    << g.origin().x() << ", " << g.origin().y() << "), occupied=" << occ << ", unknown=" << unk << ")";
  return s.str();
}

}  // namespace motionlab_py

static void init_grid(py::module_& m) {
  py::class_<GridMap>(m, "GridMap", R"doc(
Occupancy grid map (ROS ``map_server`` layout). ``occupied`` is a boolean
array of shape (height, width) whose ROW 0 IS THE LOWEST y (the opposite of
the PGM image, whose first row is the top); cell (row, col) is the square
``[ox + col*res, ox + (col+1)*res) x [oy + row*res, oy + (row+1)*res)`` with
``origin = (ox, oy)`` its lower-left corner. Cells are (row, col) pairs, so
``m.occupied[row, col]`` indexes them directly. Unknown cells and the outside
of the map count as occupied in every planning query.

>>> import motionlab as ml, numpy as np
>>> occ = np.zeros((4, 6), bool); occ[0, 5] = True
>>> m = ml.GridMap(occ, 0.5, origin=(-1.0, 2.0))
>>> m.width, m.height, m.bounds
(6, 4, (-1.0, 2.0, 2.0, 4.0))
>>> m.is_occupied((1.9, 2.1)), m.to_cell((1.9, 2.1)).tolist()
(True, [0, 5])
)doc")
      .def(py::init([](py::handle occ, py::handle resolution, py::handle origin) {
             auto a = py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(occ);
             if (!a || a.ndim() != 2) invalid("occupied", "expected a 2-D boolean array (height, width)");
             BoolArray b(a.shape(0), a.shape(1));
             auto v = a.unchecked<2>();
             for (py::ssize_t r = 0; r < a.shape(0); ++r)
               for (py::ssize_t c = 0; c < a.shape(1); ++c) b(r, c) = v(r, c);
             const VecX o = to_vector(origin, "origin");
             if (o.size() != 2 && o.size() != 3) invalid("origin", "expected (x, y) or (x, y, yaw)");
             return GridMap(b, to_scalar(resolution, "resolution"), Vec2(o[0], o[1]), o.size() == 3 ? o[2] : 0.0);
           }),
           py::arg("occupied"), py::arg("resolution"), py::arg("origin") = py::make_tuple(0.0, 0.0))
      .def_static(
          "load",
          [](py::handle path) {
            const std::string p = path_arg(path);
            return without_gil([&] { return GridMap::load(p); });  // file reading and parsing
          },
          py::arg("path"), R"doc(
Load a map_server YAML file and the PGM image it names (P5 or P2). Errors
(missing or unknown key, missing image, wrong magic, truncated data) raise
ValueError naming ``path`` or the YAML key.

>>> import motionlab as ml
>>> m = ml.GridMap.load(ml.scenarios.data_dir() / "p003" / "u_shape.yaml")
>>> m.resolution
0.05
)doc")
      .def(
          "save",
          [](const GridMap& g, py::handle path) {
            const std::string p = path_arg(path);
            ReleaseGil nogil;
            g.save(p);
          },
          py::arg("path"), R"doc(
Write the YAML file ``path`` and the PGM beside it (same stem, ``.pgm``;
free 254, occupied 0, unknown 205, default thresholds).

>>> import motionlab as ml, numpy as np, tempfile, os
>>> d = tempfile.mkdtemp(); m = ml.GridMap(np.eye(3, dtype=bool), 0.1)
>>> m.save(os.path.join(d, "m.yaml")); sorted(os.listdir(d))
['m.pgm', 'm.yaml']
>>> bool((ml.GridMap.load(os.path.join(d, "m.yaml")).occupied == np.eye(3)).all())
True
)doc")
      .def_property_readonly("width", &GridMap::width, "Number of columns (x).\n\n>>> ml.GridMap([[0, 0, 1]], 1.0).width\n3")
      .def_property_readonly("height", &GridMap::height, "Number of rows (y).\n\n>>> ml.GridMap([[0, 0, 1]], 1.0).height\n1")
      .def_property_readonly("resolution", &GridMap::resolution,
                             "Cell side in metres.\n\n>>> ml.GridMap([[0]], 0.25).resolution\n0.25")
      .def_property_readonly(
          "origin", [](const GridMap& g) { return to_numpy(VecX(g.origin())); },
          "World position (x, y) of the lower-left corner of cell (0, 0).\n\n"
          ">>> ml.GridMap([[0]], 1.0, origin=(2, 3)).origin.tolist()\n[2.0, 3.0]")
      .def_property_readonly(
          "bounds",
          [](const GridMap& g) { return py::make_tuple(g.lower().x(), g.lower().y(), g.upper().x(), g.upper().y()); },
          "(xmin, ymin, xmax, ymax) of the map in metres.\n\n"
          ">>> ml.GridMap([[0, 0]], 0.5, origin=(1, 1)).bounds\n(1.0, 1.0, 2.0, 1.5)")
      .def_property_readonly(
          "lower", [](const GridMap& g) { return to_numpy(VecX(g.lower())); },
          "Lower corner (xmin, ymin).\n\n>>> ml.GridMap([[0, 0]], 0.5).lower.tolist()\n[0.0, 0.0]")
      .def_property_readonly(
          "upper", [](const GridMap& g) { return to_numpy(VecX(g.upper())); },
          "Upper corner (xmax, ymax).\n\n>>> ml.GridMap([[0, 0]], 0.5).upper.tolist()\n[1.0, 0.5]")
      .def_property_readonly(
          "occupied", [](const GridMap& g) { return bool_image(g.occupied()); },
          "(height, width) bool array, True where the cell is not known free\n"
          "(occupied or unknown); row 0 is the lowest y.\n\n"
          ">>> ml.GridMap([[0, 1], [0, 0]], 1.0).occupied.tolist()\n[[False, True], [False, False]]")
      .def_property_readonly(
          "unknown", [](const GridMap& g) { return bool_image(g.unknown()); },
          "(height, width) bool array, True where the cell is unknown.\n\n"
          ">>> bool(ml.GridMap([[0, 1]], 1.0).unknown.any())\nFalse")
      .def(
          "to_cell",
          [](const GridMap& g, py::handle P) -> py::object {
            MatX pts;
            const bool single = grid_points_arg(P, "P", pts);
            CellMat C(pts.rows(), 2);
            for (Eigen::Index i = 0; i < pts.rows(); ++i) C.row(i) = g.to_cell(pts.row(i).transpose()).transpose();
            auto out = cells_to_numpy(C);
            if (single) return out[py::int_(0)];
            return std::move(out);
          },
          py::arg("P"), R"doc(
Cell (row, col) containing each world point: (2,) -> (2,) ints, (m, 2) -> (m, 2).
Points outside the map give cells outside [0, height) x [0, width).

>>> import motionlab as ml
>>> m = ml.GridMap([[0, 0, 0]] * 2, 0.5, origin=(-1, 0))
>>> m.to_cell([[-1.0, 0.0], [0.49, 0.99]]).tolist()
[[0, 0], [1, 2]]
)doc")
      .def(
          "to_world",
          [](const GridMap& g, py::handle C) -> py::object {
            CellMat cells;
            const bool single = grid_cells_arg(C, "C", cells);
            MatX W(cells.rows(), 2);
            for (Eigen::Index i = 0; i < cells.rows(); ++i) W.row(i) = g.to_world(cells(i, 0), cells(i, 1)).transpose();
            if (single) return to_numpy(VecX(W.row(0).transpose()));
            return to_numpy(W);
          },
          py::arg("C"), R"doc(
Centre (x, y) of each cell (row, col): (2,) -> (2,), (m, 2) -> (m, 2).

>>> import motionlab as ml
>>> ml.GridMap([[0, 0, 0]] * 2, 0.5, origin=(-1, 0)).to_world((1, 2)).tolist()
[0.25, 0.75]
)doc")
      .def(
          "is_occupied",
          [](const GridMap& g, py::handle P) -> py::object {
            MatX pts;
            const bool single = grid_points_arg(P, "P", pts);
            if (single) return py::bool_(g.is_occupied(pts.row(0).transpose()));
            py::array_t<bool> out(pts.rows());
            auto o = out.mutable_unchecked<1>();
            for (Eigen::Index i = 0; i < pts.rows(); ++i) o(i) = g.is_occupied(pts.row(i).transpose());
            return std::move(out);
          },
          py::arg("P"), R"doc(
True where the cell containing the point is not known free, or the point
is outside the map: (2,) -> bool, (m, 2) -> (m,) bool.

>>> import motionlab as ml
>>> m = ml.GridMap([[0, 1]], 1.0)
>>> m.is_occupied([[0.5, 0.5], [1.5, 0.5], [5, 5]]).tolist()
[False, True, True]
)doc")
      .def(
          "inflate",
          [](const GridMap& g, py::handle r) {
            const double radius = to_scalar(r, "radius");
            return without_gil([&] { return g.inflate(radius); });
          },
          py::arg("radius"), R"doc(
A new map where every free cell whose centre lies within ``radius`` metres
of a blocked cell's centre is occupied (exact disc, from the distance transform).

>>> import motionlab as ml, numpy as np
>>> occ = np.zeros((5, 5), bool); occ[2, 2] = True
>>> int(ml.GridMap(occ, 1.0).inflate(1.0).occupied.sum())    # the centre and its 4 neighbours
5
>>> int(ml.GridMap(occ, 1.0).inflate(1.5).occupied.sum())    # and the 4 diagonals
9
)doc")
      .def(
          "clearance",
          [](const GridMap& g) {
            MatX C;
            {
              ReleaseGil nogil;
              C = g.clearance();
            }
            return to_numpy(C);
          },
          R"doc(
Exact Euclidean distance transform: (height, width) array of the distance in
metres from each cell centre to the nearest blocked cell centre (0 on blocked
cells, inf when no cell is blocked). Row 0 is the lowest y.

>>> import motionlab as ml
>>> ml.GridMap([[1, 0, 0, 0]], 0.5).clearance().tolist()
[[0.0, 0.5, 1.0, 1.5]]
)doc")
      .def(
          "clearance_at",
          [](const GridMap& g, py::handle P) -> py::object {
            MatX pts;
            const bool single = grid_points_arg(P, "P", pts);
            VecX c(pts.rows());
            {
              ReleaseGil nogil;
              for (Eigen::Index i = 0; i < pts.rows(); ++i) c[i] = g.clearance_at(pts.row(i).transpose());
            }
            if (single) return py::float_(c[0]);
            return to_numpy(c);
          },
          py::arg("P"), R"doc(
Clearance of the cell containing each point (nearest cell, no
interpolation; 0 outside the map): (2,) -> float, (m, 2) -> (m,).

>>> import motionlab as ml
>>> ml.GridMap([[1, 0, 0, 0]], 0.5).clearance_at((1.6, 0.1))
1.5
)doc")
      .def(
          "segment_collides",
          [](const GridMap& g, py::handle a, py::handle b) {
            return g.segment_collides(to_vector(a, "a", 2), to_vector(b, "b", 2));
          },
          py::arg("a"), py::arg("b"), R"doc(
True when the straight segment a-b passes through a blocked cell or leaves
the map (exact cell traversal).

>>> import motionlab as ml
>>> m = ml.GridMap([[0, 0, 0], [0, 1, 0], [0, 0, 0]], 1.0)
>>> m.segment_collides((0.5, 0.5), (2.5, 0.5)), m.segment_collides((0.5, 0.5), (2.5, 2.5))
(False, True)
)doc")
      .def(
          "polyline_collides",
          [](const GridMap& g, py::handle P) { return g.polyline_collides(to_matrix(P, "P", -1, 2)); },
          py::arg("P"), R"doc(
True when any segment of the polyline P (m, 2) passes through a blocked
cell or leaves the map.

>>> import motionlab as ml
>>> m = ml.GridMap([[0, 0, 0], [0, 1, 0], [0, 0, 0]], 1.0)
>>> m.polyline_collides([(0.5, 0.5), (2.5, 0.5), (2.5, 2.5)])
False
)doc")
      .def(
          "sample_polyline",
          [](const GridMap& g, py::handle P, py::handle spacing) {
            return to_numpy(g.sample_polyline(to_matrix(P, "P", -1, 2), to_scalar(spacing, "spacing")));
          },
          py::arg("P"), py::arg("spacing") = 0.0, R"doc(
Points every ``spacing`` metres (default: the resolution) along the
polyline, both ends included; a segment of length L gets ceil(L/spacing) steps.

>>> import motionlab as ml
>>> ml.GridMap([[0] * 4], 0.5).sample_polyline([(0, 0.2), (1, 0.2)]).tolist()
[[0.0, 0.2], [0.5, 0.2], [1.0, 0.2]]
)doc")
      .def(
          "polyline_clearance",
          [](const GridMap& g, py::handle P, py::handle spacing) {
            return to_numpy(g.polyline_clearance(to_matrix(P, "P", -1, 2), to_scalar(spacing, "spacing")));
          },
          py::arg("P"), py::arg("spacing") = 0.0, R"doc(
Clearance (``clearance_at``) at the points of ``sample_polyline``.

>>> import motionlab as ml
>>> ml.GridMap([[1, 0, 0, 0]], 0.5).polyline_clearance([(0.6, 0.2), (1.6, 0.2)]).tolist()
[0.5, 1.0, 1.5]
)doc")
      .def(
          "add_obstacle",
          [](GridMap& g, py::object polygon, py::object circle, py::object rectangle, py::object cells,
             const std::string& state) {
            const CellState s = parse_cell_state(state);
            const int given = !polygon.is_none() + !circle.is_none() + !rectangle.is_none() + !cells.is_none();
            if (given != 1) invalid("polygon", "give exactly one of polygon, circle, rectangle, cells");
            if (!polygon.is_none()) return g.add_polygon(to_matrix(polygon, "polygon", -1, 2), s);
            if (!circle.is_none()) {
              const VecX c = to_vector(circle, "circle", 3);
              return g.add_circle(Vec2(c[0], c[1]), c[2], s);
            }
            if (!rectangle.is_none()) {
              const VecX r = to_vector(rectangle, "rectangle", 4);
              return g.add_rectangle(Vec2(r[0], r[1]), Vec2(r[2], r[3]), s);
            }
            CellMat C;
            grid_cells_arg(cells, "cells", C);
            return g.set_cells(C, s);
          },
          py::kw_only(), py::arg("polygon") = py::none(), py::arg("circle") = py::none(),
          py::arg("rectangle") = py::none(), py::arg("cells") = py::none(), py::arg("state") = "occupied",
          R"doc(
Mark the cells whose centres lie in a shape (in place) and return how many
changed: ``polygon`` (k, 2) vertices, ``circle`` (x, y, r), ``rectangle``
(xmin, ymin, xmax, ymax) or ``cells`` (m, 2) of (row, col); ``state`` is
``"occupied"`` (default), ``"free"`` or ``"unknown"``.

>>> import motionlab as ml, numpy as np
>>> m = ml.GridMap(np.zeros((10, 10), bool), 0.1)
>>> m.add_obstacle(rectangle=(0.0, 0.0, 0.3, 0.2))     # centres 0.05..0.25 x 0.05..0.15
6
>>> m.add_obstacle(circle=(0.5, 0.5, 0.08))            # the 4 centres 0.07 away
4
)doc")
      .def("copy", [](const GridMap& g) { return GridMap(g); },
           "An independent copy.\n\n>>> m = ml.GridMap([[0]], 1.0); m.copy() is m\nFalse")
      .def("__copy__", [](const GridMap& g) { return GridMap(g); })
      .def("__deepcopy__", [](const GridMap& g, py::dict) { return GridMap(g); }, py::arg("memo"))
      .def("__repr__", &grid_repr);
}

MOTIONLAB_BIND(80, init_grid)
