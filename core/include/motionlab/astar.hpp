// A* on an occupancy grid (docs/models/p003.md, "A*").
//
// Graph: the free cells of the map (after optional inflation by a robot
// radius), 8-connected. Straight moves cost 1 cell, diagonal moves sqrt(2)
// cells; a diagonal move is allowed only when BOTH orthogonal cells it
// passes between are free (no corner cutting: the robot never squeezes
// past the corner of a blocked cell, so the straight segments between
// consecutive cell centres are collision-free under the exact traversal of
// GridMap::segment_collides).
//
// Two variants of the move cost:
//  length   the textbook A*: a move costs its length only.
//  costmap  the planner the paper's robot ran (a ROS costmap with a 0.6 m
//           inflation radius): a move also pays gamma * max(0, r_o - d) of
//           the cell it enters, d being that cell's exact clearance
//           (GridMap::clearance of the map BEFORE inflation, metres) - the
//           clearance term of the via-point cost (pathcost.hpp), so A* and
//           the via-point planners optimise the same objective up to the
//           sampling of the path.
//
// Heuristic: the Euclidean distance - admissible and consistent for both
// variants (the clearance term is >= 0, so a move never costs less than
// its length), so the first time the goal is popped its cost is optimal
// and no node is re-expanded.
//
// Open list: a binary heap (std::priority_queue) with lazy deletion.
// Ties: among equal f the node with the LARGER g is expanded first (it is
// nearer the goal, which shortens the search on open ground); equal f and
// g fall back to the smaller linear cell index (row * width + col), so the
// result is deterministic. Neighbours are generated in a fixed order
// (E, N, W, S, NE, NW, SW, SE); a cell's parent only changes on a strictly
// better g.
#pragma once

#include <cstdint>
#include <string>

#include "motionlab/grid.hpp"
#include "motionlab/option_table.hpp"
#include "motionlab/plan_status.hpp"

namespace motionlab {

enum class AStarVariant { length, costmap };

// "length" / "costmap"; anything else is std::invalid_argument naming `variant`.
AStarVariant parse_astar_variant(const std::string& name);
const char* to_string(AStarVariant v);

struct AStarOptions {
  AStarVariant variant = AStarVariant::length;
  double r_o = 0.6;    // safety radius of the clearance term (m), costmap only
  double gamma = 1.0;  // weight of the clearance term, costmap only
};

// The options' one contract (names, ranges, docs, defaults from the struct),
// read by the Python keywords and the Octave name/value pairs alike.
const OptionTable<AStarOptions>& astar_option_table();

// The table's checks: throws std::invalid_argument naming `r_o` or `gamma`
// (negative or not finite).
void validate(const AStarOptions& opt);

struct AStarResult {
  PlanStatus status = PlanStatus::no_path;  // reached | no_path
  CellMat cells;                            // k x 2 (row, col), start cell first
  MatX path;                                // k x 2 world cell centres
  double length = 0.0;                      // metres along `path` (0 without a path)
  double clearance = 0.0;                   // sum of max(0, r_o - d) over the entered cells (costmap; else 0)
  double cost = 0.0;                        // the searched objective: length + gamma * clearance
  long long expanded = 0;                   // nodes popped and expanded
};

// start and goal are world points; their cells must be inside the map and
// free on the searched map (map inflated by `inflate` metres when > 0),
// otherwise std::invalid_argument naming `start` / `goal`. The costmap
// variant takes the clearance of `map` itself (not of the inflated map).
AStarResult astar(const GridMap& map, const Vec2& start, const Vec2& goal, double inflate = 0.0,
                  const AStarOptions& opt = AStarOptions());

// Same search between two cells (row, col) of a map used as is (its own
// clearance for the costmap variant).
AStarResult astar_cells(const GridMap& map, int start_row, int start_col, int goal_row, int goal_col,
                        const AStarOptions& opt = AStarOptions());

// The search on `searched` with a given per-cell clearance (metres,
// searched.height() x searched.width(); ignored by the length variant).
// Lets a caller that already holds the raw map's clearance reuse it.
AStarResult astar_cells(const GridMap& searched, const MatX& clearance, int start_row, int start_col,
                        int goal_row, int goal_col, const AStarOptions& opt);

}  // namespace motionlab
