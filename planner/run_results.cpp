#include "planner/run_results.h"

namespace srsplan::planner {

std::pair<std::string, std::string> CollidingPair(const RunResults& results, const ClearanceResult& at) {
  if (at.obstacle_collision && at.closest_link >= 0 && at.closest_obstacle >= 0) {
    return {results.geometry->link(at.closest_link).name,
            results.world->obstacles()[static_cast<std::size_t>(at.closest_obstacle)].name};
  }
  if (at.self_collision) return {results.geometry->link(at.self.link_a).name, results.geometry->link(at.self.link_b).name};
  return {"", ""};
}

bool NoPlanSolved(const RunResults& results) {
  bool any_plan = false;
  for (const SolverOutcome& o : results.solvers) {
    if (!o.plan) continue;
    any_plan = true;
    if (o.plan->result.solved()) return false;
  }
  return any_plan;
}

}  // namespace srsplan::planner
