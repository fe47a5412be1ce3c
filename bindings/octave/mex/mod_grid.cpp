// MEX commands of the occupancy grid maps. A map travels through Octave as
// a plain struct: occupied and unknown (height x width logical, ROW 1 IS THE
// LOWEST y, as in the core and Python), resolution, origin [x y], width,
// height. Cells are 1-based [row col] pairs, so m.occupied(row, col) indexes
// them directly. A struct is rebuilt, and so re-validated, on every call;
// an MlGridMap object (map_arg) is the live map, whose clearance and
// inflated copies are computed once and reused by later calls.
#include <cmath>

#include "mex_args.hpp"
#include "mex_types.hpp"
#include "mexutil.hpp"
#include "motionlab/grid.hpp"

using namespace motionlab;
using namespace motionlab_mex;

namespace motionlab_mex {

static const mxArray* map_field(const mxArray* s, const char* field, const char* name) {
  return struct_field(s, field, name, "ml_grid_map or ml_grid_map_load");
}

// Logical (or numeric 0/1) height x width array -> per-cell flags.
static void flags(const mxArray* a, const char* name, std::vector<bool>& out, mwSize& h, mwSize& w) {
  if (a == nullptr || !(mxIsLogical(a) || mxIsDouble(a)) || mxIsComplex(a) || mxIsSparse(a) ||
      mxGetNumberOfDimensions(a) != 2)
    invalid(name, "must be a 2-D logical matrix (height x width)");
  h = mxGetM(a);
  w = mxGetN(a);
  const size_t n = static_cast<size_t>(h) * w;
  out.resize(n);
  if (mxIsLogical(a)) {
    const mxLogical* p = mxGetLogicals(a);
    for (size_t i = 0; i < n; ++i) out[i] = p[i];
  } else {
    const double* p = mxGetPr(a);
    for (size_t i = 0; i < n; ++i) {
      if (!(p[i] == 0.0 || p[i] == 1.0)) invalid(name, "must hold only 0/1 or true/false");
      out[i] = p[i] != 0.0;
    }
  }
}

GridMap map_from_struct(const mxArray* s, const char* name) {
  if (s == nullptr || !mxIsStruct(s) || mxGetNumberOfElements(s) != 1)
    invalid(name, "must be a grid-map struct (from ml_grid_map or ml_grid_map_load) or an MlGridMap");
  std::vector<bool> occ, unk;
  mwSize h, w, h2, w2;
  flags(map_field(s, "occupied", name), (std::string(name) + ".occupied").c_str(), occ, h, w);
  const mxArray* u = mxGetField(s, 0, "unknown");
  if (u != nullptr && mxGetNumberOfElements(u) > 0) {
    flags(u, (std::string(name) + ".unknown").c_str(), unk, h2, w2);
    if (h2 != h || w2 != w) invalid(std::string(name) + ".unknown", "must have the size of occupied");
  }
  const double res = arg_scalar(map_field(s, "resolution", name), (std::string(name) + ".resolution").c_str());
  const Vec2 origin = arg_vector(map_field(s, "origin", name), (std::string(name) + ".origin").c_str(), 2);
  GridMap m(static_cast<int>(w), static_cast<int>(h), res, origin);
  for (mwSize c = 0; c < w; ++c)
    for (mwSize r = 0; r < h; ++r) {
      const size_t i = static_cast<size_t>(c) * h + r;
      const CellState st = (!unk.empty() && unk[i]) ? CellState::unknown
                           : occ[i]                 ? CellState::occupied
                                                    : CellState::free;
      if (st != CellState::free) m.set_state(static_cast<int>(r), static_cast<int>(c), st);
    }
  return m;
}

const MatX& MapObject::clearance() {
  if (!clearance_) {
    clearance_ = std::make_unique<MatX>(value.clearance());
    ++clearance_computations;
  }
  return *clearance_;
}

const GridMap& MapObject::inflated(double radius, const char* name) {
  require_finite(radius, name);
  require_nonnegative(radius, name);
  if (radius == 0.0) return value;
  for (const auto& e : inflated_)
    if (e.first == radius) return e.second;
  // A few radii are kept: a student tries one or two robot sizes.
  if (inflated_.size() >= 4) inflated_.erase(inflated_.begin());
  inflated_.emplace_back(radius, value.inflate(radius));
  ++inflations;
  return inflated_.back().second;
}

ObjectArg<MapObject> map_arg(const mxArray* a, const char* name) {
  return ObjectArg<MapObject>(a, name, [](const mxArray* s, const char* n) { return map_from_struct(s, n); });
}

mxArray* map_struct(const GridMap& m) {
  const mwSize h = static_cast<mwSize>(m.height()), w = static_cast<mwSize>(m.width());
  mxArray* occ = mxCreateLogicalMatrix(h, w);
  mxArray* unk = mxCreateLogicalMatrix(h, w);
  mxLogical* po = mxGetLogicals(occ);
  mxLogical* pu = mxGetLogicals(unk);
  for (int r = 0; r < m.height(); ++r)
    for (int c = 0; c < m.width(); ++c) {
      const size_t i = static_cast<size_t>(c) * h + r;
      const CellState st = m.state(r, c);
      po[i] = st != CellState::free;
      pu[i] = st == CellState::unknown;
    }
  return make_struct({{"occupied", occ},
                      {"unknown", unk},
                      {"resolution", to_mx(m.resolution())},
                      {"origin", to_mx(MatX(m.origin().transpose()))},
                      {"width", to_mx(static_cast<double>(m.width()))},
                      {"height", to_mx(static_cast<double>(m.height()))}});
}

}  // namespace motionlab_mex

