// 3-D axes: a camera from elevation/azimuth, back panes with grids, ticks on
// three box edges, depth-tested shaded meshes, voxels, lines and markers.
#include <algorithm>
#include <array>
#include <cmath>

#include "axes_common.hpp"
#include "gl_renderer.hpp"

namespace motionlab {
namespace render {
namespace detail {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
// Lines and markers drawn onto surfaces are pulled this much towards the
// viewer (NDC depth) so they do not fight with the faces they lie on.
constexpr double kLineBias = 0.002;

double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Pixel positions of the rows of P (k, 3), moved `bias` towards the viewer.
std::vector<P3> projected(const Axes3DData& d, const MatX& P, double bias) {
  std::vector<P3> pts(static_cast<size_t>(P.rows()));
  for (Eigen::Index k = 0; k < P.rows(); ++k) {
    pts[static_cast<size_t>(k)] = d.project(P(k, 0), P(k, 1), P(k, 2));
    pts[static_cast<size_t>(k)].z -= bias;
  }
  return pts;
}

}  // namespace

void Axes3DData::setup(int fw, int fh) {
  fig_w = fw;
  fig_h = fh;
  x0 = std::round(use_cell ? cell_l : opt.left * fig_w);
  w = std::round(use_cell ? cell_w : opt.width * fig_w);
  y0 = std::round(use_cell ? cell_t : (1.0 - opt.bottom - opt.height) * fig_h);
  h = std::round(use_cell ? cell_h : opt.height * fig_h);
  const double az = opt.azim * kDeg, el = opt.elev * kDeg;
  eye[0] = std::cos(el) * std::cos(az);
  eye[1] = std::cos(el) * std::sin(az);
  eye[2] = std::sin(el);
  // Right stays horizontal (z up on screen), as in matplotlib.
  right[0] = -std::sin(az);
  right[1] = std::cos(az);
  right[2] = 0.0;
  up[0] = eye[1] * right[2] - eye[2] * right[1];
  up[1] = eye[2] * right[0] - eye[0] * right[2];
  up[2] = eye[0] * right[1] - eye[1] * right[0];
  // Fit the projected box into the rectangle, leaving room for labels.
  scale = 1.0;
  cx = cy = 0.0;
  double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
  for (int k = 0; k < 8; ++k) {
    const double b[3] = {(k & 1 ? 0.5 : -0.5) * aspect[0], (k & 2 ? 0.5 : -0.5) * aspect[1],
                         (k & 4 ? 0.5 : -0.5) * aspect[2]};
    const P3 p = project_box(b);
    lo_x = std::min(lo_x, p.x);
    hi_x = std::max(hi_x, p.x);
    lo_y = std::min(lo_y, p.y);
    hi_y = std::max(hi_y, p.y);
  }
  const double margin_x = std::min(110.0, 0.16 * w), margin_top = opt.title.empty() ? 30.0 : 55.0;
  const double margin_bottom = std::min(90.0, 0.14 * h);
  const double wb = std::max(10.0, w - reserve_right);  // the box's share of the rectangle
  const double aw = std::max(10.0, wb - 2 * std::min(110.0, 0.16 * wb)),
               ah = std::max(10.0, h - margin_top - margin_bottom);
  (void)margin_x;
  scale = std::min(aw / std::max(1e-9, hi_x - lo_x), ah / std::max(1e-9, hi_y - lo_y));
  cx = x0 + wb / 2.0 - scale * 0.5 * (lo_x + hi_x);
  cy = y0 + margin_top + ah / 2.0 - scale * 0.5 * (lo_y + hi_y);
}

void Axes3DData::to_box(double x, double y, double z, double b[3]) const {
  b[0] = ((x - opt.xmin) / (opt.xmax - opt.xmin) - 0.5) * aspect[0];
  b[1] = ((y - opt.ymin) / (opt.ymax - opt.ymin) - 0.5) * aspect[1];
  b[2] = ((z - opt.zmin) / (opt.zmax - opt.zmin) - 0.5) * aspect[2];
}

P3 Axes3DData::project_box(const double b[3]) const {
  const double vx = dot3(b, right), vy = dot3(b, up), vz = dot3(b, eye);
  const double f = opt.perspective ? dist / std::max(1e-3, dist - vz) : 1.0;
  // Orthographic depth is linear in view z; perspective depth uses 1 - f,
  // which is affine in screen space (so interpolation across faces is exact).
  const double depth = opt.perspective ? 1.0 - f : -vz / 3.0;
  return {cx + scale * vx * f, cy - scale * vy * f, depth};
}

void Axes3DData::view_dir(const double n[3], float out[3]) const {
  out[0] = float(dot3(n, right));
  out[1] = float(dot3(n, up));
  out[2] = float(dot3(n, eye));
}

ClipRect Axes3DData::clip() const {
  return {static_cast<int>(x0), static_cast<int>(y0), static_cast<int>(w), static_cast<int>(h), true};
}

void Axes3DData::draw(Scene& sc, bool frame_only) const {
  const bool umin = sc.font->uses_freetype();
  const double lo[3] = {opt.xmin, opt.ymin, opt.zmin}, hi[3] = {opt.xmax, opt.ymax, opt.zmax};
  auto corner = [&](int sx, int sy, int sz) {  // sides -1 / +1
    return project(sx < 0 ? lo[0] : hi[0], sy < 0 ? lo[1] : hi[1], sz < 0 ? lo[2] : hi[2]);
  };
  auto sign = [](double v) { return v > 0 ? 1 : -1; };
  // Faces whose outward normal points away from the eye are the back panes.
  auto back = [&](int axis, int side) { return side * eye[axis] < 0; };
  const int zb = eye[2] >= 0 ? -1 : 1;  // the bottom as seen
  const int yf = sign(eye[1]), xf = sign(eye[0]);  // front faces

  // Ticks per axis, sized by the projected edge length.
  std::array<std::vector<double>, 3> ticks;
  std::array<double, 3> steps{};
  const P3 ex0 = corner(-1, yf, zb), ex1 = corner(1, yf, zb);
  const P3 ey0 = corner(xf, -1, zb), ey1 = corner(xf, 1, zb);
  // z axis on the left silhouette edge.
  int zx = 0, zy = 0;
  double best = 1e300;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1}) {
      const bool fx = sx * eye[0] > 0, fy = sy * eye[1] > 0;
      if (fx == fy) continue;
      const double X = 0.5 * (corner(sx, sy, -1).x + corner(sx, sy, 1).x);
      if (X < best) {
        best = X;
        zx = sx;
        zy = sy;
      }
    }
  if (zx == 0) {  // looking straight along an axis: take any vertical edge
    zx = -xf;
    zy = yf;
  }
  const P3 ez0 = corner(zx, zy, -1), ez1 = corner(zx, zy, 1);
  const P3 e0[3] = {ex0, ey0, ez0}, e1[3] = {ex1, ey1, ez1};
  for (int a = 0; a < 3; ++a) {
    const double len = std::hypot(e1[a].x - e0[a].x, e1[a].y - e0[a].y);
    ticks[a] = nice_ticks(lo[a], hi[a], std::clamp(static_cast<int>(len / 85.0), 3, 7), &steps[a]);
  }

