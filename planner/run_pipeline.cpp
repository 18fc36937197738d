#include "planner/run_pipeline.h"

#include <stdexcept>

namespace srsplan::planner {

std::vector<std::unique_ptr<RunStep>> DefaultRunSteps() {
  std::vector<std::unique_ptr<RunStep>> steps;
  steps.push_back(MakePathStep());
  steps.push_back(MakeSceneStep());
  steps.push_back(MakeQ0SearchStep());
  steps.push_back(MakeSolveStep());
  steps.push_back(MakeClearanceStep());
  steps.push_back(MakeSimulationStep());
  return steps;
}

RunResults RunPipeline(const RunSpec& spec, const std::vector<std::unique_ptr<RunStep>>& steps,
                       const RunProgress& progress) {
  if (!spec.model) throw std::invalid_argument("RunPipeline: the spec has no robot model");
  RunResults results;
  results.solvers_run = spec.solvers;
  results.q0_searches.resize(spec.solvers.size());
  for (const auto& step : steps) step->Run(spec, &results, progress);
  return results;
}

}  // namespace srsplan::planner