namespace {

// 1-based [row col] rows -> 0-based cells; whole numbers only.
CellMat cells_arg(const mxArray* a, const char* name) {
  const ConstMap C = arg_matrix(a, name, -1, 2);
  CellMat out(C.rows(), 2);
  for (Eigen::Index i = 0; i < C.rows(); ++i)
    for (int j = 0; j < 2; ++j) {
      const double v = C(i, j);
      if (v != std::floor(v) || std::abs(v) > 2e9) invalid(name, "cells must be whole-number [row col] pairs");
      out(i, j) = static_cast<int>(v) - 1;
    }
  return out;
}

// m = ml_grid_map(occupied, resolution, origin)
void cmd_grid_map(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 3, "grid_map");
  std::vector<bool> occ;
  mwSize h, w;
  flags(prhs[0], "occupied", occ, h, w);
  const double res = arg_scalar(prhs[1], "resolution");
  Vec2 origin = Vec2::Zero();
  if (nrhs > 2) {
    const auto o = arg_vector(prhs[2], "origin");
    if (o.size() != 2 && o.size() != 3) invalid("origin", "expected [x y] or [x y yaw]");
    origin = Vec2(o[0], o[1]);
    if (o.size() == 3 && o[2] != 0.0) invalid("origin", "yaw must be 0 (rotated maps are not supported)");
  }
  GridMap m(static_cast<int>(w), static_cast<int>(h), res, origin);
  for (mwSize c = 0; c < w; ++c)
    for (mwSize r = 0; r < h; ++r)
      if (occ[static_cast<size_t>(c) * h + r]) m.set_state(static_cast<int>(r), static_cast<int>(c), CellState::occupied);
  plhs[0] = map_struct(m);
}

// m = ml_grid_map_load(yaml_path)
void cmd_grid_map_load(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 1, 1, "grid_map_load");
  plhs[0] = map_struct(GridMap::load(arg_string(prhs[0], "path")));
}

// ml_map_save(m, yaml_path)
void cmd_map_save(int, mxArray*[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "map_save");
  map_arg(prhs[0], "m")->value.save(arg_string(prhs[1], "path"));
}

// m2 = ml_map_inflate(m, radius)
void cmd_map_inflate(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "map_inflate");
  const auto m = map_arg(prhs[0], "m");
  const double radius = arg_scalar(prhs[1], "radius");
  plhs[0] = map_struct(m.live() ? m->inflated(radius, "radius") : m->value.inflate(radius));
}

// D = ml_map_clearance(m): height x width metres
void cmd_map_clearance(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 1, 1, "map_clearance");
  plhs[0] = to_mx(map_arg(prhs[0], "m")->clearance());
}

// C = ml_map_to_cell(m, P): n x 2 world points -> 1-based [row col]
void cmd_map_to_cell(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "map_to_cell");
  const auto ma = map_arg(prhs[0], "m");
  const GridMap& m = ma->value;
  const ConstMap P = arg_matrix(prhs[1], "P", -1, 2);
  MatX C(P.rows(), 2);
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const Eigen::Vector2i c = m.to_cell(P.row(i).transpose());
    C(i, 0) = c[0] + 1;
    C(i, 1) = c[1] + 1;
  }
  plhs[0] = to_mx(C);
}

// P = ml_map_to_world(m, C): 1-based [row col] -> cell centres
void cmd_map_to_world(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "map_to_world");
  const auto ma = map_arg(prhs[0], "m");
  const GridMap& m = ma->value;
  const CellMat C = cells_arg(prhs[1], "C");
  MatX P(C.rows(), 2);
  for (Eigen::Index i = 0; i < C.rows(); ++i) P.row(i) = m.to_world(C(i, 0), C(i, 1)).transpose();
  plhs[0] = to_mx(P);
}

// b = ml_map_is_occupied(m, P): n x 1 logical
void cmd_map_is_occupied(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "map_is_occupied");
  const auto ma = map_arg(prhs[0], "m");
  const GridMap& m = ma->value;
  const ConstMap P = arg_matrix(prhs[1], "P", -1, 2);
  mxArray* out = mxCreateLogicalMatrix(static_cast<mwSize>(P.rows()), 1);
  mxLogical* o = mxGetLogicals(out);
  for (Eigen::Index i = 0; i < P.rows(); ++i) o[i] = m.is_occupied(P.row(i).transpose());
  plhs[0] = out;
}

// b = ml_map_polyline_collides(m, P)
void cmd_map_polyline_collides(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 2, "map_polyline_collides");
  const auto ma = map_arg(prhs[0], "m");
  const GridMap& m = ma->value;
  plhs[0] = mxCreateLogicalScalar(m.polyline_collides(arg_matrix(prhs[1], "P", -1, 2)));
}

}  // namespace

MOTIONLAB_MEX_COMMAND("grid_map", cmd_grid_map)
MOTIONLAB_MEX_COMMAND("grid_map_load", cmd_grid_map_load)
MOTIONLAB_MEX_COMMAND("map_save", cmd_map_save)
MOTIONLAB_MEX_COMMAND("map_inflate", cmd_map_inflate)
MOTIONLAB_MEX_COMMAND("map_clearance", cmd_map_clearance)
MOTIONLAB_MEX_COMMAND("map_to_cell", cmd_map_to_cell)
MOTIONLAB_MEX_COMMAND("map_to_world", cmd_map_to_world)
MOTIONLAB_MEX_COMMAND("map_is_occupied", cmd_map_is_occupied)
MOTIONLAB_MEX_COMMAND("map_polyline_collides", cmd_map_polyline_collides)
