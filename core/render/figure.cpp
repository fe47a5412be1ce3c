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

  void build(Scene& sc, Font& font, std::vector<VecOp>* ops);
};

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
  // The automatic layout measures text with the font renders will use
  // (same spec, so the same metrics on any thread).
  detail::Scene measure;
  measure.font = &detail::thread_font(impl_->font_spec);
  d->layout(measure);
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
  d->setup(impl_->width, impl_->height);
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

namespace detail {
// Draws every axes and text of the figure into `sc` (GL triangles, and the
// vector ops when sc.ops is set): the one figure description both backends use.
void FigureImpl::build(Scene& sc, Font& font, std::vector<VecOp>* ops) {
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
