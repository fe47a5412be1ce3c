// Argument checks, tick placement, tick labels and legends.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "axes_common.hpp"

namespace motionlab {
namespace render {
namespace detail {

void require_grid(const VecX& v, const char* name, Eigen::Index min_size) {
  require(v.size() >= min_size, name,
          "needs at least " + std::to_string(min_size) + " values, got " + std::to_string(v.size()));
  require_finite(v, name);
  for (Eigen::Index i = 1; i < v.size(); ++i) require(v[i] > v[i - 1], name, "must be strictly increasing");
}

void require_points(const MatX& P, Eigen::Index cols, Eigen::Index min_rows, const char* name) {
  require_shape(P, -1, cols, name);
  require(P.rows() >= min_rows, name,
          "needs at least " + std::to_string(min_rows) + (min_rows == 1 ? " point" : " points") +
              ", got " + std::to_string(P.rows()));
  require_finite(P, name);
}

std::pair<double, double> finite_range(const MatX& Z) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (Eigen::Index k = 0; k < Z.size(); ++k)
    if (std::isfinite(Z.data()[k])) {
      lo = std::min(lo, Z.data()[k]);
      hi = std::max(hi, Z.data()[k]);
    }
  return {lo, hi};
}

std::vector<double> cell_edges(const VecX& c) {
  const Eigen::Index n = c.size();
  std::vector<double> e(static_cast<size_t>(n) + 1);
  if (n == 1) {
    e[0] = c[0] - 0.5;
    e[1] = c[0] + 0.5;
    return e;
  }
  for (Eigen::Index i = 1; i < n; ++i) e[static_cast<size_t>(i)] = 0.5 * (c[i - 1] + c[i]);
  e[0] = c[0] - 0.5 * (c[1] - c[0]);
  e[static_cast<size_t>(n)] = c[n - 1] + 0.5 * (c[n - 1] - c[n - 2]);
  return e;
}

std::vector<double> nice_ticks(double lo, double hi, int target, double* step_out) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  target = std::max(2, target);
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw * (1 - 1e-9)) {
      step = m * mag;
      break;
    }
  const double first = std::ceil(lo / step - 1e-9);
  for (double k = first;; k += 1.0) {
    double v = k * step;
    if (v > hi + 1e-9 * step) break;
    if (std::abs(v) < 1e-12 * step) v = 0.0;
    ticks.push_back(v);
    if (ticks.size() > 100) break;
  }
  if (step_out) *step_out = step;
  return ticks;
}

std::string format_tick(double v, double step, bool unicode_minus) {
  char buf[64];
  const double a = std::abs(v);
  if ((a >= 1e6 || (step < 1e-5 && a > 0)) && step > 0) {
    std::snprintf(buf, sizeof buf, "%.3g", v);
  } else {
    int d = 0;
    for (; d < 10; ++d) {
      const double s = step * std::pow(10.0, d);
      if (std::abs(s - std::round(s)) < 1e-6 * std::max(1.0, s)) break;
    }
    std::snprintf(buf, sizeof buf, "%.*f", d, v);
  }
  std::string s = buf;
  // Avoid "-0" / "-0.00".
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  if (unicode_minus && !s.empty() && s[0] == '-') s = "\xE2\x88\x92" + s.substr(1);
  return s;
}

void draw_title(Scene& sc, const std::string& title, double x, double baseline_y, double size) {
  if (!title.empty()) draw_text(sc, title, x, baseline_y, size, kInk, Anchor::center, VAnchor::baseline);
}

double fit_title(Scene& sc, const std::string& title, double room, double base) {
  if (title.empty()) return base;
  const double tw = text_width(sc, title, base);
  if (tw <= room) return base;
  // Glyph advances scale about linearly with the size; one more step for
  // the rounding of hinted sizes.
  double size = std::max(10.0, std::floor(base * room / tw));
  while (size > 10.0 && text_width(sc, title, size) > room) size -= 1.0;
  return size;
}

