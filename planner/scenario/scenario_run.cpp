#include "planner/scenario/scenario_run.h"

namespace srsplan::scenario {

planner::RunResults Execute(const Scenario& s, const planner::RunProgress& progress) {
  try {
    return planner::RunPipeline(s.spec, progress);
  } catch (const planner::RunSpecError& e) {
    throw ScenarioError(s.file + ": " + e.field() + ": " + e.what());
  }
}

}  // namespace srsplan::scenario
