#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/run_command.h"
#include "app/scenario_loader.h"
#include "planner/constrained/constrained_planner.h"

namespace srsplan::app {

/** A plan scenario's run: the task as planned, each projection's result, metrics.json and the folder. */
struct PlanRun {
  planner::PlanTaskSpec task;
  std::vector<std::pair<std::string, planner::PlanResult>> results;
  nlohmann::json json;
  std::string target;
  std::vector<std::string> warnings;
};

/**
 * `srsplan run` on a `kind: plan` scenario: plans the query once per projection and, when request.out is
 * set, writes trajectory_<projection>.csv (joints, tool point, |F| per interpolated state), metrics.json,
 * obstacles_xy.csv / obstacles_xz.csv and plan_plots.gp (tool path top and side views with the
 * obstacles, constraint violation along the path) into a staged results folder. A start or goal that
 * violates the constraint, lies outside the limits or in collision is an error naming the file and field.
 */
PlanRun ExecutePlanRun(const Scenario& s, const RunRequest& request);

/** The table `srsplan run` prints for a plan run. */
void PrintPlanRun(const Scenario& s, const PlanRun& run);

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
