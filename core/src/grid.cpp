// Occupancy grid maps: map_server YAML + PGM I/O, conversions, editing,
// inflation, the exact distance transform and polyline queries.
//
// The YAML reader understands exactly the flat "key: value" files that
// map_server reads and writes (no yaml-cpp dependency): one key per line,
// '#' comments, optional quotes around strings, origin as a flow list
// [x, y, yaw]. Unknown keys are rejected so that a typo ("resolutoin") does
// not silently fall back to a default. Rotated maps (yaw != 0) are rejected:
// the whole library works in the map's axis-aligned frame.
#include "motionlab/grid.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

namespace motionlab {

const char* to_string(CellState s) {
  switch (s) {
    case CellState::free: return "free";
    case CellState::occupied: return "occupied";
    case CellState::unknown: return "unknown";
  }
  return "?";
}

CellState parse_cell_state(const std::string& s, const char* name) {
  for (CellState c : {CellState::occupied, CellState::free, CellState::unknown})
    if (s == to_string(c)) return c;
  invalid(name, "must be 'occupied', 'free' or 'unknown' (got '" + s + "')");
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Largest grid we accept (cells): keeps index arithmetic and memory sane.
constexpr long long kMaxCells = 400LL * 1000 * 1000;

void check_geometry(long long width, long long height, double resolution, const Vec2& origin, double yaw,
                    const char* wname = "width", const char* hname = "height") {
  if (width < 0) invalid(wname, "must be non-negative (got " + fmt(width) + ")");
  if (height < 0) invalid(hname, "must be non-negative (got " + fmt(height) + ")");
  if (width * height > kMaxCells) invalid(wname, "map too large (" + fmt(width * height) + " cells)");
  require_positive(resolution, "resolution");
  require_finite(origin, "origin");
  require_finite(yaw, "origin");
  if (yaw != 0.0) invalid("origin", "yaw must be 0 (rotated maps are not supported, got " + fmt(yaw) + ")");
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string unquote(const std::string& s) {
  if (s.size() >= 2 && ((s.front() == '"' && s.back() == '"') || (s.front() == '\'' && s.back() == '\'')))
    return s.substr(1, s.size() - 2);
  return s;
}

// Strips a '#' comment that is not inside quotes.
std::string strip_comment(const std::string& line) {
  char quote = 0;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      return line.substr(0, i);
    }
  }
  return line;
}

double parse_number(const std::string& text, const std::string& key, const std::string& path) {
  const std::string t = unquote(trim(text));
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end == nullptr || *end != '\0' || !std::isfinite(v))
    invalid(key, "expected a finite number, got '" + t + "' (in " + path + ")");
  return v;
}

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

std::string stem_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto dot = name.find_last_of('.');
  if (dot != std::string::npos && dot > 0) name = name.substr(0, dot);
  return name;
}

struct MapYaml {
  std::string image;
  double resolution = 0.0;
  Vec2 origin = Vec2::Zero();
  double yaw = 0.0;
  double occupied_thresh = kOccupiedThresh, free_thresh = kFreeThresh;
  bool negate = false;
};

