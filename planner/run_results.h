#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/cartesian_task.h"
#include "planner/constrained/constrained_planner.h"
#include "planner/heap_optional.h"
#include "planner/path_metrics.h"
#include "planner/path_runner.h"
#include "planner/q0_search.h"
#include "planner/run_spec.h"
#include "scene/collision_world.h"
#include "scene/robot_geometry.h"
#include "scene/trajectory_clearance.h"

namespace srsplan::planner {

struct ScrewSimulationResult;  // planner/screw_sequence.h (not included here)

/** @file What a run produced: the output of planner::RunPipeline (run_pipeline.h). */

/** A plan's run with one projection: what the planner returned. */
struct PlanOutcome {
  Projection projection{Projection::kSrs};
  /** The request as planned (the task's, with this projection and the resolved goal). */
  PlanRequest request;
  PlanResult result;
};

/** One solver's outcome (for a plan: one projection's): its label, the registered name of the solver
 *  that ran, its answers, their figures. */
struct SolverOutcome {
  std::string label;
  std::string solver_name;
  /** The joints along the path, one point per path point (a plan: one per interpolated state, every
   *  point solved; none when the plan failed). */
  PathSolution solution;
  /** Kind path: the path's figures (drift, errors, elbow, manipulability, solve times). */
  PathMetrics metrics;
  /** Kind plan: the planner's result. */
  std::optional<PlanOutcome> plan;
  /** With a scene: the clearance along the path (every point, the motion between points). */
  std::optional<TrajectoryClearance> clearance;
  /** With a scene: the move from the start configuration (initial_joints) to the first path point, checked
   *  like the motion between points (a q0 far from the start can swing the arm before the path begins). */
  std::optional<MotionCheckResult> start_motion;
  /** With `q0: auto`: what the search chose. */
  std::optional<Q0SearchResult> q0_search;
  /** The physics check of the solution (the simulation step); unset when not simulated. */
  HeapOptional<ScrewSimulationResult> simulation;
};

/** What a run produced. */
struct RunResults {
  /** Kind path: the path every solver traces (empty for a plan). */
  CartesianPath path;
  /** The solvers as run: the spec's, with `q0: auto` resolved into a q0, and what each search found. */
  std::vector<SolverRunSpec> solvers_run;
  std::vector<std::optional<Q0SearchResult>> q0_searches;
  std::vector<SolverOutcome> solvers;
  /** With a scene: the robot's collision geometry and the world of obstacles. */
  std::unique_ptr<const RobotGeometry> geometry;
  std::unique_ptr<const CollisionWorld> world;
  /** The run was cancelled (RunSpec::cancel): what the steps hold is partial and must not be written. */
  bool cancelled{false};
};

/** The colliding pair of a clearance query in `results`' world: (link, obstacle) or, for a self
 *  collision, (link, other link); empty names when `at` is free. */
std::pair<std::string, std::string> CollidingPair(const RunResults& results, const ClearanceResult& at);

/** Kind plan: true when no projection found a path (the run succeeded, its task did not). */
bool NoPlanSolved(const RunResults& results);

}  // namespace srsplan::planner
