#include "planner/run_pipeline.h"

#include <stdexcept>

namespace srsplan::planner {

std::vector<std::unique_ptr<RunStep>> StepsFor(const RunSpec& spec) {
  std::vector<std::unique_ptr<RunStep>> steps;
  switch (spec.kind()) {
    case RunKind::kPath:
      steps.push_back(MakePathStep());
      steps.push_back(MakeSceneStep());
      steps.push_back(MakeQ0SearchStep());
      steps.push_back(MakeSolveStep());
      break;
    case RunKind::kPlan:
      steps.push_back(MakeSceneStep());
      steps.push_back(MakePlanStep());
      break;
  }
  steps.push_back(MakeClearanceStep());
  steps.push_back(MakeSimulationStep());
  return steps;
}

RunResults RunPipeline(const RunSpec& spec, const std::vector<std::unique_ptr<RunStep>>& steps,
                       const RunProgress& progress) {
  if (auto problem = Validate(spec)) throw RunSpecError(problem->field, problem->message);
  RunResults results;
  results.solvers_run = spec.solvers;
  results.q0_searches.resize(spec.solvers.size());
  for (const auto& step : steps) step->Run(spec, &results, progress);
  return results;
}

RunResults RunPipeline(const RunSpec& spec, const RunProgress& progress) {
  return RunPipeline(spec, StepsFor(spec), progress);
}

}  // namespace srsplan::planner