  sc.flat(clip());
  // Back panes, their grid lines and edges.
  const Color pane{0.955, 0.955, 0.96, 1.0}, pane_edge{0.62, 0.62, 0.62, 1.0};
  for (int a = 0; a < 3; ++a)
    for (int s : {-1, 1}) {
      if (!back(a, s)) continue;
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      auto at = [&](double ub, double uc) {
        double p[3];
        p[a] = s < 0 ? lo[a] : hi[a];
        p[b] = ub;
        p[c] = uc;
        return project(p[0], p[1], p[2]);
      };
      const P3 q0 = at(lo[b], lo[c]), q1 = at(hi[b], lo[c]), q2 = at(hi[b], hi[c]), q3 = at(lo[b], hi[c]);
      sc.quad(q0, q1, q2, q3, pane);
      for (double v : ticks[b]) stroke(sc, {at(v, lo[c]), at(v, hi[c])}, 1.0, kGridColor);
      for (double v : ticks[c]) stroke(sc, {at(lo[b], v), at(hi[b], v)}, 1.0, kGridColor);
      stroke(sc, {q0, q1, q2, q3, q0}, 1.0, pane_edge);
    }

  if (!frame_only) draw_items(sc, true, clip());

  sc.flat();
  // Axis edges, ticks and numbers, pushed outwards from the box centre.
  const P3 centre = project(0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2]));
  const std::string labels[3] = {opt.xlabel, opt.ylabel, opt.zlabel};
  const double cap = sc.font->cap_height(static_cast<int>(kTickFont));
  // Boxes of the numbers drawn so far: where two axes meet at a corner their
  // end labels can collide, and the later one is dropped.
  std::vector<Box> drawn;
  auto overlaps = [&](const Box& b) {
    for (const Box& o : drawn)
      if (b.x0 < o.x1 + 2 && o.x0 < b.x1 + 2 && b.y0 < o.y1 + 2 && o.y0 < b.y1 + 2) return true;
    return false;
  };
  for (int a = 0; a < 3; ++a) {
    const P3 p0 = e0[a], p1 = e1[a];
    stroke(sc, {p0, p1}, 1.0, kInk);
    double dx = p1.x - p0.x, dy = p1.y - p0.y;
    const double dl = std::max(1e-9, std::hypot(dx, dy));
    dx /= dl;
    dy /= dl;
    double ox = 0.5 * (p0.x + p1.x) - centre.x, oy = 0.5 * (p0.y + p1.y) - centre.y;
    const double along = ox * dx + oy * dy;
    ox -= along * dx;
    oy -= along * dy;
    double ol = std::hypot(ox, oy);
    if (ol < 1e-6) {
      ox = -dy;
      oy = dx;
      ol = 1.0;
    }
    ox /= ol;
    oy /= ol;
    double max_extent = 0.0;
    for (double v : ticks[a]) {
      const double t = (v - lo[a]) / (hi[a] - lo[a]);
      const double X = p0.x + t * (p1.x - p0.x), Y = p0.y + t * (p1.y - p0.y);
      stroke(sc, {{X, Y, 0}, {X + ox * kTickLength, Y + oy * kTickLength, 0}}, 1.0, kInk);
      const std::string s = format_tick(v, steps[a], umin);
      const double tw = text_width(sc, s, kTickFont);
      const double ext = 0.5 * (std::abs(ox) * tw + std::abs(oy) * cap);
      max_extent = std::max(max_extent, ext);
      const double off = kTickLength + 6 + ext;
      const double lx = X + ox * off, ly = Y + oy * off;
      const Box box{lx - 0.5 * tw, ly - 0.5 * cap, lx + 0.5 * tw, ly + 0.5 * cap};
      if (overlaps(box)) continue;
      drawn.push_back(box);
      draw_text(sc, s, lx, ly, kTickFont, kInk, Anchor::center, VAnchor::center);
    }
    if (!labels[a].empty()) {
      const double lw = text_width(sc, labels[a], kLabelFont);
      const double lcap = sc.font->cap_height(static_cast<int>(kLabelFont));
      const double off = kTickLength + 6 + 2 * max_extent + 12 + 0.5 * (std::abs(ox) * lw + std::abs(oy) * lcap);
      draw_text(sc, labels[a], 0.5 * (p0.x + p1.x) + ox * off, 0.5 * (p0.y + p1.y) + oy * off,
                kLabelFont, kInk, Anchor::center, VAnchor::center);
    }
  }
  if (frame_only) return;
  draw_title(sc, opt.title, x0 + 0.5 * w, y0 + 30, title_size);
  if (colorbar) {
    const double bh = std::round(0.7 * h);
    draw_colorbar(sc, *colorbar, std::round(x0 + w - reserve_right + 18), std::round(y0 + 0.5 * (h - bh)), bh);
  }
  if (legend && !legend_entries.empty()) {
    // Inside the rectangle less the title's band and the colour bar.
    const double top = opt.title.empty() ? 0.0 : 38.0, wl = w - reserve_right;
    Coverage cov(x0, y0 + top, wl, h - top);
    for (const Footprint& f : footprints) cov.add(f);
    draw_legend(sc, x0, y0 + top, wl, h - top, cov,
                x0 + w - reserve_right + (colorbar ? colorbar_width(sc, *colorbar, 0.7 * h) : 0.0));
  }
}

