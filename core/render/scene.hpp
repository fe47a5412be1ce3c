// The CPU side of a frame: every primitive is turned into triangles in
// figure pixel coordinates (x right, y down, origin top left; z is NDC depth,
// smaller is nearer) and grouped into batches of equal GL state.
//
// The same drawing calls can also be recorded as vector operations (paths,
// text, shaded triangles) for the SVG writer: one figure description, two
// backends. Recording happens at the outermost primitive only (a marker is
// one path, not the triangles it is tessellated into).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "font.hpp"
#include "motionlab/render.hpp"

namespace motionlab {
namespace render {
namespace detail {

struct Vertex {
  float x, y, z;
  float nx, ny, nz;  // view-space normal (lit mode)
  float r, g, b, a;
  float u, v;        // atlas pixels (text mode)
};

// flat_grid / lit_grid: a surface with its wireframe drawn by the fragment
// shader from grid coordinates in (u, v) (GL only, never recorded; see
// Axes3D::surface).
enum class Mode : int { flat = 0, lit = 1, text = 2, lit_grid = 3, flat_grid = 4 };
constexpr int kModes = 5;

// A surface's wireframe: lines of this colour and width (pixels).
const Color kWireColor{0.1, 0.1, 0.1, 0.5};
constexpr double kWireWidth = 0.8;

struct ClipRect {
  int x = 0, y = 0, w = 0, h = 0;  // pixels, origin top left
  bool on = false;
  bool operator==(const ClipRect& o) const {
    return on == o.on && (!on || (x == o.x && y == o.y && w == o.w && h == o.h));
  }
};

struct Batch {
  Mode mode = Mode::flat;
  bool depth_test = false, depth_write = false;
  ClipRect clip;
  size_t first = 0, count = 0;
  bool opaque = true;  // every vertex has alpha 1 (GL may skip blending)
};

struct P3 {
  double x, y, z;
};

// One vector operation, in the same figure pixels as the triangles.
struct VecOp {
  enum class Kind { path, text, triangle, image } kind = Kind::path;
  // image: RGBA pixels, row 0 at the top, stretched over pts[0] (top left)
  // to pts[1] (bottom right): a heatmap of uniform cells in one element.
  int image_w = 0, image_h = 0;
  std::vector<std::uint8_t> rgba;
  std::vector<P3> pts;         // path vertices, or the three corners of a triangle
  bool closed = false;         // path: closed outline
  std::optional<Color> fill;   // path / triangle fill (a triangle is already shaded)
  std::optional<Color> stroke; // path outline
  double width = 0.0;          // outline width, pixels
  LineStyle style = LineStyle::solid;
  bool square_caps = true;     // projecting caps on open solid strokes (the GL look)
  std::string text;            // text: UTF-8, drawn from (x, y) = start of the baseline
  double x = 0.0, y = 0.0, size = 0.0, advance = 0.0;
  bool vertical = false;       // text reads upwards, rotated about (x, y)
  ClipRect clip;
  const char* role = nullptr;  // SVG class: "data" (series in axes), "legend", or none
  bool depth = false;          // drawn depth-tested in GL: painter-sorted in vector output
  double z = 0.0;              // mean depth (NDC, smaller is nearer)
};

struct Scene {
  int width = 0, height = 0;
  Font* font = nullptr;
  std::vector<Vertex> verts;
  std::vector<Batch> batches;

  // Current state; applies to the vertices emitted next.
  Mode mode = Mode::flat;
  bool depth_test = false, depth_write = false;
  ClipRect clip;
  const char* role = nullptr;  // stamped on the vector ops recorded next

  // Vector recording: when `ops` is set, outermost primitives are appended
  // there too. `nest` counts primitives being tessellated inside another.
  std::vector<VecOp>* ops = nullptr;
  int nest = 0;
  // Glyphs are rasterised this many times larger (and placed at figure
  // pixels), so text stays sharp when the frame is drawn scaled.
  double text_scale = 1.0;
  Vertex pending[3];
  int npending = 0;
  // Light of the lit mode (view space), shared by the GL shader and the
  // vector writer's flat shading.
  static constexpr double kAmbient = 0.3;
  static void light(double& lx, double& ly, double& lz);

  bool recording() const { return ops != nullptr && nest == 0; }
  // A vector op stamped with the current clip and depth state.
  VecOp& record(VecOp::Kind kind) {
    ops->emplace_back();
    VecOp& op = ops->back();
    op.kind = kind;
    op.clip = clip;
    op.role = role;
    op.depth = depth_test;
    return op;
  }

