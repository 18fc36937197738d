#pragma once

#include <memory>
#include <vector>

#include "planner/run_results.h"
#include "planner/run_spec.h"
#include "planner/run_step.h"
#include "planner/run_steps.h"

namespace srsplan::planner {

/**
 * @file
 * One way through a run: a plain RunSpec (what a scenario file asks for, already parsed and validated
 * field by field by the app) goes through a fixed list of steps (the path, then each solver's answers and
 * their figures; clearance, planning and simulation steps slot in as further RunSteps) and comes out as
 * RunResults, which the app writes. No step reads or writes files.
 */

/** The steps of a repetitive-task run, in order. */
std::vector<std::unique_ptr<RunStep>> DefaultRunSteps();

/** Runs `steps` on `spec`. Throws RunSpecError (input), std::invalid_argument (solver options). */
RunResults RunPipeline(const RunSpec& spec, const std::vector<std::unique_ptr<RunStep>>& steps,
                       const RunProgress& progress = {});

}  // namespace srsplan::planner
