// MEX commands of the ml_plot_* figures: potential fields (contours and
// arrows), paths, planar arms and occupancy maps drawn by motionlab's own
// renderer (render.hpp), so an Octave figure never needs Octave's graphics
// toolkit. The look follows the Python figures (motionlab/figures/style.py
// and the paper figure modules): a start is a black disc and a goal a black
// star on a white halo, a path C3, point obstacles black crosses, circles
// grey discs, arms thick lines with joint discs and a square tip, maps grey
// (free 1, inflated margin 0.82, unknown 0.55, occupied 0.25).
//
// Every command takes its positional arguments, then an optional file name
// (present when an odd number of arguments follows the positional ones),
// then name/value options. With a file (.png or .svg) it writes the figure
// and returns the file name; without one it returns the image as an
// H x W x 3 uint8 array.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "mex_args.hpp"
#include "mex_types.hpp"
#include "mexutil.hpp"
#include "motionlab/render.hpp"

using namespace motionlab;
using namespace motionlab_mex;
namespace mr = motionlab::render;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A start or goal marker sits on a white marker this many pixels larger.
constexpr double kHalo = 5.0;

// ---- arguments ---------------------------------------------------------------
std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

struct Call {
  std::string file;  // empty: return the image
  Options opts;
};

const std::vector<std::string> kCommon = {"title", "xlabel", "ylabel", "size", "xlim", "ylim",
                                          "legend", "dpi", "grid"};

std::vector<std::string> known(std::vector<std::string> own) {
  own.insert(own.end(), kCommon.begin(), kCommon.end());
  return own;
}

// Splits the arguments after the `npos` positional ones into the optional
// file name and the name/value options.
Call split_call(int nrhs, const mxArray* prhs[], int npos, const char* cmd,
                const std::vector<std::string>& known) {
  if (nrhs < npos) need_args(nrhs, npos, npos, cmd);
  const int rest = nrhs - npos;
  std::string file;
  int first = npos;
  if (rest % 2 == 1) {
    const mxArray* a = prhs[npos];
    if (!(mxIsEmpty(a) && (mxIsChar(a) || mxIsDouble(a)))) {
      file = arg_string(a, "file");
      // an option name without its value, not a file
      if (std::find(known.begin(), known.end(), file) != known.end())
        invalid("options", "expected name/value pairs (a file name ending in .png or .svg may come first), got an odd "
                           "number of arguments starting with '" + file + "'");
      if (file.empty()) invalid("file", "must be a file name ending in .png or .svg (or '' for the image)");
      const std::string ext = lower(file.substr(file.size() >= 4 ? file.size() - 4 : 0));
      if (ext != ".png" && ext != ".svg") invalid("file", "must end in .png or .svg, got '" + file + "'");
    }
    first = npos + 1;
  }
  Call c{file, Options(nrhs, prhs, first)};
  c.opts.check_known(known);
  return c;
}

MatX opt_points(const Options& o, const char* name, Eigen::Index cols = 2) {
  const mxArray* a = o.get(name);
  if (a == nullptr || mxIsEmpty(a)) return MatX(0, cols);
  return MatX(arg_matrix(a, name, -1, cols));
}

// A 1 x 2 point option, or none.
bool opt_point(const Options& o, const char* name, Vec2& p) {
  const mxArray* a = o.get(name);
  if (a == nullptr || mxIsEmpty(a)) return false;
  p = arg_vector(a, name, 2);
  return true;
}

bool opt_limits(const Options& o, const char* name, double& lo, double& hi) {
  const mxArray* a = o.get(name);
  if (a == nullptr || mxIsEmpty(a)) return false;
  const auto v = arg_vector(a, name, 2);
  if (!(v[0] < v[1])) invalid(name, "must be [lo hi] with lo < hi");
  lo = v[0];
  hi = v[1];
  return true;
}

std::string opt_string(const Options& o, const char* name, const std::string& dflt) {
  const mxArray* a = o.get(name);
  return a ? arg_string(a, name) : dflt;
}

int opt_count(const Options& o, const char* name, int dflt, int lo, int hi) {
  const int v = int_option(o, name, dflt);
  if (v < lo || v > hi)
    invalid(name, "must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " +
                      std::to_string(v));
  return v;
}

