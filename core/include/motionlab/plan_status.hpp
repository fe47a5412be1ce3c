// The planners' shared vocabulary: why a planning run ended. Its own header
// so that a planner needs no other planner's header to report a status.
#pragma once

namespace motionlab {

// The one status enum of every planner in the library (gradient descent,
// the fuzzy-GA arm planner, A*, the replanning loop, the kinodynamic RRTs);
// each planner documents which values it can return.
enum class PlanStatus {
  reached,         // the goal (region) was reached
  local_minimum,   // stuck: no progress possible from here
  oscillation,     // the path keeps revisiting the same places
  max_iterations,  // the step / node / iteration budget ran out
  no_path,         // the search space holds no path (A*, RRT level expansion)
  collision,       // the produced motion hits an obstacle (planner with safety units disabled)
  blocked,         // the robot cannot move past an obstacle (gap narrower than it needs)
  infeasible,      // the motion needs inputs outside the actuator bounds
};

const char* to_string(PlanStatus s);

}  // namespace motionlab
