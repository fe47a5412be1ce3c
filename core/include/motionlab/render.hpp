// Offscreen OpenGL renderer for motionlab's figures.
//
// A Figure records drawing commands (2-D axes, 3-D axes, text) and draws them
// all when render() is called, returning RGB8 pixels with row 0 at the top.
// Rendering runs headless through OSMesa or EGL (surfaceless Mesa); both are
// opened with dlopen at run time, so nothing links against libGL.
//
// Backend selection: the environment variable MOTIONLAB_GL_BACKEND
// ("osmesa" or "egl") forces one; otherwise OSMesa is used when it loads and
// EGL otherwise; a figure's backend is fixed when it is constructed.
//
// GL contexts are not owned by figures: every thread keeps one context per
// backend (with compiled shaders, glyph atlas and framebuffers) from its
// first figure until it exits, and each render borrows the calling thread's.
// So a new figure's first render costs about as much as a repeated one.
// Contexts of threads that end after the process started exiting, or that
// are still running at exit, are deliberately not destroyed.
//
// Thread safety: a Figure and its axes belong to one thread at a time (one
// figure per thread); different figures may render concurrently from
// different threads, and a figure may be rendered on another thread than
// the one that made it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "motionlab/common.hpp"

namespace motionlab {
namespace render {

// ---- colours and colour maps ----------------------------------------------
struct Color {
  double r = 0.0, g = 0.0, b = 0.0, a = 1.0;
};

// Validates every channel is finite and within [0, 1].
Color make_color(double r, double g, double b, double a = 1.0, const std::string& arg = "color");
// Names ('k', 'red', 'orange', ...), 'C0'..'C9' (tab10 cycle), '#rrggbb' or
// '#rrggbbaa'. Unknown text throws std::invalid_argument naming `arg`.
Color parse_color(const std::string& spec, const std::string& arg = "color");
// Every colour name parse_color knows, with its value.
std::vector<std::pair<std::string, Color>> named_colors();

enum class Colormap { viridis, plasma, jet, gray, coolwarm };
Colormap parse_colormap(const std::string& name, const std::string& arg = "colormap");
std::string colormap_name(Colormap cmap);
std::vector<std::string> colormap_names();
// Colour at t in [0, 1] (clamped); NaN maps to transparent.
Color colormap_color(Colormap cmap, double t);

// ---- style enums ------------------------------------------------------------
enum class LineStyle { solid, dashed, dotted };
enum class MarkerShape { circle, square, triangle, cross, plus, star };  // o s ^ x + *
enum class Anchor { left, center, right };
// best: the corner whose legend box covers the least drawn data (the area
// of the lines, markers, outlines and non-background heatmap cells under
// it, counted on a raster of 4-pixel cells; ties in the order upper right,
// upper left, lower left, lower right). outside: right of the axes (and of
// its colour bar), top aligned; the constrained layout makes room for it.
enum class LegendLoc { upper_right, upper_left, lower_right, lower_left, best, outside };
// How an axis gets its limits: given (xmin/xmax as set), data (the extent of
// what is drawn plus 5 % each side; none beyond a heatmap's or contour grid's
// edge; resolved when the figure is laid out) or angle (exactly -pi..pi,
// ticks at multiples of pi/2, never widened by equal_aspect: the box narrows
// instead).
enum class Limits { given, data, angle };
// constrained: the figure is laid out when drawn: every axes gets a cell
// (its rect, grown to meet its neighbours and the figure's edges), and its
// box is that cell less the room its ticks, labels, title, colour bar and
// outside legend measure; boxes of a row share top and bottom, of a column
// left and right. none: rects are used as given (an axes without one fills
// the figure less its own margins).
enum class Layout { constrained, none };

LineStyle parse_line_style(const std::string& s, const std::string& arg = "style");
MarkerShape parse_marker(const std::string& s, const std::string& arg = "shape");
Anchor parse_anchor(const std::string& s, const std::string& arg = "anchor");
LegendLoc parse_legend_loc(const std::string& s, const std::string& arg = "loc");
Layout parse_layout(const std::string& s, const std::string& arg = "layout");

// ---- images and PNG ---------------------------------------------------------
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // RGB8, row-major, row 0 at the top
  const std::uint8_t* at(int row, int col) const {
    return pixels.data() + (static_cast<size_t>(row) * width + col) * 3;
  }
};

void write_png(const Image& image, const std::string& path);
std::vector<std::uint8_t> encode_png(const Image& image);
// Reads any PNG (palette, grey, alpha and 16-bit are converted) as RGB8.
Image read_png(const std::string& path);

// ---- backends ---------------------------------------------------------------
// Backends that can create a GL 3.3 core context here, in preference order.
std::vector<std::string> available_backends();

namespace detail {
struct Scene;
struct Axes2DData;
struct Axes3DData;
struct FigureImpl;
}  // namespace detail

// ---- 2-D axes ---------------------------------------------------------------
// Placement as fractions of the figure (origin at the bottom left, as in
// matplotlib).
struct Rect {
  double left = 0.0, bottom = 0.0, width = 1.0, height = 1.0;
};

struct Axes2DOptions {
  // Unset: the axes fill the figure less margins in pixels sized to the
  // tick numbers, axis labels and title (so text fits at any figure size;
  // a colour bar needs an explicit rect that leaves room on the right).
  std::optional<Rect> rect;
  double xmin = 0.0, xmax = 1.0, ymin = 0.0, ymax = 1.0;
  Limits xmode = Limits::given, ymode = Limits::given;
  std::string title, xlabel, ylabel;
  // Equal pixel size of x and y units: widens the shorter non-angle range
  // (or narrows the box when that range is an angle axis).
  bool equal_aspect = false;
  bool grid = false;
};

class Axes2D {
 public:
  ~Axes2D();
  Axes2D(const Axes2D&) = delete;
  Axes2D& operator=(const Axes2D&) = delete;