// A path argument: a k x 2 matrix, or a struct with a `path` field (the
// result of ml_plan_gradient, ml_astar, ml_navigate, ...). `label` gets a
// legend text ("path (reached, 165 points)" for a result with a status).
MatX path_arg(const mxArray* a, const std::string& name, std::string& label) {
  if (a != nullptr && mxIsStruct(a)) {
    if (mxGetNumberOfElements(a) != 1) invalid(name, "must be one path struct, not a struct array");
    const mxArray* p = mxGetField(a, 0, "path");
    if (p == nullptr) invalid(name, "a struct needs a field 'path' (k x 2 points)");
    MatX P(arg_matrix(p, (name + ".path").c_str(), -1, 2));
    const mxArray* st = mxGetField(a, 0, "status");
    label = "path";
    if (st != nullptr && mxIsChar(st))
      label += " (" + arg_string(st, (name + ".status").c_str()) + ", " + std::to_string(P.rows()) + " points)";
    return P;
  }
  label = "path";
  return MatX(arg_matrix(a, name.c_str(), -1, 2));
}

// One or several paths (a cell array of paths).
std::vector<std::pair<MatX, std::string>> paths_arg(const mxArray* a, const std::string& name) {
  std::vector<std::pair<MatX, std::string>> out;
  if (a == nullptr || (mxIsEmpty(a) && !mxIsCell(a))) return out;
  if (mxIsCell(a)) {
    const size_t n = mxGetNumberOfElements(a);
    for (size_t i = 0; i < n; ++i) {
      std::string label;
      MatX P = path_arg(mxGetCell(a, i), name + "{" + std::to_string(i + 1) + "}", label);
      out.emplace_back(std::move(P), label);
    }
  } else {
    std::string label;
    MatX P = path_arg(a, name, label);
    out.emplace_back(std::move(P), label);
  }
  for (const auto& p : out)
    if (p.first.rows() < 1) invalid(name, "a path needs at least one point");
  return out;
}

// 'labels': a string (one path) or a cell array of strings, one per item.
void apply_labels(const Options& o, std::vector<std::string>& labels) {
  const mxArray* a = o.get("labels");
  if (a == nullptr) return;
  std::vector<std::string> given;
  if (mxIsCell(a)) {
    for (size_t i = 0; i < mxGetNumberOfElements(a); ++i)
      given.push_back(arg_string(mxGetCell(a, i), ("labels{" + std::to_string(i + 1) + "}").c_str()));
  } else {
    given.push_back(arg_string(a, "labels"));
  }
  if (given.size() != labels.size())
    invalid("labels", "expected " + std::to_string(labels.size()) + " labels, got " + std::to_string(given.size()));
  labels = given;
}

// ---- the figure and its common options ------------------------------------
struct Plot {
  std::unique_ptr<mr::Figure> fig;
  mr::Axes2D* ax = nullptr;
  std::string legend = "best";
  double scale = 1.0;
};

// Figure and axes from the common options; (x0, x1, y0, y1) are the default
// limits (NaN: the data's extent).
Plot make_plot(const Call& c, const std::string& title, const std::string& xlabel, const std::string& ylabel,
               double x0, double x1, double y0, double y1, bool grid_default) {
  const Options& o = c.opts;
  int w = 640, h = 480;
  if (const mxArray* s = o.get("size")) {
    const auto v = arg_vector(s, "size", 2);
    for (int k = 0; k < 2; ++k)
      if (v[k] != std::floor(v[k]) || v[k] < 16 || v[k] > 8192)
        invalid("size", "must be [width height], whole numbers of pixels in 16..8192");
    w = static_cast<int>(v[0]);
    h = static_cast<int>(v[1]);
  }
  Plot p;
  if (const mxArray* d = o.get("dpi")) {
    const double dpi = arg_scalar(d, "dpi");
    if (!(dpi > 0.0)) invalid("dpi", "must be positive");
    if (ends_with(lower(c.file), ".svg")) invalid("dpi", "only PNG output has a resolution (SVG is vector)");
    p.scale = dpi / 100.0;  // a figure is width / 100 inches wide, as in Python's save(dpi=...)
    if (p.scale < 0.05 || p.scale > 16.0) invalid("dpi", "must be in 5..1600");
  }
  if (const mxArray* l = o.get("legend")) {
    if (mxIsLogical(l)) {
      p.legend = arg_bool(l, "legend") ? "best" : "none";
    } else {
      p.legend = arg_string(l, "legend");
      if (p.legend != "none") mr::parse_legend_loc(p.legend, "legend");
    }
  }
  mr::Axes2DOptions ao;
  ao.title = opt_string(o, "title", title);
  ao.xlabel = opt_string(o, "xlabel", xlabel);
  ao.ylabel = opt_string(o, "ylabel", ylabel);
  ao.grid = o.flag("grid", grid_default);
  ao.equal_aspect = true;  // every ml_plot_* figure is a workspace: x and y in one unit
  if (opt_limits(o, "xlim", ao.xmin, ao.xmax)) {
    ao.xmode = mr::Limits::given;
  } else if (std::isfinite(x0) && std::isfinite(x1) && x0 < x1) {
    ao.xmin = x0; ao.xmax = x1; ao.xmode = mr::Limits::given;
  } else {
    ao.xmode = mr::Limits::data;
  }
  if (opt_limits(o, "ylim", ao.ymin, ao.ymax)) {
    ao.ymode = mr::Limits::given;
  } else if (std::isfinite(y0) && std::isfinite(y1) && y0 < y1) {
    ao.ymin = y0; ao.ymax = y1; ao.ymode = mr::Limits::given;
  } else {
    ao.ymode = mr::Limits::data;
  }
  p.fig = std::make_unique<mr::Figure>(w, h);
  p.ax = &p.fig->axes(ao);
  return p;
}

