#pragma once

#include "planner/run_pipeline.h"
#include "planner/scenario/scenario_loader.h"

namespace srsplan::scenario {

/** Runs `s` through the pipeline (planner::RunPipeline with the steps of its kind); an input only the run
 *  can reject (a path point out of reach, a start in collision, a goal pose without an answer) becomes a
 *  ScenarioError naming the file and the field. `progress` may be empty. */
planner::RunResults Execute(const Scenario& s, const planner::RunProgress& progress = {});

}  // namespace srsplan::scenario