  // P is (k, 2) in data coordinates; width in pixels.
  void line(const MatX& P, Color color, double width = 1.5, LineStyle style = LineStyle::solid,
            const std::string& label = "");
  // Simple polygon (convex or concave, either orientation); P (k >= 3, 2).
  void polygon(const MatX& P, std::optional<Color> fill, std::optional<Color> edge,
               double width = 1.0, const std::string& label = "");
  void circle(const Vec2& center, double radius, std::optional<Color> fill,
              std::optional<Color> edge, double width = 1.0, const std::string& label = "");
  // size = marker diameter in pixels.
  void markers(const MatX& P, Color color, double size = 8.0,
               MarkerShape shape = MarkerShape::circle, const std::string& label = "");
  // Arrows from P to P + scale * V; the head is `head` times the arrow length.
  void quiver(const MatX& P, const MatX& V, Color color, double scale = 1.0, double width = 1.0,
              double head = 0.3, const std::string& label = "");
  // Z (len(ys), len(xs)); NaN/inf samples are skipped. Colours map the level
  // through [vmin, vmax], which default to the finite data range.
  void contour(const VecX& xs, const VecX& ys, const MatX& Z, const std::vector<double>& levels,
               Colormap cmap = Colormap::viridis, double width = 1.0,
               std::optional<double> vmin = std::nullopt, std::optional<double> vmax = std::nullopt,
               const std::string& label = "");
  // `count` levels evenly spaced strictly inside [vmin, vmax] (default data range).
  void contour(const VecX& xs, const VecX& ys, const MatX& Z, int count,
               Colormap cmap = Colormap::viridis, double width = 1.0,
               std::optional<double> vmin = std::nullopt, std::optional<double> vmax = std::nullopt,
               const std::string& label = "");
  // Cells centred at (xs[j], ys[i]) coloured by Z(i, j); non-finite cells are left empty.
  void heatmap(const VecX& xs, const VecX& ys, const MatX& Z, Colormap cmap = Colormap::viridis,
               std::optional<double> vmin = std::nullopt, std::optional<double> vmax = std::nullopt);
  // Text at data coordinates, vertically centred on y.
  void text(double x, double y, const std::string& s, double size = 14.0, Color color = {},
            Anchor anchor = Anchor::left);
  // A vertical colour bar to the right of the axes.
  void colorbar(Colormap cmap, double vmin, double vmax, const std::string& label = "");
  void legend(LegendLoc loc = LegendLoc::best);

  // The placement actually used (after the layout pass; the automatic one
  // when none was given). Asking lays the figure out as it stands.
  Rect rect() const;
  // The limits actually used (data extent resolved, after equal_aspect widening).
  std::pair<double, double> xlim() const;
  std::pair<double, double> ylim() const;
  // Pixel position (x right, y down, origin top left of the figure) of a data point.
  Vec2 to_pixel(double x, double y) const;