void add_legend(Plot& p) {
  if (p.legend != "none") p.ax->legend(mr::parse_legend_loc(p.legend, "legend"));
}

// Draws with build(lim) over the domain lim; when equal aspect widened the
// axes beyond it (and no limits were given), draws again over the widened
// limits, so contours and arrows reach the frame instead of leaving bands.
template <class Build>
Plot fill_axes(const Options& o, double lim[4], Build build) {
  Plot p = build(lim);
  if (o.get("xlim") || o.get("ylim")) return p;
  const auto xl = p.ax->xlim(), yl = p.ax->ylim();
  const double tol = 1e-9 * std::max(lim[1] - lim[0], lim[3] - lim[2]);
  if (xl.first < lim[0] - tol || xl.second > lim[1] + tol || yl.first < lim[2] - tol || yl.second > lim[3] + tol) {
    lim[0] = xl.first; lim[1] = xl.second; lim[2] = yl.first; lim[3] = yl.second;
    p = build(lim);
  }
  return p;
}

// Writes the file (returning its name) or returns the pixels.
mxArray* finish(Plot& p, const Call& c) {
  if (!c.file.empty()) {
    const std::string ext = lower(c.file);
    try {
      if (ends_with(ext, ".svg")) {
        p.fig->save_svg(c.file);
      } else if (ends_with(ext, ".png")) {
        p.fig->save_png(c.file, p.scale);
      } else {
        invalid("file", "must end in .png or .svg, got '" + c.file + "'");
      }
    } catch (const std::invalid_argument& e) {
      // the renderer names its argument "path"; here it is "file"
      std::string m = e.what();
      if (m.rfind("path:", 0) == 0) m = "file:" + m.substr(5);
      throw std::invalid_argument(m);
    }
    return to_mx(c.file);
  }
  const mr::Image img = p.fig->render(p.scale);
  const mwSize dims[3] = {static_cast<mwSize>(img.height), static_cast<mwSize>(img.width), 3};
  mxArray* out = mxCreateNumericArray(3, dims, mxUINT8_CLASS, mxREAL);
  auto* dst = static_cast<std::uint8_t*>(mxGetData(out));
  const size_t H = img.height, W = img.width;
  for (size_t r = 0; r < H; ++r)
    for (size_t col = 0; col < W; ++col)
      for (size_t ch = 0; ch < 3; ++ch) dst[r + H * (col + W * ch)] = img.pixels[(r * W + col) * 3 + ch];
  return out;
}

// ---- drawing pieces shared by the commands --------------------------------
mr::Color C(const char* spec) { return mr::parse_color(spec); }

void mark(mr::Axes2D& ax, const Vec2& p, mr::MarkerShape shape, double size, const std::string& label) {
  MatX P(1, 2);
  P << p.x(), p.y();
  ax.markers(P, C("w"), size + kHalo, shape);  // halo first, unlabelled
  ax.markers(P, C("k"), size, shape, label);
}
void mark_start(mr::Axes2D& ax, const Vec2& p) { mark(ax, p, mr::MarkerShape::circle, 11.0, "start"); }
void mark_goal(mr::Axes2D& ax, const Vec2& p) { mark(ax, p, mr::MarkerShape::star, 17.0, "goal"); }

// The path colours: C3 first (the Python figures' path colour), then the cycle.
mr::Color path_color(size_t i) {
  static const char* order[] = {"C3", "C0", "C2", "C1", "C4", "C5", "C6", "C7", "C8", "C9"};
  return C(order[i % 10]);
}

// Point obstacles (k x 2) as black crosses, circles (k x 3) as grey discs.
void draw_obstacles(mr::Axes2D& ax, const MatX& obs) {
  if (obs.rows() == 0) return;
  if (obs.cols() == 3) {
    for (Eigen::Index i = 0; i < obs.rows(); ++i)
      ax.circle(Vec2(obs(i, 0), obs(i, 1)), obs(i, 2), mr::Color{0.35, 0.35, 0.35, 1.0}, C("k"), 1.5,
                i == 0 ? "obstacles" : "");
  } else {
    ax.markers(obs.leftCols(2), C("k"), 11.0, mr::MarkerShape::cross, "obstacles");
  }
}

