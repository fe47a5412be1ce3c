// CPU tessellation of lines, polygons, markers, arrows and text.
#include <algorithm>
#include <cmath>

#include "scene.hpp"

namespace motionlab {
namespace render {
namespace detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct D2 {
  double x, y;
};
D2 sub(const P3& a, const P3& b) { return {a.x - b.x, a.y - b.y}; }
double cross(const D2& a, const D2& b) { return a.x * b.y - a.y * b.x; }
double len(const D2& a) { return std::hypot(a.x, a.y); }
P3 offset(const P3& p, const D2& n, double s) { return {p.x + n.x * s, p.y + n.y * s, p.z}; }

// Drops points closer than a hundredth of a pixel to their predecessor
// (they have no direction) and non-finite ones.
std::vector<P3> clean(const std::vector<P3>& pts) {
  std::vector<P3> out;
  out.reserve(pts.size());
  for (const P3& p : pts) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    if (!out.empty() && std::abs(p.x - out.back().x) < 1e-2 && std::abs(p.y - out.back().y) < 1e-2)
      continue;
    out.push_back(p);
  }
  return out;
}

void stroke_solid(Scene& sc, std::vector<P3> p, double hw, const Color& col, bool project = true) {
  p = clean(p);
  const size_t n = p.size();
  if (n < 2) return;
  const bool closed = n > 3 && std::abs(p.front().x - p.back().x) < 1e-2 &&
                      std::abs(p.front().y - p.back().y) < 1e-2;
  if (closed) p.back() = p.front();
  const size_t nseg = n - 1;
  std::vector<D2> dir(nseg), nor(nseg);
  for (size_t k = 0; k < nseg; ++k) {
    D2 d = sub(p[k + 1], p[k]);
    const double l = std::max(len(d), 1e-12);
    dir[k] = {d.x / l, d.y / l};
    nor[k] = {-dir[k].y, dir[k].x};
  }
  // Left/right offset points at the start and end of every segment.
  std::vector<P3> sl(nseg), sr(nseg), el(nseg), er(nseg);
  for (size_t k = 0; k < nseg; ++k) {
    sl[k] = offset(p[k], nor[k], hw);
    sr[k] = offset(p[k], nor[k], -hw);
    el[k] = offset(p[k + 1], nor[k], hw);
    er[k] = offset(p[k + 1], nor[k], -hw);
  }
  // Matplotlib-like projecting caps on open lines: extend ends by half a width.
  if (!closed && project) {
    const D2 d0 = dir.front(), d1 = dir.back();
    sl[0] = offset(sl[0], d0, -hw);
    sr[0] = offset(sr[0], d0, -hw);
    el[nseg - 1] = offset(el[nseg - 1], d1, hw);
    er[nseg - 1] = offset(er[nseg - 1], d1, hw);
  }
  constexpr double kMiterLimit = 3.0;  // longest mitre, in half widths
  auto join = [&](size_t a, size_t b, const P3& at) {  // segment a ends where b starts
    const D2 n0 = nor[a], n1 = nor[b];
    D2 m = {n0.x + n1.x, n0.y + n1.y};
    const double ml = len(m);
    if (ml > 1e-9) {
      m = {m.x / ml, m.y / ml};
      const double c = m.x * n0.x + m.y * n0.y;  // cos of half the turn
      if (c > 1.0 / kMiterLimit) {
        const double s = hw / c;
        el[a] = sl[b] = offset(at, m, s);
        er[a] = sr[b] = offset(at, m, -s);
        return;
      }
    }
    // Bevel on the outer side; the inner side simply overlaps.
    const double turn = cross(dir[a], dir[b]);
    const double s = turn > 0 ? -hw : hw;
    sc.tri(at, offset(at, n0, s), offset(at, n1, s), col);
  };
  for (size_t k = 0; k + 1 < nseg; ++k) join(k, k + 1, p[k + 1]);
  if (closed) join(nseg - 1, 0, p[0]);
  for (size_t k = 0; k < nseg; ++k) sc.quad(sl[k], el[k], er[k], sr[k], col);
}

}  // namespace

