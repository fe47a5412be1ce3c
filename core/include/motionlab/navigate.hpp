// Navigation in a partially known map (docs/models/p003.md, paper section 4.2):
// the robot follows a global plan, scans the TRUE (world) map with its LiDAR,
// adds what it sees to its KNOWN map and replans from where it is when the
// rest of its plan runs into something it has just discovered.
//
// Simulation loop, one step of dt seconds:
//  1. at every LiDAR period the robot scans the world map from its pose
//     (heading = direction of travel); every returned cell not yet occupied
//     in the known map becomes occupied, and the planning map (the known map
//     inflated by robot_radius, updated incrementally with the same
//     cell-centre disc rule as GridMap::inflate) gains the cells around it;
//  2. if the remaining plan (from the robot's position on) passes through a
//     cell that became blocked in this scan, the global planner is called
//     again from the current position (a "blocked" event in the log);
//  3. the robot advances dt along its speed profile (SpeedProfile: v_max,
//     a_max, corner caps; after a replan the profile restarts at the current
//     speed, capped by the corner rule for the change of direction);
//  4. the step is checked against the TRUE map: the segment travelled must
//     not enter the world map inflated by body_radius (the robot's body;
//     smaller than robot_radius by the discretisation slack of planning on
//     cell centres). A hit sets `collided` and stops with status collision.
// The run ends with reached (the plan's end, within goal_tol of the goal),
// no_path (the planner failed), collision, or max_iterations (max_time of
// simulated time or max_replans replans used up).
//
// When a replan starts inside the planning map's obstacles (an obstacle
// seen late, closer than robot_radius), the planner starts from the nearest
// free cell centre instead (breadth-first search, within 1 m) and the path
// is prefixed with the robot's position, so the robot backs out first.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "motionlab/plan_status.hpp"
#include "motionlab/grid.hpp"
#include "motionlab/mobile.hpp"
#include "motionlab/option_table.hpp"

