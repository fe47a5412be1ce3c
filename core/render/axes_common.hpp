// Pieces shared by the 2-D and 3-D axes: tick placement, number formatting,
// legends and the internal data behind the public axes classes.
#pragma once

#include <functional>
#include <optional>
#include <string>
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

// Tick values at "nice" steps (1, 2, 2.5, 5 x 10^k) inside [lo, hi], about
// `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target, double* step = nullptr);
// Shortest fixed-point text that distinguishes ticks `step` apart.
std::string format_tick(double v, double step, bool unicode_minus);

struct LegendEntry {
  enum class Kind { line, marker, patch, arrow } kind = Kind::line;
  std::string label;
  Color color, edge;
  bool has_fill = true, has_edge = false;
  double width = 1.5, size = 8.0;
  LineStyle style = LineStyle::solid;
  MarkerShape shape = MarkerShape::circle;
};

// Draws a legend box in the corner `loc` of the pixel rectangle.
void draw_legend(Scene& sc, const std::vector<LegendEntry>& entries, LegendLoc loc, double x0,
                 double y0, double w, double h);

struct Axes2DData {
  Axes2DOptions opt;
  double x0 = 0, y0 = 0, w = 0, h = 0;  // pixel rectangle, top left origin
  double xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  std::vector<std::function<void(Scene&)>> items;
  std::vector<LegendEntry> legend_entries;
  std::optional<LegendLoc> legend;
  struct Colorbar {
    Colormap cmap;
    double vmin, vmax;
    std::string label;
  };
  std::optional<Colorbar> colorbar;

  P3 px(double x, double y) const {
    return {x0 + (x - xmin) / (xmax - xmin) * w, y0 + h - (y - ymin) / (ymax - ymin) * h, 0.0};
  }
  ClipRect clip() const;
  void draw(Scene& sc) const;
};

struct Axes3DData {
  Axes3DOptions opt;
  double x0 = 0, y0 = 0, w = 0, h = 0;
  // Camera: box coordinates -> view coordinates (right, up, towards the eye).
  double right[3], up[3], eye[3];
  double aspect[3] = {1.0, 1.0, 0.75};  // box side lengths (matplotlib's 4:4:3)
  double scale = 1, cx = 0, cy = 0, dist = 3.5;
  std::vector<std::function<void(Scene&)>> items;
  std::vector<LegendEntry> legend_entries;
  std::optional<LegendLoc> legend;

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
