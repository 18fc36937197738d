#pragma once

#include "planner/constrained/constrained_planner.h"
#include "planner/run_spec.h"

namespace srsplan::planner {

/**
 * The request a plan run plans with `projection`: the task's request as the spec holds it (constraint,
 * planner, time and iteration budgets, clearance margin, sampling region, simplification, seed, SRS
 * options), with the start at spec.initial_joints and a pose goal solved by the SRS IK on the start's
 * branch. The plan step plans exactly this; a benchmark plans it too, varying only the planner, the seed
 * and the time limit, as ompl::tools::Benchmark runs one SimpleSetup. Throws RunSpecError
 * ("task.goal_pose") when the goal pose has no answer. Precondition: spec.kind() == RunKind::kPlan.
 */
PlanRequest PlanRequestFor(const RunSpec& spec, Projection projection);

/** A plan the planner refused before searching (the start, the goal or the request invalid) as the
 *  RunSpecError naming the field (initial_joints, task.goal_joints or task.goal_pose, task); returns for
 *  every other status. */
void ThrowIfRefused(const RunSpec& spec, const PlanResult& result);

}  // namespace srsplan::planner
