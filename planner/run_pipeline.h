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
 * One way through every run: a plain RunSpec (what a scenario file asks for, read and checked field by
 * field by planner/scenario, or filled by a library user) is validated (Validate) and goes through the
 * steps of its kind (StepsFor), and comes out as RunResults, which planner/scenario writes. A plan is a
 * step like the others: the scene, the clearance along every result and the physics check (where the
 * task allows it) are the same steps for every kind. No step reads or writes files.
 */

/** The steps of a run of `spec`'s kind, in order: a path: path, scene, q0_search, solve, clearance,
 *  simulate; a plan: scene, plan, clearance, simulate. */
std::vector<std::unique_ptr<RunStep>> StepsFor(const RunSpec& spec);

/** Validates `spec` and runs `steps` on it. Throws RunSpecError (a Validate problem or input a step
 *  rejects), std::invalid_argument (solver options). */
RunResults RunPipeline(const RunSpec& spec, const std::vector<std::unique_ptr<RunStep>>& steps,
                       const RunProgress& progress = {});

/** Validates `spec` and runs StepsFor(spec) on it. */
RunResults RunPipeline(const RunSpec& spec, const RunProgress& progress = {});

}  // namespace srsplan::planner
