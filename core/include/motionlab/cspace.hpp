// Configuration-space maps of a planar chain (docs/models/p000.md): the
// C-space obstacle of segment and circle obstacles (2 dof: a grid, 3 dof: a
// voxel grid), the potential over the C-space and the GA fitness space.
//
// Sampling convention (all maps): with resolution n every joint range
// [-pi, pi) is cut into n equal cells of width h = 2 pi / n, and cell k is
// represented by its centre q_k = -pi + (k + 1/2) h (cspace_axis). A cell's
// value is the value at that centre configuration, never an average.
//
// Memory order of the raw maps: joint 1 fastest, i.e. configuration
// (q1[i1], q2[i2], q3[i3]) sits at index i1 + n (i2 + n i3). Read as
//   - a numpy C-order (n, n) array: rows are q2, columns q1 (M[i2, i1]),
//     the heatmap layout (x = q1 across, y = q2 up);
//   - a numpy F-order (n, n, n) array: M[i1, i2, i3], the layout the
//     renderer's Axes3D.voxels(q, q, q, M) expects, and an Octave n x n x n
//     array indexed M(i1, i2, i3).
//
// Collision rule: a configuration is forbidden when some link segment comes
// within `clearance` of an obstacle (segment-segment distance <= clearance,
// or segment-to-circle-rim distance <= clearance; touching counts). The
// links are not checked against each other.
#pragma once

#include <cstdint>
#include <vector>

#include "motionlab/common.hpp"
#include "motionlab/geometry.hpp"
#include "motionlab/kinematics.hpp"
#include "motionlab/line_field.hpp"
#include "motionlab/option_table.hpp"

namespace motionlab {

// Largest number of cells a map may have (guards against an accidental
// resolution that would need gigabytes).
constexpr std::int64_t kMaxCSpaceCells = std::int64_t(1) << 27;

// The options of the maps by name (Python keywords, Octave pairs).
struct CSpaceOptions {
  double clearance = 0.0;     // cspace_map: a link this close to an obstacle collides
  int resolution = 256;       // cells per joint range [-pi, pi)
  int samples_per_link = 16;  // cspace_potential, fitness_space: points per link (0: exact)
};
// cspace_map takes clearance and resolution; cspace_potential and
// fitness_space take resolution and samples_per_link (0, or 2..100000). The
// cell limit for the arm's dof (kMaxCSpaceCells) is checked by the maps.
const OptionTable<CSpaceOptions>& cspace_map_option_table();
const OptionTable<CSpaceOptions>& cspace_potential_option_table();
const OptionTable<CSpaceOptions>& fitness_space_option_table();

// Cell centres -pi + (k + 1/2) 2 pi / n, k = 0..n-1 (resolution >= 2).
VecX cspace_axis(int resolution);

// Obstacles of a C-space map: segments k x 4 (x0 y0 x1 y1), circles k x 3
// (x y R, R >= 0); either may have 0 rows.
struct CSpaceObstacles {
  MatX segments = MatX(0, 4);
  MatX circles = MatX(0, 3);
};

// Throws naming `segments` / `circles` on bad shapes, NaN/inf, negative radii.
void validate(const CSpaceObstacles& obstacles);

struct CSpaceMap {
  int dof = 0;
  int resolution = 0;
  VecX axis;                           // cell centres (same for every joint)
  std::vector<std::uint8_t> occupied;  // resolution^dof cells, joint 1 fastest; 1 = forbidden
  std::size_t index(int i1, int i2, int i3 = 0) const {
    const std::size_t n = static_cast<std::size_t>(resolution);
    return static_cast<std::size_t>(i1) + n * (static_cast<std::size_t>(i2) + n * static_cast<std::size_t>(i3));
  }
  std::size_t count() const;  // number of forbidden cells
};

// Direct check of one configuration (same rule as the map). Validates q.
bool configuration_collides(const PlanarArm& arm, const CSpaceObstacles& obstacles, double clearance,
                            const Eigen::Ref<const VecX>& q);

// C-space obstacle map of a 2- or 3-dof arm (anything else: error naming
// `arm`). clearance >= 0, resolution >= 2.
CSpaceMap cspace_map(const PlanarArm& arm, const CSpaceObstacles& obstacles,
                     double clearance = CSpaceOptions().clearance, int resolution = CSpaceOptions().resolution);

// Potential over the 2-dof C-space: for each configuration the largest
// repulsive Po of `field` over points sampled along both links. With
// samples_per_link = S >= 2 the points are a + t (b - a), t = j / (S - 1);
// S = 0 asks for the exact per-link value sum_k Po(distance(link, segment k))
// (the true largest Po over the continuous link when at most one segment is
// within s of it, an upper bound otherwise). Result: resolution x resolution,
// rows = q2, columns = q1 (entry (i2, i1)).
MatX cspace_potential(const PlanarArm& arm, const LineObstacleField& field,
                      int resolution = CSpaceOptions().resolution,
                      int samples_per_link = CSpaceOptions().samples_per_link);

// Half-width, in cells, of the window a fitness maximum must dominate
// (5 x 5 cells): wide enough to ignore sampling artefacts of oblique ridges.
constexpr int kMaximaWindow = 2;

struct FitnessMaximum {
  int i1 = 0, i2 = 0;     // cell indices
  double q1 = 0.0, q2 = 0.0;  // the cell's centre configuration
  double value = 0.0;
};

struct FitnessSpace {
  VecX q1, q2;  // axes (cell centres)
  MatX F;       // rows = q2, columns = q1
  MatX Po;      // the C-space potential used (same layout)
  // Local maxima, highest first: cells higher than every other cell within
  // kMaximaWindow cells in q1 and q2 (angles wrap around); equal values are
  // broken by cell index so a flat top gives one maximum.
  std::vector<FitnessMaximum> maxima;
};

// GA fitness of paper eq. 3 over the 2-dof C-space:
//   F(q) = 1 / (Po(q) + exp(|fk(q) - goal|)),
// Po(q) as in cspace_potential (same samples_per_link rule).
FitnessSpace fitness_space(const PlanarArm& arm, const LineObstacleField& field, const Vec2& goal,
                           int resolution = CSpaceOptions().resolution,
                           int samples_per_link = CSpaceOptions().samples_per_link);

}  // namespace motionlab
