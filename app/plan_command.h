#pragma once

#include <string>
#include <vector>

#include "app/run_command.h"
#include "planner/scenario/scenario_loader.h"

namespace srsplan::app {

/**
 * `srsplan run` on a `kind: plan` scenario: plans the query once per projection and writes
 * trajectory_<projection>.csv (joints, tool point, |F| per interpolated state), metrics.json,
 * obstacles_xy.csv / obstacles_xz.csv and plan_plots.gp (tool path top and side views with the
 * obstacles, constraint violation along the path) into a staged results folder, then prints the table.
 * A start or goal that violates the constraint, lies outside the limits or in collision is an error
 * naming the file and field. Returns the exit code.
 */
int RunPlanScenario(const scenario::Scenario& s, const RunArgs& args);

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
  bool quiet{false};
};

/** `srsplan bench plan`: every projection x planner, N seeded runs each, on a plan scenario; prints
 *  the table (success, median / p90 / mean time, path length, max |F|, projection call time) and the
 *  srs speed-up, and with --json writes {scenario, runs, time_limit_s, cells, projection_call_us}. */
int RunBenchPlan(const BenchPlanArgs& args);

}  // namespace srsplan::app