std::vector<double> angle_ticks(double lo, double hi, int target, double* step_out) {
  const double pi = 3.14159265358979323846;
  // Half-pi steps when they are no more than the ticks asked for.
  double step = 2 * (hi - lo) / pi + 1 > target + 0.5 ? pi : 0.5 * pi;
  std::vector<double> t;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9; k += 1.0) t.push_back(k * step);
  if (step_out) *step_out = step;
  return t;
}

std::string format_angle(double v, bool unicode) {
  const double pi = 3.14159265358979323846;
  const long q = std::lround(v / (0.25 * pi));  // quarters of pi
  if (q == 0) return "0";
  const std::string p = unicode ? "\xCF\x80" : "pi", minus = unicode ? "\xE2\x88\x92" : "-";
  long n = std::labs(q), d = 4;
  while (d > 1 && n % 2 == 0) {
    n /= 2;
    d /= 2;
  }
  std::string s = (q < 0 ? minus : "") + (n == 1 ? "" : std::to_string(n)) + p;
  if (d > 1) s += "/" + std::to_string(d);
  return s;
}

TitleFit fit_title_lines(Scene& sc, const std::string& title, double room, double base) {
  TitleFit t;
  t.size = base;
  if (title.empty()) return t;
  t.lines = {title};
  t.size = fit_title(sc, title, room, base);
  if (t.size >= 0.8 * base) return t;
  size_t best = std::string::npos;
  for (size_t k = title.find(' '); k != std::string::npos; k = title.find(' ', k + 1))
    if (best == std::string::npos || std::abs(double(k) - 0.5 * title.size()) < std::abs(double(best) - 0.5 * title.size()))
      best = k;
  if (best == std::string::npos) return t;
  const std::string a = title.substr(0, best), b = title.substr(best + 1);
  const double size = std::min(fit_title(sc, a, room, base), fit_title(sc, b, room, base));
  if (size > t.size) {
    t.lines = {a, b};
    t.size = size;
  }
  return t;
}

void draw_title_lines(Scene& sc, const TitleFit& t, double x, double baseline_y) {
  const double n = double(t.lines.size());
  for (size_t k = 0; k < t.lines.size(); ++k)
    draw_title(sc, t.lines[k], x, baseline_y - (n - 1 - double(k)) * 1.2 * t.size, t.size);
}

// The fields in declaration order: kind, label, color, edge, has_fill,
// has_edge, width, size, style, shape.
LegendEntry LegendEntry::for_line(const std::string& label, const Color& color, double width,
                                  LineStyle style) {
  return {Kind::line, label, color, {}, true, false, width, 8.0, style};
}

LegendEntry LegendEntry::for_marker(const std::string& label, const Color& color, double size,
                                    MarkerShape shape) {
  return {Kind::marker, label, color, {}, true, false, 1.5, size, LineStyle::solid, shape};
}

LegendEntry LegendEntry::for_patch(const std::string& label, const std::optional<Color>& fill,
                                   const std::optional<Color>& edge, double width) {
  return {Kind::patch, label, fill.value_or(Color{}), edge.value_or(Color{}), fill.has_value(),
          edge.has_value(), width};
}

LegendEntry LegendEntry::for_arrow(const std::string& label, const Color& color, double width) {
  return {Kind::arrow, label, color, {}, true, false, width};
}

void AxesCommon::draw_items(Scene& sc, bool depth, const ClipRect& clip) const {
  sc.role = "data";
  for (const auto& item : items) {
    sc.flat(clip, depth);
    item(sc);
  }
  sc.role = nullptr;
}

namespace {
// Legend metrics in pixels.
constexpr double kLegendSample = 34.0, kLegendPad = 9.0, kLegendGap = 8.0, kLegendInset = 10.0;
double legend_row() { return std::round(kLegendFont * 1.55); }
}  // namespace