void draw_segments(mr::Axes2D& ax, const MatX& segs) {
  for (Eigen::Index i = 0; i < segs.rows(); ++i) {
    MatX P(2, 2);
    P << segs(i, 0), segs(i, 1), segs(i, 2), segs(i, 3);
    ax.line(P, C("k"), 4.0, mr::LineStyle::solid, i == 0 ? "obstacles" : "");
  }
}

// A point field or a line-obstacle field, told apart by its fields.
struct AnyField {
  bool line = false;
  std::unique_ptr<PotentialField> pf;
  std::unique_ptr<LineObstacleField> lf;

  Vec2 goal() const { return line ? lf->goal() : pf->goal(); }
  // U and the force -grad U at n points.
  void eval(const VecX& x, const VecX& y, VecX& U, VecX* Fx, VecX* Fy, FieldPart part = FieldPart::total) const {
    const Eigen::Index n = x.size();
    U.resize(n);
    if (Fx) { Fx->resize(n); Fy->resize(n); }
    if (line) {
      lf->evaluate(x.data(), y.data(), n, U.data(), Fx ? Fx->data() : nullptr, Fy ? Fy->data() : nullptr, part);
      if (Fx) { *Fx = -*Fx; *Fy = -*Fy; }  // the line field returns the gradient
    } else {
      pf->evaluate(x.data(), y.data(), n, U.data(), Fx ? Fx->data() : nullptr, Fy ? Fy->data() : nullptr, part);
    }
  }
  // Extent of the goal and the obstacles: (xmin, xmax, ymin, ymax).
  void extent(double e[4]) const {
    const Vec2 g = goal();
    e[0] = e[1] = g.x();
    e[2] = e[3] = g.y();
    auto add = [&](double x, double y, double r) {
      e[0] = std::min(e[0], x - r); e[1] = std::max(e[1], x + r);
      e[2] = std::min(e[2], y - r); e[3] = std::max(e[3], y + r);
    };
    if (line) {
      const MatX S = lf->segments_matrix();
      for (Eigen::Index i = 0; i < S.rows(); ++i) { add(S(i, 0), S(i, 1), 0); add(S(i, 2), S(i, 3), 0); }
    } else {
      const MatX O = pf->obstacles();
      for (Eigen::Index i = 0; i < O.rows(); ++i) add(O(i, 0), O(i, 1), O.cols() == 3 ? O(i, 2) : 0.0);
    }
  }
  void draw_obstacles(mr::Axes2D& ax) const {
    if (line) draw_segments(ax, lf->segments_matrix());
    else ::draw_obstacles(ax, pf->obstacles());
  }
};

AnyField field_arg(const mxArray* a, const char* name) {
  AnyField f;
  if (is_handle_object(a)) {  // a live field: drawn from a copy
    if (mxIsClass(a, "MlLineObstacleField")) {
      f.line = true;
      f.lf = std::make_unique<LineObstacleField>(lfield_arg(a, name)->value);
    } else {
      f.pf = std::make_unique<PotentialField>(pfield_arg(a, name)->value);
    }
    return f;
  }
  if (a != nullptr && mxIsStruct(a) && mxGetField(a, 0, "segments") != nullptr) {
    f.line = true;
    f.lf = std::make_unique<LineObstacleField>(lfield_from_struct(a, name));
  } else {
    if (a == nullptr || !mxIsStruct(a))
      invalid(name, "must be a field struct (from ml_potential_field or ml_line_obstacle_field)");
    f.pf = std::make_unique<PotentialField>(field_from_struct(a));
  }
  return f;
}

// Default domain of a field figure: the goal, the obstacles and the given
// points, 10 % wider each side (paper 001's 0..100 scene gives -10..110).
void field_domain(const AnyField& f, const std::vector<const MatX*>& extra, const Options& o, double lim[4]) {
  f.extent(lim);
  for (const MatX* P : extra)
    for (Eigen::Index i = 0; i < P->rows(); ++i) {
      lim[0] = std::min(lim[0], (*P)(i, 0)); lim[1] = std::max(lim[1], (*P)(i, 0));
      lim[2] = std::min(lim[2], (*P)(i, 1)); lim[3] = std::max(lim[3], (*P)(i, 1));
    }
  double pad = 0.1 * std::max(lim[1] - lim[0], lim[3] - lim[2]);
  if (!(pad > 0.0)) pad = 1.0;
  lim[0] -= pad; lim[1] += pad; lim[2] -= pad; lim[3] += pad;
  opt_limits(o, "xlim", lim[0], lim[1]);
  opt_limits(o, "ylim", lim[2], lim[3]);
}