// The YAML text; errors about the text as a whole name `arg`, `source`
// says where it came from ("'file.yaml'" or "YAML text"), `path` is the
// same without quotes for the "(in ...)" suffix.
MapYaml parse_map_yaml(const std::string& text, const char* arg, const std::string& source,
                       const std::string& path) {
  std::istringstream in(text);
  MapYaml y;
  bool have_image = false, have_res = false, have_origin = false;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string body = trim(strip_comment(line));
    if (body.empty() || body == "---") continue;
    const auto colon = body.find(':');
    if (colon == std::string::npos)
      invalid(arg, source + " line " + fmt(lineno) + ": expected 'key: value', got '" + body + "'");
    const std::string key = trim(body.substr(0, colon));
    const std::string value = trim(body.substr(colon + 1));
    if (key == "image") {
      y.image = unquote(value);
      if (y.image.empty()) invalid("image", "must name the PGM file (in " + path + ")");
      have_image = true;
    } else if (key == "resolution") {
      y.resolution = parse_number(value, key, path);
      if (!(y.resolution > 0)) invalid("resolution", "must be positive (in " + path + ")");
      have_res = true;
    } else if (key == "origin") {
      if (value.size() < 2 || value.front() != '[' || value.back() != ']')
        invalid("origin", "expected [x, y, yaw], got '" + value + "' (in " + path + ")");
      std::vector<double> v;
      std::stringstream ss(value.substr(1, value.size() - 2));
      std::string item;
      while (std::getline(ss, item, ',')) v.push_back(parse_number(item, key, path));
      if (v.size() != 3 && v.size() != 2)
        invalid("origin", "expected [x, y, yaw], got " + fmt(v.size()) + " values (in " + path + ")");
      y.origin = Vec2(v[0], v[1]);
      y.yaw = v.size() == 3 ? v[2] : 0.0;
      if (y.yaw != 0.0)
        invalid("origin", "yaw must be 0 (rotated maps are not supported, got " + fmt(y.yaw) + ") (in " + path + ")");
      have_origin = true;
    } else if (key == "occupied_thresh") {
      y.occupied_thresh = parse_number(value, key, path);
    } else if (key == "free_thresh") {
      y.free_thresh = parse_number(value, key, path);
    } else if (key == "negate") {
      const std::string v = unquote(value);
      if (v == "0" || v == "false" || v == "False") y.negate = false;
      else if (v == "1" || v == "true" || v == "True") y.negate = true;
      else invalid("negate", "expected 0 or 1, got '" + v + "' (in " + path + ")");
    } else if (key == "mode") {
      // Only the trinary reading exists here; "scale" maps are read the same
      // way (thresholded), "raw" values cannot be.
      const std::string v = unquote(value);
      if (v != "trinary" && v != "scale")
        invalid("mode", "only 'trinary' (or 'scale', read as trinary) is supported, got '" + v + "' (in " + path + ")");
    } else {
      invalid(arg, source + " line " + fmt(lineno) + ": unknown key '" + key + "'");
    }
  }
  if (!have_image) invalid(arg, source + ": missing key 'image'");
  if (!have_res) invalid(arg, source + ": missing key 'resolution'");
  if (!have_origin) invalid(arg, source + ": missing key 'origin'");
  if (!(y.occupied_thresh >= 0 && y.occupied_thresh <= 1))
    invalid("occupied_thresh", "must lie in [0, 1] (in " + path + ")");
  if (!(y.free_thresh >= 0 && y.free_thresh <= 1)) invalid("free_thresh", "must lie in [0, 1] (in " + path + ")");
  if (!(y.free_thresh < y.occupied_thresh))
    invalid("free_thresh", "must be below occupied_thresh (in " + path + ")");
  return y;
}

struct Pgm {
  int width = 0, height = 0, maxval = 0;
  std::vector<int> pixels;  // row-major, image row 0 = top
};

std::string read_bytes(const std::string& path, const char* what) {
  // A directory opens fine as an ifstream on Linux and only fails on the first
  // read (with an ios_base::failure from the stream buffer), so ask first.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    invalid("path", std::string(what) + " '" + path + "' is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) invalid("path", std::string("cannot open ") + what + " '" + path + "'");
  try {
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  } catch (const std::exception& e) {
    invalid("path", std::string("cannot read ") + what + " '" + path + "': " + e.what());
  }
}