void Axes3DData::refit(Scene& measure) {
  reserve_right = 0.0;
  if (colorbar) reserve_right += colorbar_width(measure, *colorbar, h * 0.7);
  if (legend_outside()) reserve_right += outside_legend_width(measure, legend_entries);
  setup(fig_w, fig_h);
  title_size = fit_title(measure, opt.title, w - 8);
  // setup() guesses the room the tick numbers and labels take; measure what
  // the frame really draws and fit that into the rectangle (less the
  // reserve and the title's band). Text keeps its size while the box
  // scales, so a few rounds settle it.
  constexpr double kPad = 6.0;
  const double rx0 = x0 + kPad, rx1 = x0 + w - reserve_right - kPad;
  const double ry0 = y0 + (opt.title.empty() ? kPad : 38.0), ry1 = y0 + h - kPad;
  aspect[2] = 0.75;
  double last_h = 0.0;
  if (use_cell && rx1 - rx0 > 20 && ry1 - ry0 > 20)  // layout none keeps setup()'s fit
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (attempt == 1) {
      // Width-bound with height to spare: a taller box (z side up to 1.0
      // of the 4:4:3 box's 0.75) fills the cell instead of leaving bands.
      const double spare = (ry1 - ry0) / std::max(1.0, last_h);
      if (spare < 1.04) break;
      aspect[2] = std::min(1.0, 0.75 * spare);
      setup(fig_w, fig_h);
    }
    for (int round = 0; round < 4; ++round) {
      Scene ms;
      ms.font = measure.font;
      ms.width = fig_w;
      ms.height = fig_h;
      std::vector<VecOp> ops;
      ms.ops = &ops;
      draw(ms, true);
      double bx0 = 1e300, bx1 = -1e300, by0 = 1e300, by1 = -1e300;
      auto grow = [&](double x, double y) {
        bx0 = std::min(bx0, x), bx1 = std::max(bx1, x), by0 = std::min(by0, y), by1 = std::max(by1, y);
      };
      for (const VecOp& op : ops) {
        if (op.kind == VecOp::Kind::text) {
          if (op.vertical) {
            grow(op.x - 0.76 * op.size, op.y - op.advance);
            grow(op.x + 0.24 * op.size, op.y);
          } else {
            grow(op.x, op.y - 0.76 * op.size);
            grow(op.x + op.advance, op.y + 0.24 * op.size);
          }
        } else {
          for (const P3& p : op.pts) grow(p.x, p.y);
        }
      }
      if (!(bx1 > bx0 && by1 > by0)) break;
      const double k = std::min((rx1 - rx0) / (bx1 - bx0), (ry1 - ry0) / (by1 - by0));
      last_h = (by1 - by0) * k;
      const double bcx = 0.5 * (bx0 + bx1), bcy = 0.5 * (by0 + by1);
      const double rcx = 0.5 * (rx0 + rx1), rcy = 0.5 * (ry0 + ry1);
      if (std::abs(k - 1) < 0.005 && std::abs(bcx - rcx) < 0.5 && std::abs(bcy - rcy) < 0.5) break;
      scale *= k;
      cx = rcx - k * (bcx - cx);
      cy = rcy - k * (bcy - cy);
    }
  }
  const double k = scale / fp_scale;
  for (auto& f : footprints)
    for (P3& q : f.pts) q = {cx + k * (q.x - fp_cx), cy + k * (q.y - fp_cy), q.z};
  fp_scale = scale;
  fp_cx = cx;
  fp_cy = cy;
}

}  // namespace detail

