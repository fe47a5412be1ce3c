// 2-D axes: recorded commands, then frame, ticks, labels, colour bar, legend.
#include <algorithm>
#include <array>
#include <cmath>

#include "axes_common.hpp"
#include "motionlab/contour.hpp"

namespace motionlab {
namespace render {
namespace detail {
namespace {

void require_range(std::optional<double>& vmin, std::optional<double>& vmax, const MatX& Z) {
  if (vmin) require_finite(*vmin, "vmin");
  if (vmax) require_finite(*vmax, "vmax");
  const auto [lo, hi] = finite_range(Z);
  if (!vmin) vmin = std::isfinite(lo) ? lo : 0.0;
  if (!vmax) vmax = std::isfinite(hi) ? hi : 1.0;
  if (*vmax == *vmin) {  // flat data: any non-empty range will do
    *vmin -= 0.5;
    *vmax += 0.5;
  }
  require(*vmax > *vmin, "vmax", "must be greater than vmin");
}

template <class Points>
std::vector<P3> to_pixels(const Axes2DData& d, const Points& P) {
  std::vector<P3> out(static_cast<size_t>(P.rows()));
  for (Eigen::Index k = 0; k < P.rows(); ++k) out[static_cast<size_t>(k)] = d.px(P(k, 0), P(k, 1));
  return out;
}

// A tick on a vertical scale at height Y: the mark runs from X outwards
// (side -1 to the left, +1 to the right) and the number sits beyond it.
// Returns the number's width.
double side_tick(Scene& sc, const std::string& s, double X, double Y, int side) {
  const double X1 = X + side * kTickLength;
  stroke(sc, {{std::min(X, X1), Y, 0}, {std::max(X, X1), Y, 0}}, 1.0, kInk);
  draw_text(sc, s, X1 + side * 4, Y, kTickFont, kInk, side < 0 ? Anchor::right : Anchor::left,
            VAnchor::center);
  return text_width(sc, s, kTickFont);
}

bool uniform(const std::vector<double>& e) {
  const double step = (e.back() - e.front()) / static_cast<double>(e.size() - 1);
  for (size_t k = 1; k < e.size(); ++k)
    if (std::abs((e[k] - e[k - 1]) - step) > 1e-9 * std::max(1.0, std::abs(step))) return false;
  return true;
}

// A heatmap in the vector output: one embedded image when the cells are
// uniform (a C-space map has 10^5 of them), else one rectangle per cell.
void record_heatmap(Scene& sc, const Axes2DData& d, const std::vector<double>& ex, const std::vector<double>& ey,
                    const MatX& Z, Colormap cmap, double lo, double hi) {
  const Eigen::Index ny = Z.rows(), nx = Z.cols();
  if (uniform(ex) && uniform(ey)) {
    VecOp& op = sc.record(VecOp::Kind::image);
    // Rows of Z go up in y; image rows go down the screen.
    const P3 a = d.px(ex.front(), ey.back()), b = d.px(ex.back(), ey.front());
    op.pts = {a, b};
    op.image_w = static_cast<int>(nx);
    op.image_h = static_cast<int>(ny);
    op.rgba.resize(static_cast<size_t>(nx * ny) * 4, 0);
    for (Eigen::Index i = 0; i < ny; ++i)
      for (Eigen::Index j = 0; j < nx; ++j) {
        const double z = Z(i, j);
        if (!std::isfinite(z)) continue;
        const Color c = colormap_color(cmap, (z - lo) / (hi - lo));
        std::uint8_t* px = op.rgba.data() + static_cast<size_t>((ny - 1 - i) * nx + j) * 4;
        px[0] = static_cast<std::uint8_t>(std::lround(std::clamp(c.r, 0.0, 1.0) * 255));
        px[1] = static_cast<std::uint8_t>(std::lround(std::clamp(c.g, 0.0, 1.0) * 255));
        px[2] = static_cast<std::uint8_t>(std::lround(std::clamp(c.b, 0.0, 1.0) * 255));
        px[3] = static_cast<std::uint8_t>(std::lround(std::clamp(c.a, 0.0, 1.0) * 255));
      }
    return;
  }
  for (Eigen::Index i = 0; i < ny; ++i)
    for (Eigen::Index j = 0; j < nx; ++j) {
      const double z = Z(i, j);
      if (!std::isfinite(z)) continue;
      const P3 a = d.px(ex[static_cast<size_t>(j)], ey[static_cast<size_t>(i)]);
      const P3 b = d.px(ex[static_cast<size_t>(j) + 1], ey[static_cast<size_t>(i) + 1]);
      VecOp& op = sc.record(VecOp::Kind::path);
      op.pts = {a, {b.x, a.y, 0}, b, {a.x, b.y, 0}};
      op.closed = true;
      op.fill = colormap_color(cmap, (z - lo) / (hi - lo));
    }
}

}  // namespace

ClipRect Axes2DData::clip() const {
  return {static_cast<int>(std::lround(x0)), static_cast<int>(std::lround(y0)),
          static_cast<int>(std::lround(w)), static_cast<int>(std::lround(h)), true};
}

void Axes2DData::place(double left_px, double top_px, double width_px, double height_px) {
  x0 = left_px;
  y0 = top_px;
  w = width_px;
  h = height_px;
  xmin = opt.xmin;
  xmax = opt.xmax;
  ymin = opt.ymin;
  ymax = opt.ymax;
  if (opt.equal_aspect && w > 0 && h > 0) {
    // Widen whichever range is too short, keeping its centre.
    const double ux = (opt.xmax - opt.xmin) / w, uy = (opt.ymax - opt.ymin) / h;
    if (ux > uy) {
      const double c = 0.5 * (opt.ymin + opt.ymax), half = 0.5 * ux * h;
      ymin = c - half;
      ymax = c + half;
    } else {
      const double c = 0.5 * (opt.xmin + opt.xmax), half = 0.5 * uy * w;
      xmin = c - half;
      xmax = c + half;
    }
  }
}

Axes2DData::Ticks Axes2DData::ticks() const {
  Ticks t;
  t.x = nice_ticks(xmin, xmax, std::clamp(static_cast<int>(w / 95.0), 3, 10), &t.xstep);
  t.y = nice_ticks(ymin, ymax, std::clamp(static_cast<int>(h / 70.0), 3, 10), &t.ystep);
  return t;
}

void Axes2DData::layout(Scene& sc) {
  const double W = fig_w, H = fig_h;
  if (opt.rect) {
    const Rect& r = *opt.rect;
    place(std::round(r.left * W), std::round((1.0 - r.bottom - r.height) * H), std::round(r.width * W),
          std::round(r.height * H));
    return;
  }
  // The margins follow the text drawn in draw(): numbers kTickLength + 4
  // beyond the frame, the x label 14 below them, the y label 12 left of
  // them, the title's baseline 12 above the frame; kPad is air to the edge.
  constexpr double kPad = 8.0;
  const bool umin = sc.font->uses_freetype();
  const double cap = sc.font->cap_height(static_cast<int>(kTickFont));
  const double label_cap = sc.font->cap_height(static_cast<int>(kLabelFont));
  const double label_depth = 0.25 * kLabelFont;  // descenders below the baseline
  const double title_cap = sc.font->cap_height(static_cast<int>(kTitleFont));
  auto needed = [&](std::array<double, 4>& m) {  // left, right, top, bottom
    const Ticks t = ticks();
    double xw = 0.0, yw = 0.0;
    for (double v : t.x) xw = std::max(xw, text_width(sc, format_tick(v, t.xstep, umin), kTickFont));
    for (double v : t.y) yw = std::max(yw, text_width(sc, format_tick(v, t.ystep, umin), kTickFont));
    double left = kTickLength + 4 + yw + kPad;
    if (!opt.ylabel.empty()) left += 12 + label_depth + 1.2 * label_cap;
    double bottom = kTickLength + 4 + cap + kPad;
    if (!opt.xlabel.empty()) bottom += 14 + label_cap + label_depth;
    // A number centred on the frame's corner sticks out by half its size.
    const double top = opt.title.empty() ? 0.5 * cap + kPad : 12 + 1.2 * title_cap + kPad;
    const double side = 0.5 * xw + kPad;
    const std::array<double, 4> want = {std::max(left, side), side, top, bottom};
    bool grew = false;
    for (int k = 0; k < 4; ++k)
      if (std::ceil(want[k]) > m[k]) {
        m[k] = std::ceil(want[k]);
        grew = true;
      }
    return grew;
  };
  // Keep at least a quarter of the figure for the data, whatever the text.
  auto apply = [&](const std::array<double, 4>& m) {
    const double sx = std::min(1.0, 0.75 * W / std::max(1.0, m[0] + m[1]));
    const double sy = std::min(1.0, 0.75 * H / std::max(1.0, m[2] + m[3]));
    const double l = std::round(m[0] * sx), r = std::round(m[1] * sx);
    const double t = std::round(m[2] * sy), b = std::round(m[3] * sy);
    place(l, t, W - l - r, H - t - b);
  };
  // The numbers depend on the rectangle (tick count, equal_aspect limits),
  // so measure, place and measure again until the margins stop growing.
  std::array<double, 4> m = {0.0, 0.0, 0.0, 0.0};
  place(0.1 * W, 0.1 * H, 0.8 * W, 0.8 * H);
  for (int pass = 0; pass < 4 && needed(m); ++pass) apply(m);
}

void Axes2DData::draw(Scene& sc) const {
  const bool umin = sc.font->uses_freetype();
  const Ticks t = ticks();
  const std::vector<double>& xt = t.x;
  const std::vector<double>& yt = t.y;
  const double xstep = t.xstep, ystep = t.ystep;
  // Pixel centres for one-pixel lines, so the frame and ticks stay crisp.
  auto snap = [](double v) { return std::floor(v) + 0.5; };
  const double L = x0 + 0.5, R = x0 + w - 0.5, T = y0 + 0.5, B = y0 + h - 0.5;

  sc.flat(clip());
  if (opt.grid) {
    for (double v : xt) {
      const double X = snap(px(v, 0).x);
      stroke(sc, {{X, y0, 0}, {X, y0 + h, 0}}, 1.0, kGridColor);
    }
    for (double v : yt) {
      const double Y = snap(px(0, v).y);
      stroke(sc, {{x0, Y, 0}, {x0 + w, Y, 0}}, 1.0, kGridColor);
    }
  }
  draw_items(sc, false, clip());
  sc.flat();
  // Frame and ticks.
  stroke(sc, {{L, T, 0}, {R, T, 0}, {R, B, 0}, {L, B, 0}, {L, T, 0}}, 1.0, kInk);
  double max_ylabel = 0.0;
  for (double v : xt) {
    const double X = snap(px(v, 0).x);
    stroke(sc, {{X, B, 0}, {X, B + kTickLength, 0}}, 1.0, kInk);
    draw_text(sc, format_tick(v, xstep, umin), X, B + kTickLength + 4, kTickFont, kInk,
              Anchor::center, VAnchor::top);
  }
  for (double v : yt) {
    max_ylabel = std::max(max_ylabel, side_tick(sc, format_tick(v, ystep, umin), L, snap(px(0, v).y), -1));
  }
  const double cap = sc.font->cap_height(static_cast<int>(kTickFont));
  if (!opt.xlabel.empty())
    draw_text(sc, opt.xlabel, x0 + 0.5 * w, B + kTickLength + 4 + cap + 14, kLabelFont, kInk,
              Anchor::center, VAnchor::top);
  if (!opt.ylabel.empty())
    draw_text(sc, opt.ylabel, L - kTickLength - 4 - max_ylabel - 12, y0 + 0.5 * h, kLabelFont, kInk,
              Anchor::center, VAnchor::bottom, true);
  draw_title(sc, opt.title, x0 + 0.5 * w, y0 - 12);

  if (colorbar) draw_colorbar(sc, *colorbar, std::round(x0 + w + 18), std::round(y0), std::round(h));
  draw_legend(sc, x0, y0, w, h);
}

}  // namespace detail

using detail::Axes2DData;
using detail::P3;
using detail::Scene;

Axes2D::Axes2D(std::unique_ptr<Axes2DData> d) : d_(std::move(d)) {}
Axes2D::~Axes2D() = default;

Rect Axes2D::rect() const {
  const double W = d_->fig_w, H = d_->fig_h;
  return {d_->x0 / W, (H - d_->y0 - d_->h) / H, d_->w / W, d_->h / H};
}

std::pair<double, double> Axes2D::xlim() const { return {d_->xmin, d_->xmax}; }
std::pair<double, double> Axes2D::ylim() const { return {d_->ymin, d_->ymax}; }
Vec2 Axes2D::to_pixel(double x, double y) const {
  const P3 p = d_->px(x, y);
  return {p.x, p.y};
}

void Axes2D::line(const MatX& P, Color color, double width, LineStyle style,
                  const std::string& label) {
  detail::require_points(P, 2, 2, "P");
  require_positive(width, "width");
  make_color(color.r, color.g, color.b, color.a, "color");
  // The limits are fixed, so points go to pixels once, here.
  std::vector<P3> pts = detail::to_pixels(*d_, P);
  d_->add_footprint(pts, true);
  d_->items.push_back([pts = std::move(pts), color, width, style](Scene& sc) {
    detail::stroke(sc, pts, width, color, style);
  });
  d_->add_entry(detail::LegendEntry::for_line(label, color, width, style));
}

void Axes2D::polygon(const MatX& P, std::optional<Color> fill, std::optional<Color> edge,
                     double width, const std::string& label) {
  detail::require_points(P, 2, 3, "P");
  require_positive(width, "width");
  if (fill) make_color(fill->r, fill->g, fill->b, fill->a, "fill");
  if (edge) make_color(edge->r, edge->g, edge->b, edge->a, "edge");
  std::vector<P3> pts = detail::to_pixels(*d_, P), ring = pts;
  ring.push_back(pts.front());
  d_->add_footprint(ring, true);
  d_->items.push_back([pts = std::move(pts), ring = std::move(ring), fill, edge, width](Scene& sc) {
    if (fill) detail::fill_polygon(sc, pts, *fill);
    if (edge) detail::stroke(sc, ring, width, *edge);
  });
  d_->add_entry(detail::LegendEntry::for_patch(label, fill, edge, width));
}

void Axes2D::circle(const Vec2& center, double radius, std::optional<Color> fill,
                    std::optional<Color> edge, double width, const std::string& label) {
  require_finite(center, "center");
  require_positive(radius, "radius");
  require_positive(width, "width");
  if (fill) make_color(fill->r, fill->g, fill->b, fill->a, "fill");
  if (edge) make_color(edge->r, edge->g, edge->b, edge->a, "edge");
  const Axes2DData* d = d_.get();
  d_->items.push_back([d, center, radius, fill, edge, width](Scene& sc) {
    const P3 c = d->px(center.x(), center.y());
    const double rx = radius / (d->xmax - d->xmin) * d->w, ry = radius / (d->ymax - d->ymin) * d->h;
    if (fill) detail::fill_polygon(sc, detail::circle_points(c, rx, ry, false), *fill);
    if (edge) detail::stroke(sc, detail::circle_points(c, rx, ry, true), width, *edge);
  });
  const double rx = radius / (d->xmax - d->xmin) * d->w, ry = radius / (d->ymax - d->ymin) * d->h;
  d_->add_footprint(detail::circle_points(d->px(center.x(), center.y()), rx, ry, true), true);
  d_->add_entry(detail::LegendEntry::for_patch(label, fill, edge, width));
}

void Axes2D::markers(const MatX& P, Color color, double size, MarkerShape shape,
                     const std::string& label) {
  detail::require_points(P, 2, 1, "P");
  require_positive(size, "size");
  make_color(color.r, color.g, color.b, color.a, "color");
  std::vector<P3> pts = detail::to_pixels(*d_, P);
  d_->add_footprint(pts, false);
  d_->items.push_back([pts = std::move(pts), color, size, shape](Scene& sc) {
    for (const P3& p : pts) detail::marker(sc, p, size, shape, color);
  });
  d_->add_entry(detail::LegendEntry::for_marker(label, color, size, shape));
}

void Axes2D::quiver(const MatX& P, const MatX& V, Color color, double scale, double width,
                    double head, const std::string& label) {
  detail::require_points(P, 2, 1, "P");
  require_shape(V, P.rows(), 2, "V");
  require_finite(V, "V");
  require_finite(scale, "scale");
  require_positive(width, "width");
  require_finite(head, "head");
  require(head >= 0.0 && head <= 1.0, "head", "must be a fraction in [0, 1]");
  make_color(color.r, color.g, color.b, color.a, "color");
  const Axes2DData* d = d_.get();
  d_->items.push_back([d, P, V, color, scale, width, head](Scene& sc) {
    for (Eigen::Index k = 0; k < P.rows(); ++k) {
      const P3 a = d->px(P(k, 0), P(k, 1));
      const P3 b = d->px(P(k, 0) + scale * V(k, 0), P(k, 1) + scale * V(k, 1));
      detail::arrow(sc, a, b, width, head, color);
    }
  });
  std::vector<P3> ends = detail::to_pixels(*d, P);  // tails, then tips
  for (Eigen::Index k = 0; k < P.rows(); ++k)
    ends.push_back(d->px(P(k, 0) + scale * V(k, 0), P(k, 1) + scale * V(k, 1)));
  d_->add_footprint(std::move(ends), false);
  d_->add_entry(detail::LegendEntry::for_arrow(label, color, width));
}

void Axes2D::contour(const VecX& xs, const VecX& ys, const MatX& Z, int count, Colormap cmap,
                     double width, std::optional<double> vmin, std::optional<double> vmax,
                     const std::string& label) {
  require(count >= 1, "levels", "the number of levels must be at least 1");
  require(count <= 1000, "levels", "at most 1000 levels");
  detail::require_grid(xs, "xs", 2);
  detail::require_grid(ys, "ys", 2);
  require_shape(Z, ys.size(), xs.size(), "Z");
  std::optional<double> lo = vmin, hi = vmax;
  detail::require_range(lo, hi, Z);
  std::vector<double> levels;
  for (int k = 1; k <= count; ++k) levels.push_back(*lo + (*hi - *lo) * k / (count + 1.0));
  contour(xs, ys, Z, levels, cmap, width, lo, hi, label);
}

void Axes2D::contour(const VecX& xs, const VecX& ys, const MatX& Z,
                     const std::vector<double>& levels, Colormap cmap, double width,
                     std::optional<double> vmin, std::optional<double> vmax,
                     const std::string& label) {
  detail::require_grid(xs, "xs", 2);
  detail::require_grid(ys, "ys", 2);
  require_shape(Z, ys.size(), xs.size(), "Z");
  require(!levels.empty(), "levels", "must not be empty");
  for (double l : levels) require_finite(l, "levels");
  require_positive(width, "width");
  detail::require_range(vmin, vmax, Z);
  // Contours are computed now (the data is fixed), drawn at render time.
  // Lines go to pixels once, here (the limits are fixed).
  struct Level {
    std::vector<std::vector<P3>> lines;
    Color color;
  };
  const Axes2DData* d = d_.get();
  const std::vector<std::vector<ContourLine>> lines = contour_lines(xs, ys, Z, levels);
  std::vector<Level> out(levels.size());
  for (size_t k = 0; k < levels.size(); ++k) {
    out[k].color = colormap_color(cmap, (levels[k] - *vmin) / (*vmax - *vmin));
    for (const ContourLine& line : lines[k]) {
      out[k].lines.push_back(detail::to_pixels(*d, line));
      d_->add_footprint(out[k].lines.back(), true);
    }
  }
  d_->items.push_back([out = std::move(out), width](Scene& sc) {
    for (const Level& lv : out)
      for (const std::vector<P3>& pts : lv.lines) detail::stroke(sc, pts, width, lv.color);
  });
  d_->add_entry(detail::LegendEntry::for_line(label, colormap_color(cmap, 0.5), width));
}

void Axes2D::heatmap(const VecX& xs, const VecX& ys, const MatX& Z, Colormap cmap,
                     std::optional<double> vmin, std::optional<double> vmax) {
  detail::require_grid(xs, "xs", 1);
  detail::require_grid(ys, "ys", 1);
  require_shape(Z, ys.size(), xs.size(), "Z");
  detail::require_range(vmin, vmax, Z);
  const std::vector<double> ex = detail::cell_edges(xs), ey = detail::cell_edges(ys);
  const Axes2DData* d = d_.get();
  const double lo = *vmin, hi = *vmax;
  d_->items.push_back([d, ex, ey, Z, cmap, lo, hi](Scene& sc) {
    if (sc.recording()) detail::record_heatmap(sc, *d, ex, ey, Z, cmap, lo, hi);
    detail::NoRecord inner(sc);
    for (Eigen::Index i = 0; i < Z.rows(); ++i)
      for (Eigen::Index j = 0; j < Z.cols(); ++j) {
        const double z = Z(i, j);
        if (!std::isfinite(z)) continue;
        const Color c = colormap_color(cmap, (z - lo) / (hi - lo));
        const P3 a = d->px(ex[static_cast<size_t>(j)], ey[static_cast<size_t>(i)]);
        const P3 b = d->px(ex[static_cast<size_t>(j) + 1], ey[static_cast<size_t>(i) + 1]);
        sc.quad(a, {b.x, a.y, 0}, b, {a.x, b.y, 0}, c);
      }
  });
}

void Axes2D::text(double x, double y, const std::string& s, double size, Color color, Anchor anchor) {
  require_finite(x, "x");
  require_finite(y, "y");
  require_positive(size, "size");
  require(size <= 256, "size", "must be at most 256 pixels");
  make_color(color.r, color.g, color.b, color.a, "color");
  const Axes2DData* d = d_.get();
  d_->items.push_back([d, x, y, s, size, color, anchor](Scene& sc) {
    sc.clip = {};
    const P3 p = d->px(x, y);
    detail::draw_text(sc, s, p.x, p.y, size, color, anchor, detail::VAnchor::center);
  });
  d_->add_footprint({d->px(x, y)}, false);
}

void Axes2D::colorbar(Colormap cmap, double vmin, double vmax, const std::string& label) {
  require_finite(vmin, "vmin");
  require_finite(vmax, "vmax");
  require(vmax > vmin, "vmax", "must be greater than vmin");
  d_->colorbar = detail::Colorbar{cmap, vmin, vmax, label};
}

void Axes2D::legend(LegendLoc loc) { d_->legend = loc; }

}  // namespace render
}  // namespace motionlab
