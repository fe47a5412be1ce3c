// The shared vocabulary's few out-of-line pieces (plan_status.hpp,
// objective.hpp); the other shared helpers are header-only (common.hpp).
#include "motionlab/common.hpp"
#include "motionlab/objective.hpp"
#include "motionlab/plan_status.hpp"

namespace motionlab {

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::reached: return "reached";
    case PlanStatus::local_minimum: return "local_minimum";
    case PlanStatus::oscillation: return "oscillation";
    case PlanStatus::max_iterations: return "max_iterations";
    case PlanStatus::no_path: return "no_path";
    case PlanStatus::collision: return "collision";
    case PlanStatus::blocked: return "blocked";
    case PlanStatus::infeasible: return "infeasible";
  }
  return "unknown";
}

FunctionObjective::FunctionObjective(Eigen::Index dim, Function f) : dim_(dim), f_(std::move(f)) {
  require(dim >= 1, "dim", "must be at least 1 (got " + fmt(dim) + ")");
  require(static_cast<bool>(f_), "f", "must be a callable");
}

}  // namespace motionlab