using detail::Axes3DData;
using detail::P3;
using detail::Scene;
using detail::kLineBias;

Axes3D::Axes3D(std::unique_ptr<Axes3DData> d) : d_(std::move(d)) {}
Axes3D::~Axes3D() = default;

Eigen::Vector3d Axes3D::project(double x, double y, double z) const {
  detail::ensure_layout(d_->fig);
  const P3 p = d_->project(x, y, z);
  return {p.x, p.y, p.z};
}

void Axes3D::surface(const VecX& xs, const VecX& ys, const MatX& Z, Colormap cmap,
                     std::optional<double> vmin, std::optional<double> vmax, bool shading,
                     bool wireframe) {
  detail::require_grid(xs, "xs", 2);
  detail::require_grid(ys, "ys", 2);
  require_shape(Z, ys.size(), xs.size(), "Z");
  if (vmin) require_finite(*vmin, "vmin");
  if (vmax) require_finite(*vmax, "vmax");
  const auto [lo, hi] = detail::finite_range(Z);
  const double v0 = vmin ? *vmin : (std::isfinite(lo) ? lo : 0.0);
  double v1 = vmax ? *vmax : (std::isfinite(hi) ? hi : 1.0);
  if (!vmin && !vmax && v1 == v0) v1 = v0 + 1.0;
  require(v1 > v0, "vmax", "must be greater than vmin");
  const Axes3DData* d = d_.get();
  std::vector<P3> nodes;
  for (Eigen::Index i = 0; i < ys.size(); ++i)
    for (Eigen::Index j = 0; j < xs.size(); ++j)
      if (std::isfinite(Z(i, j))) nodes.push_back(d->project(xs[j], ys[i], Z(i, j)));
  d_->add_footprint(std::move(nodes), false);
  d_->items.push_back([d, xs, ys, Z, cmap, v0, v1, shading, wireframe](Scene& sc) {
    const Eigen::Index nx = xs.size(), ny = ys.size();
    // Project every node once; normals from central differences in box space
    // (so they account for the box's non-uniform scaling).
    std::vector<double> box(static_cast<size_t>(nx * ny * 3));
    std::vector<P3> scr(static_cast<size_t>(nx * ny));
    std::vector<char> ok(static_cast<size_t>(nx * ny));
    auto id = [nx](Eigen::Index i, Eigen::Index j) { return static_cast<size_t>(i * nx + j); };
    for (Eigen::Index i = 0; i < ny; ++i)
      for (Eigen::Index j = 0; j < nx; ++j) {
        const size_t k = id(i, j);
        ok[k] = std::isfinite(Z(i, j));
        if (!ok[k]) continue;
        d->to_box(xs[j], ys[i], Z(i, j), &box[3 * k]);
        scr[k] = d->project_box(&box[3 * k]);
      }
    // The wireframe's line spacing in nodes: at most about 40 lines each way.
    const Eigen::Index si = std::max<Eigen::Index>(1, (ny + 39) / 40), sj = std::max<Eigen::Index>(1, (nx + 39) / 40);
    // In GL the fragment shader draws the wireframe on the faces (from grid
    // coordinates in u, v): thin strokes would add as many small triangles
    // as the faces have, each costly to rasterise with multisampling. It
    // shows the lines where the faces are, so a grid with holes (NaN nodes,
    // where a stroke may run between faces) and the vector output keep the
    // strokes.
    const bool all_ok = std::all_of(ok.begin(), ok.end(), [](char c) { return c != 0; });
    const bool shader_grid = wireframe && all_ok && sc.ops == nullptr;
    std::vector<detail::Vertex> vert(static_cast<size_t>(nx * ny));
    for (Eigen::Index i = 0; i < ny; ++i)
      for (Eigen::Index j = 0; j < nx; ++j) {
        const size_t k = id(i, j);
        if (!ok[k]) continue;
        auto pick = [&](Eigen::Index ii, Eigen::Index jj) -> const double* {
          if (ii < 0 || jj < 0 || ii >= ny || jj >= nx || !ok[id(ii, jj)]) return &box[3 * k];
          return &box[3 * id(ii, jj)];
        };
        const double *xp = pick(i, j + 1), *xm = pick(i, j - 1), *yp = pick(i + 1, j), *ym = pick(i - 1, j);
        const double tx[3] = {xp[0] - xm[0], xp[1] - xm[1], xp[2] - xm[2]};
        const double ty[3] = {yp[0] - ym[0], yp[1] - ym[1], yp[2] - ym[2]};
        double n[3] = {tx[1] * ty[2] - tx[2] * ty[1], tx[2] * ty[0] - tx[0] * ty[2], tx[0] * ty[1] - tx[1] * ty[0]};
        const double nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (nl > 0) for (double& c : n) c /= nl; else { n[0] = n[1] = 0; n[2] = 1; }
        float vn[3];
        d->view_dir(n, vn);
        const Color c = colormap_color(cmap, (Z(i, j) - v0) / (v1 - v0));
        const float gu = shader_grid ? float(double(j) / double(sj)) : 0.0f;
        const float gv = shader_grid ? float(double(i) / double(si)) : 0.0f;
        vert[k] = {float(scr[k].x), float(scr[k].y), float(scr[k].z), vn[0], vn[1], vn[2],
                   float(c.r), float(c.g), float(c.b), 1.0f, gu, gv};
      }
    if (shader_grid) sc.mode = shading ? detail::Mode::lit_grid : detail::Mode::flat_grid;
    else sc.mode = shading ? detail::Mode::lit : detail::Mode::flat;
    auto tri = [&](size_t a, size_t b, size_t c) {
      sc.emit(vert[a]);
      sc.emit(vert[b]);
      sc.emit(vert[c]);
    };
    if (!sc.recording()) sc.verts.reserve(sc.verts.size() + static_cast<size_t>(6 * (nx - 1) * (ny - 1)));
    for (Eigen::Index i = 0; i + 1 < ny; ++i)
      for (Eigen::Index j = 0; j + 1 < nx; ++j) {
        const size_t a = id(i, j), b = id(i, j + 1), c = id(i + 1, j + 1), e = id(i + 1, j);
        const int n_ok = ok[a] + ok[b] + ok[c] + ok[e];
        if (n_ok == 4) {
          tri(a, b, c);
          tri(a, c, e);
        } else if (n_ok == 3) {  // keep the finite corner triangle
          if (!ok[a]) tri(b, c, e);
          else if (!ok[b]) tri(a, c, e);
          else if (!ok[c]) tri(a, b, e);
          else tri(a, b, c);
        }
      }
    if (wireframe && !shader_grid) {
      sc.mode = detail::Mode::flat;
      std::vector<P3> run;
      auto flush = [&]() {
        if (run.size() >= 2) detail::stroke(sc, run, detail::kWireWidth, detail::kWireColor);
        run.clear();
      };
      // Grid lines along rows, then along columns; NaN nodes break them.
      auto add = [&](size_t k) {
        if (!ok[k]) return flush();
        P3 p = scr[k];
        p.z -= kLineBias;
        run.push_back(p);
      };
      for (Eigen::Index i = 0; i < ny; i += si) {
        for (Eigen::Index j = 0; j < nx; ++j) add(id(i, j));
        flush();
      }
      for (Eigen::Index j = 0; j < nx; j += sj) {
        for (Eigen::Index i = 0; i < ny; ++i) add(id(i, j));
        flush();
      }
    }
  });
}

