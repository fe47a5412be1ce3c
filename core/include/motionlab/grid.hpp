// Occupancy grid maps in the ROS map_server format (docs/models/p003.md):
// loading and saving YAML + PGM, world <-> cell conversion, obstacle
// inflation by a robot radius, an exact Euclidean distance transform
// (clearance in metres) and collision / clearance queries along polylines.
//
// Layout. A map has width x height square cells of side `resolution`
// metres. Cell (row, col) covers
//     x in [ox + col*res, ox + (col+1)*res),  y in [oy + row*res, oy + (row+1)*res)
// with (ox, oy) the map origin (the lower-left corner of cell (0, 0), as in
// map_server), so ROW 0 IS THE LOWEST ROW IN WORLD y. A PGM image stores its
// top row first; load() and save() flip rows so that image row 0 becomes
// map row height-1. Cell centres are origin + ((col + 0.5) res, (row + 0.5) res).
// Cells are addressed as (row, col) pairs everywhere (numpy indexing order).
//
// States. Each cell is free, occupied or unknown. Every planning query
// (blocked(), is_occupied(), collision checks, inflation, clearance) treats
// unknown like occupied - only known-free space is safe - and treats the
// outside of the map as occupied.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "motionlab/common.hpp"

namespace motionlab {

enum class CellState : std::uint8_t { free = 0, occupied = 1, unknown = 2 };

const char* to_string(CellState s);
// "occupied" | "free" | "unknown"; anything else is an error naming `name`.
CellState parse_cell_state(const std::string& s, const char* name = "state");

// map_server's defaults for a map YAML that omits them.
constexpr double kOccupiedThresh = 0.65;
constexpr double kFreeThresh = 0.196;

// The PGM grey levels save() writes (those of ROS map_saver): they load back
// to the same states with the default thresholds and negate = 0.
constexpr std::uint8_t kPgmFree = 254, kPgmOccupied = 0, kPgmUnknown = 205;

using BoolArray = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>;
using CellMat = Eigen::Matrix<int, Eigen::Dynamic, 2>;  // rows of (row, col)

class GridMap {
 public:
  // An empty 0 x 0 map (placeholder; every query on it reports "outside").
  GridMap() = default;
  // width x height cells, all in state `fill`. origin_yaw must be 0
  // (rotated maps are rejected, see the file comment of grid.cpp).
  GridMap(int width, int height, double resolution, const Vec2& origin = Vec2::Zero(),
          CellState fill = CellState::free, double origin_yaw = 0.0);
  // From a boolean occupancy array: occupied(row, col), row 0 = lowest y.
  GridMap(const BoolArray& occupied, double resolution, const Vec2& origin = Vec2::Zero(),
          double origin_yaw = 0.0);

  GridMap(const GridMap& o);
  GridMap& operator=(const GridMap& o);
  GridMap(GridMap&& o) noexcept;
  GridMap& operator=(GridMap&& o) noexcept;

  // map_server YAML (image, resolution, origin, occupied_thresh, free_thresh,
  // negate, mode) and the PGM it names (P5 binary or P2 ASCII, relative to
  // the YAML's folder unless absolute). A cell is occupied when
  // p = (maxval - v)/maxval (negate = 0; v/maxval when negate = 1) is above
  // occupied_thresh, free when below free_thresh, unknown otherwise.
  static GridMap load(const std::string& path);
  // The same reading from memory: the YAML text and the bytes of the PGM
  // file (the YAML must still name an image, which is not opened). Errors
  // about the text as a whole name "yaml" or "pgm", others name the key.
  static GridMap parse(const std::string& yaml, const std::string& pgm);
  // Writes `path` (YAML) and the PGM beside it (same stem, ".pgm"), P5 with
  // the grey levels kPgm*, default thresholds, negate 0; numbers in the
  // shortest form that reads back to the same double.
  void save(const std::string& path) const;
  // The two files' contents as save() writes them (the YAML names `image`).
  std::string to_yaml(const std::string& image) const;
  std::string to_pgm() const;

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Vec2& origin() const { return origin_; }
  // Axis-aligned extent: lower = origin, upper = origin + (width, height) * res.
  Vec2 lower() const { return origin_; }
  Vec2 upper() const { return origin_ + resolution_ * Vec2(width_, height_); }
  Eigen::Index cells() const { return static_cast<Eigen::Index>(width_) * height_; }