// PGM file bytes; errors name `arg` and describe the data as `source`.
Pgm parse_pgm(const std::string& data, const char* arg, const std::string& source) {
  size_t pos = 0;
  auto bad = [&](const std::string& what) { invalid(arg, source + ": " + what); };
  if (data.size() < 2 || data[0] != 'P' || (data[1] != '5' && data[1] != '2'))
    bad("not a PGM file (expected magic P5 or P2)");
  const bool binary = data[1] == '5';
  pos = 2;
  // Header tokens, skipping whitespace and comments.
  auto token = [&]() -> long long {
    while (pos < data.size()) {
      const char c = data[pos];
      if (c == '#') {
        while (pos < data.size() && data[pos] != '\n') ++pos;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++pos;
      } else {
        break;
      }
    }
    if (pos >= data.size()) bad("truncated header");
    long long v = 0;
    size_t digits = 0;
    while (pos < data.size() && std::isdigit(static_cast<unsigned char>(data[pos]))) {
      v = v * 10 + (data[pos] - '0');
      if (v > 1000000000LL) bad("number too large in header");
      ++pos;
      ++digits;
    }
    if (digits == 0) bad("malformed header");
    return v;
  };
  Pgm p;
  const long long w = token(), h = token(), mv = token();
  if (w <= 0 || h <= 0) bad("width and height must be positive");
  if (w * h > kMaxCells) bad("image too large");
  if (mv <= 0 || mv > 65535) bad("maxval must lie in 1..65535");
  p.width = static_cast<int>(w);
  p.height = static_cast<int>(h);
  p.maxval = static_cast<int>(mv);
  const size_t n = static_cast<size_t>(w * h);
  if (binary) {
    // Exactly one whitespace byte separates the header from the raster.
    if (pos >= data.size() || !std::isspace(static_cast<unsigned char>(data[pos]))) bad("truncated header");
    ++pos;
    const size_t bpp = mv > 255 ? 2 : 1;
    if (data.size() - pos < n * bpp) bad("truncated pixel data (expected " + fmt(n * bpp) + " bytes, found " +
                                         fmt(data.size() - pos) + ")");
    p.pixels.resize(n);
    const auto* u = reinterpret_cast<const unsigned char*>(data.data() + pos);
    for (size_t i = 0; i < n; ++i) p.pixels[i] = bpp == 1 ? u[i] : (u[2 * i] << 8) | u[2 * i + 1];
  } else {
    // Every value takes at least one byte: a header claiming more cells than
    // the file has bytes is truncated (checked before allocating for them).
    if (data.size() - pos < n) bad("truncated pixel data (expected " + fmt(n) + " values, found fewer bytes)");
    p.pixels.resize(n);
    for (size_t i = 0; i < n; ++i) {
      while (pos < data.size() && (std::isspace(static_cast<unsigned char>(data[pos])) || data[pos] == '#')) {
        if (data[pos] == '#')
          while (pos < data.size() && data[pos] != '\n') ++pos;
        else
          ++pos;
      }
      if (pos >= data.size()) bad("truncated pixel data (expected " + fmt(n) + " values, found " + fmt(i) + ")");
      long long v = 0;
      size_t digits = 0;
      while (pos < data.size() && std::isdigit(static_cast<unsigned char>(data[pos]))) {
        v = v * 10 + (data[pos] - '0');
        if (v > 65535) bad("pixel value above maxval");
        ++pos;
        ++digits;
      }
      if (digits == 0) bad("malformed pixel data");
      p.pixels[i] = static_cast<int>(v);
    }
  }
  for (int v : p.pixels)
    if (v > p.maxval) bad("pixel value above maxval");
  return p;
}

// Cell-centre range [c0, c1] whose centres lie in [lo, hi] along one axis.
void centre_range(double lo, double hi, double origin, double res, int n, int& c0, int& c1) {
  const double a = std::ceil((lo - origin) / res - 0.5);
  const double b = std::floor((hi - origin) / res - 0.5);
  c0 = static_cast<int>(std::max(0.0, std::min(a, static_cast<double>(n))));
  c1 = static_cast<int>(std::min(static_cast<double>(n - 1), std::max(b, -1.0)));
}

}  // namespace

// ---- construction ----------------------------------------------------------

