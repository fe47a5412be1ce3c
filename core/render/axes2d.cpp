// 2-D axes: recorded commands, then frame, ticks, labels, colour bar, legend.
#include <algorithm>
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

std::vector<P3> to_pixels(const Axes2DData& d, const MatX& P) {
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

}  // namespace

ClipRect Axes2DData::clip() const {
  return {static_cast<int>(std::lround(x0)), static_cast<int>(std::lround(y0)),
          static_cast<int>(std::lround(w)), static_cast<int>(std::lround(h)), true};
}

void Axes2DData::draw(Scene& sc) const {
  const bool umin = sc.font->uses_freetype();
  const int xt_target = std::clamp(static_cast<int>(w / 95.0), 3, 10);
  const int yt_target = std::clamp(static_cast<int>(h / 70.0), 3, 10);
  double xstep = 1, ystep = 1;
  const std::vector<double> xt = nice_ticks(xmin, xmax, xt_target, &xstep);
  const std::vector<double> yt = nice_ticks(ymin, ymax, yt_target, &ystep);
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

  if (colorbar) {
    const double bx = std::round(x0 + w + 18), bw = 18, by = std::round(y0), bh = std::round(h);
    const int n = 256;
    for (int k = 0; k < n; ++k) {
      const double t0 = double(k) / n, t1 = double(k + 1) / n;
      const Color c = colormap_color(colorbar->cmap, (k + 0.5) / n);
      sc.quad({bx, by + bh * (1 - t1), 0}, {bx + bw, by + bh * (1 - t1), 0},
              {bx + bw, by + bh * (1 - t0), 0}, {bx, by + bh * (1 - t0), 0}, c);
    }
    stroke(sc, {{bx + 0.5, by + 0.5, 0}, {bx + bw - 0.5, by + 0.5, 0}, {bx + bw - 0.5, by + bh - 0.5, 0},
                {bx + 0.5, by + bh - 0.5, 0}, {bx + 0.5, by + 0.5, 0}},
           1.0, kInk);
    double cstep = 1;
    const auto ct = nice_ticks(colorbar->vmin, colorbar->vmax, std::clamp(int(bh / 70), 3, 10), &cstep);
    double max_w = 0;
    for (double v : ct) {
      const double Y = snap(by + bh * (1 - (v - colorbar->vmin) / (colorbar->vmax - colorbar->vmin)));
      max_w = std::max(max_w, side_tick(sc, format_tick(v, cstep, umin), bx + bw, Y, 1));
    }
    if (!colorbar->label.empty())
      draw_text(sc, colorbar->label, bx + bw + kTickLength + 4 + max_w + 10, by + 0.5 * bh,
                kLabelFont, kInk, Anchor::center, VAnchor::top, true);
  }
  if (legend) draw_legend(sc, legend_entries, *legend, x0, y0, w, h);
}

}  // namespace detail

using detail::Axes2DData;
using detail::P3;
using detail::Scene;

Axes2D::Axes2D(std::unique_ptr<Axes2DData> d) : d_(std::move(d)) {}
Axes2D::~Axes2D() = default;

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
  const Axes2DData* d = d_.get();
  d_->items.push_back([d, P, color, width, style](Scene& sc) {
    detail::stroke(sc, detail::to_pixels(*d, P), width, color, style);
  });
  d_->add_entry(detail::LegendEntry::for_line(label, color, width, style));
}

void Axes2D::polygon(const MatX& P, std::optional<Color> fill, std::optional<Color> edge,
                     double width, const std::string& label) {
  detail::require_points(P, 2, 3, "P");
  require_positive(width, "width");
  if (fill) make_color(fill->r, fill->g, fill->b, fill->a, "fill");
  if (edge) make_color(edge->r, edge->g, edge->b, edge->a, "edge");
  const Axes2DData* d = d_.get();
  d_->items.push_back([d, P, fill, edge, width](Scene& sc) {
    std::vector<P3> pts = detail::to_pixels(*d, P);
    if (fill) detail::fill_polygon(sc, pts, *fill);
    if (edge) {
      pts.push_back(pts.front());
      detail::stroke(sc, pts, width, *edge);
    }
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
  d_->add_entry(detail::LegendEntry::for_patch(label, fill, edge, width));
}

void Axes2D::markers(const MatX& P, Color color, double size, MarkerShape shape,
                     const std::string& label) {
  detail::require_points(P, 2, 1, "P");
  require_positive(size, "size");
  make_color(color.r, color.g, color.b, color.a, "color");
  const Axes2DData* d = d_.get();
  d_->items.push_back([d, P, color, size, shape](Scene& sc) {
    for (const P3& p : detail::to_pixels(*d, P)) detail::marker(sc, p, size, shape, color);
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
  struct Level {
    std::vector<ContourLine> lines;
    Color color;
  };
  std::vector<std::vector<ContourLine>> lines = contour_lines(xs, ys, Z, levels);
  std::vector<Level> out;
  for (size_t k = 0; k < levels.size(); ++k)
    out.push_back({std::move(lines[k]), colormap_color(cmap, (levels[k] - *vmin) / (*vmax - *vmin))});
  const Axes2DData* d = d_.get();
  d_->items.push_back([d, out = std::move(out), width](Scene& sc) {
    for (const Level& lv : out)
      for (const ContourLine& line : lv.lines) {
        std::vector<P3> pts(static_cast<size_t>(line.rows()));
        for (Eigen::Index k = 0; k < line.rows(); ++k) pts[static_cast<size_t>(k)] = d->px(line(k, 0), line(k, 1));
        detail::stroke(sc, pts, width, lv.color);
      }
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
}

void Axes2D::colorbar(Colormap cmap, double vmin, double vmax, const std::string& label) {
  require_finite(vmin, "vmin");
  require_finite(vmax, "vmax");
  require(vmax > vmin, "vmax", "must be greater than vmin");
  d_->colorbar = Axes2DData::Colorbar{cmap, vmin, vmax, label};
}

void Axes2D::legend(LegendLoc loc) { d_->legend = loc; }

}  // namespace render
}  // namespace motionlab
