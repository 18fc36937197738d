#pragma once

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
  /** The optimal planner (planner::OptimalPlannerNames) runs once per budget here, so that the table
   *  gives its path length against time; empty = time_limit_s alone. */
  std::vector<double> optimal_time_limits_s;
  std::uint32_t first_seed{1};
  bool progress{false};
  /** The request every run starts from (the scenario's: constraint, ends, margin, motion step, iteration
   *  cap, simplify, ...); its projection, planner, seed and time limit are set per run. Unset = built
   *  from the PlanCase. */
  std::optional<planner::PlanRequest> request;
};

/** One run of a cell. */
struct PlanRun {
  std::uint32_t seed{0};
  planner::PlanStatus status{planner::PlanStatus::kNotSolved};
  int ompl_status{0};  ///< the OMPL planner's status (planner::OmplPlannerStatusNames)
  double planning_s{0.0};
  double simplify_s{0.0};
  double total_s{0.0};
  double joint_length_rad{0.0};  ///< of a solved run
  double max_violation{0.0};
  double max_segment_violation{0.0};
  int raw_states{0};
  int simplified_states{0};
  int path_states{0};
  long checked_states{0};
  long collision_queries{0};
  long projection_calls{0};
  bool solved() const { return status == planner::PlanStatus::kSolved; }
};

struct PlanCell {
  planner::Projection projection;
  std::string planner;
  double time_limit_s{0.0};
  std::vector<PlanRun> run_records;  ///< every run, in seed order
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

/** "RRTConnect", or "AITstar@0.5s" for an optimal planner's cell (its budget). */
std::string CellPlannerLabel(const PlanCell& cell);

/** Runs every projection x planner cell, seeds first_seed, first_seed + 1, ...; `progress` (when given)
 *  shows the cell and run on one line, rewritten in place. */
std::vector<PlanCell> RunPlanBenchmark(const RobotModel& model, const CollisionWorld* world, const PlanCase& plan_case,
                                       const PlanBenchmarkOptions& options, std::ostream* progress);


}  // namespace srsplan::bench