GridMap::GridMap(int width, int height, double resolution, const Vec2& origin, CellState fill, double origin_yaw) {
  check_geometry(width, height, resolution, origin, origin_yaw);
  width_ = width;
  height_ = height;
  resolution_ = resolution;
  origin_ = origin;
  states_.assign(static_cast<size_t>(width) * height, static_cast<std::uint8_t>(fill));
}

GridMap::GridMap(const BoolArray& occupied, double resolution, const Vec2& origin, double origin_yaw) {
  check_geometry(occupied.cols(), occupied.rows(), resolution, origin, origin_yaw, "occupied", "occupied");
  width_ = static_cast<int>(occupied.cols());
  height_ = static_cast<int>(occupied.rows());
  resolution_ = resolution;
  origin_ = origin;
  states_.resize(static_cast<size_t>(width_) * height_);
  for (int r = 0; r < height_; ++r)
    for (int c = 0; c < width_; ++c)
      states_[index(r, c)] = static_cast<std::uint8_t>(occupied(r, c) ? CellState::occupied : CellState::free);
}

GridMap::GridMap(const GridMap& o)
    : width_(o.width_), height_(o.height_), resolution_(o.resolution_), origin_(o.origin_), states_(o.states_) {
  std::lock_guard<std::mutex> lock(o.cache_mutex_);
  clearance_cache_ = o.clearance_cache_;
}

GridMap& GridMap::operator=(const GridMap& o) {
  if (this == &o) return *this;
  width_ = o.width_;
  height_ = o.height_;
  resolution_ = o.resolution_;
  origin_ = o.origin_;
  states_ = o.states_;
  std::shared_ptr<const MatX> c;
  {
    std::lock_guard<std::mutex> lock(o.cache_mutex_);
    c = o.clearance_cache_;
  }
  std::lock_guard<std::mutex> lock(cache_mutex_);
  clearance_cache_ = c;
  return *this;
}

GridMap::GridMap(GridMap&& o) noexcept
    : width_(o.width_),
      height_(o.height_),
      resolution_(o.resolution_),
      origin_(o.origin_),
      states_(std::move(o.states_)),
      clearance_cache_(std::move(o.clearance_cache_)) {}

GridMap& GridMap::operator=(GridMap&& o) noexcept {
  width_ = o.width_;
  height_ = o.height_;
  resolution_ = o.resolution_;
  origin_ = o.origin_;
  states_ = std::move(o.states_);
  clearance_cache_ = std::move(o.clearance_cache_);
  return *this;
}

// ---- I/O --------------------------------------------------------------------

namespace {

GridMap from_yaml_and_pgm(const MapYaml& y, const Pgm& pgm);

}  // namespace

GridMap GridMap::load(const std::string& path) {
  if (path.empty()) invalid("path", "must not be empty");
  const MapYaml y = parse_map_yaml(read_bytes(path, "map YAML"), "path", "'" + path + "'", path);
  const std::string image = (!y.image.empty() && y.image[0] == '/') ? y.image : folder_of(path) + y.image;
  return from_yaml_and_pgm(y, parse_pgm(read_bytes(image, "map image"), "path", "map image '" + image + "'"));
}

GridMap GridMap::parse(const std::string& yaml, const std::string& pgm) {
  const MapYaml y = parse_map_yaml(yaml, "yaml", "YAML text", "YAML text");
  return from_yaml_and_pgm(y, parse_pgm(pgm, "pgm", "PGM data"));
}

namespace {

GridMap from_yaml_and_pgm(const MapYaml& y, const Pgm& pgm) {
  GridMap m(pgm.width, pgm.height, y.resolution, y.origin, CellState::free);
  const double maxval = pgm.maxval;
  for (int ir = 0; ir < pgm.height; ++ir) {
    const int row = pgm.height - 1 - ir;  // image top row = highest y
    for (int c = 0; c < pgm.width; ++c) {
      const double v = pgm.pixels[static_cast<size_t>(ir) * pgm.width + c];
      const double p = y.negate ? v / maxval : (maxval - v) / maxval;
      CellState s = CellState::unknown;
      if (p > y.occupied_thresh) s = CellState::occupied;
      else if (p < y.free_thresh) s = CellState::free;
      m.set_state(row, c, s);
    }
  }
  return m;
}

}  // namespace

