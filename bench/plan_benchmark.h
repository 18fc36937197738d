#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "planner/constrained/constrained_planner.h"
#include "planner/run_spec.h"
#include "planner/value_range.h"

namespace srsplan::bench {

/**
 * @file
 * The constrained planning benchmark: a plan run's validated spec (planner::RunSpec of kind plan, from a
 * scenario file) planned many times, as ompl::tools::Benchmark runs one SimpleSetup: every run plans the
 * very request `srsplan run` plans (planner::PlanRequestFor: constraint, budgets, clearance margin,
 * region, simplification, SRS options) in the run's world, varying only the projection, the planner, the
 * seed and (when asked) the time limit.
 */

/** Seeded runs per cell (--runs, --rrtconnect-runs, --other-runs). */
inline constexpr planner::ValueRange kPlanRunsRange{1.0, 100000.0, false, true, ""};

/** Options of the plan benchmark. */
struct PlanBenchmarkOptions {
  std::vector<planner::Projection> projections;  ///< empty = the spec's task.projections
  std::vector<std::string> planners;              ///< empty = the spec's task.planner
  int runs{10};
  /** Runs for RRTConnect when set (the 50); others use `runs`. */
  std::optional<int> rrtconnect_runs;
  /** Runs for the other planners when set (srsplan_plan_benchmark's --other-runs). */
  std::optional<int> other_runs;
  /** Unset = the spec's task.time_limit_s. */
  std::optional<double> time_limit_s;
  /** Seeds first_seed, first_seed + 1, ...; unset = the spec's task.seed. */
  std::optional<std::uint32_t> first_seed;
  /** The optimal planner (planner::OptimalPlannerNames) runs once per budget here, so that the table
   *  gives its path length against time; empty = the time limit alone. */
  std::vector<double> optimal_time_limits_s;
  /** A part of the runs (bench/plan_experiment.h): runs first_run .. first_run + run_count - 1 of every
   *  cell (seeds first_seed + run), clipped to the cell's runs; a cell's `runs` is then the part's.
   *  Unset run_count = every run from first_run. */
  int first_run{0};
  std::optional<int> run_count;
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

/** The time limit and first seed the cells use (the options', else the spec's). */
double BenchTimeLimit(const planner::RunSpec& spec, const PlanBenchmarkOptions& options);
std::uint32_t BenchFirstSeed(const planner::RunSpec& spec, const PlanBenchmarkOptions& options);

/**
 * Runs every planner x projection cell on `spec` (kind plan), seeds first_seed, first_seed + 1, ...: the
 * spec is validated, its scene built once (the scene step: the run's world, self-collision as the file
 * says) and a start, goal or request the planner refuses is refused before the first cell. Throws
 * planner::RunSpecError naming the field (the caller prefixes the file). Empty planners = the spec's
 * task.planner. `progress` (when given) shows the cell and run on one line, rewritten in place.
 */
std::vector<PlanCell> RunPlanBenchmark(const planner::RunSpec& spec, const PlanBenchmarkOptions& options,
                                       std::ostream* progress);

}  // namespace srsplan::bench