  void clear() {
    verts.clear();
    batches.clear();
    npending = 0;
    nest = 0;
    role = nullptr;
    flat();
  }
  // Flat colour, clipped to `c`, depth tested and written only if `depth`.
  void flat(const ClipRect& c = {}, bool depth = false) {
    mode = Mode::flat;
    depth_test = depth_write = depth;
    clip = c;
  }
  void emit(const Vertex& v) {
    if (recording() && mode != Mode::text) record_vertex(v);
    if (batches.empty() || batches.back().mode != mode || batches.back().depth_test != depth_test ||
        batches.back().depth_write != depth_write || !(batches.back().clip == clip)) {
      batches.push_back({mode, depth_test, depth_write, clip, verts.size(), 0, true});
    }
    verts.push_back(v);
    Batch& b = batches.back();
    ++b.count;
    if (v.a < 1.0f) b.opaque = false;
  }
  void tri(const P3& a, const P3& b, const P3& c, const Color& col) {
    for (const P3* p : {&a, &b, &c})
      emit({float(p->x), float(p->y), float(p->z), 0, 0, 1, float(col.r), float(col.g),
            float(col.b), float(col.a), 0, 0});
  }
  void quad(const P3& a, const P3& b, const P3& c, const P3& d, const Color& col) {
    tri(a, b, c, col);
    tri(a, c, d, col);
  }
  // Triangles emitted directly (surfaces, panes, voxels) become shaded
  // triangle ops, three vertices at a time.
  void record_vertex(const Vertex& v);
};

// Keeps a primitive's inner tessellation out of the vector recording.
struct NoRecord {
  Scene& sc;
  explicit NoRecord(Scene& s) : sc(s) { ++sc.nest; }
  ~NoRecord() { --sc.nest; }
};

// ---- geometry (geometry.cpp) -------------------------------------------------
// Thick polyline; joins are mitred (bevelled when the mitre would be long).
void stroke(Scene& sc, const std::vector<P3>& pts, double width, const Color& color,
            LineStyle style = LineStyle::solid);
// Simple polygon by ear clipping (either orientation, concave allowed).
void fill_polygon(Scene& sc, const std::vector<P3>& pts, const Color& color);
void fill_disc(Scene& sc, const P3& c, double radius, const Color& color);
std::vector<P3> circle_points(const P3& c, double rx, double ry, bool closed);
void marker(Scene& sc, const P3& c, double size, MarkerShape shape, const Color& color);
void arrow(Scene& sc, const P3& from, const P3& to, double width, double head_fraction,
           const Color& color);
// Triangulates a simple polygon into index triples (exposed for tests).
std::vector<int> ear_clip(const std::vector<P3>& pts);

enum class VAnchor { center, top, bottom, baseline };
// A piece of text at one size and baseline: mathtext_runs splits a label
// into them. `scale` is relative to the label's size and `rise` (in units
// of that size, up positive) lifts superscripts and lowers subscripts.
struct TextRun {
  std::string text;
  double scale = 1.0, rise = 0.0;
};
// Matplotlib's mathtext subset: text between unescaped $...$ (pairs only;
// an odd count leaves the label as it is) reads \alpha ... \Omega and
// common symbols (\times, \leq, \infty, \rightarrow, ...), x_i, x^2, x_{ij},
// x^{-1}, nested, { } grouping and \mathrm{...}; spaces inside math are
// ignored, as in TeX ("\ " and "\," give one). "\$" is a literal dollar.
std::vector<TextRun> mathtext_runs(const std::string& s);
// Draws text; vertical = rotated 90 degrees counter-clockwise (reads upwards).
// Returns the text advance width in pixels.
double draw_text(Scene& sc, const std::string& s, double x, double y, double size,
                 const Color& color, Anchor h, VAnchor v, bool vertical = false, double z = 0.0);
double text_width(Scene& sc, const std::string& s, double size);

// ---- vector output (svg.cpp) ---------------------------------------------------
// PNG bytes of an RGBA8 buffer (png_io.cpp).
std::vector<std::uint8_t> encode_png_rgba(int width, int height, const std::vector<std::uint8_t>& rgba);
// An SVG document of the recorded operations, width x height pixels (one
// SVG user unit per pixel), on `background`. Depth-tested operations are
// drawn far to near (painter's order), the others in recording order.
std::string write_svg(const std::vector<VecOp>& ops, int width, int height, const Color& background,
                      const std::string& font_family);

}  // namespace detail
}  // namespace render
}  // namespace motionlab
