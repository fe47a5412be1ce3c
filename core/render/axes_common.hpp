// Pieces shared by the 2-D and 3-D axes: argument checks, tick placement,
// number formatting, legends and the internal data behind the public axes
// classes.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scene.hpp"

namespace motionlab {
namespace render {
namespace detail {

// Style constants, chosen so a 1024x768 figure reads like a matplotlib one.
constexpr double kTickFont = 15.0;
constexpr double kLabelFont = 16.0;
constexpr double kTitleFont = 18.0;
constexpr double kLegendFont = 14.0;
constexpr double kTickLength = 5.0;
const Color kInk{0.13, 0.13, 0.13, 1.0};
const Color kGridColor{0.86, 0.86, 0.86, 1.0};

// ---- argument checks ---------------------------------------------------------
// Grid coordinates: at least `min_size` finite, strictly increasing values.
void require_grid(const VecX& v, const char* name, Eigen::Index min_size);
// Points as rows of P (k >= min_rows, cols), all finite.
void require_points(const MatX& P, Eigen::Index cols, Eigen::Index min_rows, const char* name);
// Smallest and largest finite entry of Z; {+inf, -inf} when none is finite.
std::pair<double, double> finite_range(const MatX& Z);
// Cell edges around centres: midpoints, extended by half a spacing at the
// ends (a single centre gets a unit cell).
std::vector<double> cell_edges(const VecX& centres);

// ---- ticks and text ----------------------------------------------------------
// Tick values at "nice" steps (1, 2, 2.5, 5 x 10^k) inside [lo, hi], about
// `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target, double* step = nullptr);
// Shortest fixed-point text that distinguishes ticks `step` apart.
std::string format_tick(double v, double step, bool unicode_minus);
// A title centred on x with its baseline at y.
void draw_title(Scene& sc, const std::string& title, double x, double baseline_y);

// ---- legends -----------------------------------------------------------------
struct LegendEntry {
  enum class Kind { line, marker, patch, arrow } kind = Kind::line;
  std::string label;
  Color color, edge;
  bool has_fill = true, has_edge = false;
  double width = 1.5, size = 8.0;
  LineStyle style = LineStyle::solid;
  MarkerShape shape = MarkerShape::circle;

  static LegendEntry for_line(const std::string& label, const Color& color, double width,
                              LineStyle style = LineStyle::solid);
  static LegendEntry for_marker(const std::string& label, const Color& color, double size,
                                MarkerShape shape);
  static LegendEntry for_patch(const std::string& label, const std::optional<Color>& fill,
                               const std::optional<Color>& edge, double width);
  static LegendEntry for_arrow(const std::string& label, const Color& color, double width);
};

// A legend box in pixels (top left origin).
struct Box {
  double x0, y0, x1, y1;
};
// Where the legend of `entries` goes in the corner `loc` (not best) of the
// pixel rectangle.
Box legend_box(Scene& sc, const std::vector<LegendEntry>& entries, LegendLoc loc, double x0,
               double y0, double w, double h);
// Draws the legend box `box`.
void draw_legend(Scene& sc, const std::vector<LegendEntry>& entries, const Box& box);

// What an item put on screen, in figure pixels, for placing a legend where
// it hides the least: points, and for polylines also the segments between.
struct Footprint {
  std::vector<P3> pts;
  bool connected = false;
};
// Points of the footprints inside the box plus segments that cross it
// without a vertex inside.
size_t covered(const std::vector<Footprint>& footprints, const Box& box);

// ---- axes data -----------------------------------------------------------------
// What both kinds of axes hold: drawing commands recorded now and run at
// render time, and the legend.
struct Colorbar {
  Colormap cmap;
  double vmin, vmax;
  std::string label;
};
// Horizontal room a colour bar takes right of its axes: gap, bar, ticks,
// numbers and label (pixels, measured with sc's font).
double colorbar_width(Scene& sc, const Colorbar& cb, double bar_height);
// Draws a vertical colour bar whose left edge is at bx, from by to by + bh.
void draw_colorbar(Scene& sc, const Colorbar& cb, double bx, double by, double bh);

struct AxesCommon {
  std::optional<Colorbar> colorbar;
  std::vector<std::function<void(Scene&)>> items;
  std::vector<LegendEntry> legend_entries;
  std::optional<LegendLoc> legend;
  std::vector<Footprint> footprints;

  void add_footprint(std::vector<P3> pts, bool connected) {
    footprints.push_back({std::move(pts), connected});
  }
  // The legend, if asked for, in the pixel rectangle (best resolved here).
  void draw_legend(Scene& sc, double x0, double y0, double w, double h) const;

  // Entries without a label stay out of the legend.
  void add_entry(const LegendEntry& e) {
    if (!e.label.empty()) legend_entries.push_back(e);
  }
  // Runs every item, each starting from flat colour and `clip`, with depth
  // testing and writing on or off.
  void draw_items(Scene& sc, bool depth, const ClipRect& clip) const;
};

struct Axes2DData : AxesCommon {
  Axes2DOptions opt;
  int fig_w = 1, fig_h = 1;
  double x0 = 0, y0 = 0, w = 0, h = 0;  // pixel rectangle, top left origin
  double xmin = 0, xmax = 1, ymin = 0, ymax = 1;

  // Sets the pixel rectangle and the limits (widened for equal_aspect).
  void place(double left_px, double top_px, double width_px, double height_px);
  // Places the axes from opt.rect, or when unset inside margins that the
  // tick numbers, labels and title need (measured with sc's font).
  void layout(Scene& sc);
  struct Ticks {
    std::vector<double> x, y;
    double xstep = 1, ystep = 1;
  };
  // Tick values for the current rectangle and limits.
  Ticks ticks() const;
  P3 px(double x, double y) const {
    return {x0 + (x - xmin) / (xmax - xmin) * w, y0 + h - (y - ymin) / (ymax - ymin) * h, 0.0};
  }
  ClipRect clip() const;
  void draw(Scene& sc) const;
};

struct Axes3DData : AxesCommon {
  Axes3DOptions opt;
  double x0 = 0, y0 = 0, w = 0, h = 0;
  // Camera: box coordinates -> view coordinates (right, up, towards the eye).
  double right[3], up[3], eye[3];
  double aspect[3] = {1.0, 1.0, 0.75};  // box side lengths (matplotlib's 4:4:3)
  double scale = 1, cx = 0, cy = 0, dist = 3.5;

  int fig_w = 1, fig_h = 1;
  // Pixels kept free right of the box (for a colour bar).
  double reserve_right = 0.0;
  void setup(int fig_w, int fig_h);
  // Data -> box coordinates in [-aspect/2, aspect/2].
  void to_box(double x, double y, double z, double b[3]) const;
  // Box -> pixel x, y and NDC depth (smaller is nearer).
  P3 project_box(const double b[3]) const;
  P3 project(double x, double y, double z) const {
    double b[3];
    to_box(x, y, z, b);
    return project_box(b);
  }
  // A box-space direction in view space (for normals).
  void view_dir(const double n[3], float out[3]) const;
  ClipRect clip() const;
  void draw(Scene& sc) const;
};

}  // namespace detail
}  // namespace render
}  // namespace motionlab
