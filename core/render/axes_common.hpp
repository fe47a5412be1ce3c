// Pieces shared by the 2-D and 3-D axes: argument checks, tick placement,
// number formatting, legends and the internal data behind the public axes
// classes.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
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
constexpr double kSuptitleFont = 21.0;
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
void draw_title(Scene& sc, const std::string& title, double x, double baseline_y, double size = kTitleFont);
// The title size that fits `room` pixels (kTitleFont, or smaller down to 10).
double fit_title(Scene& sc, const std::string& title, double room, double base = kTitleFont);
// A title laid out into `room` pixels: one line at the full size when it
// fits, else two lines split at the space nearest the middle, else smaller.
struct TitleFit {
  std::vector<std::string> lines;
  double size = kTitleFont;
};
TitleFit fit_title_lines(Scene& sc, const std::string& title, double room, double base = kTitleFont);
// Draws the lines with the last baseline at y.
void draw_title_lines(Scene& sc, const TitleFit& t, double x, double baseline_y);
// Ticks of an angle axis (-pi..pi): multiples of pi/2, or of pi when fewer fit.
std::vector<double> angle_ticks(double lo, double hi, int target, double* step);
// "−π/2", "π", "0" for a multiple of pi/4 (plain "pi" without FreeType).
std::string format_angle(double v, bool unicode);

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
// pixel rectangle; outside puts its top left at (x0, y0).
Box legend_box(Scene& sc, const std::vector<LegendEntry>& entries, LegendLoc loc, double x0,
               double y0, double w, double h);
// Pixels the gap and the box of an outside legend take right of the axes.
double outside_legend_width(Scene& sc, const std::vector<LegendEntry>& entries);
constexpr double kOutsideGap = 12.0;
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

// Where data is drawn over a pixel rectangle, on a raster of `cell`-pixel
// cells, with a summed-area table so any box is counted in O(1): the area
// (in cells) of data a legend box would hide.
class Coverage {
 public:
  Coverage(double x0, double y0, double w, double h, double cell = 4.0);
  void point(double x, double y);
  void segment(const P3& a, const P3& b);
  void rect(double xa, double ya, double xb, double yb);  // filled
  void add(const Footprint& f);
  // Cells marked inside the box (after the last mark).
  size_t count(const Box& box);

 private:
  double x0_, y0_, cell_;
  int nx_, ny_;
  std::vector<std::uint8_t> mark_;
  std::vector<std::uint32_t> sat_;
  bool fresh_ = false;
};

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
  // The legend, if asked for, in the pixel rectangle (best resolved here
  // against `cov`, the data drawn there; outside: right of x_out).
  void draw_legend(Scene& sc, double x0, double y0, double w, double h, Coverage& cov,
                   double x_out) const;
  bool legend_outside() const { return legend && *legend == LegendLoc::outside && !legend_entries.empty(); }

  // Entries without a label stay out of the legend.
  void add_entry(const LegendEntry& e) {
    if (!e.label.empty()) legend_entries.push_back(e);
  }
  // Runs every item, each starting from flat colour and `clip`, with depth
  // testing and writing on or off.
  void draw_items(Scene& sc, bool depth, const ClipRect& clip) const;
};

// The figure that owns some axes: asking an axes for its placement lays
// the figure out first; adding data marks the layout stale (figure.cpp).
void ensure_layout(FigureImpl* fig);
void mark_stale(FigureImpl* fig);

// Bounding box of data coordinates.
struct Extent {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  void add(double x, double y) {
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  bool empty() const { return !(x1 >= x0); }
};

// A heatmap as the legend placement sees it: cells that differ from the
// map's most common value (its background) count as data.
struct HeatFootprint {
  std::vector<double> ex, ey;       // cell edges
  std::vector<std::uint8_t> data;   // (ny, nx) row-major
};

struct Axes2DData : AxesCommon {
  Axes2DOptions opt;
  FigureImpl* fig = nullptr;
  int fig_w = 1, fig_h = 1;
  double x0 = 0, y0 = 0, w = 0, h = 0;  // pixel rectangle, top left origin
  double xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  // Limits before equal_aspect: given, or resolved from the data extent.
  double bx0 = 0, bx1 = 1, by0 = 0, by1 = 1;
  Extent ext;     // everything drawn
  Extent sticky;  // heatmap and contour grids: no margin past their edges
  std::vector<HeatFootprint> heat;
  std::vector<std::pair<std::vector<P3>, double>> marker_footprints;  // data points, size in px
  double title_y = 0;  // title baseline (a row of the constrained layout shares it)
  TitleFit title_fit;              // lines and size of the title in its room
  TitleFit xlabel_fit;             // the same for the x label
  double cell_l = -1, cell_r = -1; // the layout cell's sides (-1: the figure's)
  int xtarget = 0;     // tick count asked for on x (0: from the width)

  // Resolves the base limits from opt and the extent.
  void resolve_limits();
  // Sets the pixel rectangle and the limits (widened for equal_aspect, or
  // the box narrowed, centred, when the range to widen is an angle axis).
  void place(double left_px, double top_px, double width_px, double height_px);
  // Margins (left, right, top, bottom) the text around the current box
  // needs, grown into m; true when any grew.
  bool needed(Scene& sc, std::array<double, 4>& m);
  // Places the axes inside the pixel cell less the margins m (each scaled
  // down so at least a quarter of the cell stays for the data).
  void place_in(double l, double t, double r, double b, const std::array<double, 4>& m);
  // Places the axes from opt.rect, or when unset inside margins that the
  // tick numbers, labels and title need (measured with sc's font).
  void layout(Scene& sc);
  struct Ticks {
    std::vector<double> x, y;
    double xstep = 1, ystep = 1;
  };
  // Tick values for the current rectangle and limits.
  Ticks ticks() const;
  std::string xtick(double v, double step, bool umin) const;
  std::string ytick(double v, double step, bool umin) const;
  // Data footprints in pixels (for the legend).
  void coverage(Coverage& cov) const;
  P3 px(double x, double y) const {
    return {x0 + (x - xmin) / (xmax - xmin) * w, y0 + h - (y - ymin) / (ymax - ymin) * h, 0.0};
  }
  ClipRect clip() const;
  void draw(Scene& sc) const;
};

struct Axes3DData : AxesCommon {
  Axes3DOptions opt;
  FigureImpl* fig = nullptr;
  // Screen map at which the footprints were taken (they follow a refit).
  double fp_scale = 1, fp_cx = 0, fp_cy = 0;
  // Fits the box into the rectangle opt gives (keeping room for a colour
  // bar and an outside legend) and moves the footprints with it.
  void refit(Scene& measure);
  double title_size = kTitleFont;
  double x0 = 0, y0 = 0, w = 0, h = 0;
  // Camera: box coordinates -> view coordinates (right, up, towards the eye).
  double right[3], up[3], eye[3];
  double aspect[3] = {1.0, 1.0, 0.75};  // box side lengths (matplotlib's 4:4:3)
  double scale = 1, cx = 0, cy = 0, dist = 3.5;

  int fig_w = 1, fig_h = 1;
  // Pixels kept free right of the box (for a colour bar, an outside legend).
  double reserve_right = 0.0;
  // The constrained layout's cell (pixels, top left origin), used instead
  // of opt's rectangle when set.
  bool use_cell = false;
  double cell_l = 0, cell_t = 0, cell_w = 0, cell_h = 0;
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
  // frame_only: box, ticks and labels, without the items and the legend
  // (what refit measures).
  void draw(Scene& sc, bool frame_only = false) const;
};

}  // namespace detail
}  // namespace render
}  // namespace motionlab
