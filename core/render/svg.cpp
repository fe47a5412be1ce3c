// Vector output: the recorded operations of a figure as an SVG document.
//
// The figure is drawn once into the Scene with recording on, so the SVG has
// exactly the primitives, colours, text and placement of the PNG (text is
// measured by the same font). What GL does per fragment is done per
// primitive here: lit triangles get the shader's lighting at their mean
// normal, and depth-tested runs are drawn far to near.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <sstream>
#include <tuple>

#include "scene.hpp"

namespace motionlab {
namespace render {
namespace detail {

void Scene::light(double& lx, double& ly, double& lz) {
  // Slightly above and left of the viewer (view space, z to the eye): the
  // three visible faces of an axis-aligned cube read differently.
  const double x = -0.15, y = 0.4, z = 0.9, n = std::sqrt(x * x + y * y + z * z);
  lx = x / n;
  ly = y / n;
  lz = z / n;
}

void Scene::record_vertex(const Vertex& v) {
  pending[npending++] = v;
  if (npending < 3) return;
  npending = 0;
  VecOp& op = record(VecOp::Kind::triangle);
  double r = 0, g = 0, b = 0, a = 0, nx = 0, ny = 0, nz = 0, z = 0;
  for (const Vertex& q : pending) {
    op.pts.push_back({q.x, q.y, q.z});
    r += q.r, g += q.g, b += q.b, a += q.a;
    nx += q.nx, ny += q.ny, nz += q.nz;
    z += q.z;
  }
  Color c{r / 3, g / 3, b / 3, a / 3};
  if (mode == Mode::lit) {
    double lx, ly, lz;
    light(lx, ly, lz);
    const double n = std::sqrt(nx * nx + ny * ny + nz * nz);
    const double d = n > 0 ? std::abs((nx * lx + ny * ly + nz * lz) / n) : 1.0;
    const double f = kAmbient + (1.0 - kAmbient) * d;
    c.r *= f, c.g *= f, c.b *= f;
  }
  op.fill = c;
  op.z = z / 3;
}

namespace {

// Shortest text of a coordinate at a hundredth of a pixel.
std::string num(double v) {
  if (!std::isfinite(v)) v = 0.0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s(buf);
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

int channel(double c) { return static_cast<int>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0)); }

std::string rgb(const Color& c) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", channel(c.r), channel(c.g), channel(c.b));
  return buf;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default:
        // Control characters are not allowed in XML 1.0 text.
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n') out += ' ';
        else out += ch;
    }
  }
  return out;
}

void paint(std::ostringstream& o, const char* what, const Color& c) {
  o << ' ' << what << "=\"" << rgb(c) << '"';
  if (c.a < 1.0) o << ' ' << what << "-opacity=\"" << num(std::clamp(c.a, 0.0, 1.0)) << '"';
}

void path_data(std::ostringstream& o, const std::vector<P3>& pts, bool closed) {
  o << " d=\"";
  for (size_t k = 0; k < pts.size(); ++k) o << (k ? " L" : "M") << num(pts[k].x) << ' ' << num(pts[k].y);
  if (closed) o << " Z";
  o << '"';
}

std::string base64(const std::vector<std::uint8_t>& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (unsigned(in[i]) << 16) | (unsigned(in[i + 1]) << 8) | in[i + 2];
    out += k[(v >> 18) & 63], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += k[v & 63];
  }
  if (i + 1 == in.size()) {
    const unsigned v = unsigned(in[i]) << 16;
    out += k[(v >> 18) & 63], out += k[(v >> 12) & 63], out += "==";
  } else if (i + 2 == in.size()) {
    const unsigned v = (unsigned(in[i]) << 16) | (unsigned(in[i + 1]) << 8);
    out += k[(v >> 18) & 63], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += '=';
  }
  return out;
}