namespace {
// Records a polyline or polygon outline/fill as one vector path.
void record_path(Scene& sc, const std::vector<P3>& pts, bool closed, std::optional<Color> fill,
                 std::optional<Color> stroke, double width, LineStyle style, bool square_caps) {
  if (!sc.recording() || pts.size() < 2) return;
  if (sc.depth_test && !closed && !fill && pts.size() > 2) {
    // A depth-tested polyline (3-D) is sorted among the surface's triangles
    // segment by segment, each at its own depth, as the depth buffer would.
    for (size_t k = 0; k + 1 < pts.size(); ++k)
      record_path(sc, {pts[k], pts[k + 1]}, false, std::nullopt, stroke, width, style, square_caps);
    return;
  }
  VecOp& op = sc.record(VecOp::Kind::path);
  op.pts = pts;
  op.closed = closed;
  op.fill = fill;
  op.stroke = stroke;
  op.width = width;
  op.style = style;
  op.square_caps = square_caps;
  double z = 0.0;
  for (const P3& q : pts) z += q.z;
  op.z = z / static_cast<double>(pts.size());
}

bool is_closed(const std::vector<P3>& p) {
  return p.size() > 3 && std::abs(p.front().x - p.back().x) < 1e-2 &&
         std::abs(p.front().y - p.back().y) < 1e-2;
}
}  // namespace

void stroke(Scene& sc, const std::vector<P3>& raw, double width, const Color& color0,
            LineStyle style) {
  if (!(width > 0.0) || color0.a <= 0.0) return;
  if (sc.recording()) {
    std::vector<P3> pts = clean(raw);
    const bool closed = is_closed(pts);
    if (closed) pts.pop_back();
    record_path(sc, pts, closed, std::nullopt, color0, width, style, true);
  }
  NoRecord inner(sc);
  Color color = color0;
  // Hairlines: keep one pixel of geometry (so MSAA can cover it) and fade
  // instead, which reads as a thinner line.
  if (width < 1.0) {
    color.a *= width;
    width = 1.0;
  }
  const std::vector<P3> pts = clean(raw);
  if (pts.size() < 2) return;
  const double hw = 0.5 * width;
  if (style == LineStyle::solid) {
    stroke_solid(sc, pts, hw, color);
    return;
  }
  // Dashes: walk the arc length and cut the polyline into pieces.
  const double on = style == LineStyle::dashed ? std::max(4.0, 3.7 * width) : 0.0;
  const double off = style == LineStyle::dashed ? std::max(2.5, 1.6 * width) : std::max(2.0, 1.6 * width);
  if (style == LineStyle::dotted) {
    // Round dots spaced along the line.
    const double period = width + off;
    double carry = 0.0;  // distance to the next dot along the current segment
    for (size_t k = 0; k + 1 < pts.size(); ++k) {
      const D2 d = sub(pts[k + 1], pts[k]);
      const double l = len(d);
      double s = carry;
      for (; s <= l; s += period) {
        const double t = s / l;
        fill_disc(sc, {pts[k].x + t * d.x, pts[k].y + t * d.y, pts[k].z + t * (pts[k + 1].z - pts[k].z)},
                  std::max(0.6, hw), color);
      }
      carry = s - l;
    }
    return;
  }
  std::vector<P3> piece;
  bool drawing = true;
  double left = on;  // length remaining in the current dash or gap
  piece.push_back(pts[0]);
  for (size_t k = 0; k + 1 < pts.size(); ++k) {
    const P3 a = pts[k], b = pts[k + 1];
    const D2 d = sub(b, a);
    const double l = len(d);
    double pos = 0.0;
    while (l - pos > left) {
      pos += left;
      const double t = pos / l;
      const P3 q = {a.x + t * d.x, a.y + t * d.y, a.z + t * (b.z - a.z)};
      if (drawing) {
        piece.push_back(q);
        stroke_solid(sc, piece, hw, color, false);
        piece.clear();
      } else {
        piece.assign(1, q);
      }
      drawing = !drawing;
      left = drawing ? on : off;
    }
    left -= l - pos;
    if (drawing) piece.push_back(b);
  }
  if (drawing && piece.size() >= 2) stroke_solid(sc, piece, hw, color, false);
}