 private:
  friend class Figure;
  friend struct detail::FigureImpl;
  explicit Axes2D(std::unique_ptr<detail::Axes2DData> d);
  std::unique_ptr<detail::Axes2DData> d_;
};

// ---- 3-D axes ---------------------------------------------------------------
struct Axes3DOptions {
  double left = 0.0, bottom = 0.0, width = 1.0, height = 1.0;
  double xmin = 0.0, xmax = 1.0, ymin = 0.0, ymax = 1.0, zmin = 0.0, zmax = 1.0;
  double elev = 30.0, azim = -60.0;  // degrees, as in matplotlib
  bool perspective = false;          // orthographic by default
  std::string title, xlabel = "x", ylabel = "y", zlabel = "z";
};

class Axes3D {
 public:
  ~Axes3D();
  Axes3D(const Axes3D&) = delete;
  Axes3D& operator=(const Axes3D&) = delete;

  // Z (len(ys), len(xs)), NaN cells skipped; coloured by height.
  void surface(const VecX& xs, const VecX& ys, const MatX& Z, Colormap cmap = Colormap::viridis,
               std::optional<double> vmin = std::nullopt, std::optional<double> vmax = std::nullopt,
               bool shading = true, bool wireframe = false);
  void line(const MatX& P, Color color, double width = 2.0, const std::string& label = "");
  void markers(const MatX& P, Color color, double size = 8.0,
               MarkerShape shape = MarkerShape::circle, const std::string& label = "");
  // occupied[i + nx * (j + ny * k)] for cell centre (xs[i], ys[j], zs[k]).
  // Only faces between an occupied and a free cell are drawn.
  void voxels(const VecX& xs, const VecX& ys, const VecX& zs,
              const std::vector<std::uint8_t>& occupied, Color color, double alpha = 1.0);
  // A vertical colour bar right of the box; the box is refitted into the
  // rest of the rectangle (items already drawn move with it).
  void colorbar(Colormap cmap, double vmin, double vmax, const std::string& label = "");
  void legend(LegendLoc loc = LegendLoc::best);

  // Pixel position and depth (-1 near .. 1 far) of a data point.
  Eigen::Vector3d project(double x, double y, double z) const;

 private:
  friend class Figure;
  friend struct detail::FigureImpl;
  explicit Axes3D(std::unique_ptr<detail::Axes3DData> d);
  std::unique_ptr<detail::Axes3DData> d_;
};

// ---- figure -----------------------------------------------------------------
class Figure {
 public:
  // backend "" = automatic. Throws std::invalid_argument for bad sizes or an
  // unknown backend name and std::runtime_error when no backend works.
  explicit Figure(int width = 1024, int height = 768, Color background = {1.0, 1.0, 1.0, 1.0},
                  int samples = 4, const std::string& backend = "");
  ~Figure();
  Figure(const Figure&) = delete;
  Figure& operator=(const Figure&) = delete;

  const std::string& backend() const;
  int width() const;
  int height() const;
  int samples() const;  // MSAA samples actually used

  // Axes stay owned by the figure; the references live as long as it does.
  Axes2D& axes(const Axes2DOptions& options = {});
  Axes3D& axes3d(const Axes3DOptions& options = {});
  // Text at figure pixels (origin top left), vertically centred on y_px.
  void text(double x_px, double y_px, const std::string& s, double size = 16.0, Color color = {},
            Anchor anchor = Anchor::left);
  // A figure title centred above every axes (the layout keeps a band for it).
  void suptitle(const std::string& s);
  void set_layout(Layout layout);
  Layout layout() const;

  // scale > 1 draws at print resolution: the image is scale times wider and
  // taller, with lines, markers and text scaled alike (the layout is that of
  // the figure's own size). 0.05 <= scale <= 16.
  Image render(double scale = 1.0);
  void save_png(const std::string& path, double scale = 1.0);
  // The same figure as an SVG document (vector paths and text, one user
  // unit per pixel): what render() draws, primitive for primitive.
  std::string svg();
  void save_svg(const std::string& path);

 private:
  std::unique_ptr<detail::FigureImpl> impl_;
};

}  // namespace render
}  // namespace motionlab