void write_op(std::ostringstream& o, const VecOp& op, const std::string& family) {
  // The role lets readers (and the layout tests) tell data from decoration.
  const std::string cls = op.role ? std::string(" class=\"") + op.role + "\"" : std::string();
  switch (op.kind) {
    case VecOp::Kind::path: {
      o << "<path" << cls;
      path_data(o, op.pts, op.closed);
      if (op.fill) paint(o, "fill", *op.fill);
      else o << " fill=\"none\"";
      if (op.stroke) {
        paint(o, "stroke", *op.stroke);
        o << " stroke-width=\"" << num(op.width) << "\" stroke-linejoin=\"miter\" stroke-miterlimit=\"3\"";
        if (op.style == LineStyle::dashed) {
          o << " stroke-dasharray=\"" << num(std::max(4.0, 3.7 * op.width)) << ' '
            << num(std::max(2.5, 1.6 * op.width)) << "\" stroke-linecap=\"butt\"";
        } else if (op.style == LineStyle::dotted) {
          o << " stroke-dasharray=\"0 " << num(op.width + std::max(2.0, 1.6 * op.width))
            << "\" stroke-linecap=\"round\"";
        } else {
          o << " stroke-linecap=\"" << (op.square_caps && !op.closed ? "square" : "butt") << '"';
        }
      }
      o << "/>\n";
      break;
    }
    case VecOp::Kind::triangle: {
      o << "<path" << cls;
      path_data(o, op.pts, true);
      paint(o, "fill", *op.fill);
      // A hairline of the same colour closes the anti-aliasing seams between
      // the triangles of a mesh (only where it cannot darken an overlap).
      if (op.fill->a >= 1.0) o << " stroke=\"" << rgb(*op.fill) << "\" stroke-width=\"0.5\" stroke-linejoin=\"round\"";
      o << "/>\n";
      break;
    }
    case VecOp::Kind::image: {
      const P3& a = op.pts[0];
      const P3& b = op.pts[1];
      const std::vector<std::uint8_t> png = encode_png_rgba(op.image_w, op.image_h, op.rgba);
      o << "<image" << cls << " x=\"" << num(std::min(a.x, b.x)) << "\" y=\"" << num(std::min(a.y, b.y)) << "\" width=\""
        << num(std::abs(b.x - a.x)) << "\" height=\"" << num(std::abs(b.y - a.y))
        << "\" preserveAspectRatio=\"none\" style=\"image-rendering:pixelated\" xlink:href=\"data:image/png;base64,"
        << base64(png) << "\"/>\n";
      break;
    }
    case VecOp::Kind::text: {
      o << "<text" << cls;
      if (op.vertical)
        o << " transform=\"translate(" << num(op.x) << ' ' << num(op.y) << ") rotate(-90)\"";
      else
        o << " x=\"" << num(op.x) << "\" y=\"" << num(op.y) << '"';
      o << " font-family=\"" << xml_escape(family) << "\" font-size=\"" << num(op.size) << '"';
      // Same advance as the raster font, so anchors and layout agree.
      if (op.advance > 0) o << " textLength=\"" << num(op.advance) << "\" lengthAdjust=\"spacingAndGlyphs\"";
      paint(o, "fill", op.fill ? *op.fill : Color{});
      o << " xml:space=\"preserve\">" << xml_escape(op.text) << "</text>\n";
      break;
    }
  }
}

}  // namespace

std::string write_svg(const std::vector<VecOp>& ops, int width, int height, const Color& background,
                      const std::string& font_family) {
  // Painter's order: runs of depth-tested ops are drawn far (large z) to near.
  std::vector<size_t> order(ops.size());
  std::iota(order.begin(), order.end(), size_t{0});
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j < order.size() && ops[order[j]].depth) ++j;
    if (j > i) {
      std::stable_sort(order.begin() + i, order.begin() + j,
                       [&](size_t a, size_t b) { return ops[a].z > ops[b].z; });
      i = j;
    } else {
      ++i;
    }
  }
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" version=\"1.1\" width=\"" << width << "\" height=\""
    << height << "\" viewBox=\"0 0 " << width << ' ' << height << "\">\n";
  // Clip rectangles, one definition each.
  std::map<std::tuple<int, int, int, int>, int> clip_id;
  for (const VecOp& op : ops)
    if (op.clip.on) clip_id.emplace(std::make_tuple(op.clip.x, op.clip.y, op.clip.w, op.clip.h), 0);
  if (!clip_id.empty()) {
    o << "<defs>\n";
    int k = 0;
    for (auto& [rect, id] : clip_id) {
      id = k++;
      o << "<clipPath id=\"clip" << id << "\"><rect x=\"" << std::get<0>(rect) << "\" y=\"" << std::get<1>(rect)
        << "\" width=\"" << std::max(0, std::get<2>(rect)) << "\" height=\"" << std::max(0, std::get<3>(rect))
        << "\"/></clipPath>\n";
    }
    o << "</defs>\n";
  }
  if (background.a > 0) {
    o << "<rect x=\"0\" y=\"0\" width=\"" << width << "\" height=\"" << height << '"';
    paint(o, "fill", background);
    o << "/>\n";
  }
  int open = -1;  // clip group currently open
  for (size_t i : order) {
    const VecOp& op = ops[i];
    const int want = op.clip.on ? clip_id[std::make_tuple(op.clip.x, op.clip.y, op.clip.w, op.clip.h)] : -1;
    if (want != open) {
      if (open >= 0) o << "</g>\n";
      if (want >= 0) o << "<g clip-path=\"url(#clip" << want << ")\">\n";
      open = want;
    }
    write_op(o, op, font_family);
  }
  if (open >= 0) o << "</g>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace detail
}  // namespace render
}  // namespace motionlab