VecX linspace(double a, double b, int n) { return VecX::LinSpaced(n, a, b); }

// Contours of the field over lim (n x n nodes) on ax, with the colour bar.
// Returns nothing; options 'levels', 'cap', 'colormap', 'colorbar', 'n'.
void draw_field_contours(mr::Axes2D& ax, const AnyField& f, const double lim[4], const Options& o) {
  const int n = opt_count(o, "n", 121, 2, 1000);
  const VecX xs = linspace(lim[0], lim[1], n), ys = linspace(lim[2], lim[3], n);
  VecX X(n * n), Y(n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) { X(i * n + j) = xs(j); Y(i * n + j) = ys(i); }
  VecX U, Ua;
  f.eval(X, Y, U, nullptr, nullptr);
  double umin = std::numeric_limits<double>::infinity(), umax = -umin;
  for (Eigen::Index k = 0; k < U.size(); ++k)
    if (std::isfinite(U(k))) { umin = std::min(umin, U(k)); umax = std::max(umax, U(k)); }
  if (!std::isfinite(umin)) invalid("f", "the potential is not finite anywhere on the plotted domain");
  // Display cap: a point obstacle's repulsion is unbounded, so the picture
  // clips U at the attractive part's largest value on the domain (the bowl
  // around the goal then spans the colours, as in the Python figures).
  double cap = umax;
  if (!f.line) {
    f.eval(X, Y, Ua, nullptr, nullptr, FieldPart::attractive);
    const double amax = Ua.maxCoeff();
    if (std::isfinite(amax) && amax > umin) cap = std::min(umax, amax);
  }
  if (const mxArray* a = o.get("cap")) {
    cap = arg_scalar(a, "cap");
    if (!(cap > umin)) invalid("cap", "must be above the smallest potential on the domain");
  }
  if (!(cap > umin)) cap = umin + 1.0;  // a flat field: one colour, no lines
  MatX Z(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = U(i * n + j);
      Z(i, j) = std::isnan(u) ? kNaN : std::min(u, cap);
    }
  const mr::Colormap cmap = mr::parse_colormap(opt_string(o, "colormap", "viridis"), "colormap");
  const mxArray* lv = o.get("levels");
  if (lv != nullptr && mxGetNumberOfElements(lv) > 1) {
    const auto v = arg_vector(lv, "levels");
    ax.contour(xs, ys, Z, std::vector<double>(v.data(), v.data() + v.size()), cmap, 1.2, umin, cap);
  } else {
    ax.contour(xs, ys, Z, opt_count(o, "levels", 30, 1, 1000), cmap, 1.2, umin, cap);
  }
  if (o.flag("colorbar", true)) ax.colorbar(cmap, umin, cap, "U");
}

// ---- commands -----------------------------------------------------------------

// plot_field(f, [file], 'start', s, 'path', P, 'n', n, 'levels', L, 'cap', c,
//            'colormap', name, 'colorbar', tf, + common options)
void cmd_plot_field(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  Call c = split_call(nrhs, prhs, 1, "plot_field", known({"start", "path", "n", "levels", "cap", "colormap", "colorbar"}));
  const AnyField f = field_arg(prhs[0], "f");
  Vec2 start;
  const bool has_start = opt_point(c.opts, "start", start);
  const auto paths = paths_arg(c.opts.get("path"), "path");
  MatX S(has_start ? 1 : 0, 2);
  if (has_start) S << start.x(), start.y();
  std::vector<const MatX*> extra{&S};
  for (const auto& p : paths) extra.push_back(&p.first);
  double lim[4];
  field_domain(f, extra, c.opts, lim);
  Plot p = fill_axes(c.opts, lim, [&](const double L[4]) {
    Plot q = make_plot(c, "potential field", "x", "y", L[0], L[1], L[2], L[3], false);
    draw_field_contours(*q.ax, f, L, c.opts);
    for (size_t i = 0; i < paths.size(); ++i)
      q.ax->line(paths[i].first, path_color(i), 2.5, mr::LineStyle::solid, paths[i].second);
    f.draw_obstacles(*q.ax);
    if (has_start) mark_start(*q.ax, start);
    mark_goal(*q.ax, f.goal());
    add_legend(q);
    return q;
  });
  plhs[0] = finish(p, c);
}