std::string GridMap::to_pgm() const {
  if (width_ == 0 || height_ == 0) invalid("map", "cannot save an empty map");
  std::string out = "P5\n# motionlab GridMap\n" + std::to_string(width_) + " " + std::to_string(height_) + "\n255\n";
  const size_t header = out.size();
  out.resize(header + states_.size());
  char* px = &out[header];
  for (int ir = 0; ir < height_; ++ir) {
    const int r = height_ - 1 - ir;  // top image row = highest y
    for (int c = 0; c < width_; ++c) {
      const CellState s = state(r, c);
      *px++ = static_cast<char>(s == CellState::free ? kPgmFree : s == CellState::occupied ? kPgmOccupied : kPgmUnknown);
    }
  }
  return out;
}

std::string GridMap::to_yaml(const std::string& image) const {
  return "image: " + image + "\n" + "resolution: " + number_text(resolution_) + "\n" + "origin: [" +
         number_text(origin_.x()) + ", " + number_text(origin_.y()) + ", 0.0]\n" + "negate: 0\n" +
         "occupied_thresh: " + number_text(kOccupiedThresh) + "\n" + "free_thresh: " + number_text(kFreeThresh) +
         "\n";
}

void GridMap::save(const std::string& path) const {
  if (path.empty()) invalid("path", "must not be empty");
  if (width_ == 0 || height_ == 0) invalid("map", "cannot save an empty map");
  const std::string image = stem_of(path) + ".pgm";
  const std::string image_path = folder_of(path) + image;
  {
    std::ofstream out(image_path, std::ios::binary);
    if (!out) invalid("path", "cannot write map image '" + image_path + "'");
    const std::string pgm = to_pgm();
    out.write(pgm.data(), static_cast<std::streamsize>(pgm.size()));
    if (!out) invalid("path", "failed writing map image '" + image_path + "'");
  }
  std::ofstream y(path);
  if (!y) invalid("path", "cannot write map YAML '" + path + "'");
  y << to_yaml(image);
  if (!y) invalid("path", "failed writing map YAML '" + path + "'");
}

// ---- cells ------------------------------------------------------------------

BoolArray GridMap::occupied() const {
  BoolArray a(height_, width_);
  for (int r = 0; r < height_; ++r)
    for (int c = 0; c < width_; ++c) a(r, c) = states_[index(r, c)] != static_cast<std::uint8_t>(CellState::free);
  return a;
}

BoolArray GridMap::unknown() const {
  BoolArray a(height_, width_);
  for (int r = 0; r < height_; ++r)
    for (int c = 0; c < width_; ++c) a(r, c) = states_[index(r, c)] == static_cast<std::uint8_t>(CellState::unknown);
  return a;
}

void GridMap::to_cell(const Vec2& p, int& row, int& col) const {
  // Clamp before the cast: points far outside must not overflow int.
  const double fc = std::floor((p.x() - origin_.x()) / resolution_);
  const double fr = std::floor((p.y() - origin_.y()) / resolution_);
  col = static_cast<int>(std::clamp(fc, -1e9, 1e9));
  row = static_cast<int>(std::clamp(fr, -1e9, 1e9));
}

Eigen::Vector2i GridMap::to_cell(const Vec2& p) const {
  int r, c;
  to_cell(p, r, c);
  return Eigen::Vector2i(r, c);
}

bool GridMap::is_occupied(const Vec2& p) const {
  int r, c;
  to_cell(p, r, c);
  return blocked(r, c);
}