Box legend_box(Scene& sc, const std::vector<LegendEntry>& entries, LegendLoc loc, double x0,
               double y0, double w, double h) {
  double tw = 0.0;
  for (const auto& e : entries) tw = std::max(tw, text_width(sc, e.label, kLegendFont));
  const double bw = std::round(kLegendPad + kLegendSample + kLegendGap + tw + kLegendPad);
  const double bh = std::round(kLegendPad * 0.7 * 2 + legend_row() * entries.size());
  if (loc == LegendLoc::outside) return {std::round(x0), std::round(y0), std::round(x0) + bw, std::round(y0) + bh};
  const bool right = loc == LegendLoc::upper_right || loc == LegendLoc::lower_right;
  const bool upper = loc == LegendLoc::upper_right || loc == LegendLoc::upper_left;
  const double bx = std::round(right ? x0 + w - kLegendInset - bw : x0 + kLegendInset);
  const double by = std::round(upper ? y0 + kLegendInset : y0 + h - kLegendInset - bh);
  return {bx, by, bx + bw, by + bh};
}

double outside_legend_width(Scene& sc, const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return 0.0;
  const Box b = legend_box(sc, entries, LegendLoc::outside, 0, 0, 0, 0);
  return kOutsideGap + (b.x1 - b.x0);
}

Coverage::Coverage(double x0, double y0, double w, double h, double cell)
    : x0_(x0), y0_(y0), cell_(cell), nx_(std::max(1, int(std::ceil(w / cell)))),
      ny_(std::max(1, int(std::ceil(h / cell)))), mark_(size_t(nx_) * ny_, 0) {}

void Coverage::point(double x, double y) {
  const double i = std::floor((x - x0_) / cell_), j = std::floor((y - y0_) / cell_);
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return;
  mark_[size_t(j) * nx_ + size_t(i)] = 1;
  fresh_ = false;
}

void Coverage::segment(const P3& a, const P3& b) {
  // Clip to the raster first, so a long segment far outside costs nothing.
  double t0 = 0.0, t1 = 1.0;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - x0_, x0_ + nx_ * cell_ - a.x, a.y - y0_, y0_ + ny_ * cell_ - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return;
    } else {
      const double t = q[k] / p[k];
      if (p[k] < 0.0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
      if (t0 > t1) return;
    }
  }
  const double len = std::hypot(dx, dy) * (t1 - t0);
  const int n = std::max(1, int(std::ceil(len / (0.5 * cell_))));
  for (int k = 0; k <= n; ++k) {
    const double t = t0 + (t1 - t0) * k / n;
    point(a.x + t * dx, a.y + t * dy);
  }
}

void Coverage::rect(double xa, double ya, double xb, double yb) {
  const int i0 = std::max(0, int(std::floor((std::min(xa, xb) - x0_) / cell_)));
  const int i1 = std::min(nx_ - 1, int(std::floor((std::max(xa, xb) - x0_) / cell_)));
  const int j0 = std::max(0, int(std::floor((std::min(ya, yb) - y0_) / cell_)));
  const int j1 = std::min(ny_ - 1, int(std::floor((std::max(ya, yb) - y0_) / cell_)));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) mark_[size_t(j) * nx_ + size_t(i)] = 1;
  fresh_ = false;
}

void Coverage::add(const Footprint& f) {
  for (size_t k = 0; k < f.pts.size(); ++k) {
    if (f.connected && k > 0) segment(f.pts[k - 1], f.pts[k]);
    else point(f.pts[k].x, f.pts[k].y);
  }
}

size_t Coverage::count(const Box& box) {
  if (!fresh_) {
    sat_.assign(size_t(nx_ + 1) * (ny_ + 1), 0);
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i)
        sat_[size_t(j + 1) * (nx_ + 1) + i + 1] = mark_[size_t(j) * nx_ + i] + sat_[size_t(j) * (nx_ + 1) + i + 1] +
                                                  sat_[size_t(j + 1) * (nx_ + 1) + i] - sat_[size_t(j) * (nx_ + 1) + i];
    fresh_ = true;
  }
  auto clampi = [](double v, int hi) { return std::clamp(int(std::lround(v)), 0, hi); };
  const int i0 = clampi((box.x0 - x0_) / cell_, nx_), i1 = clampi((box.x1 - x0_) / cell_, nx_);
  const int j0 = clampi((box.y0 - y0_) / cell_, ny_), j1 = clampi((box.y1 - y0_) / cell_, ny_);
  if (i1 <= i0 || j1 <= j0) return 0;
  auto at = [&](int i, int j) { return sat_[size_t(j) * (nx_ + 1) + i]; };
  return at(i1, j1) - at(i0, j1) - at(i1, j0) + at(i0, j0);
}

