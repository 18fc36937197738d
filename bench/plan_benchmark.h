#pragma once

#include <atomic>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "ik/robot_model.h"
#include "planner/constrained/constrained_planner.h"
#include "scene/obstacle.h"

namespace srsplan::bench {

/** A constrained planning case: obstacles, the constraint, start and goal. */
struct PlanCase {
  std::string name;
  std::vector<Obstacle> obstacles;
  planner::ToolConstraintSpec constraint;
  Eigen::VectorXd start, goal;
  std::optional<planner::ToolRegion> region;
};

/** The case on the iiwa 14: the tool held pointing down (axis constraint, z along -z of the
 *  base), a wall 0.6 m high between start (tool at y = -0.45 m) and goal (y = +0.45 m) in front of the
 *  robot, tolerance 1e-6. Start and goal are solved by the SRS IK at swivel 0 and checked on the
 *  constraint. Throws std::runtime_error when they cannot be solved (a changed model). */
PlanCase WallCase(const RobotModel& model, bool with_wall = true);

/** Options of the plan benchmark. */
struct PlanBenchmarkOptions {
  std::vector<planner::Projection> projections;  ///< empty = all
  std::vector<std::string> planners;              ///< empty = all
  int runs{10};
  /** Runs for RRTConnect when set (the 50); others use `runs`. */
  std::optional<int> rrtconnect_runs;
  /** Runs for the other planners when set (srsplan_plan_benchmark's --other-runs). */
  std::optional<int> other_runs;
  double time_limit_s{10.0};
  std::uint32_t first_seed{1};
  bool progress{false};
  /** Cancellation hook (planner/cancel.h), passed to every plan; once set, RunPlanBenchmark returns the
   *  cells so far (partial). Null = never. */
  const std::atomic<bool>* cancel{nullptr};
};

struct PlanCell {
  planner::Projection projection;
  std::string planner;
  int runs{0};
  int solved{0};
  int invalid_paths{0};
  std::vector<double> times_s;          ///< planning time of every run (solved or not)
  std::vector<double> solved_times_s;   ///< of the solved runs
  std::vector<double> path_lengths_rad; ///< of the solved runs
  double max_violation{0.0};            ///< over every solved path's interpolated states
  long projection_calls{0};
  long projection_successes{0};
  long on_held_branch{0};
  std::vector<double> call_us;          ///< per-call projection times, pooled over the runs
};

/** Runs every projection x planner cell, seeds first_seed, first_seed + 1, ... */
std::vector<PlanCell> RunPlanBenchmark(const RobotModel& model, const CollisionWorld* world, const PlanCase& plan_case,
                                       const PlanBenchmarkOptions& options, std::ostream* progress);

/** Our table: one line per cell (solved, median / p90 / mean planning time, path length, max |F|,
 *  projection call median / p99 and success share), then the srs speed-up over each other projection. */
void PrintPlanTable(const std::vector<PlanCell>& cells, std::ostream& out);

}  // namespace srsplan::bench
