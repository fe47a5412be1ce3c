// Python bindings of the C-space maps, the C-space potential and the GA
// fitness space (docs/models/p000.md).
#include <sstream>

#include "convert.hpp"
#include "motionlab/cspace.hpp"
#include "nogil.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using namespace motionlab_py;

namespace {

// Circles: a (k, 3) array of (x, y, R), or None / [] for none.
MatX circles_arg(py::handle obj, const char* name) {
  if (obj.is_none()) return MatX(0, 3);
  auto a = as_array(obj, name);
  if (a.size() == 0) return MatX(0, 3);
  return to_matrix(obj, name, -1, 3);
}

// MatX (rows q2, cols q1) -> numpy (n, n) with the same meaning.
py::array_t<double> grid_numpy(const MatX& M) { return to_numpy(M); }

std::string fitness_repr(const FitnessSpace& f) {
  std::ostringstream s;
  s << "FitnessSpace(resolution=" << f.q1.size() << ", maxima=" << f.maxima.size();
  if (!f.maxima.empty())
    s << ", best=(" << f.maxima[0].q1 << ", " << f.maxima[0].q2 << ", " << f.maxima[0].value << ")";
  s << ")";
  return s.str();
}

}  // namespace

static void init_cspace(py::module_& m) {
  const auto& mt = cspace_map_option_table();
  const auto& pt = cspace_potential_option_table();
  const auto& ft = fitness_space_option_table();
  publish("cspace_map", specs_of(mt));
  publish("cspace_potential", specs_of(pt));
  publish("fitness_space", specs_of(ft));
  m.def(
      "cspace_axis",
      [](py::handle resolution) {
        CSpaceOptions o;  // the maps' resolution, through their table
        set_option(cspace_map_option_table(), o, "resolution", resolution);
        return to_numpy(cspace_axis(o.resolution));
      },
      option_arg(mt, "resolution"), R"doc(
Joint values sampled by the C-space maps: the centres -pi + (k + 1/2) 2 pi / n
of n equal cells covering [-pi, pi).

>>> import motionlab as ml
>>> (ml.cspace_axis(4) / 3.141592653589793).tolist()
[-0.75, -0.25, 0.25, 0.75]
)doc");

  m.def(
      "cspace_map",
      [](const PlanarArm& arm, py::handle segments, py::handle circles, py::handle clearance, py::handle resolution) {
        CSpaceObstacles o;
        o.segments = to_segments(segments, "segments");
        o.circles = circles_arg(circles, "circles");
        CSpaceOptions opt;
        set_option(cspace_map_option_table(), opt, "clearance", clearance);
        set_option(cspace_map_option_table(), opt, "resolution", resolution);
        const double c = opt.clearance;
        const int n = opt.resolution;
        CSpaceMap map;
        {
          ReleaseGil nogil;
          map = cspace_map(arm, o, c, n);
        }
        const py::ssize_t N = n;
        if (map.dof == 2) {
          // Joint 1 fastest = C order with rows q2, columns q1.
          py::array_t<bool> out({N, N});
          std::copy(map.occupied.begin(), map.occupied.end(), reinterpret_cast<std::uint8_t*>(out.mutable_data()));
          return out;
        }
        // Joint 1 fastest = Fortran order indexed [i1, i2, i3].
        py::array_t<bool, py::array::f_style> out({N, N, N});
        std::copy(map.occupied.begin(), map.occupied.end(), reinterpret_cast<std::uint8_t*>(out.mutable_data()));
        return py::array_t<bool>(out);
      },
      py::arg("arm"), py::arg("segments") = py::none(), py::arg("circles") = py::none(),
      option_arg(mt, "clearance"), option_arg(mt, "resolution"), with_options_doc(R"doc(
C-space obstacle of a 2- or 3-dof ``PlanarArm``: True where some link comes
within ``clearance`` of a segment ((k, 4) rows x0 y0 x1 y1, or a list of
``ml.Segment``) or of a circle's rim ((k, 3) rows x y R). Each joint range
[-pi, pi) is cut into ``resolution`` cells, sampled at their centres
(``cspace_axis``); links are not checked against each other.

* 2 dof: shape (n, n), ``M[i2, i1]`` (rows q2, columns q1), ready for
  ``ax.heatmap(q, q, M)``;
* 3 dof: shape (n, n, n), ``M[i1, i2, i3]``, ready for
  ``ax.voxels(q, q, q, M)``.

>>> import motionlab as ml
>>> arm = ml.PlanarArm([1.0, 1.0])
>>> M = ml.cspace_map(arm, segments=[(1.2, -0.2, 1.2, 0.4)], resolution=64)
>>> M.shape, bool(M[32, 32]), bool(M[32, 0])   # (0.05, 0.05) stretched out hits it; q1 = -3.1 does not
((64, 64), True, False)
)doc", specs_of(mt)));

  m.def(
      "cspace_potential",
      [](const PlanarArm& arm, const LineObstacleField& field, py::handle resolution, py::handle samples) {
        CSpaceOptions opt;
        set_option(cspace_potential_option_table(), opt, "resolution", resolution);
        set_option(cspace_potential_option_table(), opt, "samples_per_link", samples);
        const int n = opt.resolution, s = opt.samples_per_link;
        MatX P;
        {
          ReleaseGil nogil;
          P = cspace_potential(arm, field, n, s);
        }
        return grid_numpy(P);
      },
      py::arg("arm"), py::arg("field"), option_arg(pt, "resolution"), option_arg(pt, "samples_per_link"),
      with_options_doc(R"doc(
Potential over the 2-dof C-space: for every configuration (cell centres, see
``cspace_axis``) the largest repulsive Po of the ``LineObstacleField`` over
``samples_per_link`` evenly spaced points of each link, ends included
(0 = exact: Po of each segment at its distance to the link, summed).
Shape (n, n), rows q2, columns q1.

>>> import motionlab as ml
>>> f = ml.LineObstacleField([(1.2, -0.2, 1.2, 0.4)], goal=(1.7, 0.5), s=0.5, r=0.1)
>>> P = ml.cspace_potential(ml.PlanarArm([1.0, 1.0]), f, resolution=64, samples_per_link=0)
>>> round(float(P.max()), 12), float(P[32, 0])      # contact value 2*0.4 + 10*0.1; far away: 0
(1.8, 0.0)
)doc", specs_of(pt)));

  py::class_<FitnessSpace>(m, "FitnessSpace", R"doc(
Result of ``fitness_space``: ``F`` (n, n) fitness (rows q2, columns q1),
``Po`` the C-space potential it used, the axes ``q1`` and ``q2`` (cell
centres) and ``maxima``, the strict local maxima (angles wrap around) as
``(q1, q2, value)`` tuples, highest first.

>>> import motionlab as ml
>>> fs = ml.fitness_space(ml.PlanarArm([1.0, 1.0]), ml.LineObstacleField([], (0, 0)), (1.7, 0.5), resolution=64)
>>> fs.F.shape, len(fs.maxima)
((64, 64), 2)
)doc")
      .def_property_readonly("F", [](const FitnessSpace& f) { return grid_numpy(f.F); }, "Fitness grid (n, n).")
      .def_property_readonly("Po", [](const FitnessSpace& f) { return grid_numpy(f.Po); },
                             "C-space potential grid (n, n).")
      .def_property_readonly("q1", [](const FitnessSpace& f) { return to_numpy(f.q1); }, "Axis of q1 (columns).")
      .def_property_readonly("q2", [](const FitnessSpace& f) { return to_numpy(f.q2); }, "Axis of q2 (rows).")
      .def_property_readonly("maxima",
                             [](const FitnessSpace& f) {
                               py::list l;
                               for (const auto& x : f.maxima) l.append(py::make_tuple(x.q1, x.q2, x.value));
                               return l;
                             },
                             "Local maxima as (q1, q2, value), highest first.")
      .def_property_readonly("maxima_index",
                             [](const FitnessSpace& f) {
                               py::list l;
                               for (const auto& x : f.maxima) l.append(py::make_tuple(x.i1, x.i2));
                               return l;
                             },
                             "Cell indices (i1, i2) of the maxima (F[i2, i1] is the value).")
      .def("__repr__", &fitness_repr);

  m.def(
      "fitness_space",
      [](const PlanarArm& arm, const LineObstacleField& field, py::handle goal, py::handle resolution,
         py::handle samples) {
        const Vec2 g = to_vector(goal, "goal", 2);
        CSpaceOptions opt;
        set_option(fitness_space_option_table(), opt, "resolution", resolution);
        set_option(fitness_space_option_table(), opt, "samples_per_link", samples);
        const int n = opt.resolution, s = opt.samples_per_link;
        return without_gil([&] { return fitness_space(arm, field, g, n, s); });
      },
      py::arg("arm"), py::arg("field"), py::arg("goal"), option_arg(ft, "resolution"),
      option_arg(ft, "samples_per_link"), with_options_doc(R"doc(
GA fitness of paper 000 eq. 3 over the 2-dof C-space,
F = 1 / (Po(q) + exp(|fk(q) - goal|)), with Po(q) as in ``cspace_potential``.
Away from obstacles its two maxima are the elbow-up and elbow-down inverse
kinematics solutions of ``goal``.

>>> import motionlab as ml
>>> arm = ml.PlanarArm([1.0, 1.0])
>>> fs = ml.fitness_space(arm, ml.LineObstacleField([], (0, 0)), (1.7, 0.5))   # no obstacle
>>> [[round(q1, 2), round(q2, 2)] for q1, q2, value in fs.maxima]
[[0.77, -0.97], [-0.18, 0.94]]
>>> ik = ml.ik_halfangle(1.0, 1.0, (1.7, 0.5))      # within one cell (0.025 rad) of them
>>> [[round(float(q), 2) for q in ik.elbow_up], [round(float(q), 2) for q in ik.elbow_down]]
[[0.77, -0.96], [-0.2, 0.96]]
)doc", specs_of(ft)));
}

MOTIONLAB_BIND(70, init_cspace)
