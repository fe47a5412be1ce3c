// 2-D axes: recorded commands, then frame, ticks, labels, colour bar, legend.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>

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

namespace {
constexpr double kPi = 3.14159265358979323846;
// One axis' base limits from its mode (see Limits in render.hpp).
void resolve_axis(Limits mode, double gmin, double gmax, double e0, double e1, double s0, double s1,
                  double& lo, double& hi) {
  if (mode == Limits::given) {
    lo = gmin;
    hi = gmax;
  } else if (mode == Limits::angle) {
    lo = -kPi;
    hi = kPi;
  } else if (!(e1 >= e0)) {  // nothing drawn yet
    lo = 0.0;
    hi = 1.0;
  } else if (e1 == e0) {
    lo = e0 - 0.5;
    hi = e1 + 0.5;
  } else {
    // matplotlib's default margins, but none past a grid's edge (an image
    // or a contour grid fills its axes, as with sticky edges there).
    const double m = 0.05 * (e1 - e0);
    const bool grid = s1 >= s0;
    lo = grid && e0 >= s0 ? e0 : e0 - m;
    hi = grid && e1 <= s1 ? e1 : e1 + m;
  }
}
}  // namespace

void Axes2DData::resolve_limits() {
  resolve_axis(opt.xmode, opt.xmin, opt.xmax, ext.x0, ext.x1, sticky.x0, sticky.x1, bx0, bx1);
  resolve_axis(opt.ymode, opt.ymin, opt.ymax, ext.y0, ext.y1, sticky.y0, sticky.y1, by0, by1);
}

void Axes2DData::place(double left_px, double top_px, double width_px, double height_px) {
  x0 = left_px;
  y0 = top_px;
  w = width_px;
  h = height_px;
  xmin = bx0;
  xmax = bx1;
  ymin = by0;
  ymax = by1;
  if (opt.equal_aspect && w > 0 && h > 0) {
    // Widen whichever range is too short, keeping its centre; an angle
    // range stays -pi..pi and the box narrows instead.
    const double ux = (bx1 - bx0) / w, uy = (by1 - by0) / h;
    if (ux > uy) {
      if (opt.ymode == Limits::angle) {
        const double nh = std::round((by1 - by0) / ux);
        y0 = std::round(y0 + 0.5 * (h - nh));
        h = nh;
      } else {
        const double c = 0.5 * (by0 + by1), half = 0.5 * ux * h;
        ymin = c - half;
        ymax = c + half;
      }
    } else {
      if (opt.xmode == Limits::angle) {
        const double nw = std::round((bx1 - bx0) / uy);
        x0 = std::round(x0 + 0.5 * (w - nw));
        w = nw;
      } else {
        const double c = 0.5 * (bx0 + bx1), half = 0.5 * uy * w;
        xmin = c - half;
        xmax = c + half;
      }
    }
  }
  title_y = y0 - 12;
}

Axes2DData::Ticks Axes2DData::ticks() const {
  Ticks t;
  const int tx = xtarget > 0 ? xtarget : std::clamp(static_cast<int>(w / 95.0), 3, 10);
  const int ty = std::clamp(static_cast<int>(h / 70.0), 3, 10);
  t.x = opt.xmode == Limits::angle ? angle_ticks(xmin, xmax, tx, &t.xstep) : nice_ticks(xmin, xmax, tx, &t.xstep);
  t.y = opt.ymode == Limits::angle ? angle_ticks(ymin, ymax, ty, &t.ystep) : nice_ticks(ymin, ymax, ty, &t.ystep);
  return t;
}

std::string Axes2DData::xtick(double v, double step, bool umin) const {
  return opt.xmode == Limits::angle ? format_angle(v, umin) : format_tick(v, step, umin);
}
std::string Axes2DData::ytick(double v, double step, bool umin) const {
  return opt.ymode == Limits::angle ? format_angle(v, umin) : format_tick(v, step, umin);
}