// plot_quiver(f, [file], 'n', n, 'normalize', tf, 'start', s, 'path', P, + common)
void cmd_plot_quiver(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  Call c = split_call(nrhs, prhs, 1, "plot_quiver", known({"start", "path", "n", "normalize", "color"}));
  const AnyField f = field_arg(prhs[0], "f");
  Vec2 start;
  const bool has_start = opt_point(c.opts, "start", start);
  const auto paths = paths_arg(c.opts.get("path"), "path");
  MatX S(has_start ? 1 : 0, 2);
  if (has_start) S << start.x(), start.y();
  std::vector<const MatX*> extra{&S};
  for (const auto& p : paths) extra.push_back(&p.first);
  double lim[4];
  field_domain(f, extra, c.opts, lim);
  const int n = opt_count(c.opts, "n", 20, 2, 200);
  const bool unit = c.opts.flag("normalize", true);
  const mr::Color color = mr::parse_color(opt_string(c.opts, "color", "C0"), "color");
  Plot p = fill_axes(c.opts, lim, [&](const double L[4]) {
    // Square cells, n across the shorter side, one arrow centred on each
    // cell's centre, so none sticks out of the axes (as Python's paper 001
    // figure 7 does on its square domain).
    const double h = std::min(L[1] - L[0], L[3] - L[2]) / n;
    const int nx = std::max(1, static_cast<int>(std::floor((L[1] - L[0]) / h + 1e-9)));
    const int ny = std::max(1, static_cast<int>(std::floor((L[3] - L[2]) / h + 1e-9)));
    const double x0 = 0.5 * (L[0] + L[1]) - 0.5 * nx * h, y0 = 0.5 * (L[2] + L[3]) - 0.5 * ny * h;
    VecX X(nx * ny), Y(nx * ny), U, Fx, Fy;
    for (int i = 0; i < ny; ++i)
      for (int j = 0; j < nx; ++j) { X(i * nx + j) = x0 + (j + 0.5) * h; Y(i * nx + j) = y0 + (i + 0.5) * h; }
    f.eval(X, Y, U, &Fx, &Fy);
    double mmax = 0.0;
    std::vector<Eigen::Index> keep;
    for (Eigen::Index k = 0; k < X.size(); ++k) {
      const double m = std::hypot(Fx(k), Fy(k));
      if (std::isfinite(m) && m > 0.0) { keep.push_back(k); mmax = std::max(mmax, m); }
    }
    const double length = 0.8 * h;
    MatX P(keep.size(), 2), V(keep.size(), 2);
    for (size_t r = 0; r < keep.size(); ++r) {
      const Eigen::Index k = keep[r];
      // unit: a common length shows the direction (the magnitude spans orders
      // of magnitude near obstacles); otherwise lengths relative to the largest.
      const double sc = unit ? length / std::hypot(Fx(k), Fy(k)) : length / mmax;
      V(r, 0) = Fx(k) * sc;
      V(r, 1) = Fy(k) * sc;
      P(r, 0) = X(k) - 0.5 * V(r, 0);
      P(r, 1) = Y(k) - 0.5 * V(r, 1);
    }
    Plot q = make_plot(c, unit ? "force F = -grad U (unit arrows)" : "force F = -grad U", "x", "y", L[0], L[1], L[2],
                       L[3], false);
    if (P.rows() > 0) q.ax->quiver(P, V, color, 1.0, 1.2, 0.35);
    for (size_t i = 0; i < paths.size(); ++i)
      q.ax->line(paths[i].first, path_color(i), 2.5, mr::LineStyle::solid, paths[i].second);
    f.draw_obstacles(*q.ax);
    if (has_start) mark_start(*q.ax, start);
    mark_goal(*q.ax, f.goal());
    add_legend(q);
    return q;
  });
  plhs[0] = finish(p, c);
}

// Grey levels of a map (Python's p003 map_image): free 1, inflated margin
// 0.82, unknown 0.55, occupied 0.25. Cells centred at (xs(j), ys(i)).
void draw_map(mr::Axes2D& ax, const GridMap& m, double inflate) {
  const int W = m.width(), H = m.height();
  const double res = m.resolution();
  VecX xs(W), ys(H);
  for (int j = 0; j < W; ++j) xs(j) = m.origin().x() + (j + 0.5) * res;
  for (int i = 0; i < H; ++i) ys(i) = m.origin().y() + (i + 0.5) * res;
  GridMap infl = inflate > 0.0 ? m.inflate(inflate) : m;
  MatX Z(H, W);
  for (int i = 0; i < H; ++i)
    for (int j = 0; j < W; ++j) {
      const CellState s = m.state(i, j);
      Z(i, j) = s == CellState::occupied ? 0.25
                : s == CellState::unknown ? 0.55
                : infl.state(i, j) == CellState::occupied ? 0.82 : 1.0;
    }
  ax.heatmap(xs, ys, Z, mr::Colormap::gray, 0.0, 1.0);
}