void GridMap::set_state(int row, int col, CellState s) {
  if (!in_bounds(row, col)) invalid("cell", "(" + fmt(row) + ", " + fmt(col) + ") is outside the map");
  states_[index(row, col)] = static_cast<std::uint8_t>(s);
  invalidate();
}

int GridMap::set_cells(const Eigen::Ref<const CellMat>& cells, CellState s) {
  int changed = 0;
  const auto v = static_cast<std::uint8_t>(s);
  for (Eigen::Index i = 0; i < cells.rows(); ++i) {
    const int r = cells(i, 0), c = cells(i, 1);
    if (!in_bounds(r, c)) continue;
    auto& cell = states_[index(r, c)];
    if (cell != v) {
      cell = v;
      ++changed;
    }
  }
  if (changed) invalidate();
  return changed;
}

template <class Inside>
int GridMap::paint(const Vec2& lo, const Vec2& hi, CellState s, Inside inside) {
  int c0, c1, r0, r1;
  centre_range(lo.x(), hi.x(), origin_.x(), resolution_, width_, c0, c1);
  centre_range(lo.y(), hi.y(), origin_.y(), resolution_, height_, r0, r1);
  const auto v = static_cast<std::uint8_t>(s);
  int changed = 0;
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      if (!inside(to_world(r, c))) continue;
      auto& cell = states_[index(r, c)];
      if (cell != v) {
        cell = v;
        ++changed;
      }
    }
  if (changed) invalidate();
  return changed;
}

int GridMap::add_circle(const Vec2& centre, double radius, CellState s) {
  require_finite(centre, "centre");
  require_nonnegative(radius, "radius");
  const double r2 = radius * radius;
  return paint(centre.array() - radius, centre.array() + radius, s,
               [&](const Vec2& p) { return (p - centre).squaredNorm() <= r2; });
}

int GridMap::add_rectangle(const Vec2& lo, const Vec2& hi, CellState s) {
  require_finite(lo, "lo");
  require_finite(hi, "hi");
  if (!(lo.x() <= hi.x() && lo.y() <= hi.y())) invalid("hi", "must not be below lo in x or y");
  return paint(lo, hi, s, [](const Vec2&) { return true; });
}

int GridMap::add_polygon(const Eigen::Ref<const MatX>& V, CellState s) {
  require_shape(V, -1, 2, "vertices");
  if (V.rows() < 3) invalid("vertices", "a polygon needs at least 3 vertices, got " + fmt(V.rows()));
  require_finite(V, "vertices");
  const Vec2 lo = V.colwise().minCoeff().transpose(), hi = V.colwise().maxCoeff().transpose();
  const Eigen::Index n = V.rows();
  return paint(lo, hi, s, [&](const Vec2& p) {
    // Even-odd crossing test, plus the boundary itself (closed polygon).
    bool in = false;
    for (Eigen::Index i = 0, j = n - 1; i < n; j = i++) {
      const Vec2 a = V.row(j).transpose(), b = V.row(i).transpose();
      const Vec2 d = b - a;
      const double cross = d.x() * (p.y() - a.y()) - d.y() * (p.x() - a.x());
      if (std::abs(cross) <= 1e-12 * (d.norm() + 1.0) && std::min(a.x(), b.x()) - 1e-12 <= p.x() &&
          p.x() <= std::max(a.x(), b.x()) + 1e-12 && std::min(a.y(), b.y()) - 1e-12 <= p.y() &&
          p.y() <= std::max(a.y(), b.y()) + 1e-12)
        return true;
      if ((a.y() > p.y()) != (b.y() > p.y())) {
        const double x = a.x() + (p.y() - a.y()) * d.x() / d.y();
        if (p.x() < x) in = !in;
      }
    }
    return in;
  });
}

// ---- distance transform -------------------------------------------------------

