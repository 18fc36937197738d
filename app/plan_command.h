#pragma once

#include <string>
#include <vector>

#include "app/run_command.h"
#include "app/scenario_loader.h"

namespace srsplan::app {

/**
 * `srsplan run` on a `kind: plan` scenario: plans the query once per projection and writes
 * trajectory_<projection>.csv (joints, tool point, |F| per interpolated state), metrics.json,
 * obstacles_xy.csv / obstacles_xz.csv and plan_plots.gp (tool path top and side views with the
 * obstacles, constraint violation along the path) into a staged results folder, then prints the table.
 * A start or goal that violates the constraint, lies outside the limits or in collision is an error
 * naming the file and field. Returns the exit code.
 */
int RunPlanScenario(const Scenario& s, const RunArgs& args);

/** Arguments of `srsplan bench plan`. */
struct BenchPlanArgs {
  std::string scenario;
  int runs{10};
  /** RRTConnect's runs (the 50); 0 = `runs`. */
  int rrtconnect_runs{0};
  std::string projections;  ///< comma-separated; empty = all
  std::string planners;     ///< comma-separated; empty = all
  double time_limit_s{0.0}; ///< 0 = the scenario's
  std::string json_path;
  /** Optimal planner budgets "0.5,1,2" (s; each its own cell, for path length against time). */
  std::string optimal_times;
  /** Results folder: table.txt, table.csv, plan_runs.csv, bench_plan.json, ompl_benchmark.log, box plots. */
  std::string out;
  bool force{false};
  /** The cells in OMPL's benchmark log format (for Planner Arena). */
  std::string ompl_log;
  bool quiet{false};
};

/** `srsplan bench plan`: every space x planner, N seeded runs each, on a plan scenario (the scenario's
 *  request: margin, motion step, iteration cap, simplify); prints the table (bench::PrintPlanTable) and
 *  srs_chart's comparison; --json writes bench::PlanBenchmarkJson, --ompl-log OMPL's benchmark log,
 *  --out a results folder with the tables, the runs, the log and box plots (gnuplot). */
int RunBenchPlan(const BenchPlanArgs& args);

}  // namespace srsplan::app
