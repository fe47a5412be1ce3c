// Python binding of the offscreen renderer. The classes live in the private
// submodule motionlab._core._render; motionlab/render.py re-exports them as
// motionlab.render (so `from motionlab._core import *` stays uncluttered).
#include <cmath>
#include <cstdint>
#include <exception>
#include <optional>
#include <sstream>

#include "convert.hpp"
#include "motionlab/render.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab_py;
namespace mr = motionlab::render;

namespace {

// Colour from a name / '#rrggbb' string or an (r, g, b[, a]) sequence.
mr::Color to_color(py::handle obj, const char* name) {
  if (py::isinstance<py::str>(obj)) return mr::parse_color(obj.cast<std::string>(), name);
  if (obj.is_none()) throw py::value_error(std::string(name) + ": a colour is required, got None");
  Eigen::VectorXd v;
  try {
    v = to_vector(obj, name, -1, false);
  } catch (const py::error_already_set&) {
    throw py::value_error(std::string(name) + ": expected a colour name, '#rrggbb' or an (r, g, b[, a]) tuple");
  }
  if (v.size() != 3 && v.size() != 4)
    throw py::value_error(std::string(name) + ": a colour tuple needs 3 or 4 values, got " +
                          std::to_string(v.size()));
  return mr::make_color(v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0, name);
}

std::optional<mr::Color> to_opt_color(py::handle obj, const char* name) {
  if (obj.is_none()) return std::nullopt;
  return to_color(obj, name);
}

std::optional<double> to_opt_scalar(py::handle obj, const char* name) {
  if (obj.is_none()) return std::nullopt;
  return to_scalar(obj, name);
}

std::string to_label(py::handle obj) { return obj.is_none() ? std::string() : py::str(obj).cast<std::string>(); }

std::pair<double, double> to_lim(py::handle obj, const char* name) {
  const Eigen::VectorXd v = to_vector(obj, name, 2);
  return {v[0], v[1]};
}

// None: the data's extent; "angle": -pi..pi; else a (lo, hi) pair.
mr::Limits to_limits(py::handle obj, const char* name, double& lo, double& hi) {
  if (obj.is_none()) return mr::Limits::data;
  if (py::isinstance<py::str>(obj)) {
    const std::string s = obj.cast<std::string>();
    if (s == "angle") return mr::Limits::angle;
    throw py::value_error(std::string(name) + ": expected (lo, hi), None (the data's extent) or 'angle' (-pi..pi), got '" +
                          s + "'");
  }
  std::tie(lo, hi) = to_lim(obj, name);
  return mr::Limits::given;
}

std::array<double, 4> to_rect(py::handle obj) {
  const Eigen::VectorXd v = to_vector(obj, "rect", 4);
  return {v[0], v[1], v[2], v[3]};
}

mr::Colormap to_cmap(py::handle obj) {
  if (!py::isinstance<py::str>(obj)) throw py::value_error("colormap: must be a colour map name");
  return mr::parse_colormap(obj.cast<std::string>(), "colormap");
}

py::tuple color_tuple(const mr::Color& c) { return py::make_tuple(c.r, c.g, c.b, c.a); }

py::array_t<std::uint8_t> image_to_numpy(const mr::Image& im) {
  py::array_t<std::uint8_t> out({im.height, im.width, 3});
  std::copy(im.pixels.begin(), im.pixels.end(), out.mutable_data());
  return out;
}

template <class F>
auto nogil_call(F&& fn) -> decltype(fn()) {
  // Not py::gil_scoped_release: when the interpreter is shutting down,
  // retaking the GIL ends a daemon thread with pthread_exit, whose unwinding
  // through that guard's (noexcept) destructor calls std::terminate. Retaken
  // here in plain code, the unwinding passes on to pybind11, which lets it
  // through, and the thread ends quietly.
  PyThreadState* state = PyEval_SaveThread();
  decltype(fn()) result{};
  std::exception_ptr error;
  try {
    result = fn();
  } catch (...) {
    error = std::current_exception();
  }
  PyEval_RestoreThread(state);
  if (error) std::rethrow_exception(error);
  return result;
}

mr::Image render_nogil(mr::Figure& fig, double scale = 1.0) {
  return nogil_call([&] { return fig.render(scale); });
}

}  // namespace