// plot_path(P, [file], 'field', f, 'map', m, 'start', s, 'goal', g, 'labels', L,
//           'inflate', r, + common options). P: k x 2, a result struct with a
//           `path` field, or a cell array of these.
void cmd_plot_path(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  Call c = split_call(nrhs, prhs, 1, "plot_path", known({"field", "map", "start", "goal", "labels", "inflate", "n", "levels", "cap",
                            "colormap", "colorbar"}));
  auto paths = paths_arg(prhs[0], "P");
  if (paths.empty()) invalid("P", "must be a k x 2 path (or a result struct or cell array of them)");
  std::vector<std::string> labels;
  for (const auto& p : paths) labels.push_back(p.second);
  apply_labels(c.opts, labels);
  if (c.opts.get("field") && c.opts.get("map")) invalid("map", "give either 'field' or 'map', not both");
  Vec2 start = paths[0].first.row(0).transpose(), goal = paths[0].first.row(paths[0].first.rows() - 1).transpose();
  opt_point(c.opts, "start", start);
  opt_point(c.opts, "goal", goal);
  const double inflate = c.opts.scalar("inflate", 0.0);
  if (inflate < 0.0) invalid("inflate", "must be >= 0");
  auto draw_paths = [&](Plot& q) {
    for (size_t i = 0; i < paths.size(); ++i)
      q.ax->line(paths[i].first, path_color(i), 2.5, mr::LineStyle::solid, labels[i]);
    mark_start(*q.ax, start);
    mark_goal(*q.ax, goal);
    add_legend(q);
  };
  Plot p;
  if (const mxArray* fa = c.opts.get("field")) {
    const AnyField f = field_arg(fa, "field");
    MatX S(2, 2);
    S << start.x(), start.y(), goal.x(), goal.y();
    std::vector<const MatX*> extra{&S};
    for (const auto& q : paths) extra.push_back(&q.first);
    double lim[4];
    field_domain(f, extra, c.opts, lim);
    p = fill_axes(c.opts, lim, [&](const double L[4]) {
      Plot q = make_plot(c, "path", "x", "y", L[0], L[1], L[2], L[3], false);
      draw_field_contours(*q.ax, f, L, c.opts);
      f.draw_obstacles(*q.ax);
      draw_paths(q);
      return q;
    });
  } else if (const mxArray* ma = c.opts.get("map")) {
    const auto map = map_arg(ma, "map");
    const GridMap& m = map->value;
    p = make_plot(c, "path", "x [m]", "y [m]", m.lower().x(), m.upper().x(), m.lower().y(), m.upper().y(), false);
    draw_map(*p.ax, m, inflate);
    draw_paths(p);
  } else {
    p = make_plot(c, "path", "x", "y", kNaN, kNaN, kNaN, kNaN, true);
    draw_paths(p);
  }
  plhs[0] = finish(p, c);
}

// plot_map(m, [file], 'path', P, 'start', s, 'goal', g, 'inflate', r, 'labels', L, + common)
void cmd_plot_map(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  Call c = split_call(nrhs, prhs, 1, "plot_map", known({"path", "start", "goal", "inflate", "labels"}));
  const auto ma = map_arg(prhs[0], "m");
  const GridMap& m = ma->value;
  const auto paths = paths_arg(c.opts.get("path"), "path");
  std::vector<std::string> labels;
  for (const auto& q : paths) labels.push_back(q.second);
  apply_labels(c.opts, labels);
  const double inflate = c.opts.scalar("inflate", 0.0);
  if (inflate < 0.0) invalid("inflate", "must be >= 0");
  Vec2 start, goal;
  bool has_start = opt_point(c.opts, "start", start), has_goal = opt_point(c.opts, "goal", goal);
  if (!paths.empty()) {
    const MatX& P0 = paths[0].first;
    if (!has_start) { start = P0.row(0).transpose(); has_start = true; }
    if (!has_goal) { goal = P0.row(P0.rows() - 1).transpose(); has_goal = true; }
  }
  Plot p = make_plot(c, "occupancy map", "x [m]", "y [m]", m.lower().x(), m.upper().x(), m.lower().y(),
                     m.upper().y(), false);
  draw_map(*p.ax, m, inflate);
  for (size_t i = 0; i < paths.size(); ++i)
    p.ax->line(paths[i].first, path_color(i), 2.5, mr::LineStyle::solid, labels[i]);
  if (has_start) mark_start(*p.ax, start);
  if (has_goal) mark_goal(*p.ax, goal);
  if (has_start || has_goal || !paths.empty()) add_legend(p);
  plhs[0] = finish(p, c);
}