bool Axes2DData::needed(Scene& sc, std::array<double, 4>& m) {
  // The margins follow the text drawn in draw(): numbers kTickLength + 4
  // beyond the frame, the x label 14 below them, the y label 12 left of
  // them, the title's baseline 12 above the frame; kPad is air to the edge.
  constexpr double kPad = 8.0;
  const bool umin = sc.font->uses_freetype();
  const double cap = sc.font->cap_height(static_cast<int>(kTickFont));
  const double label_cap = sc.font->cap_height(static_cast<int>(kLabelFont));
  const double label_depth = 0.25 * kLabelFont;  // descenders below the baseline
  const double title_cap = sc.font->cap_height(static_cast<int>(kTitleFont));
  // Fewer x ticks while neighbouring numbers would come closer than 8 px.
  Ticks t = ticks();
  for (int guard = 0; guard < 8 && t.x.size() > 2; ++guard) {
    bool crowded = false;
    for (size_t k = 1; k < t.x.size() && !crowded; ++k) {
      const double gap = px(t.x[k], 0).x - px(t.x[k - 1], 0).x;
      const double half = 0.5 * (text_width(sc, xtick(t.x[k], t.xstep, umin), kTickFont) +
                                 text_width(sc, xtick(t.x[k - 1], t.xstep, umin), kTickFont));
      crowded = gap - half < 8.0;
    }
    if (!crowded) break;
    xtarget = std::max(2, static_cast<int>(t.x.size()) - 1);
    const size_t before = t.x.size();
    t = ticks();
    if (t.x.size() >= before && xtarget == 2) break;
  }
  double xw = 0.0, yw = 0.0;
  for (double v : t.x) xw = std::max(xw, text_width(sc, xtick(v, t.xstep, umin), kTickFont));
  for (double v : t.y) yw = std::max(yw, text_width(sc, ytick(v, t.ystep, umin), kTickFont));
  double left = kTickLength + 4 + yw + kPad;
  if (!opt.ylabel.empty()) left += 12 + label_depth + 1.2 * label_cap;
  // Titles and x labels fit the room their cell leaves about the box's centre.
  const double xc = x0 + 0.5 * w, cl = cell_l < 0 ? 0.0 : cell_l, cr = cell_r < 0 ? double(fig_w) : cell_r;
  const double room = 2 * std::min(xc - cl, cr - xc) - 8;
  xlabel_fit = fit_title_lines(sc, opt.xlabel, room, kLabelFont);
  double bottom = kTickLength + 4 + cap + kPad;
  if (!opt.xlabel.empty())
    bottom += 14 + (label_cap + label_depth) * xlabel_fit.size / kLabelFont +
              1.2 * xlabel_fit.size * (xlabel_fit.lines.size() - 1.0);
  title_fit = fit_title_lines(sc, opt.title, room);
  const double tsize = title_fit.size, tcap = title_cap * tsize / kTitleFont;
  const double top = opt.title.empty() ? 0.5 * cap + kPad
                                       : 12 + 1.2 * tcap + 1.2 * tsize * (title_fit.lines.size() - 1.0) + kPad;
  // A number centred on the frame's corner sticks out by half its size; an
  // x label wider than the box by half the excess.
  double xlw = 0.0;
  for (const std::string& line : xlabel_fit.lines) xlw = std::max(xlw, text_width(sc, line, xlabel_fit.size));
  const double side = std::max(0.5 * xw, 0.5 * (xlw - w)) + kPad;
  double right = side;
  if (colorbar || legend_outside()) {
    right = kPad;
    if (colorbar) right += colorbar_width(sc, *colorbar, h);
    if (legend_outside()) right += outside_legend_width(sc, legend_entries);
    right = std::max(right, side);
  }
  const std::array<double, 4> want = {std::max(left, side), right, top, bottom};
  bool grew = false;
  for (int k = 0; k < 4; ++k)
    if (std::ceil(want[k]) > m[k]) {
      m[k] = std::ceil(want[k]);
      grew = true;
    }
  return grew;
}

void Axes2DData::place_in(double l, double t, double r, double b, const std::array<double, 4>& m) {
  // Keep at least a quarter of the cell for the data, whatever the text.
  const double W = r - l, H = b - t;
  const double sx = std::min(1.0, 0.75 * W / std::max(1.0, m[0] + m[1]));
  const double sy = std::min(1.0, 0.75 * H / std::max(1.0, m[2] + m[3]));
  const double ml = std::round(m[0] * sx), mr = std::round(m[1] * sx);
  const double mt = std::round(m[2] * sy), mb = std::round(m[3] * sy);
  place(std::round(l) + ml, std::round(t) + mt, std::round(r) - std::round(l) - ml - mr,
        std::round(b) - std::round(t) - mt - mb);
}

