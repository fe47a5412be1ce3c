// Figure: the recorded axes and text. GL contexts and fonts are not owned
// here: each render borrows the calling thread's (see gl_renderer.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "axes_common.hpp"
#include "gl_renderer.hpp"

namespace motionlab {
namespace render {
namespace detail {

struct FigureImpl {
  int width = 0, height = 0, samples = 1;
  Color background;
  std::string backend;    // resolved name: "osmesa" or "egl"
  std::string font_spec;  // MOTIONLAB_FONT at construction
  Scene scene;
  // Axes in creation order (exactly one pointer set per entry).
  struct Slot {
    std::unique_ptr<Axes2D> a2;
    std::unique_ptr<Axes3D> a3;
  };
  std::vector<Slot> axes;
  struct Text {
    double x, y, size;
    std::string s;
    Color color;
    Anchor anchor;
  };
  std::vector<Text> texts;
  std::string suptitle;
  Layout layout = Layout::constrained;
  bool stale = true;

  void build(Scene& sc, Font& font, std::vector<VecOp>* ops);
  // Places every axes (see Layout in render.hpp); runs when stale.
  void run_layout();
  double suptitle_band(Scene& measure) const;
};

void ensure_layout(FigureImpl* fig) {
  if (fig && fig->stale) fig->run_layout();
}
void mark_stale(FigureImpl* fig) {
  if (fig) fig->stale = true;
}

double FigureImpl::suptitle_band(Scene& measure) const {
  if (suptitle.empty()) return 0.0;
  return std::ceil(10 + 1.3 * measure.font->cap_height(static_cast<int>(kSuptitleFont)) + 4);
}

void FigureImpl::run_layout() {
  stale = false;
  Scene measure;
  measure.font = &thread_font(font_spec);
  const double W = width, H = height;
  const size_t n = axes.size();
  if (layout == Layout::none) {
    for (auto& slot : axes) {
      if (slot.a2) {
        slot.a2->d_->cell_l = slot.a2->d_->cell_r = -1;
        slot.a2->d_->xtarget = 0;
        slot.a2->d_->layout(measure);
      }
      if (slot.a3) {
        slot.a3->d_->use_cell = false;
        slot.a3->d_->refit(measure);
      }
    }
    return;
  }
  // The rectangles asked for, in pixels (top left origin): an axes without
  // one asks for the whole figure.
  struct Cell {
    double l, t, r, b;
  };
  std::vector<Cell> req(n), cell(n);
  for (size_t i = 0; i < n; ++i) {
    double left = 0, bottom = 0, w = 1, h = 1;
    if (axes[i].a2 && axes[i].a2->d_->opt.rect) {
      const Rect& r = *axes[i].a2->d_->opt.rect;
      left = r.left, bottom = r.bottom, w = r.width, h = r.height;
    } else if (axes[i].a3) {
      const Axes3DOptions& o = axes[i].a3->d_->opt;
      left = o.left, bottom = o.bottom, w = o.width, h = o.height;
    }
    req[i] = {left * W, (1 - bottom - h) * H, (left + w) * W, (1 - bottom) * H};
  }
  // Cells: each rectangle grows to the figure's edges (below the figure
  // title's band) and to the midpoints of the gaps to its neighbours, so a
  // grid of rects becomes a grid of cells with no blank bands. An axes
  // inside another one (an inset) keeps its own rectangle.
  const double top0 = suptitle_band(measure);
  std::vector<bool> inset(n, false);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const Cell &a = req[i], &b = req[j];
      const bool within = a.l >= b.l - 1 && a.r <= b.r + 1 && a.t >= b.t - 1 && a.b <= b.b + 1;
      const bool smaller = (a.r - a.l) * (a.b - a.t) < 0.9 * (b.r - b.l) * (b.b - b.t);
      if (within && smaller) inset[i] = true;
    }
  for (size_t i = 0; i < n; ++i) cell[i] = inset[i] ? req[i] : Cell{0, top0, W, H};
  const double tolx = 0.02 * W, toly = 0.02 * H;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      if (i == j || inset[i] || inset[j]) continue;
      const Cell &a = req[i], &b = req[j];
      const double vov = std::min(a.b, b.b) - std::max(a.t, b.t), hov = std::min(a.r, b.r) - std::max(a.l, b.l);
      if (vov > 0.2 * std::min(a.b - a.t, b.b - b.t) && a.r <= b.l + tolx && a.l < b.l) {
        const double mid = std::round(0.5 * (a.r + b.l));
        cell[i].r = std::min(cell[i].r, mid);
        cell[j].l = std::max(cell[j].l, mid);
      }
      if (hov > 0.2 * std::min(a.r - a.l, b.r - b.l) && a.b <= b.t + toly && a.t < b.t) {
        const double mid = std::round(0.5 * (a.b + b.t));
        cell[i].b = std::min(cell[i].b, mid);
        cell[j].t = std::max(cell[j].t, mid);
      }
    }
  // 3-D axes fit their box into the cell themselves.
  for (size_t i = 0; i < n; ++i)
    if (axes[i].a3) {
      Axes3DData& d = *axes[i].a3->d_;
      d.use_cell = true;
      d.cell_l = cell[i].l, d.cell_t = cell[i].t, d.cell_w = cell[i].r - cell[i].l, d.cell_h = cell[i].b - cell[i].t;
      d.refit(measure);
    }
  // 2-D axes: the box is the cell less the margins its text measures; the
  // text depends on the box (tick count, equal_aspect limits), so measure
  // and place until the margins stop growing. Rows share top and bottom
  // margins, columns left and right, so boxes and titles line up.
  auto same = [](double p, double q) { return std::abs(p - q) < 1.5; };
  std::vector<std::array<double, 4>> m(n, {0.0, 0.0, 0.0, 0.0});
  for (size_t i = 0; i < n; ++i)
    if (axes[i].a2) {
      Axes2DData& d = *axes[i].a2->d_;
      d.resolve_limits();
      d.xtarget = 0;
      const Cell& c = cell[i];
      d.cell_l = c.l;
      d.cell_r = c.r;
      const double cw = c.r - c.l, ch = c.b - c.t;
      d.place(c.l + 0.1 * cw, c.t + 0.1 * ch, 0.8 * cw, 0.8 * ch);
    }
  for (int pass = 0; pass < 5; ++pass) {
    bool grew = false;
    for (size_t i = 0; i < n; ++i)
      if (axes[i].a2) grew = axes[i].a2->d_->needed(measure, m[i]) || grew;
    if (!grew && pass > 0) break;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j) {
        if (i == j || !axes[i].a2 || !axes[j].a2) continue;
        if (same(cell[i].t, cell[j].t) && same(cell[i].b, cell[j].b))
          for (int k : {2, 3}) m[i][k] = m[j][k] = std::max(m[i][k], m[j][k]);
        if (same(cell[i].l, cell[j].l) && same(cell[i].r, cell[j].r))
          for (int k : {0, 1}) m[i][k] = m[j][k] = std::max(m[i][k], m[j][k]);
      }
    for (size_t i = 0; i < n; ++i)
      if (axes[i].a2) axes[i].a2->d_->place_in(cell[i].l, cell[i].t, cell[i].r, cell[i].b, m[i]);
  }
  for (size_t i = 0; i < n; ++i)  // the titles' fit for the final boxes
    if (axes[i].a2) axes[i].a2->d_->needed(measure, m[i]);
  // Titles of a row share one baseline (a box narrowed by equal_aspect
  // would otherwise lower its title).
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      if (i == j || !axes[i].a2 || !axes[j].a2) continue;
      if (same(cell[i].t, cell[j].t) && same(cell[i].b, cell[j].b)) {
        const double y = std::min(axes[i].a2->d_->title_y, axes[j].a2->d_->title_y);
        axes[i].a2->d_->title_y = axes[j].a2->d_->title_y = y;
      }
    }
}

}  // namespace detail