void Axes3D::line(const MatX& P, Color color, double width, const std::string& label) {
  detail::require_points(P, 3, 2, "P");
  require_positive(width, "width");
  make_color(color.r, color.g, color.b, color.a, "color");
  // In front of a surface's wireframe too. Projected when drawn, so a colour
  // bar added later (which refits the box) moves it along.
  d_->add_footprint(detail::projected(*d_, P, 2 * kLineBias), true);
  const Axes3DData* d = d_.get();
  d_->items.push_back([d, P, color, width](Scene& sc) {
    detail::stroke(sc, detail::projected(*d, P, 2 * kLineBias), width, color);
  });
  d_->add_entry(detail::LegendEntry::for_line(label, color, width));
}

void Axes3D::markers(const MatX& P, Color color, double size, MarkerShape shape,
                     const std::string& label) {
  detail::require_points(P, 3, 1, "P");
  require_positive(size, "size");
  make_color(color.r, color.g, color.b, color.a, "color");
  d_->add_footprint(detail::projected(*d_, P, 3 * kLineBias), false);
  const Axes3DData* d = d_.get();
  d_->items.push_back([d, P, color, size, shape](Scene& sc) {
    for (const P3& p : detail::projected(*d, P, 3 * kLineBias)) detail::marker(sc, p, size, shape, color);
  });
  d_->add_entry(detail::LegendEntry::for_marker(label, color, size, shape));
}