void Axes2DData::layout(Scene& sc) {
  const double W = fig_w, H = fig_h;
  resolve_limits();
  if (opt.rect) {
    const Rect& r = *opt.rect;
    place(std::round(r.left * W), std::round((1.0 - r.bottom - r.height) * H), std::round(r.width * W),
          std::round(r.height * H));
    std::array<double, 4> unused = {0.0, 0.0, 0.0, 0.0};
    needed(sc, unused);  // the title's and x label's fit, the x ticks' thinning
    return;
  }
  // The numbers depend on the rectangle (tick count, equal_aspect limits),
  // so measure, place and measure again until the margins stop growing.
  std::array<double, 4> m = {0.0, 0.0, 0.0, 0.0};
  place(0.1 * W, 0.1 * H, 0.8 * W, 0.8 * H);
  for (int pass = 0; pass < 4 && needed(sc, m); ++pass) place_in(0, 0, W, H, m);
  needed(sc, m);  // the title's fit for the final box
}

void Axes2DData::coverage(Coverage& cov) const {
  for (const auto& [pts, size] : marker_footprints)  // markers hide their square
    for (const P3& q : pts) {
      const P3 c = px(q.x, q.y);
      cov.rect(c.x - 0.5 * size, c.y - 0.5 * size, c.x + 0.5 * size, c.y + 0.5 * size);
    }
  for (const Footprint& f : footprints) {
    Footprint p{{}, f.connected};
    p.pts.reserve(f.pts.size());
    for (const P3& q : f.pts) p.pts.push_back(px(q.x, q.y));
    cov.add(p);
  }
  for (const HeatFootprint& hf : heat) {
    const size_t nx = hf.ex.size() - 1, ny = hf.ey.size() - 1;
    for (size_t i = 0; i < ny; ++i)
      for (size_t j = 0; j < nx; ++j)
        if (hf.data[i * nx + j]) {
          const P3 a = px(hf.ex[j], hf.ey[i]), b = px(hf.ex[j + 1], hf.ey[i + 1]);
          cov.rect(a.x, a.y, b.x - 0.01, b.y + 0.01);
        }
  }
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
    draw_text(sc, xtick(v, xstep, umin), X, B + kTickLength + 4, kTickFont, kInk, Anchor::center, VAnchor::top);
  }
  for (double v : yt) {
    max_ylabel = std::max(max_ylabel, side_tick(sc, ytick(v, ystep, umin), L, snap(px(0, v).y), -1));
  }
  const double cap = sc.font->cap_height(static_cast<int>(kTickFont));
  for (size_t k = 0; k < xlabel_fit.lines.size(); ++k)
    draw_text(sc, xlabel_fit.lines[k], x0 + 0.5 * w, B + kTickLength + 4 + cap + 14 + 1.2 * xlabel_fit.size * k,
              xlabel_fit.size, kInk, Anchor::center, VAnchor::top);
  if (!opt.ylabel.empty())
    draw_text(sc, opt.ylabel, L - kTickLength - 4 - max_ylabel - 12, y0 + 0.5 * h, kLabelFont, kInk,
              Anchor::center, VAnchor::bottom, true);
  draw_title_lines(sc, title_fit, x0 + 0.5 * w, title_y);

  double x_out = x0 + w;
  if (colorbar) {
    draw_colorbar(sc, *colorbar, std::round(x0 + w + 18), std::round(y0), std::round(h));
    x_out += colorbar_width(sc, *colorbar, h);
  }
  if (legend && !legend_entries.empty()) {
    Coverage cov(x0, y0, w, h);
    if (*legend == LegendLoc::best) coverage(cov);
    draw_legend(sc, x0, y0, w, h, cov, x_out);
  }
}

}  // namespace detail

using detail::Axes2DData;
using detail::P3;
using detail::Scene;

Axes2D::Axes2D(std::unique_ptr<Axes2DData> d) : d_(std::move(d)) {}
Axes2D::~Axes2D() = default;

Rect Axes2D::rect() const {
  detail::ensure_layout(d_->fig);
  const double W = d_->fig_w, H = d_->fig_h;
  return {d_->x0 / W, (H - d_->y0 - d_->h) / H, d_->w / W, d_->h / H};
}