namespace {
void check_rect(double left, double bottom, double width, double height) {
  require_finite(left, "rect");
  require_finite(bottom, "rect");
  require_positive(width, "rect");
  require_positive(height, "rect");
}
void check_lim(double lo, double hi, const char* name) {
  require_finite(lo, name);
  require_finite(hi, name);
  require(hi > lo, name, "lower limit must be below the upper limit");
}
}  // namespace

Figure::Figure(int width, int height, Color background, int samples, const std::string& backend)
    : impl_(std::make_unique<detail::FigureImpl>()) {
  require(width >= 1 && width <= 16384, "width", "must be between 1 and 16384 pixels");
  require(height >= 1 && height <= 16384, "height", "must be between 1 and 16384 pixels");
  require(samples >= 1 && samples <= 16, "samples", "must be between 1 and 16");
  make_color(background.r, background.g, background.b, background.a, "background");
  impl_->width = width;
  impl_->height = height;
  impl_->background = background;
  // Borrowing the thread's context here checks that the backend works and
  // gives the GL limits; it also warms the context for the first render.
  detail::GLRenderer& gl = detail::thread_renderer(backend);
  if (width > gl.max_size() || height > gl.max_size())
    invalid(width > gl.max_size() ? "width" : "height",
            "exceeds the GL limit of " + std::to_string(gl.max_size()) + " pixels");
  impl_->backend = gl.backend();
  impl_->samples = std::min(samples, gl.max_samples());
  impl_->font_spec = Font::env_spec();
}

Figure::~Figure() = default;

const std::string& Figure::backend() const { return impl_->backend; }
int Figure::width() const { return impl_->width; }
int Figure::height() const { return impl_->height; }
int Figure::samples() const { return impl_->samples; }