namespace {
bool inside(const P3& p, const Box& b) { return p.x >= b.x0 && p.x <= b.x1 && p.y >= b.y0 && p.y <= b.y1; }

// Whether segment a-b meets the box (Liang-Barsky clipping).
bool crosses(const P3& a, const P3& b, const Box& box) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - box.x0, box.x1 - a.x, a.y - box.y0, box.y1 - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;  // parallel to this side and outside it
    } else {
      const double t = q[k] / p[k];
      if (p[k] < 0.0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
      if (t0 > t1) return false;
    }
  }
  return true;
}
}  // namespace

size_t covered(const std::vector<Footprint>& footprints, const Box& box) {
  size_t n = 0;
  for (const Footprint& f : footprints) {
    for (size_t k = 0; k < f.pts.size(); ++k) {
      if (inside(f.pts[k], box)) {
        ++n;
      } else if (f.connected && k > 0 && !inside(f.pts[k - 1], box) && crosses(f.pts[k - 1], f.pts[k], box)) {
        ++n;
      }
    }
  }
  return n;
}

void AxesCommon::draw_legend(Scene& sc, double x0, double y0, double w, double h, Coverage& cov,
                             double x_out) const {
  if (!legend || legend_entries.empty()) return;
  LegendLoc loc = *legend;
  if (loc == LegendLoc::outside) {
    detail::draw_legend(sc, legend_entries, legend_box(sc, legend_entries, loc, x_out + kOutsideGap, y0, 0, 0));
    return;
  }
  if (loc == LegendLoc::best) {
    size_t least = SIZE_MAX;
    for (LegendLoc c : {LegendLoc::upper_right, LegendLoc::upper_left, LegendLoc::lower_left,
                        LegendLoc::lower_right}) {
      const size_t n = cov.count(legend_box(sc, legend_entries, c, x0, y0, w, h));
      if (n < least) {
        least = n;
        loc = c;
      }
    }
  }
  detail::draw_legend(sc, legend_entries, legend_box(sc, legend_entries, loc, x0, y0, w, h));
}

void draw_legend(Scene& sc, const std::vector<LegendEntry>& entries, const Box& box) {
  if (entries.empty()) return;
  const double fs = kLegendFont, row = legend_row(), sample = kLegendSample, pad = kLegendPad,
               gap = kLegendGap;
  const double bx = box.x0, by = box.y0, bw = box.x1 - box.x0, bh = box.y1 - box.y0;
  sc.flat();
  sc.role = "legend";
  sc.quad({bx, by, 0}, {bx + bw, by, 0}, {bx + bw, by + bh, 0}, {bx, by + bh, 0}, {1, 1, 1, 0.88});
  stroke(sc, {{bx + 0.5, by + 0.5, 0}, {bx + bw - 0.5, by + 0.5, 0}, {bx + bw - 0.5, by + bh - 0.5, 0},
              {bx + 0.5, by + bh - 0.5, 0}, {bx + 0.5, by + 0.5, 0}},
         1.0, {0.78, 0.78, 0.78, 1.0});
  double y = by + pad * 0.7 + 0.5 * row;
  for (const auto& e : entries) {
    const double sx0 = bx + pad, sx1 = sx0 + sample, sxm = 0.5 * (sx0 + sx1);
    switch (e.kind) {
      case LegendEntry::Kind::line:
        stroke(sc, {{sx0, y, 0}, {sx1, y, 0}}, e.width, e.color, e.style);
        break;
      case LegendEntry::Kind::marker:
        marker(sc, {sxm, y, 0}, std::min(e.size, row * 0.8), e.shape, e.color);
        break;
      case LegendEntry::Kind::arrow:
        arrow(sc, {sx0, y, 0}, {sx1, y, 0}, e.width, 0.35, e.color);
        break;
      case LegendEntry::Kind::patch: {
        const double ph = std::round(row * 0.55);
        const double px0 = sx0 + 4, px1 = sx1 - 4, py0 = std::round(y - ph / 2), py1 = py0 + ph;
        if (e.has_fill) sc.quad({px0, py0, 0}, {px1, py0, 0}, {px1, py1, 0}, {px0, py1, 0}, e.color);
        if (e.has_edge)
          stroke(sc, {{px0, py0, 0}, {px1, py0, 0}, {px1, py1, 0}, {px0, py1, 0}, {px0, py0, 0}},
                 std::min(e.width, 2.0), e.edge);
        break;
      }
    }
    draw_text(sc, e.label, sx1 + gap, y, fs, kInk, Anchor::left, VAnchor::center);
    y += row;
  }
  sc.role = nullptr;
}