std::pair<double, double> Axes2D::xlim() const {
  detail::ensure_layout(d_->fig);
  return {d_->xmin, d_->xmax};
}
std::pair<double, double> Axes2D::ylim() const {
  detail::ensure_layout(d_->fig);
  return {d_->ymin, d_->ymax};
}
Vec2 Axes2D::to_pixel(double x, double y) const {
  detail::ensure_layout(d_->fig);
  const P3 p = d_->px(x, y);
  return {p.x, p.y};
}

namespace {
// Data points as P3 (x, y, 0), growing the extent.
template <class Points>
std::vector<P3> data_points(Axes2DData& d, const Points& P) {
  std::vector<P3> out(static_cast<size_t>(P.rows()));
  for (Eigen::Index k = 0; k < P.rows(); ++k) {
    out[static_cast<size_t>(k)] = {P(k, 0), P(k, 1), 0.0};
    d.ext.add(P(k, 0), P(k, 1));
  }
  return out;
}
std::vector<P3> px_of(const Axes2DData& d, const std::vector<P3>& pts) {
  std::vector<P3> out(pts.size());
  for (size_t k = 0; k < pts.size(); ++k) out[k] = d.px(pts[k].x, pts[k].y);
  return out;
}
}  // namespace

// Items keep data coordinates and go to pixels when drawn: the layout pass
// (and the data limits) are only known once every item is in.
void Axes2D::line(const MatX& P, Color color, double width, LineStyle style,
                  const std::string& label) {
  detail::require_points(P, 2, 2, "P");
  require_positive(width, "width");
  make_color(color.r, color.g, color.b, color.a, "color");
  std::vector<P3> pts = data_points(*d_, P);
  d_->add_footprint(pts, true);
  const Axes2DData* d = d_.get();
  d_->items.push_back([d, pts = std::move(pts), color, width, style](Scene& sc) {
    detail::stroke(sc, px_of(*d, pts), width, color, style);
  });
  d_->add_entry(detail::LegendEntry::for_line(label, color, width, style));
  detail::mark_stale(d_->fig);
}

void Axes2D::polygon(const MatX& P, std::optional<Color> fill, std::optional<Color> edge,
                     double width, const std::string& label) {
  detail::require_points(P, 2, 3, "P");
  require_positive(width, "width");
  if (fill) make_color(fill->r, fill->g, fill->b, fill->a, "fill");
  if (edge) make_color(edge->r, edge->g, edge->b, edge->a, "edge");
  std::vector<P3> pts = data_points(*d_, P), ring = pts;
  ring.push_back(pts.front());
  d_->add_footprint(ring, true);
  const Axes2DData* d = d_.get();
  d_->items.push_back([d, pts = std::move(pts), ring = std::move(ring), fill, edge, width](Scene& sc) {
    if (fill) detail::fill_polygon(sc, px_of(*d, pts), *fill);
    if (edge) detail::stroke(sc, px_of(*d, ring), width, *edge);
  });
  d_->add_entry(detail::LegendEntry::for_patch(label, fill, edge, width));
  detail::mark_stale(d_->fig);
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
  d_->ext.add(center.x() - radius, center.y() - radius);
  d_->ext.add(center.x() + radius, center.y() + radius);
  d_->add_footprint(detail::circle_points({center.x(), center.y(), 0.0}, radius, radius, true), true);
  d_->add_entry(detail::LegendEntry::for_patch(label, fill, edge, width));
  detail::mark_stale(d_->fig);
}