std::vector<int> ear_clip(const std::vector<P3>& in) {
  std::vector<int> tris;
  const int n = static_cast<int>(in.size());
  if (n < 3) return tris;
  double area2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const P3& a = in[i];
    const P3& b = in[(i + 1) % n];
    area2 += a.x * b.y - b.x * a.y;
  }
  const double sgn = area2 >= 0 ? 1.0 : -1.0;  // work as if counter-clockwise
  std::vector<int> prev(n), next(n);
  for (int i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  auto convexity = [&](int i) {
    return sgn * cross(sub(in[i], in[prev[i]]), sub(in[next[i]], in[i]));
  };
  auto inside = [&](const P3& p, int a, int b, int c) {
    const double d1 = sgn * cross(sub(in[b], in[a]), sub(p, in[a]));
    const double d2 = sgn * cross(sub(in[c], in[b]), sub(p, in[b]));
    const double d3 = sgn * cross(sub(in[a], in[c]), sub(p, in[c]));
    return d1 >= 0 && d2 >= 0 && d3 >= 0;
  };
  int remaining = n, i = 0, since_ear = 0;
  tris.reserve(static_cast<size_t>(3 * (n - 2)));
  while (remaining > 3) {
    const int a = prev[i], c = next[i];
    bool ear = false;
    const double cv = convexity(i);
    if (cv <= 1e-12) {
      // A collinear vertex contributes nothing: drop it.
      ear = std::abs(cv) <= 1e-12;
      if (ear) {
        next[a] = c;
        prev[c] = a;
        --remaining;
        i = c;
        since_ear = 0;
        continue;
      }
    } else {
      ear = true;
      // Only reflex vertices can lie inside a convex corner's triangle.
      for (int j = next[c]; j != a; j = next[j]) {
        if (convexity(j) > 1e-12) continue;
        const P3& q = in[j];
        if ((q.x == in[a].x && q.y == in[a].y) || (q.x == in[c].x && q.y == in[c].y)) continue;
        if (inside(q, a, i, c)) {
          ear = false;
          break;
        }
      }
    }
    if (ear || since_ear > remaining) {
      // (a full lap without an ear means a self-touching polygon: clip anyway)
      tris.insert(tris.end(), {a, i, c});
      next[a] = c;
      prev[c] = a;
      --remaining;
      i = c;
      since_ear = 0;
    } else {
      i = next[i];
      ++since_ear;
    }
  }
  tris.insert(tris.end(), {prev[i], i, next[i]});
  return tris;
}

void fill_polygon(Scene& sc, const std::vector<P3>& raw, const Color& color) {
  if (color.a <= 0.0) return;
  std::vector<P3> pts = clean(raw);
  if (pts.size() > 2 && std::abs(pts.front().x - pts.back().x) < 1e-2 &&
      std::abs(pts.front().y - pts.back().y) < 1e-2)
    pts.pop_back();
  if (pts.size() < 3) return;
  record_path(sc, pts, true, color, std::nullopt, 0.0, LineStyle::solid, false);
  NoRecord inner(sc);
  const std::vector<int> t = ear_clip(pts);
  for (size_t k = 0; k + 2 < t.size(); k += 3) sc.tri(pts[t[k]], pts[t[k + 1]], pts[t[k + 2]], color);
}