void Axes3D::voxels(const VecX& xs, const VecX& ys, const VecX& zs,
                    const std::vector<std::uint8_t>& occupied, Color color, double alpha) {
  detail::require_grid(xs, "xs", 1);
  detail::require_grid(ys, "ys", 1);
  detail::require_grid(zs, "zs", 1);
  const size_t nx = static_cast<size_t>(xs.size()), ny = static_cast<size_t>(ys.size()),
               nz = static_cast<size_t>(zs.size());
  require(occupied.size() == nx * ny * nz, "occupied",
          "expected " + std::to_string(nx * ny * nz) + " cells (len(xs) * len(ys) * len(zs)), got " +
              std::to_string(occupied.size()));
  make_color(color.r, color.g, color.b, 1.0, "color");
  require_finite(alpha, "alpha");
  require(alpha >= 0.0 && alpha <= 1.0, "alpha", "must be in [0, 1]");
  const std::vector<double> ex = detail::cell_edges(xs), ey = detail::cell_edges(ys), ez = detail::cell_edges(zs);
  const Axes3DData* d = d_.get();
  const Color col{color.r, color.g, color.b, alpha};
  std::vector<P3> centres;
  for (size_t k = 0; k < nz; ++k)
    for (size_t j = 0; j < ny; ++j)
      for (size_t i = 0; i < nx; ++i)
        if (occupied[i + nx * (j + ny * k)]) centres.push_back(d->project(xs[long(i)], ys[long(j)], zs[long(k)]));
  d_->add_footprint(std::move(centres), false);
  d_->items.push_back([d, ex, ey, ez, occupied, nx, ny, nz, col](Scene& sc) {
    auto occ = [&](long i, long j, long k) {
      if (i < 0 || j < 0 || k < 0 || i >= long(nx) || j >= long(ny) || k >= long(nz)) return false;
      return occupied[size_t(i) + nx * (size_t(j) + ny * size_t(k))] != 0;
    };
    struct Face {
      detail::Vertex v[4];
      float depth;
    };
    std::vector<Face> faces;
    const double* e[3] = {ex.data(), ey.data(), ez.data()};
    for (size_t k = 0; k < nz; ++k)
      for (size_t j = 0; j < ny; ++j)
        for (size_t i = 0; i < nx; ++i) {
          if (!occ(long(i), long(j), long(k))) continue;
          const size_t idx[3] = {i, j, k};
          for (int a = 0; a < 3; ++a)
            for (int s : {-1, 1}) {
              long n[3] = {long(i), long(j), long(k)};
              n[a] += s;
              if (occ(n[0], n[1], n[2])) continue;  // hidden between two cells
              const int b = (a + 1) % 3, c = (a + 2) % 3;
              double nb[3] = {0, 0, 0};
              nb[a] = s;
              float vn[3];
              d->view_dir(nb, vn);
              Face f;
              float depth = 0;
              for (int q = 0; q < 4; ++q) {
                double p[3];
                p[a] = e[a][idx[a] + (s > 0 ? 1 : 0)];
                p[b] = e[b][idx[b] + ((q == 1 || q == 2) ? 1 : 0)];
                p[c] = e[c][idx[c] + ((q >= 2) ? 1 : 0)];
                const P3 pr = d->project(p[0], p[1], p[2]);
                f.v[q] = {float(pr.x), float(pr.y), float(pr.z), vn[0], vn[1], vn[2],
                          float(col.r), float(col.g), float(col.b), float(col.a), 0, 0};
                depth += float(pr.z);
              }
              f.depth = depth;
              faces.push_back(f);
            }
        }
    const bool translucent = col.a < 1.0;
    if (translucent) {
      // Far to near, and no depth writes, so blending composes correctly.
      std::sort(faces.begin(), faces.end(), [](const Face& p, const Face& q) { return p.depth > q.depth; });
      sc.depth_write = false;
    }
    sc.mode = detail::Mode::lit;
    for (const Face& f : faces) {
      for (int q : {0, 1, 2, 0, 2, 3}) sc.emit(f.v[q]);
    }
  });
}

void Axes3D::colorbar(Colormap cmap, double vmin, double vmax, const std::string& label) {
  require_finite(vmin, "vmin");
  require_finite(vmax, "vmax");
  require(vmax > vmin, "vmax", "must be greater than vmin");
  d_->colorbar = detail::Colorbar{cmap, vmin, vmax, label};
  // The bar takes its room from the right of the rectangle; the layout
  // refits the box into the rest (Axes3DData::refit).
  detail::mark_stale(d_->fig);
}

void Axes3D::legend(LegendLoc loc) {
  d_->legend = loc;
  detail::mark_stale(d_->fig);
}

}  // namespace render
}  // namespace motionlab