void Axes2D::markers(const MatX& P, Color color, double size, MarkerShape shape,
                     const std::string& label) {
  detail::require_points(P, 2, 1, "P");
  require_positive(size, "size");
  make_color(color.r, color.g, color.b, color.a, "color");
  std::vector<P3> pts = data_points(*d_, P);
  d_->marker_footprints.emplace_back(pts, size);
  const Axes2DData* d = d_.get();
  d_->items.push_back([d, pts = std::move(pts), color, size, shape](Scene& sc) {
    for (const P3& p : pts) detail::marker(sc, d->px(p.x, p.y), size, shape, color);
  });
  d_->add_entry(detail::LegendEntry::for_marker(label, color, size, shape));
  detail::mark_stale(d_->fig);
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
  for (Eigen::Index k = 0; k < P.rows(); ++k) {  // each arrow, tail to tip
    const double tx = P(k, 0) + scale * V(k, 0), ty = P(k, 1) + scale * V(k, 1);
    d_->ext.add(P(k, 0), P(k, 1));
    d_->ext.add(tx, ty);
    d_->add_footprint({{P(k, 0), P(k, 1), 0.0}, {tx, ty, 0.0}}, true);
  }
  d_->add_entry(detail::LegendEntry::for_arrow(label, color, width));
  detail::mark_stale(d_->fig);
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
    std::vector<std::vector<P3>> lines;
    Color color;
  };
  const Axes2DData* d = d_.get();
  const std::vector<std::vector<ContourLine>> lines = contour_lines(xs, ys, Z, levels);
  std::vector<Level> out(levels.size());
  for (size_t k = 0; k < levels.size(); ++k) {
    out[k].color = colormap_color(cmap, (levels[k] - *vmin) / (*vmax - *vmin));
    for (const ContourLine& line : lines[k]) {
      out[k].lines.push_back(data_points(*d_, line));
      d_->add_footprint(out[k].lines.back(), true);
    }
  }
  // The grid is the contour's extent (as in matplotlib): lines reach the frame.
  for (detail::Extent* e : {&d_->ext, &d_->sticky}) {
    e->add(xs[0], ys[0]);
    e->add(xs[xs.size() - 1], ys[ys.size() - 1]);
  }
  d_->items.push_back([d, out = std::move(out), width](Scene& sc) {
    for (const Level& lv : out)
      for (const std::vector<P3>& pts : lv.lines) detail::stroke(sc, px_of(*d, pts), width, lv.color);
  });
  d_->add_entry(detail::LegendEntry::for_line(label, colormap_color(cmap, 0.5), width));
  detail::mark_stale(d_->fig);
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
  for (detail::Extent* e : {&d_->ext, &d_->sticky}) {
    e->add(ex.front(), ey.front());
    e->add(ex.back(), ey.back());
  }
  // For the legend: every finite cell whose colour (8 bits a channel, as
  // drawn) differs from the most common one (free space of a map, the
  // empty part of a C-space, a plateau of a field) is data.
  std::vector<std::uint32_t> key(static_cast<size_t>(Z.size()), 0);
  std::map<std::uint32_t, size_t> freq;
  for (Eigen::Index i = 0; i < Z.rows(); ++i)
    for (Eigen::Index j = 0; j < Z.cols(); ++j) {
      if (!std::isfinite(Z(i, j))) continue;
      const Color c = colormap_color(cmap, (Z(i, j) - lo) / (hi - lo));
      auto q = [](double v) { return std::uint32_t(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
      const std::uint32_t k = (q(c.r) << 24) | (q(c.g) << 16) | (q(c.b) << 8) | q(c.a) | 0u;
      key[static_cast<size_t>(i * Z.cols() + j)] = k + 1;  // 0: not drawn
      ++freq[k + 1];
    }
  std::uint32_t mode = 0;
  size_t best = 0;
  for (const auto& [k, n] : freq)
    if (n > best) {
      best = n;
      mode = k;
    }
  detail::HeatFootprint hf{ex, ey, std::vector<std::uint8_t>(static_cast<size_t>(Z.size()), 0)};
  for (size_t k = 0; k < key.size(); ++k) hf.data[k] = key[k] != 0 && key[k] != mode;
  d_->heat.push_back(std::move(hf));
  detail::mark_stale(d_->fig);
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
  d_->add_footprint({{x, y, 0.0}}, false);
}

void Axes2D::colorbar(Colormap cmap, double vmin, double vmax, const std::string& label) {
  require_finite(vmin, "vmin");
  require_finite(vmax, "vmax");
  require(vmax > vmin, "vmax", "must be greater than vmin");
  d_->colorbar = detail::Colorbar{cmap, vmin, vmax, label};
  detail::mark_stale(d_->fig);
}

void Axes2D::legend(LegendLoc loc) {
  d_->legend = loc;
  detail::mark_stale(d_->fig);
}

}  // namespace render
}  // namespace motionlab
