#pragma once

#include <memory>

#include "planner/run_step.h"

namespace srsplan::planner {

/** @file The steps of the run pipeline (run_pipeline.h), one concept each. */

/** The path from the task (generated, and checked for reach when the arm is SRS). */
std::unique_ptr<RunStep> MakePathStep();
/** The scene (when there is one): the robot's collision geometry and the world, and the start
 *  configuration checked (in collision: a RunSpecError naming the link and the obstacle). */
std::unique_ptr<RunStep> MakeSceneStep();
/** `q0: auto` resolved for every SRS solver that asks for it (needs the scene). */
std::unique_ptr<RunStep> MakeQ0SearchStep();
/** Every solver along the path, with its figures (planner::SolvePath, ComputePathMetrics). */
std::unique_ptr<RunStep> MakeSolveStep();
/** Kind plan: the query planned once per projection (PlanRequestFor, ConstrainedPlanner) in the scene's
 *  world; each projection's interpolated states become a SolverOutcome (plan_step.cpp). */
std::unique_ptr<RunStep> MakePlanStep();
/** Every solver's path (a plan's states) checked against the scene (CheckTrajectory): every point and the
 *  motion between points at the scene's motion step; a plan that found no path has nothing to check. */
std::unique_ptr<RunStep> MakeClearanceStep();

/** When the spec asks for it (RunSpec::simulate), every solver's solution played in the physics world
 *  (SolverOutcome::simulation); the obstacles are the scene's (simulation_step.cpp). */
std::unique_ptr<RunStep> MakeSimulationStep();

}  // namespace srsplan::planner