// plot_arm(arm, Q, [file], 'target', T, 'obstacles', O, 'segments', S, 'labels', L, + common)
// arm: a struct from ml_planar_arm or a vector of link lengths (base at the
// origin); Q: one pose per row (m x n).
void cmd_plot_arm(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  Call c = split_call(nrhs, prhs, 2, "plot_arm", known({"target", "obstacles", "segments", "labels"}));
  const PlanarArm arm = mxIsStruct(prhs[0]) ? arm_from_struct(prhs[0], "arm")
                                            : PlanarArm(VecX(arg_vector(prhs[0], "arm")));
  const ConstMap Q = arg_matrix(prhs[1], "Q", -1, arm.n());
  if (Q.rows() < 1) invalid("Q", "needs at least one pose (a row of " + std::to_string(arm.n()) + " angles)");
  const Eigen::Index m = Q.rows();
  std::vector<std::string> labels;
  for (Eigen::Index k = 0; k < m; ++k) labels.push_back(m == 1 ? "arm" : "pose " + std::to_string(k + 1));
  apply_labels(c.opts, labels);
  const MatX targets = opt_points(c.opts, "target");
  const MatX segs = opt_points(c.opts, "segments", 4);
  const mxArray* oa = c.opts.get("obstacles");
  MatX obs(0, 2);
  if (oa != nullptr && !mxIsEmpty(oa)) {
    obs = MatX(arg_matrix(oa, "obstacles"));
    if (obs.cols() != 2 && obs.cols() != 3) invalid("obstacles", "must be k x 2 points or k x 3 circles [x y r]");
    if (obs.cols() == 3 && (obs.col(2).array() < 0).any()) invalid("obstacles", "circle radii must be >= 0");
  }
  // Limits: every joint of every pose, target and obstacle, 10 % wider.
  std::vector<MatX> joints;
  for (Eigen::Index k = 0; k < m; ++k) joints.push_back(arm.fk(Q.row(k).transpose()));
  double lim[4] = {arm.base().x(), arm.base().x(), arm.base().y(), arm.base().y()};
  auto grow = [&](double x, double y, double r) {
    lim[0] = std::min(lim[0], x - r); lim[1] = std::max(lim[1], x + r);
    lim[2] = std::min(lim[2], y - r); lim[3] = std::max(lim[3], y + r);
  };
  for (const MatX& J : joints)
    for (Eigen::Index i = 0; i < J.rows(); ++i) grow(J(i, 0), J(i, 1), 0);
  for (Eigen::Index i = 0; i < targets.rows(); ++i) grow(targets(i, 0), targets(i, 1), 0);
  for (Eigen::Index i = 0; i < obs.rows(); ++i) grow(obs(i, 0), obs(i, 1), obs.cols() == 3 ? obs(i, 2) : 0);
  for (Eigen::Index i = 0; i < segs.rows(); ++i) { grow(segs(i, 0), segs(i, 1), 0); grow(segs(i, 2), segs(i, 3), 0); }
  double pad = 0.1 * std::max(lim[1] - lim[0], lim[3] - lim[2]);
  if (!(pad > 0.0)) pad = 0.1 * arm.lengths().sum();
  Plot p = make_plot(c, m == 1 ? "planar arm" : "planar arm poses", "x", "y", lim[0] - pad, lim[1] + pad,
                     lim[2] - pad, lim[3] + pad, true);
  draw_segments(*p.ax, segs);
  draw_obstacles(*p.ax, obs);
  for (Eigen::Index k = 0; k < m; ++k) {
    const MatX& J = joints[k];
    // up to 10 poses: the colour cycle, each in the legend; more: viridis
    // from the first pose to the last, only those two in the legend
    const bool many = m > 10;
    const mr::Color col = many ? mr::colormap_color(mr::Colormap::viridis, double(k) / double(m - 1))
                               : mr::parse_color("C" + std::to_string(k));
    const std::string label = (!many || k == 0 || k == m - 1) ? labels[k] : "";
    p.ax->line(J, col, many ? 2.0 : 3.5, mr::LineStyle::solid, label);
    p.ax->markers(J.topRows(J.rows() - 1), col, many ? 6.0 : 8.0, mr::MarkerShape::circle);
    p.ax->markers(J.bottomRows(1), col, many ? 7.0 : 9.0, mr::MarkerShape::square);
  }
  for (Eigen::Index i = 0; i < targets.rows(); ++i)
    mark(*p.ax, targets.row(i).transpose(), mr::MarkerShape::star, 17.0, i == 0 ? "target" : "");
  add_legend(p);
  plhs[0] = finish(p, c);
}

}  // namespace

MOTIONLAB_MEX_COMMAND("plot_field", cmd_plot_field)
MOTIONLAB_MEX_COMMAND("plot_quiver", cmd_plot_quiver)
MOTIONLAB_MEX_COMMAND("plot_path", cmd_plot_path)
MOTIONLAB_MEX_COMMAND("plot_map", cmd_plot_map)
MOTIONLAB_MEX_COMMAND("plot_arm", cmd_plot_arm)
