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
  bool quiet{false};
};

/** `srsplan bench plan`: the plan scenario's validated request (every task key) planned N seeded times
 *  per planner x projection cell; prints the table (success, median / p90 / mean time, path length,
 *  max |F|, projection call time) and the srs speed-up, and with --json writes {scenario, runs,
 *  time_limit_s, cells, projection_call_us}. Returns the exit code. */
int RunBenchPlan(const BenchPlanArgs& args);

}  // namespace srsplan::app
