#pragma once

#include <string>
#include <vector>

#include "bench/plan_benchmark.h"
#include "planner/scenario/scenario_loader.h"

namespace srsplan::bench {

/**
 * @file
 * The plan benchmark of a scenario file (`srsplan bench plan`) and its split by run: a part plans runs
 * first_run .. first_run + run_count - 1 of every cell (seeds first_seed + run, as the serial benchmark
 * plans them), and parts covering the runs in order merge into the serial benchmark's cells.
 */

/** The benchmark's options as written on the command line (each checked against the range its scenario
 *  key or the benchmark defines, with that message after the flag's name; empty = the default). */
struct PlanBenchmarkFlags {
  std::string runs{"10"};
  std::string rrtconnect_runs;  ///< empty = runs
  std::string projections;      ///< comma-separated or `all`; empty = the file's task.projections
  std::string planners;         ///< comma-separated or `all`; empty = the file's task.planner
  std::string time_limit_s;     ///< empty = the file's task.time_limit_s
  std::string optimal_times;    ///< "0.5,1,2" (s)
};

/** The options of `flags`; throws std::invalid_argument naming the flag (--runs, --projections, ...). */
PlanBenchmarkOptions ParsePlanBenchmarkFlags(const PlanBenchmarkFlags& flags);

/** The scenario file with `set` applied; throws scenario::ScenarioError naming the file and field (task.kind
 *  for a file that is not a plan, or a sweep). */
scenario::ScenarioPlan LoadPlanBenchmarkScenario(const std::string& path, const std::vector<std::string>& set);

/** The benchmark's first line ("bench plan NAME: runs 10, time limit ..., seeds from 1, ..."), with "\n". */
std::string PlanBenchmarkHeader(const scenario::Scenario& s, const PlanBenchmarkOptions& options);

/** The largest number of runs of any cell (the range parts split). */
int PlanBenchmarkMaxRuns(const PlanBenchmarkOptions& options);

/** A part's cells as text (JSON, every run record and IK call time; doubles round-trip exactly), and back. */
std::string PlanCellsToText(const std::vector<PlanCell>& cells);
std::vector<PlanCell> PlanCellsFromText(const std::string& text);

/** Parts of one benchmark (the same cells), each a range of runs, given in run order: the cells of the
 *  serial benchmark (run records in seed order, counts summed). Throws std::invalid_argument when the
 *  parts' cells differ or their seeds do not follow each other. */
std::vector<PlanCell> MergePlanParts(const std::vector<std::vector<PlanCell>>& parts);

}  // namespace srsplan::bench
