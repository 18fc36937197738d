#pragma once

#include <string>
#include <vector>

namespace srsplan::app {

/** Arguments of `srsplan bench plan`, as written on the command line (each checked against the range its
 *  scenario key or the benchmark defines, with the same message). */
struct BenchPlanArgs {
  std::string scenario;
  std::string runs{"10"};
  /** RRTConnect's runs (the 50); empty = `runs`. */
  std::string rrtconnect_runs;
  std::string projections;  ///< comma-separated or `all`; empty = the file's task.projections
  std::string planners;     ///< comma-separated or `all`; empty = the file's task.planner
  std::string time_limit_s; ///< empty = the file's task.time_limit_s (the same range)
  /** `FIELD=VALUE` overrides of the scenario, as `srsplan run --set`. */
  std::vector<std::string> set;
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

/** `srsplan bench plan`: the plan scenario's validated request (every task key) planned N seeded times
 *  per planner x space cell (an optimal planner once per --optimal-times budget); prints the table
 *  (bench::PrintPlanTable) and srs_chart's comparison; --json writes bench::PlanBenchmarkJson,
 *  --ompl-log OMPL's benchmark log, --out a results folder with the tables, the runs, the log and box
 *  plots (gnuplot). The outputs are checked before the first run. Returns the exit code. */
int RunBenchPlan(const BenchPlanArgs& args);

}  // namespace srsplan::app