namespace motionlab {

// What a global planner is asked to solve.
struct PlanRequest {
  const GridMap& known;     // the robot's map: mapped obstacles plus everything seen so far
  const GridMap& inflated;  // `known` inflated by robot_radius: plan collision-free on this one
  Vec2 start, goal;
  double robot_radius = 0.2;
  std::uint64_t seed = 0;   // a different seed for every call of a run (options.seed + call index)
};

// A global planner: writes a path (k x 2, world coordinates, from near
// start to near goal) and returns true, or returns false when it found no
// collision-free path. navigate() prefixes the start and appends the goal
// when the path does not already begin / end there.
using GlobalPlanner = std::function<bool(const PlanRequest& request, MatX& path)>;

enum class ReplanReason {
  initial,  // the first plan, at t = 0
  blocked,  // the remaining plan crossed a newly seen obstacle
};
const char* to_string(ReplanReason r);

struct ReplanEvent {
  double time = 0.0;           // simulated time of the call (s)
  Vec3 pose = Vec3::Zero();    // (x, y, heading) of the robot then
  ReplanReason reason = ReplanReason::initial;
  bool success = false;        // the planner returned a path
  MatX path;                   // the new plan (k x 2; empty on failure)
  double cpu_time = 0.0;       // CPU time of the planner call (s, this thread)
  int new_cells = 0;           // cells the triggering scan added to the known map
};

struct NavigateOptions {
  double robot_radius = 0.2;   // inflation of the planning map (m)
  double body_radius = 0.15;   // the robot's body for the check against the true map (m)
  double v_max = 0.3;          // m/s
  double a_max = 0.5;          // m/s^2
  double dt = 0.05;            // simulation step (s); the trajectory is sampled with it
  double goal_tol = 0.1;       // the plan must end this close to the goal (m)
  double max_time = 300.0;     // simulated time budget (s)
  int max_replans = 50;        // replans after the initial plan
  Lidar lidar = Lidar();       // its rate sets the scan period; its noise is seeded by `seed`
  std::uint64_t seed = 0;
};

// The loop's numeric options with ranges, defaults and docs (the one
// contract of navigate's keywords and ml_navigate's name/value pairs; the
// lidar is an object and travels beside them).
const OptionTable<NavigateOptions>& navigate_option_table();
// Throws std::invalid_argument naming the offending option (the table).
void validate(const NavigateOptions& options);

struct NavigationResult {
  PlanStatus status = PlanStatus::max_iterations;
  MatX trajectory;             // m x 4 rows (t, x, y, heading) every dt, from t = 0
  double time = 0.0;           // traversed time (s)
  double length = 0.0;         // traversed length (m)
  int replans = 0;             // planner calls after the initial one
  std::vector<ReplanEvent> log;  // every planner call, the initial one first
  bool collided = false;       // the trajectory entered the true map's obstacles (body_radius)
  double planning_time = 0.0;  // total planner CPU time (s)
  GridMap known;               // the known map at the end (mapped + seen)
};

// world_map: the truth the LiDAR sees and collisions are checked against;
// known_map: the robot's prior map (same size, resolution and origin).
// start and goal must be free in the known map inflated by robot_radius.
NavigationResult navigate(const GridMap& world_map, const GridMap& known_map, const Vec2& start,
                          const Vec2& goal, const GlobalPlanner& planner,
                          const NavigateOptions& options = NavigateOptions());

// ---- the global-planner adapter ----------------------------------------------
//
// One entry point for the paper's four planners on a known map, so that
// navigate(), the benchmarks and the comparison runner use the same
// settings:
//   astar            8-connected A* on the map inflated by robot_radius,
//                    by default the costmap variant (each move also pays
//                    gamma * max(0, safety_radius - d), astar.hpp);
//   ga, coa, mcoa,   the via-point path (docs/models/p003.md, k via points)
//   emcoa            optimised with the GA / cuckoo variant; the path counts
//                    as found only when it is collision-free on the inflated
//                    map (no colliding samples).
struct GlobalPlannerSettings {
  int via_points = 6;            // k
  double safety_radius = 0.6;    // r_o of the clearance penalty (m)
  double gamma = 1.0;            // clearance penalty weight
  double collision_cost = 1000;  // C_coll per colliding sample
  // A*: "costmap" (the paper's global planner on its inflated costmap,
  // the default) or "length" (the textbook A*).
  std::string astar_variant = "costmap";
  // GA (paper section 2.1.2 / fig. 8: population 600, crossover 0.95);
  // generations chosen so that the GA spends about the evaluations of an
  // EMCOA run (~9000), our choice: the paper gives no generation count.
  int ga_population = 600;
  int ga_generations = 15;
  double ga_crossover_prob = 0.95;
  // Cuckoo: the defaults of CuckooOptions are the paper's table 2.
  int cuckoo_population = 14;
  int cuckoo_max_iterations = 100;
};

struct GlobalPlan {
  PlanStatus status = PlanStatus::no_path;  // reached (a collision-free path) or no_path
  MatX path;                 // k x 2 from start to goal (the best found, even when it collides)
  double length = 0.0;       // m
  double cost = 0.0;         // via-point cost of `path` (polyline_cost, for every method)
  std::int64_t evaluations = 0;  // cost evaluations (A*: expanded nodes)
  double cpu_time = 0.0;     // s, this thread
  std::vector<double> history;  // best cost per iteration / generation (empty for A*)
};

// method: "astar" (settings.astar_variant, costmap by default),
// "astar_length" (the textbook A*), "ga", "coa", "mcoa" or "emcoa". `map` is the robot's map
// (not inflated); it is inflated by robot_radius here.
GlobalPlan plan_global(const GridMap& map, const Vec2& start, const Vec2& goal, const std::string& method,
                       std::uint64_t seed = 0, double robot_radius = 0.2,
                       const GlobalPlannerSettings& settings = GlobalPlannerSettings());

// The same as a GlobalPlanner for navigate() (it plans on request.known,
// with request.seed and request.robot_radius). Throws for an unknown method.
GlobalPlanner make_global_planner(const std::string& method,
                                  const GlobalPlannerSettings& settings = GlobalPlannerSettings());

// CPU time of the calling thread (s), for timing planners.
double thread_cpu_seconds();

}  // namespace motionlab
