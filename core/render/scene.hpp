// The CPU side of a frame: every primitive is turned into triangles in
// figure pixel coordinates (x right, y down, origin top left; z is NDC depth,
// smaller is nearer) and grouped into batches of equal GL state.
#pragma once

#include <cstddef>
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

enum class Mode : int { flat = 0, lit = 1, text = 2 };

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
};

struct P3 {
  double x, y, z;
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

  void clear() {
    verts.clear();
    batches.clear();
    flat();
  }
  // Flat colour, clipped to `c`, depth tested and written only if `depth`.
  void flat(const ClipRect& c = {}, bool depth = false) {
    mode = Mode::flat;
    depth_test = depth_write = depth;
    clip = c;
  }
  void emit(const Vertex& v) {
    if (batches.empty() || batches.back().mode != mode || batches.back().depth_test != depth_test ||
        batches.back().depth_write != depth_write || !(batches.back().clip == clip)) {
      batches.push_back({mode, depth_test, depth_write, clip, verts.size(), 0});
    }
    verts.push_back(v);
    ++batches.back().count;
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
// Draws text; vertical = rotated 90 degrees counter-clockwise (reads upwards).
// Returns the text advance width in pixels.
double draw_text(Scene& sc, const std::string& s, double x, double y, double size,
                 const Color& color, Anchor h, VAnchor v, bool vertical = false, double z = 0.0);
double text_width(Scene& sc, const std::string& s, double size);

}  // namespace detail
}  // namespace render
}  // namespace motionlab