namespace {
constexpr double kBarWidth = 18.0;
std::vector<double> bar_ticks(const Colorbar& cb, double bh, double* step) {
  return nice_ticks(cb.vmin, cb.vmax, std::clamp(int(bh / 70), 3, 10), step);
}
}  // namespace

double colorbar_width(Scene& sc, const Colorbar& cb, double bar_height) {
  const bool umin = sc.font->uses_freetype();
  double step = 1, max_w = 0;
  for (double v : bar_ticks(cb, bar_height, &step))
    max_w = std::max(max_w, text_width(sc, format_tick(v, step, umin), kTickFont));
  const double label = cb.label.empty() ? 0.0 : 10 + 1.25 * kLabelFont;
  return 18 + kBarWidth + kTickLength + 4 + max_w + label + 6;
}

void draw_colorbar(Scene& sc, const Colorbar& cb, double bx, double by, double bh) {
  const bool umin = sc.font->uses_freetype();
  const double bw = kBarWidth;
  const int n = 256;
  for (int k = 0; k < n; ++k) {
    const double t0 = double(k) / n, t1 = double(k + 1) / n;
    const Color c = colormap_color(cb.cmap, (k + 0.5) / n);
    sc.quad({bx, by + bh * (1 - t1), 0}, {bx + bw, by + bh * (1 - t1), 0}, {bx + bw, by + bh * (1 - t0), 0},
            {bx, by + bh * (1 - t0), 0}, c);
  }
  stroke(sc, {{bx + 0.5, by + 0.5, 0}, {bx + bw - 0.5, by + 0.5, 0}, {bx + bw - 0.5, by + bh - 0.5, 0},
              {bx + 0.5, by + bh - 0.5, 0}, {bx + 0.5, by + 0.5, 0}},
         1.0, kInk);
  double step = 1, max_w = 0;
  for (double v : bar_ticks(cb, bh, &step)) {
    const double Y = std::floor(by + bh * (1 - (v - cb.vmin) / (cb.vmax - cb.vmin))) + 0.5;
    const std::string s = format_tick(v, step, umin);
    stroke(sc, {{bx + bw, Y, 0}, {bx + bw + kTickLength, Y, 0}}, 1.0, kInk);
    draw_text(sc, s, bx + bw + kTickLength + 4, Y, kTickFont, kInk, Anchor::left, VAnchor::center);
    max_w = std::max(max_w, text_width(sc, s, kTickFont));
  }
  if (!cb.label.empty())
    draw_text(sc, cb.label, bx + bw + kTickLength + 4 + max_w + 10, by + 0.5 * bh, kLabelFont, kInk,
              Anchor::center, VAnchor::top, true);
}

}  // namespace detail
}  // namespace render
}  // namespace motionlab