static void init_render(py::module_& root) {
  py::module_ m = root.def_submodule("_render", "Offscreen OpenGL renderer (use motionlab.render).");

  m.def("backends", &mr::available_backends,
        R"doc(Names of the OpenGL backends that work here, in preference order.

>>> import motionlab.render as mr
>>> set(mr.backends()) <= {"osmesa", "egl"}
True
)doc");
  m.def("to_rgba", [](py::handle c) { return color_tuple(to_color(c, "color")); }, py::arg("color"),
        R"doc(Parses a colour (name, 'C0'..'C9', '#rrggbb[aa]' or a tuple) into (r, g, b, a).

>>> import motionlab.render as mr
>>> mr.to_rgba("r")
(1.0, 0.0, 0.0, 1.0)
)doc");
  m.def("named_colors", [] {
    py::dict d;
    for (const auto& [name, c] : mr::named_colors()) d[py::str(name)] = color_tuple(c);
    return d;
  }, R"doc(Every colour name the renderer understands, mapped to (r, g, b, a).

>>> import motionlab.render as mr
>>> mr.named_colors()["k"]
(0.0, 0.0, 0.0, 1.0)
)doc");
  m.def("colormaps", &mr::colormap_names, R"doc(Names of the tabulated colour maps.

>>> import motionlab.render as mr
>>> "viridis" in mr.colormaps()
True
)doc");
  m.def("colormap", [](const std::string& name, py::handle t) {
    const mr::Colormap c = mr::parse_colormap(name, "name");
    const Eigen::VectorXd v = to_vector(t, "t");
    py::array_t<double> out({static_cast<py::ssize_t>(v.size()), py::ssize_t(4)});
    auto r = out.mutable_unchecked<2>();
    for (Eigen::Index k = 0; k < v.size(); ++k) {
      const mr::Color col = mr::colormap_color(c, v[k]);
      r(k, 0) = col.r; r(k, 1) = col.g; r(k, 2) = col.b; r(k, 3) = col.a;
    }
    return out;
  }, py::arg("name"), py::arg("t"), R"doc(RGBA colours (n, 4) of colour map `name` at values t in [0, 1].

>>> import motionlab.render as mr
>>> mr.colormap("gray", [0.0, 1.0])[:, :3].tolist()
[[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]]
)doc");

  py::class_<mr::Axes2D>(m, "Axes", R"doc(2-D axes of a Figure (create with Figure.axes).

Commands are recorded and drawn by Figure.render(), in the order given,
clipped to the axes rectangle.

>>> import motionlab.render as mr
>>> fig = mr.Figure(320, 240)
>>> ax = fig.axes(xlim=(0, 2), ylim=(0, 1), title="demo")
>>> ax.line([[0, 0], [2, 1]], color="C0", label="diagonal")
>>> ax.legend()
)doc")
      .def_property_readonly("rect", [](const mr::Axes2D& a) {
        const mr::Rect r = a.rect();
        return py::make_tuple(r.left, r.bottom, r.width, r.height);
      }, "(left, bottom, width, height) in use, as figure fractions (the automatic placement when none was given).")
      .def_property_readonly("xlim", &mr::Axes2D::xlim, "x limits in use (after equal_aspect widening).")
      .def_property_readonly("ylim", &mr::Axes2D::ylim, "y limits in use (after equal_aspect widening).")
      .def("to_pixel", [](const mr::Axes2D& a, double x, double y) {
        const auto p = a.to_pixel(x, y);
        return py::make_tuple(p.x(), p.y());
      }, py::arg("x"), py::arg("y"), R"doc(Figure pixel (x right, y down) of a data point.

>>> import motionlab.render as mr
>>> ax = mr.Figure(100, 100, layout="none").axes(rect=(0, 0, 1, 1))
>>> ax.to_pixel(0.5, 0.5)
(50.0, 50.0)
)doc")
      .def("line", [](mr::Axes2D& a, py::handle P, py::handle color, double width, const std::string& style, py::handle label) {
        a.line(to_matrix(P, "P", -1, 2), to_color(color, "color"), width, mr::parse_line_style(style, "style"), to_label(label));
      }, py::arg("P"), py::arg("color") = "C0", py::arg("width") = 1.5, py::arg("style") = "solid", py::arg("label") = py::none(),
         R"doc(Polyline through the rows of P (k, 2); width in pixels; style 'solid', 'dashed' or 'dotted'.

>>> import motionlab.render as mr
>>> mr.Figure(64, 64).axes().line([[0, 0], [1, 1]], color="r", style="dashed")
)doc")
      .def("polygon", [](mr::Axes2D& a, py::handle P, py::handle fill, py::handle edge, double width, py::handle label) {
        a.polygon(to_matrix(P, "P", -1, 2), to_opt_color(fill, "fill"), to_opt_color(edge, "edge"), width, to_label(label));
      }, py::arg("P"), py::arg("fill") = py::make_tuple(0.5, 0.5, 0.5, 1.0), py::arg("edge") = py::none(),
         py::arg("width") = 1.0, py::arg("label") = py::none(),
         R"doc(Filled simple polygon (convex or concave) with an optional edge; fill=None draws only the edge.

>>> import motionlab.render as mr
>>> mr.Figure(64, 64).axes().polygon([[0.1, 0.1], [0.9, 0.1], [0.5, 0.9]], fill="C2", edge="k")
)doc")
      .def("circle", [](mr::Axes2D& a, py::handle center, double radius, py::handle fill, py::handle edge, double width, py::handle label) {
        a.circle(to_vector(center, "center", 2), radius, to_opt_color(fill, "fill"), to_opt_color(edge, "edge"), width, to_label(label));
      }, py::arg("center"), py::arg("radius"), py::arg("fill") = py::none(), py::arg("edge") = "k",
         py::arg("width") = 1.0, py::arg("label") = py::none(),
         R"doc(Circle of `radius` data units (an ellipse on screen unless equal_aspect).

>>> import motionlab.render as mr
>>> mr.Figure(64, 64).axes().circle((0.5, 0.5), 0.2, fill=(1, 0, 0, 0.5))
)doc")
      .def("markers", [](mr::Axes2D& a, py::handle P, py::handle color, double size, const std::string& shape, py::handle label) {
        a.markers(to_matrix(P, "P", -1, 2), to_color(color, "color"), size, mr::parse_marker(shape, "shape"), to_label(label));
      }, py::arg("P"), py::arg("color") = "C1", py::arg("size") = 8.0, py::arg("shape") = "o", py::arg("label") = py::none(),
         R"doc(Markers at the rows of P (k, 2); size = diameter in pixels; shapes 'o', 's', '^', 'x', '+', '*'.

>>> import motionlab.render as mr
>>> mr.Figure(64, 64).axes().markers([[0.5, 0.5]], shape="*", size=12)
)doc")
      .def("quiver", [](mr::Axes2D& a, py::handle P, py::handle V, py::handle color, double scale, double width, double head, py::handle label) {
        const Eigen::MatrixXd Pm = to_matrix(P, "P", -1, 2);
        a.quiver(Pm, to_matrix(V, "V", Pm.rows(), 2), to_color(color, "color"), scale, width, head, to_label(label));
      }, py::arg("P"), py::arg("V"), py::arg("color") = "k", py::arg("scale") = 1.0, py::arg("width") = 1.0,
         py::arg("head") = 0.3, py::arg("label") = py::none(),
         R"doc(Arrows from P to P + scale * V (both (k, 2)); head = head length as a fraction of the arrow.

>>> import motionlab.render as mr
>>> mr.Figure(64, 64).axes().quiver([[0.2, 0.2]], [[0.5, 0.3]])
)doc")
      .def("contour", [](mr::Axes2D& a, py::handle xs_, py::handle ys_, py::handle Z_, py::handle levels,
                         py::handle colormap, double width, py::handle vmin, py::handle vmax, py::handle label) {
        const Eigen::VectorXd xs = to_vector(xs_, "xs"), ys = to_vector(ys_, "ys");
        const Eigen::MatrixXd Z = to_matrix(Z_, "Z", ys.size(), xs.size(), false);
        const auto lo = to_opt_scalar(vmin, "vmin"), hi = to_opt_scalar(vmax, "vmax");
        if (py::isinstance<py::int_>(levels) && !py::isinstance<py::bool_>(levels)) {
          a.contour(xs, ys, Z, to_int(levels, "levels"), to_cmap(colormap), width, lo, hi, to_label(label));
        } else {
          const Eigen::VectorXd lv = to_vector(levels, "levels");
          a.contour(xs, ys, Z, std::vector<double>(lv.data(), lv.data() + lv.size()), to_cmap(colormap), width, lo, hi, to_label(label));
        }
      }, py::arg("xs"), py::arg("ys"), py::arg("Z"), py::arg("levels") = 10, py::arg("colormap") = "viridis",
         py::arg("width") = 1.0, py::arg("vmin") = py::none(), py::arg("vmax") = py::none(), py::arg("label") = py::none(),
         R"doc(Contour lines of Z (len(ys), len(xs)); levels = a count (evenly spaced inside [vmin, vmax]) or the values.

Line colours map each level through [vmin, vmax] (default: the finite data range).
NaN samples are skipped.

>>> import numpy as np, motionlab.render as mr
>>> xs = ys = np.linspace(-1, 1, 30)
>>> X, Y = np.meshgrid(xs, ys)
>>> mr.Figure(64, 64).axes(xlim=(-1, 1), ylim=(-1, 1)).contour(xs, ys, X**2 + Y**2, levels=[0.25, 0.5])
)doc")
      .def("heatmap", [](mr::Axes2D& a, py::handle xs_, py::handle ys_, py::handle Z_, py::handle colormap, py::handle vmin, py::handle vmax) {
        const Eigen::VectorXd xs = to_vector(xs_, "xs"), ys = to_vector(ys_, "ys");
        a.heatmap(xs, ys, to_matrix(Z_, "Z", ys.size(), xs.size(), false), to_cmap(colormap),
                  to_opt_scalar(vmin, "vmin"), to_opt_scalar(vmax, "vmax"));
      }, py::arg("xs"), py::arg("ys"), py::arg("Z"), py::arg("colormap") = "viridis", py::arg("vmin") = py::none(),
         py::arg("vmax") = py::none(),
         R"doc(Coloured cells centred at (xs[j], ys[i]) with value Z[i, j]; NaN cells stay empty.

>>> import numpy as np, motionlab.render as mr
>>> mr.Figure(64, 64).axes().heatmap([0.25, 0.75], [0.25, 0.75], np.eye(2), colormap="gray")
)doc")
      .def("text", [](mr::Axes2D& a, double x, double y, const std::string& s, double size, py::handle color, const std::string& anchor) {
        a.text(x, y, s, size, to_color(color, "color"), mr::parse_anchor(anchor, "anchor"));
      }, py::arg("x"), py::arg("y"), py::arg("s"), py::arg("size") = 14.0, py::arg("color") = "k", py::arg("anchor") = "left",
         R"doc(Text at data coordinates, vertically centred on y; anchor 'left', 'center' or 'right'.

>>> import motionlab.render as mr
>>> mr.Figure(64, 64).axes().text(0.5, 0.5, "goal", anchor="center")
)doc")
      .def("colorbar", [](mr::Axes2D& a, py::handle colormap, double vmin, double vmax, const std::string& label) {
        a.colorbar(to_cmap(colormap), vmin, vmax, label);
      }, py::arg("colormap") = "viridis", py::arg("vmin") = 0.0, py::arg("vmax") = 1.0, py::arg("label") = "",
         R"doc(Vertical colour bar with numbered ticks, to the right of the axes.

The constrained layout makes room for it (with layout='none' leave room in rect).

>>> import motionlab.render as mr
>>> mr.Figure(64, 64).axes().colorbar("plasma", 0.0, 5.0, label="U")
)doc")
      .def("legend", [](mr::Axes2D& a, const std::string& loc) { a.legend(mr::parse_legend_loc(loc, "loc")); },
           py::arg("loc") = "best",
           R"doc(Legend of every labelled item; loc 'best' (the default), 'outside', 'upper right', 'upper left', 'lower right' or 'lower left'.

'best' takes the corner whose box hides the least drawn data, as
matplotlib does: the lines, outlines, arrows and markers under it and the
heatmap cells that differ from the map's most common value (its
background), counted as area on a raster of 4-pixel cells. 'outside'
puts the legend right of the axes (and of its colour bar); the
constrained layout makes room for it.

>>> import motionlab.render as mr
>>> ax = mr.Figure(160, 120).axes()
>>> ax.line([[0, 0], [1, 1]], label="path")
>>> ax.legend("lower right")
>>> ax.legend()                      # best: the diagonal leaves the upper left and lower right free
>>> ax.legend("outside")
)doc")
      .def("__repr__", [](const mr::Axes2D& a) {
        std::ostringstream s;
        s << "Axes(xlim=(" << a.xlim().first << ", " << a.xlim().second << "), ylim=(" << a.ylim().first
          << ", " << a.ylim().second << "))";
        return s.str();
      });

  py::class_<mr::Axes3D>(m, "Axes3D", R"doc(3-D axes of a Figure (create with Figure.axes3d).

>>> import numpy as np, motionlab.render as mr
>>> fig = mr.Figure(320, 240)
>>> ax = fig.axes3d(xlim=(-1, 1), ylim=(-1, 1), zlim=(0, 1))
>>> xs = ys = np.linspace(-1, 1, 20)
>>> X, Y = np.meshgrid(xs, ys)
>>> ax.surface(xs, ys, np.exp(-2 * (X**2 + Y**2)))
)doc")
      .def("surface", [](mr::Axes3D& a, py::handle xs_, py::handle ys_, py::handle Z_, py::handle colormap,
                         py::handle vmin, py::handle vmax, bool shading, bool wireframe) {
        const Eigen::VectorXd xs = to_vector(xs_, "xs"), ys = to_vector(ys_, "ys");
        a.surface(xs, ys, to_matrix(Z_, "Z", ys.size(), xs.size(), false), to_cmap(colormap),
                  to_opt_scalar(vmin, "vmin"), to_opt_scalar(vmax, "vmax"), shading, wireframe);
      }, py::arg("xs"), py::arg("ys"), py::arg("Z"), py::arg("colormap") = "viridis", py::arg("vmin") = py::none(),
         py::arg("vmax") = py::none(), py::arg("shading") = true, py::arg("wireframe") = false,
         R"doc(Surface z = Z[i, j] over (xs[j], ys[i]), coloured by height, depth-tested, Lambert shaded.

NaN samples leave holes.

>>> import numpy as np, motionlab.render as mr
>>> ax = mr.Figure(64, 64).axes3d()
>>> ax.surface([0, 1], [0, 1], [[0, 1], [1, 0]], wireframe=True)
)doc")
      .def("line", [](mr::Axes3D& a, py::handle P, py::handle color, double width, py::handle label) {
        a.line(to_matrix(P, "P", -1, 3), to_color(color, "color"), width, to_label(label));
      }, py::arg("P"), py::arg("color") = "r", py::arg("width") = 2.0, py::arg("label") = py::none(),
         R"doc(3-D polyline through the rows of P (k, 3).

>>> import motionlab.render as mr
>>> mr.Figure(64, 64).axes3d().line([[0, 0, 0], [1, 1, 1]])
)doc")
      .def("markers", [](mr::Axes3D& a, py::handle P, py::handle color, double size, const std::string& shape, py::handle label) {
        a.markers(to_matrix(P, "P", -1, 3), to_color(color, "color"), size, mr::parse_marker(shape, "shape"), to_label(label));
      }, py::arg("P"), py::arg("color") = "k", py::arg("size") = 8.0, py::arg("shape") = "o", py::arg("label") = py::none(),
         R"doc(Markers at the rows of P (k, 3).

>>> import motionlab.render as mr
>>> mr.Figure(64, 64).axes3d().markers([[0.5, 0.5, 0.5]], shape="s")
)doc")
      .def("voxels", [](mr::Axes3D& a, py::handle xs_, py::handle ys_, py::handle zs_, py::handle occupied,
                        py::handle color, double alpha) {
        const Eigen::VectorXd xs = to_vector(xs_, "xs"), ys = to_vector(ys_, "ys"), zs = to_vector(zs_, "zs");
        // read as numbers (a cast to uint8 would turn 0.5 into free and NaN into anything)
        auto arr = as_array(occupied, "occupied");
        if (arr.ndim() != 3)
          throw py::value_error("occupied: expected a 3-D boolean array of shape (len(xs), len(ys), len(zs))");
        const size_t nx = size_t(xs.size()), ny = size_t(ys.size()), nz = size_t(zs.size());
        if (size_t(arr.shape(0)) != nx || size_t(arr.shape(1)) != ny || size_t(arr.shape(2)) != nz)
          throw py::value_error("occupied: expected shape (" + std::to_string(nx) + ", " + std::to_string(ny) + ", " +
                                std::to_string(nz) + "), got (" + std::to_string(arr.shape(0)) + ", " +
                                std::to_string(arr.shape(1)) + ", " + std::to_string(arr.shape(2)) + ")");
        // numpy C order (i, j, k) -> x fastest, as the C++ API expects.
        std::vector<std::uint8_t> occ(nx * ny * nz);
        const double* src = arr.data();
        for (size_t i = 0; i < size_t(arr.size()); ++i)
          if (!std::isfinite(src[i])) throw py::value_error("occupied: must contain only finite values");
        for (size_t i = 0; i < nx; ++i)
          for (size_t j = 0; j < ny; ++j)
            for (size_t k = 0; k < nz; ++k) occ[i + nx * (j + ny * k)] = src[(i * ny + j) * nz + k] != 0;
        a.voxels(xs, ys, zs, occ, to_color(color, "color"), alpha);
      }, py::arg("xs"), py::arg("ys"), py::arg("zs"), py::arg("occupied"), py::arg("color") = py::make_tuple(0.8, 0.3, 0.3),
         py::arg("alpha") = 1.0,
         R"doc(Cubes for the occupied cells (bool array (len(xs), len(ys), len(zs)); xs, ys, zs = cell centres).

Only faces between an occupied and a free cell are drawn; alpha < 1 draws
them sorted back to front.

>>> import numpy as np, motionlab.render as mr
>>> c = np.array([0.25, 0.75])
>>> mr.Figure(64, 64).axes3d().voxels(c, c, c, np.eye(2, dtype=bool)[:, :, None].repeat(2, axis=2))
)doc")
      .def("colorbar", [](mr::Axes3D& a, py::handle colormap, double vmin, double vmax, const std::string& label) {
        a.colorbar(to_cmap(colormap), vmin, vmax, label);
      }, py::arg("colormap") = "viridis", py::arg("vmin") = 0.0, py::arg("vmax") = 1.0, py::arg("label") = "",
         R"doc(Vertical colour bar right of the box, with numbered ticks; the box shrinks to make room.

Give the surface's colormap and value range so the bar reads its colours.

>>> import motionlab.render as mr, numpy as np
>>> ax = mr.Figure(320, 240).axes3d(zlim=(0, 2))
>>> g = np.linspace(-1, 1, 9)
>>> ax.surface(g, g, np.add.outer(g ** 2, g ** 2), vmin=0, vmax=2)
>>> ax.colorbar("viridis", 0, 2, label="$U$")
)doc")
      .def("legend", [](mr::Axes3D& a, const std::string& loc) { a.legend(mr::parse_legend_loc(loc, "loc")); },
           py::arg("loc") = "best",
           R"doc(Legend of the labelled lines and markers; loc as for Axes.legend ('best' avoids drawn data, 'outside' goes right of the box).

>>> import motionlab.render as mr
>>> ax = mr.Figure(64, 64).axes3d()
>>> ax.line([[0, 0, 0], [1, 1, 1]], label="path")
>>> ax.legend()
)doc")
      .def("project", [](const mr::Axes3D& a, double x, double y, double z) {
        const auto p = a.project(x, y, z);
        return py::make_tuple(p.x(), p.y(), p.z());
      }, py::arg("x"), py::arg("y"), py::arg("z"), R"doc(Pixel (x, y) and depth (-1 near .. 1 far) of a data point.

>>> import motionlab.render as mr
>>> ax = mr.Figure(100, 100, layout="none").axes3d(elev=90.0, azim=-90.0)
>>> x_px, y_px, depth = ax.project(0.5, 0.5, 0.5)      # seen from above: the box centre
>>> round(x_px)
50
)doc")
      .def("__repr__", [](const mr::Axes3D&) { return std::string("Axes3D()"); });

  py::class_<mr::Figure>(m, "Figure", R"doc(An offscreen figure: record axes and text, then render() to pixels.

Each thread keeps one GL context per backend (shaders, glyph atlas,
framebuffers) and every render borrows the calling thread's, so a new
figure draws about as fast as an old one. Backend: 'osmesa' or 'egl'; None
picks MOTIONLAB_GL_BACKEND if set, else OSMesa when it loads, else EGL.
A figure belongs to one thread at a time.

>>> import motionlab.render as mr
>>> fig = mr.Figure(width=320, height=240)
>>> ax = fig.axes(xlim=(0, 1), ylim=(0, 1), title="hello")
>>> ax.markers([[0.5, 0.5]])
>>> img = fig.render()
>>> img.shape, img.dtype.name
((240, 320, 3), 'uint8')
)doc")
      .def(py::init([](int width, int height, py::handle background, int samples, py::handle backend,
                       const std::string& layout) {
             const std::string b = backend.is_none() ? std::string() : py::str(backend).cast<std::string>();
             const mr::Color bg = to_color(background, "background");
             const mr::Layout lay = mr::parse_layout(layout, "layout");
             auto f = std::make_unique<mr::Figure>(width, height, bg, samples, b);
             f->set_layout(lay);
             return f;
           }),
           py::arg("width") = 1024, py::arg("height") = 768, py::arg("background") = py::make_tuple(1.0, 1.0, 1.0),
           py::arg("samples") = 4, py::arg("backend") = py::none(), py::arg("layout") = "constrained")
      .def_property("layout", [](const mr::Figure& f) {
        return std::string(f.layout() == mr::Layout::constrained ? "constrained" : "none");
      }, [](mr::Figure& f, const std::string& layout) { f.set_layout(mr::parse_layout(layout, "layout")); },
      R"doc(The layout pass: 'constrained' (the default) or 'none'.

'constrained' lays the figure out when it is drawn (or an axes is asked
for its rect): every axes gets a cell, its rect grown to its neighbours
and the figure's edges, and its box is the cell less the room its tick
numbers, labels, title, colour bar and outside legend measure; boxes of a
row share top and bottom, boxes of a column left and right. 'none' uses
the rects as given.

>>> import motionlab.render as mr
>>> mr.Figure(200, 100).layout, mr.Figure(200, 100, layout="none").layout
('constrained', 'none')
>>> fig = mr.Figure(200, 100)
>>> fig.layout = "none"                  # settable until the figure is drawn (and after)
>>> fig.axes(rect=(0, 0, 1, 1)).rect
(0.0, 0.0, 1.0, 1.0)
)doc")
      .def("suptitle", [](mr::Figure& f, const std::string& s) { f.suptitle(s); }, py::arg("s"),
           R"doc(A figure title centred above every axes; the constrained layout keeps a band for it.

>>> import motionlab.render as mr
>>> fig = mr.Figure(400, 200)
>>> fig.suptitle("two panels")
>>> a, b = fig.axes(rect=(0, 0, 0.5, 1), title="left"), fig.axes(rect=(0.5, 0, 0.5, 1), title="right")
>>> a.to_pixel(0, 1)[1] == b.to_pixel(0, 1)[1]      # one row: the boxes share their top
True
)doc")
      .def_property_readonly("backend", &mr::Figure::backend, "The GL backend in use: 'osmesa' or 'egl'.")
      .def_property_readonly("width", &mr::Figure::width, "Width in pixels.")
      .def_property_readonly("height", &mr::Figure::height, "Height in pixels.")
      .def_property_readonly("samples", &mr::Figure::samples, "MSAA samples per pixel actually used.")
      .def("axes", [](mr::Figure& f, py::handle rect, py::handle xlim, py::handle ylim, const std::string& title,
                      const std::string& xlabel, const std::string& ylabel, bool equal_aspect, bool grid) -> mr::Axes2D& {
        mr::Axes2DOptions o;
        if (!rect.is_none()) {
          const auto r = to_rect(rect);
          o.rect = mr::Rect{r[0], r[1], r[2], r[3]};
        }
        o.xmode = to_limits(xlim, "xlim", o.xmin, o.xmax);
        o.ymode = to_limits(ylim, "ylim", o.ymin, o.ymax);
        o.title = title; o.xlabel = xlabel; o.ylabel = ylabel;
        o.equal_aspect = equal_aspect; o.grid = grid;
        return f.axes(o);
      }, py::return_value_policy::reference_internal,
         py::arg("rect") = py::none(), py::arg("xlim") = py::none(),
         py::arg("ylim") = py::none(), py::arg("title") = "", py::arg("xlabel") = "",
         py::arg("ylabel") = "", py::arg("equal_aspect") = false, py::arg("grid") = false,
         R"doc(New 2-D axes; rect = (left, bottom, width, height) as figure fractions (origin bottom left).

With the figure's default layout='constrained', rect is the axes' cell in
a grid (grown to meet its neighbours and the figure's edges) and the box
shrinks inside it to fit the tick numbers, labels, title, colour bar and
an outside legend; without rect the cell is the whole figure. With
layout='none' rect is the box itself.

xlim / ylim: (lo, hi); None (the default): the extent of what is drawn
plus 5 % each side (none past a heatmap's or contour grid's edge);
'angle': exactly -pi..pi with ticks at multiples of pi/2, which
equal_aspect never widens (the box narrows instead).

>>> import motionlab.render as mr
>>> fig = mr.Figure(200, 100, layout="none")
>>> ax = fig.axes(rect=(0.1, 0.1, 0.8, 0.8), xlim=(0, 4), ylim=(0, 1), equal_aspect=True)
>>> ax.xlim
(0.0, 4.0)
>>> ax.rect
(0.1, 0.1, 0.8, 0.8)
>>> auto = mr.Figure(200, 100).axes()
>>> auto.line([[0, 0], [10, 2]])
>>> auto.xlim
(-0.5, 10.5)
>>> mr.Figure(200, 200).axes(xlim="angle", ylim="angle").xlim == (-3.141592653589793, 3.141592653589793)
True
)doc")
      .def("axes3d", [](mr::Figure& f, py::handle rect, py::handle xlim, py::handle ylim, py::handle zlim, double elev,
                        double azim, const std::string& title, const std::string& xlabel, const std::string& ylabel,
                        const std::string& zlabel, bool perspective) -> mr::Axes3D& {
        mr::Axes3DOptions o;
        const auto r = to_rect(rect);
        o.left = r[0]; o.bottom = r[1]; o.width = r[2]; o.height = r[3];
        std::tie(o.xmin, o.xmax) = to_lim(xlim, "xlim");
        std::tie(o.ymin, o.ymax) = to_lim(ylim, "ylim");
        std::tie(o.zmin, o.zmax) = to_lim(zlim, "zlim");
        o.elev = elev; o.azim = azim; o.title = title;
        o.xlabel = xlabel; o.ylabel = ylabel; o.zlabel = zlabel; o.perspective = perspective;
        return f.axes3d(o);
      }, py::return_value_policy::reference_internal,
         py::arg("rect") = py::make_tuple(0.0, 0.0, 1.0, 1.0), py::arg("xlim") = py::make_tuple(0.0, 1.0),
         py::arg("ylim") = py::make_tuple(0.0, 1.0), py::arg("zlim") = py::make_tuple(0.0, 1.0),
         py::arg("elev") = 30.0, py::arg("azim") = -60.0, py::arg("title") = "", py::arg("xlabel") = "x",
         py::arg("ylabel") = "y", py::arg("zlabel") = "z", py::arg("perspective") = false,
         R"doc(New 3-D axes seen from elevation/azimuth in degrees (matplotlib's convention); orthographic unless perspective.

>>> import motionlab.render as mr
>>> ax3 = mr.Figure(200, 200).axes3d(zlim=(-1, 1), elev=20.0, azim=30.0)
)doc")
      .def("text", [](mr::Figure& f, double x, double y, const std::string& s, double size, py::handle color, const std::string& anchor) {
        motionlab::require_finite(x, "x_px");  // the renderer's own check would say "x"
        motionlab::require_finite(y, "y_px");
        f.text(x, y, s, size, to_color(color, "color"), mr::parse_anchor(anchor, "anchor"));
      }, py::arg("x_px"), py::arg("y_px"), py::arg("s"), py::arg("size") = 16.0, py::arg("color") = "k",
         py::arg("anchor") = "left",
         R"doc(Text at figure pixels (origin top left), vertically centred on y_px.

>>> import motionlab.render as mr
>>> mr.Figure(200, 100).text(100, 20, "Figure 6", anchor="center")
)doc")
      .def("render", [](mr::Figure& f, double scale) { return image_to_numpy(render_nogil(f, scale)); },
           py::arg("scale") = 1.0,
           R"doc(Draws everything and returns the pixels, numpy uint8 (height, width, 3), row 0 at the top.

scale > 1 draws at print resolution: scale times the pixels in each
direction, with lines, markers and text scaled alike (the layout stays
that of the figure's size); 0.05 <= scale <= 16.

>>> import motionlab.render as mr
>>> mr.Figure(8, 4, background="k").render()[0, 0].tolist()
[0, 0, 0]
>>> mr.Figure(8, 4).render(scale=3).shape
(12, 24, 3)
)doc")
      .def("save_png", [](mr::Figure& f, const std::string& path, double scale) {
        const mr::Image im = render_nogil(f, scale);
        mr::write_png(im, path);
      }, py::arg("path"), py::arg("scale") = 1.0, R"doc(Renders (at ``scale``, see render) and writes a PNG file.

>>> import motionlab.render as mr, tempfile, os
>>> path = os.path.join(tempfile.mkdtemp(), "f.png")
>>> mr.Figure(16, 16).save_png(path)
>>> open(path, "rb").read(4) == b"\x89PNG"
True
)doc")
      .def("svg", [](mr::Figure& f) {
        return nogil_call([&] { return f.svg(); });
      }, R"doc(The figure as an SVG document (str): the same primitives, colours and text as render(), as vector paths.

One SVG unit is one figure pixel; text is real text in DejaVu Sans with
the raster font's advance, and 3-D meshes are shaded triangles drawn far
to near.

>>> import motionlab.render as mr
>>> fig = mr.Figure(200, 100)
>>> fig.axes(xlim=(0, 1), ylim=(0, 1), title="path").line([[0, 0], [1, 1]], color="C3")
>>> doc = fig.svg()
>>> doc.startswith("<?xml") and ">path</text>" in doc
True
)doc")
      .def("save_svg", [](mr::Figure& f, const std::string& path) {
        nogil_call([&] { f.save_svg(path); return 0; });
      }, py::arg("path"), R"doc(Writes svg() to a file.

>>> import motionlab.render as mr, tempfile, os
>>> path = os.path.join(tempfile.mkdtemp(), "f.svg")
>>> mr.Figure(16, 16).save_svg(path)
>>> open(path).read(5)
'<?xml'
)doc")
      .def("_repr_png_", [](mr::Figure& f) {
        const mr::Image im = render_nogil(f);
        const std::vector<std::uint8_t> bytes = mr::encode_png(im);
        return py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size());
      }, R"doc(PNG bytes of the rendered figure (lets Jupyter show figures inline).

>>> import motionlab.render as mr
>>> mr.Figure(16, 16)._repr_png_()[:4] == b"\x89PNG"
True
)doc")
      .def("__repr__", [](const mr::Figure& f) {
        return "Figure(width=" + std::to_string(f.width()) + ", height=" + std::to_string(f.height()) +
               ", backend='" + f.backend() + "', samples=" + std::to_string(f.samples()) + ")";
      });
}

MOTIONLAB_BIND(90, init_render)
