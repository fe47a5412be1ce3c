// Python binding of the core marching squares (motionlab.contour_lines).
#include "convert.hpp"
#include "motionlab/contour.hpp"
#include "nogil.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab_py;

static void init_contour(py::module_& m) {
  m.def(
      "contour_lines",
      [](py::handle xs_, py::handle ys_, py::handle Z_, py::handle level_) {
        const Eigen::VectorXd xs = to_vector(xs_, "xs");
        const Eigen::VectorXd ys = to_vector(ys_, "ys");
        // NaN / inf in Z are allowed: those cells are skipped.
        const Eigen::MatrixXd Z = to_matrix(Z_, "Z", ys.size(), xs.size(), false);
        const double level = to_scalar(level_, "level");
        std::vector<motionlab::ContourLine> lines;
        {
          ReleaseGil release;
          lines = motionlab::contour_lines(xs, ys, Z, level);
        }
        py::list out;
        for (const auto& l : lines) out.append(to_numpy(Eigen::MatrixXd(l)));
        return out;
      },
      py::arg("xs"), py::arg("ys"), py::arg("Z"), py::arg("level"),
      R"doc(Iso-lines Z(x, y) = level of a field sampled on a grid (marching squares).

Z has shape (len(ys), len(xs)): row i holds the samples at y = ys[i].
xs and ys must be strictly increasing. Crossings are interpolated linearly
along cell edges; saddle cells are resolved with the average of their four
corners. Cells touching a NaN or inf sample are skipped. Returns a list of
(k, 2) arrays of (x, y) points; a closed loop repeats its first point.

>>> import numpy as np, motionlab as ml
>>> xs = ys = np.linspace(-2, 2, 81)
>>> X, Y = np.meshgrid(xs, ys)
>>> [loop] = ml.contour_lines(xs, ys, X**2 + Y**2, 1.0)
>>> bool(np.allclose(np.hypot(loop[:, 0], loop[:, 1]), 1.0, atol=1e-3))
True
>>> bool((loop[0] == loop[-1]).all())
True
)doc");
}

MOTIONLAB_BIND(50, init_contour)