std::vector<P3> circle_points(const P3& c, double rx, double ry, bool closed) {
  const double r = std::max(std::abs(rx), std::abs(ry));
  const int n = std::clamp(static_cast<int>(std::ceil(2 * kPi * r / 2.5)), 16, 512);
  std::vector<P3> pts;
  pts.reserve(static_cast<size_t>(n) + 1);
  for (int k = 0; k < n; ++k) {
    const double a = 2 * kPi * k / n;
    pts.push_back({c.x + rx * std::cos(a), c.y + ry * std::sin(a), c.z});
  }
  if (closed) pts.push_back(pts.front());
  return pts;
}

void fill_disc(Scene& sc, const P3& c, double radius, const Color& color) {
  const std::vector<P3> pts = circle_points(c, radius, radius, false);
  record_path(sc, pts, true, color, std::nullopt, 0.0, LineStyle::solid, false);
  NoRecord inner(sc);
  for (size_t k = 0; k < pts.size(); ++k) sc.tri(c, pts[k], pts[(k + 1) % pts.size()], color);
}

void marker(Scene& sc, const P3& c, double size, MarkerShape shape, const Color& color) {
  const double r = 0.5 * size;
  const double lw = std::max(1.5, size / 6.0);
  if (sc.recording()) {
    // The same outlines as the tessellation below, as paths.
    const double s = r * 1.15, sx = r * 0.85, ro = r * 1.2, ri = ro * 0.4;
    auto fillp = [&](std::vector<P3> pts) {
      record_path(sc, pts, true, color, std::nullopt, 0.0, LineStyle::solid, false);
    };
    auto bar = [&](P3 a, P3 b) { record_path(sc, {a, b}, false, std::nullopt, color, lw, LineStyle::solid, true); };
    switch (shape) {
      case MarkerShape::circle: fillp(circle_points(c, r, r, false)); break;
      case MarkerShape::square:
        fillp({{c.x - r, c.y - r, c.z}, {c.x + r, c.y - r, c.z}, {c.x + r, c.y + r, c.z}, {c.x - r, c.y + r, c.z}});
        break;
      case MarkerShape::triangle:
        fillp({{c.x, c.y - s, c.z}, {c.x - s * 0.866, c.y + s * 0.5, c.z}, {c.x + s * 0.866, c.y + s * 0.5, c.z}});
        break;
      case MarkerShape::cross:
        bar({c.x - sx, c.y - sx, c.z}, {c.x + sx, c.y + sx, c.z});
        bar({c.x - sx, c.y + sx, c.z}, {c.x + sx, c.y - sx, c.z});
        break;
      case MarkerShape::plus:
        bar({c.x - r, c.y, c.z}, {c.x + r, c.y, c.z});
        bar({c.x, c.y - r, c.z}, {c.x, c.y + r, c.z});
        break;
      case MarkerShape::star: {
        std::vector<P3> pts;
        for (int k = 0; k < 10; ++k) {
          const double a = -kPi / 2 + k * kPi / 5, rr = (k % 2 == 0) ? ro : ri;
          pts.push_back({c.x + rr * std::cos(a), c.y + rr * std::sin(a), c.z});
        }
        fillp(pts);
        break;
      }
    }
  }
  NoRecord inner(sc);
  switch (shape) {
    case MarkerShape::circle:
      fill_disc(sc, c, r, color);
      break;
    case MarkerShape::square:
      sc.quad({c.x - r, c.y - r, c.z}, {c.x + r, c.y - r, c.z}, {c.x + r, c.y + r, c.z},
              {c.x - r, c.y + r, c.z}, color);
      break;
    case MarkerShape::triangle: {
      // Centred on the circumcircle, pointing up (screen y grows down).
      const double s = r * 1.15;
      sc.tri({c.x, c.y - s, c.z}, {c.x - s * 0.866, c.y + s * 0.5, c.z},
             {c.x + s * 0.866, c.y + s * 0.5, c.z}, color);
      break;
    }
    case MarkerShape::cross: {
      const double s = r * 0.85;
      stroke_solid(sc, {{c.x - s, c.y - s, c.z}, {c.x + s, c.y + s, c.z}}, 0.5 * lw, color);
      stroke_solid(sc, {{c.x - s, c.y + s, c.z}, {c.x + s, c.y - s, c.z}}, 0.5 * lw, color);
      break;
    }
    case MarkerShape::plus:
      stroke_solid(sc, {{c.x - r, c.y, c.z}, {c.x + r, c.y, c.z}}, 0.5 * lw, color);
      stroke_solid(sc, {{c.x, c.y - r, c.z}, {c.x, c.y + r, c.z}}, 0.5 * lw, color);
      break;
    case MarkerShape::star: {
      // Five-pointed star; star-shaped about its centre, so a fan fills it.
      const double ro = r * 1.2, ri = ro * 0.4;
      std::vector<P3> pts;
      for (int k = 0; k < 10; ++k) {
        const double a = -kPi / 2 + k * kPi / 5;
        const double rr = (k % 2 == 0) ? ro : ri;
        pts.push_back({c.x + rr * std::cos(a), c.y + rr * std::sin(a), c.z});
      }
      for (int k = 0; k < 10; ++k) sc.tri(c, pts[k], pts[(k + 1) % 10], color);
      break;
    }
  }
}