  bool in_bounds(int row, int col) const { return row >= 0 && col >= 0 && row < height_ && col < width_; }
  // Linear index row * width + col (row-major, the layout of states()).
  Eigen::Index index(int row, int col) const { return static_cast<Eigen::Index>(row) * width_ + col; }
  CellState state(int row, int col) const { return static_cast<CellState>(states_[index(row, col)]); }
  // Not known free, or outside the map.
  bool blocked(int row, int col) const {
    return !in_bounds(row, col) || states_[index(row, col)] != static_cast<std::uint8_t>(CellState::free);
  }
  // Row-major cell states (values of CellState), row 0 = lowest y.
  const std::vector<std::uint8_t>& states() const { return states_; }
  // occupied(row, col) = blocked (occupied or unknown); unknown(row, col) = unknown only.
  BoolArray occupied() const;
  BoolArray unknown() const;

  // World point -> the cell containing it (may be outside the map: check in_bounds).
  void to_cell(const Vec2& p, int& row, int& col) const;
  Eigen::Vector2i to_cell(const Vec2& p) const;
  // Centre of a cell (any integers: cells outside the map extrapolate).
  Vec2 to_world(int row, int col) const {
    return origin_ + resolution_ * Vec2(col + 0.5, row + 0.5);
  }
  // The cell containing p is blocked (outside the map counts as blocked).
  bool is_occupied(const Vec2& p) const;

  // ---- editing (e.g. obstacles seen by a LiDAR) ---------------------------
  void set_state(int row, int col, CellState s);
  // Sets every in-map cell listed (rows of (row, col)); cells outside are
  // ignored. Returns the number of cells changed.
  int set_cells(const Eigen::Ref<const CellMat>& cells, CellState s = CellState::occupied);
  // Every cell whose centre lies in the closed disc / polygon (vertices as
  // rows, either orientation, simple) / rectangle gets state s. Returns the
  // number of cells changed.
  int add_circle(const Vec2& centre, double radius, CellState s = CellState::occupied);
  int add_polygon(const Eigen::Ref<const MatX>& vertices, CellState s = CellState::occupied);
  int add_rectangle(const Vec2& lo, const Vec2& hi, CellState s = CellState::occupied);

  // ---- derived maps ---------------------------------------------------------
  // Every free cell whose centre is within `radius` metres of the centre of
  // a blocked cell becomes occupied (a disc structuring element, exact on
  // the cell centres: computed from the squared distance transform).
  GridMap inflate(double radius) const;
  // Euclidean distance (metres) from each cell centre to the nearest blocked
  // cell centre; 0 on blocked cells, +inf everywhere when nothing is
  // blocked. height x width, entry (row, col). Exact
  // (Felzenszwalb-Huttenlocher lower envelope, two 1-D passes, O(cells)).
  MatX clearance() const;
  // Squared distance in cells, row-major (the raw transform).
  void squared_distance_cells(std::vector<double>& out) const;
  // Clearance of the cell containing p (nearest-cell lookup, no
  // interpolation: the value is that of the cell's centre); 0 outside the
  // map. The transform is computed on first use and cached until the map
  // is edited.
  double clearance_at(const Vec2& p) const;

  // ---- polylines (rows = vertices, m x 2) -----------------------------------
  // True when the segment a-b visits a blocked cell: exact grid traversal
  // (every cell the segment passes through, both neighbours when it passes
  // exactly through a cell corner), the end cells included.
  bool segment_collides(const Vec2& a, const Vec2& b) const;
  bool polyline_collides(const Eigen::Ref<const MatX>& P) const;
  // Sample points every `spacing` metres along the polyline (<= 0: the
  // resolution), both ends included: each segment of length L gets
  // ceil(L / spacing) equal steps.
  MatX sample_polyline(const Eigen::Ref<const MatX>& P, double spacing = 0.0) const;
  // clearance_at at those samples.
  VecX polyline_clearance(const Eigen::Ref<const MatX>& P, double spacing = 0.0) const;

 private:
  void check_cell_args() const;
  void invalidate() { clearance_cache_.reset(); }
  template <class Inside>
  int paint(const Vec2& lo, const Vec2& hi, CellState s, Inside inside);
  std::shared_ptr<const MatX> cached_clearance() const;

  int width_ = 0, height_ = 0;
  double resolution_ = 1.0;
  Vec2 origin_ = Vec2::Zero();
  std::vector<std::uint8_t> states_;
  // Clearance cache for clearance_at (shared between copies until an edit).
  mutable std::shared_ptr<const MatX> clearance_cache_;
  mutable std::mutex cache_mutex_;
};

// 1-D squared Euclidean distance transform of the sampled function f
// (Felzenszwalb & Huttenlocher): d[q] = min_p (q - p)^2 + f[p]. f may hold
// +inf. v and z are work buffers of at least n and n + 1 entries, so the
// caller's loop allocates nothing.
void distance_transform_1d(const double* f, int n, double* d, int* v, double* z);

}  // namespace motionlab