Axes2D& Figure::axes(const Axes2DOptions& o) {
  if (o.rect) check_rect(o.rect->left, o.rect->bottom, o.rect->width, o.rect->height);
  check_lim(o.xmin, o.xmax, "xlim");
  check_lim(o.ymin, o.ymax, "ylim");
  auto d = std::make_unique<detail::Axes2DData>();
  d->opt = o;
  d->fig_w = impl_->width;
  d->fig_h = impl_->height;
  d->fig = impl_.get();
  impl_->stale = true;  // laid out when drawn or asked for its placement
  detail::FigureImpl::Slot slot;
  slot.a2.reset(new Axes2D(std::move(d)));
  impl_->axes.push_back(std::move(slot));
  return *impl_->axes.back().a2;
}

Axes3D& Figure::axes3d(const Axes3DOptions& o) {
  check_rect(o.left, o.bottom, o.width, o.height);
  check_lim(o.xmin, o.xmax, "xlim");
  check_lim(o.ymin, o.ymax, "ylim");
  check_lim(o.zmin, o.zmax, "zlim");
  require_finite(o.elev, "elev");
  require_finite(o.azim, "azim");
  auto d = std::make_unique<detail::Axes3DData>();
  d->opt = o;
  d->fig = impl_.get();
  d->setup(impl_->width, impl_->height);
  d->fp_scale = d->scale;
  d->fp_cx = d->cx;
  d->fp_cy = d->cy;
  impl_->stale = true;
  detail::FigureImpl::Slot slot;
  slot.a3.reset(new Axes3D(std::move(d)));
  impl_->axes.push_back(std::move(slot));
  return *impl_->axes.back().a3;
}

void Figure::text(double x_px, double y_px, const std::string& s, double size, Color color,
                  Anchor anchor) {
  require_finite(x_px, "x");
  require_finite(y_px, "y");
  require_positive(size, "size");
  require(size <= 256, "size", "must be at most 256 pixels");
  make_color(color.r, color.g, color.b, color.a, "color");
  impl_->texts.push_back({x_px, y_px, size, s, color, anchor});
}

void Figure::suptitle(const std::string& s) {
  impl_->suptitle = s;
  impl_->stale = true;
}

void Figure::set_layout(Layout layout) {
  impl_->layout = layout;
  impl_->stale = true;
}

Layout Figure::layout() const { return impl_->layout; }

namespace detail {
// Draws every axes and text of the figure into `sc` (GL triangles, and the
// vector ops when sc.ops is set): the one figure description both backends use.
void FigureImpl::build(Scene& sc, Font& font, std::vector<VecOp>* ops) {
  ensure_layout(this);
  sc.clear();
  sc.ops = ops;
  sc.width = width;
  sc.height = height;
  sc.font = &font;
  for (const auto& slot : axes) {
    if (slot.a2) slot.a2->d_->draw(sc);
    if (slot.a3) slot.a3->d_->draw(sc);
  }
  sc.flat();
  if (!suptitle.empty())
    draw_text(sc, suptitle, 0.5 * width, 10 + 1.3 * font.cap_height(static_cast<int>(kSuptitleFont)), kSuptitleFont,
              kInk, Anchor::center, VAnchor::baseline);
  for (const auto& t : texts)
    draw_text(sc, t.s, t.x, t.y, t.size, t.color, t.anchor, VAnchor::center);
  sc.ops = nullptr;
}
}  // namespace detail

std::string Figure::svg() {
  Font& font = detail::thread_font(impl_->font_spec);
  detail::Scene sc;
  std::vector<detail::VecOp> ops;
  impl_->build(sc, font, &ops);
  // DejaVu Sans is the raster font; a viewer without it falls back to a sans.
  return detail::write_svg(ops, impl_->width, impl_->height, impl_->background,
                           font.uses_freetype() ? "DejaVu Sans, sans-serif" : "monospace");
}

void Figure::save_svg(const std::string& path) {
  const std::string doc = svg();
  std::FILE* fh = std::fopen(path.c_str(), "wb");
  if (!fh) invalid("path", "cannot open '" + path + "' for writing");
  const size_t n = std::fwrite(doc.data(), 1, doc.size(), fh);
  const bool ok = std::fclose(fh) == 0 && n == doc.size();
  if (!ok) invalid("path", "writing '" + path + "' failed");
}

Image Figure::render(double scale) {
  require_finite(scale, "scale");
  require(scale >= 0.05 && scale <= 16.0, "scale", "must be between 0.05 and 16");
  detail::GLRenderer& gl = detail::thread_renderer(impl_->backend);
  const double big = std::max(impl_->width, impl_->height) * scale;
  if (big > gl.max_size())
    invalid("scale", "gives " + std::to_string(std::lround(big)) + " pixels, above the GL limit of " +
                         std::to_string(gl.max_size()));
  Font& font = detail::thread_font(impl_->font_spec);
  detail::Scene& sc = impl_->scene;
  sc.text_scale = scale;
  impl_->build(sc, font, nullptr);
  Image out;
  gl.draw(sc, font, impl_->width, impl_->height, impl_->samples, impl_->background, out, scale);
  return out;
}

void Figure::save_png(const std::string& path, double scale) { write_png(render(scale), path); }

}  // namespace render
}  // namespace motionlab
