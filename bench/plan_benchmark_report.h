#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "bench/plan_benchmark.h"

namespace srsplan::bench {

/** A cell's figures over its runs. Times are planning times (the planner's solve) of every run, a
 *  failed run counting with the time it took; lengths are joint-space lengths (rad) of solved paths. */
struct PlanCellSummary {
  int runs{0};
  int solved{0};
  int invalid_paths{0};
  double median_s{0.0};
  double p90_s{0.0};
  double mean_s{0.0};
  double simplify_median_s{0.0};
  double total_median_s{0.0};           ///< setup + planning + simplification + the path's re-check
  double length_median_rad{0.0};        ///< NaN when no run solved
  double max_violation{0.0};            ///< largest ||F|| of a solved path's state
  double max_segment_violation{0.0};    ///< largest ||F|| at a solved path's segment midpoint
  double checked_median{0.0};           ///< states checked for validity (planning and simplification)
  double queries_median{0.0};           ///< of those, collision queries
  double ik_median_us{0.0};             ///< per projection or chart IK call, NaN without calls
  double ik_p99_us{0.0};
  double ik_max_us{0.0};
};
PlanCellSummary Summarize(const PlanCell& cell);

/** The text table: one line per cell (planner, space, solved, median / p90 / mean planning time, median
 *  simplification time, median path length, max |F|, median checked states and collision queries, IK
 *  call median / p99), then per planner how srs_chart compares with the other spaces (CompareChart). */
void PrintPlanTable(const std::vector<PlanCell>& cells, std::ostream& out);

/** Per planner label: srs_chart's solved count against the best other space's; its median planning
 *  time against the fastest of newton / newton_tight / atlas / tangent_bundle that solved a run (and
 *  the ratio); its median path length against the shortest median of those. One line each, for the
 *  table. Empty when there is no srs_chart cell. */
std::vector<std::string> CompareChart(const std::vector<PlanCell>& cells);

/** The table as CSV (one row per cell, the PlanCellSummary fields). */
std::string PlanTableCsv(const std::vector<PlanCell>& cells);

/** Every run as CSV: cell, planner, space, seed, status, solved, times, length, |F|, counts. */
std::string PlanRunsCsv(const std::vector<PlanCell>& cells);

/** What the benchmark logs around the cells. */
struct PlanBenchmarkInfo {
  std::string experiment;   ///< the scenario's name
  std::string host;         ///< the machine's host name
  std::string cpu;          ///< the machine's description
  std::string date;         ///< start, "YYYY-MM-DD HH:MM:SS"
  std::uint32_t first_seed{1};
  double time_limit_s{0.0};
  int runs{0};
  double total_s{0.0};      ///< wall time of the whole benchmark
  std::string setup;        ///< free text: file, constraint tolerance, motion step, ...
  std::string ompl_version; ///< of the linked OMPL (planner::OmplVersion)
};

/** {scenario (the experiment), ..., cells: [{planner, projection, time_limit_s, summary..., run_records: [...]}]}. */
std::string PlanBenchmarkJson(const std::vector<PlanCell>& cells, const PlanBenchmarkInfo& info);

/**
 * The cells in the log format of ompl::tools::Benchmark (OMPL 1.5.2's saveResultsToStream), which
 * ompl_benchmark_statistics.py reads into the database Planner Arena loads: one "planner" per cell,
 * named geometric_<planner>_<space> (geometric_AITstar_0.5s_srs_chart for a budget of the optimal
 * planner), with per-run properties under OMPL's names where they mean the same ("time REAL" the
 * planning time, "solved BOOLEAN" and "correct solution BOOLEAN" whether the path passed srsplan's
 * re-check, "simplified solution length REAL" the joint-space length, "simplification time REAL",
 * "status ENUM" by OMPL's PlannerStatus values) and srsplan's own ("checked states INTEGER", "collision
 * queries INTEGER", "max violation REAL", "seed INTEGER"). A value that was not measured (the length
 * of a failed run) is left empty, as OMPL does.
 */
std::string OmplBenchmarkLog(const std::vector<PlanCell>& cells, const PlanBenchmarkInfo& info);

/** A gnuplot script (run in the folder holding plan_runs.csv from PlanRunsCsv) drawing Planner Arena
 *  style box plots of the planning times (log scale, every run) and of the path lengths (solved runs),
 *  one box per cell of `cells` (in their order): plan_times and path_lengths, each as PNG and SVG. */
std::string PlanBoxPlotScript(const std::string& title, const std::vector<PlanCell>& cells);

}  // namespace srsplan::bench