void distance_transform_1d(const double* f, int n, double* d, int* v, double* z) {
  // Lower envelope of the parabolas (q - p)^2 + f[p]; points with f = inf
  // contribute no parabola.
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (!std::isfinite(f[q])) continue;
    const double fq = f[q] + static_cast<double>(q) * q;
    while (k >= 0) {
      const int p = v[k];
      const double s = (fq - (f[p] + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s <= z[k]) {
        --k;
      } else {
        break;
      }
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -kInf : (fq - (f[v[k - 1]] + static_cast<double>(v[k - 1]) * v[k - 1])) / (2.0 * (q - v[k - 1]));
    z[k + 1] = kInf;
  }
  if (k < 0) {
    for (int q = 0; q < n; ++q) d[q] = kInf;
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double dq = q - v[j];
    d[q] = dq * dq + f[v[j]];
  }
}

void GridMap::squared_distance_cells(std::vector<double>& out) const {
  const int W = width_, H = height_;
  out.assign(static_cast<size_t>(W) * H, kInf);
  if (W == 0 || H == 0) return;
  for (size_t i = 0; i < out.size(); ++i)
    if (states_[i] != static_cast<std::uint8_t>(CellState::free)) out[i] = 0.0;
  const int n = std::max(W, H);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  // Columns first (stride W), then rows (contiguous).
  for (int c = 0; c < W; ++c) {
    for (int r = 0; r < H; ++r) f[r] = out[static_cast<size_t>(r) * W + c];
    distance_transform_1d(f.data(), H, d.data(), v.data(), z.data());
    for (int r = 0; r < H; ++r) out[static_cast<size_t>(r) * W + c] = d[r];
  }
  for (int r = 0; r < H; ++r) {
    double* row = out.data() + static_cast<size_t>(r) * W;
    std::copy(row, row + W, f.data());
    distance_transform_1d(f.data(), W, row, v.data(), z.data());
  }
}

MatX GridMap::clearance() const {
  std::vector<double> d2;
  squared_distance_cells(d2);
  MatX out(height_, width_);
  for (int r = 0; r < height_; ++r)
    for (int c = 0; c < width_; ++c) out(r, c) = std::sqrt(d2[index(r, c)]) * resolution_;
  return out;
}

std::shared_ptr<const MatX> GridMap::cached_clearance() const {
  std::lock_guard<std::mutex> lock(cache_mutex_);
  if (!clearance_cache_) clearance_cache_ = std::make_shared<const MatX>(clearance());
  return clearance_cache_;
}

double GridMap::clearance_at(const Vec2& p) const {
  int r, c;
  to_cell(p, r, c);
  if (!in_bounds(r, c)) return 0.0;
  return (*cached_clearance())(r, c);
}

GridMap GridMap::inflate(double radius) const {
  require_nonnegative(radius, "radius");
  GridMap out(*this);
  out.invalidate();
  if (radius == 0.0 || cells() == 0) return out;
  std::vector<double> d2;
  squared_distance_cells(d2);
  // d2 holds sums of squared integers; the tolerance only absorbs rounding of (r/res)^2.
  const double lim = (radius / resolution_) * (radius / resolution_) * (1.0 + 1e-12);
  for (size_t i = 0; i < d2.size(); ++i)
    if (out.states_[i] == static_cast<std::uint8_t>(CellState::free) && d2[i] <= lim)
      out.states_[i] = static_cast<std::uint8_t>(CellState::occupied);
  return out;
}

// ---- polylines ------------------------------------------------------------------

bool GridMap::segment_collides(const Vec2& a, const Vec2& b) const {
  // Amanatides-Woo traversal in cell coordinates.
  const double ax = (a.x() - origin_.x()) / resolution_, ay = (a.y() - origin_.y()) / resolution_;
  const double bx = (b.x() - origin_.x()) / resolution_, by = (b.y() - origin_.y()) / resolution_;
  // Anything leaving the map collides; both ends inside imply the whole segment is (convex box).
  if (!(ax >= 0 && ay >= 0 && ax <= width_ && ay <= height_ && bx >= 0 && by >= 0 && bx <= width_ &&
        by <= height_))
    return true;
  int c = std::min(static_cast<int>(std::floor(ax)), width_ - 1);
  int r = std::min(static_cast<int>(std::floor(ay)), height_ - 1);
  const int ce = std::min(static_cast<int>(std::floor(bx)), width_ - 1);
  const int re = std::min(static_cast<int>(std::floor(by)), height_ - 1);
  if (blocked(r, c)) return true;
  const double dx = bx - ax, dy = by - ay;
  const int sc = dx > 0 ? 1 : (dx < 0 ? -1 : 0), sr = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  const double tdx = sc != 0 ? std::abs(1.0 / dx) : kInf, tdy = sr != 0 ? std::abs(1.0 / dy) : kInf;
  double tmx = sc > 0 ? (c + 1 - ax) * tdx : (sc < 0 ? (ax - c) * tdx : kInf);
  double tmy = sr > 0 ? (r + 1 - ay) * tdy : (sr < 0 ? (ay - r) * tdy : kInf);
  // At most |dc| + |dr| steps; the bound also guards against rounding
  // drift (the end cell is checked after the loop in any case).
  int steps = std::abs(ce - c) + std::abs(re - r);
  while (steps-- > 0 && (r != re || c != ce)) {
    if (tmx < tmy) {
      c += sc;
      tmx += tdx;
    } else if (tmy < tmx) {
      r += sr;
      tmy += tdy;
    } else {
      // Exactly through a corner: both side cells are touched.
      if (blocked(r, c + sc) || blocked(r + sr, c)) return true;
      c += sc;
      r += sr;
      tmx += tdx;
      tmy += tdy;
      --steps;
    }
    if (blocked(r, c)) return true;
  }
  return blocked(re, ce);
}

bool GridMap::polyline_collides(const Eigen::Ref<const MatX>& P) const {
  require_shape(P, -1, 2, "P");
  require_nonempty(P, "P");
  require_finite(P, "P");
  if (P.rows() == 1) return is_occupied(P.row(0).transpose());
  for (Eigen::Index i = 0; i + 1 < P.rows(); ++i)
    if (segment_collides(P.row(i).transpose(), P.row(i + 1).transpose())) return true;
  return false;
}

MatX GridMap::sample_polyline(const Eigen::Ref<const MatX>& P, double spacing) const {
  require_shape(P, -1, 2, "P");
  require_nonempty(P, "P");
  require_finite(P, "P");
  require_finite(spacing, "spacing");
  const double h = spacing > 0 ? spacing : resolution_;
  Eigen::Index total = 1;
  std::vector<int> steps(static_cast<size_t>(P.rows() > 0 ? P.rows() - 1 : 0));
  for (Eigen::Index i = 0; i + 1 < P.rows(); ++i) {
    const double L = (P.row(i + 1) - P.row(i)).norm();
    const double n = std::ceil(L / h);
    if (n > 1e7) invalid("spacing", "too many samples (" + fmt(n) + ") for this polyline");
    steps[i] = std::max(1, static_cast<int>(n));
    total += steps[i];
  }
  MatX S(total, 2);
  S.row(0) = P.row(0);
  Eigen::Index k = 1;
  for (Eigen::Index i = 0; i + 1 < P.rows(); ++i)
    for (int j = 1; j <= steps[i]; ++j) {
      const double t = static_cast<double>(j) / steps[i];
      S.row(k++) = (1 - t) * P.row(i) + t * P.row(i + 1);
    }
  return S;
}

VecX GridMap::polyline_clearance(const Eigen::Ref<const MatX>& P, double spacing) const {
  const MatX S = sample_polyline(P, spacing);
  const auto C = cached_clearance();
  VecX out(S.rows());
  for (Eigen::Index i = 0; i < S.rows(); ++i) {
    int r, c;
    to_cell(S.row(i).transpose(), r, c);
    out[i] = in_bounds(r, c) ? (*C)(r, c) : 0.0;
  }
  return out;
}

}  // namespace motionlab