void arrow(Scene& sc, const P3& from, const P3& to, double width, double head_fraction,
           const Color& color) {
  const D2 d = sub(to, from);
  const double l = len(d);
  if (!(l > 1e-6)) return;
  const D2 u = {d.x / l, d.y / l}, nrm = {-u.y, u.x};
  const double head = std::clamp(head_fraction, 0.0, 1.0) * l;
  const double half = std::max(0.35 * head, 1.2 * width);
  const P3 base = {to.x - u.x * head, to.y - u.y * head, to.z};
  // Stop the shaft inside the head so its square end never shows at the tip.
  const P3 shaft_end = head > 0 ? P3{base.x + u.x * 0.3 * head, base.y + u.y * 0.3 * head, to.z} : to;
  std::vector<P3> shaft = {from, shaft_end};
  const double w = std::max(width, 1.0);
  const Color c = width < 1.0 ? Color{color.r, color.g, color.b, color.a * width} : color;
  record_path(sc, shaft, false, std::nullopt, c, w, LineStyle::solid, false);
  if (head > 0)
    record_path(sc, {to, offset(base, nrm, half), offset(base, nrm, -half)}, true, color, std::nullopt, 0.0,
                LineStyle::solid, false);
  NoRecord inner(sc);
  // Butt ends (no projection) for arrow shafts.
  {
    const P3 a0 = offset(from, nrm, 0.5 * w), a1 = offset(from, nrm, -0.5 * w);
    const P3 b0 = offset(shaft_end, nrm, 0.5 * w), b1 = offset(shaft_end, nrm, -0.5 * w);
    sc.quad(a0, b0, b1, a1, c);
  }
  if (head > 0) sc.tri(to, offset(base, nrm, half), offset(base, nrm, -half), color);
}

