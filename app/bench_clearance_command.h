#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace srsplan::app {

/** Arguments of `srsplan bench clearance`. */
struct BenchClearanceArgs {
  std::string scenario;
  /** Random scenes; each adds `obstacles_per_scene` random obstacles to the scenario's own. */
  int scenes{100};
  int obstacles_per_scene{1};
  unsigned long long seed{1};
  /** The first scene of the seed's sequence this run measures (scenes first_scene .. first_scene + scenes
   *  - 1): a part of a larger experiment, for MergeBenchClearance. */
  int first_scene{0};
  /** Part files (--json of runs with --first-scene) to merge instead of running. */
  std::vector<std::string> merge;
  std::string solvers;
  std::vector<std::string> set;
  std::string json_path;
  /** Also time the clearance queries per configuration against a 10-obstacle random scene. */
  bool query_speed{false};
  bool quiet{false};
};

/**
 * `srsplan bench clearance SCENARIO`: every solver's path for the scenario's task, checked in N random
 * scenes around the task (the same scenes for every solver; `q0: auto` searches again in each), and for
 * each solver the share of scenes its path crosses without collision (points and the motion between them),
 * its mean minimum clearance and mean minimum elbow clearance. Prints a table; `--json FILE` writes
 * `{scenario, scenes, seed, solvers: [{name, collision_free_share, mean_min_clearance_m,
 * mean_min_elbow_clearance_m}]}`. Returns the exit code.
 */
int RunBenchClearance(const BenchClearanceArgs& args);

/** The --json object of `args` (query speed left out), with every scene's figures per solver
 *  (`per_scene`: collision_free, min_clearance_m, min_elbow_clearance_m), `first_scene` and
 *  `short_placements`. The scenes before first_scene are drawn and skipped, so scene k is the same
 *  whichever part measures it. Throws ScenarioError / std::invalid_argument on bad input. */
nlohmann::json BenchClearancePart(const BenchClearanceArgs& args);

/** Parts of one experiment (the same scenario, seed, obstacles per scene and solvers) that cover scenes 0
 *  .. N-1 without gap or overlap, in any order, as the object a serial run of N scenes gives: its figures
 *  summed in scene order, so they are the serial run's to the bit. Throws std::invalid_argument saying
 *  which part does not fit. */
nlohmann::json MergeBenchClearance(const std::vector<nlohmann::json>& parts);

/** The table `srsplan bench clearance` prints, from a BenchClearancePart or MergeBenchClearance object. */
std::string BenchClearanceTable(const nlohmann::json& result);

}  // namespace srsplan::app