namespace {

// Glyph quads of one run at pixel size px (drawn at text_scale for sharp
// scaled renders); returns the advance in figure pixels.
double run_quads(Scene& sc, const std::string& s, int px, std::vector<Font::Quad>* quads) {
  const double w = sc.font->layout(s, px, sc.text_scale == 1.0 ? quads : nullptr);
  if (quads && sc.text_scale != 1.0) {
    // Placement keeps the figure-pixel advance; the glyphs come from the
    // larger size, shrunk back into figure pixels.
    const double k = sc.text_scale;
    const size_t first = quads->size();
    sc.font->layout(s, static_cast<int>(std::lround(px * k)), quads);
    const float inv = static_cast<float>(1.0 / k);
    for (size_t i = first; i < quads->size(); ++i) {
      Font::Quad& q = (*quads)[i];
      q.x0 *= inv, q.y0 *= inv, q.x1 *= inv, q.y1 *= inv;
    }
  }
  return w;
}

// One run with its pen on the baseline at (ox, oy); vertical runs read upwards.
void draw_run(Scene& sc, const std::string& s, int px, double ox, double oy, const Color& color, bool vertical,
              double z) {
  std::vector<Font::Quad> quads;
  const double w = run_quads(sc, s, px, &quads);
  if (sc.recording()) {
    VecOp& op = sc.record(VecOp::Kind::text);
    op.text = s;
    op.size = px;
    op.advance = w;
    op.vertical = vertical;
    op.x = ox;
    op.y = oy;
    op.z = z;
    op.fill = color;
  }
  NoRecord inner(sc);
  const Mode saved = sc.mode;
  sc.mode = Mode::text;
  auto vert = [&](double X, double Y, float u, float vv) {
    sc.emit({float(X), float(Y), float(z), 0, 0, 1, float(color.r), float(color.g), float(color.b),
             float(color.a), u, vv});
  };
  // Glyph (gx, gy) -> screen (ox + gx, oy + gy), or (ox + gy, oy - gx) when vertical.
  auto P = [&](float gx, float gy, float u, float vv) {
    if (vertical) vert(ox + gy, oy - gx, u, vv);
    else vert(ox + gx, oy + gy, u, vv);
  };
  for (const auto& q : quads) {
    P(q.x0, q.y0, q.u0, q.v0);
    P(q.x1, q.y0, q.u1, q.v0);
    P(q.x1, q.y1, q.u1, q.v1);
    P(q.x0, q.y0, q.u0, q.v0);
    P(q.x1, q.y1, q.u1, q.v1);
    P(q.x0, q.y1, q.u0, q.v1);
  }
  sc.mode = saved;
}

struct SizedRun {
  const TextRun* run;
  int px;
  double advance;
};

std::vector<SizedRun> size_runs(Scene& sc, const std::vector<TextRun>& runs, double size) {
  std::vector<SizedRun> out;
  out.reserve(runs.size());
  for (const TextRun& r : runs) {
    const int px = std::max(1, static_cast<int>(std::lround(size * r.scale)));
    out.push_back({&r, px, sc.font->layout(r.text, px, nullptr)});
  }
  return out;
}

}  // namespace

double text_width(Scene& sc, const std::string& s, double size) {
  const std::vector<TextRun> runs = mathtext_runs(s);
  double w = 0.0;
  for (const SizedRun& r : size_runs(sc, runs, size)) w += r.advance;
  return w;
}

double draw_text(Scene& sc, const std::string& s, double x, double y, double size,
                 const Color& color, Anchor h, VAnchor v, bool vertical, double z) {
  if (s.empty() || color.a <= 0.0) return 0.0;
  const std::vector<TextRun> runs = mathtext_runs(s);
  const std::vector<SizedRun> sized = size_runs(sc, runs, size);
  double w = 0.0;
  for (const SizedRun& r : sized) w += r.advance;
  const int px = static_cast<int>(std::lround(size));
  const double cap = sc.font->cap_height(px);
  const double along = h == Anchor::left ? 0.0 : h == Anchor::center ? -0.5 * w : -w;
  // Baseline offset (glyph y grows downwards from the baseline).
  const double across = v == VAnchor::center ? 0.5 * cap
                        : v == VAnchor::top  ? cap
                        : v == VAnchor::bottom ? -0.25 * size
                                               : 0.0;
  // The pen of the first run, rounded to whole pixels so glyphs stay crisp.
  const double ox = vertical ? std::round(x + across) : std::round(x + along);
  const double oy = vertical ? std::round(y - along) : std::round(y + across);
  double pen = 0.0;
  for (const SizedRun& r : sized) {
    // Raised runs move against the glyph's y: up on screen, or left for vertical text.
    const double rise = std::round(r.run->rise * size);
    const double rx = vertical ? ox - rise : ox + std::round(pen);
    const double ry = vertical ? oy - std::round(pen) : oy - rise;
    if (!r.run->text.empty()) draw_run(sc, r.run->text, r.px, rx, ry, color, vertical, z);
    pen += r.advance;
  }
  return w;
}

}  // namespace detail
}  // namespace render
}  // namespace motionlab
