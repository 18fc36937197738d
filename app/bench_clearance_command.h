#pragma once

#include <string>
#include <vector>

namespace srsplan::app {

/** Arguments of `srsplan bench clearance`. */
struct BenchClearanceArgs {
  std::string scenario;
  /** Random scenes; each adds `obstacles_per_scene` random obstacles to the scenario's own. */
  int scenes{100};
  int obstacles_per_scene{1};
  unsigned long long seed{1};
  std::string solvers;
  std::vector<std::string> set;
  std::string json_path;
  /** Also time the clearance queries per configuration against a 10-obstacle random scene. */
  bool query_speed{false};
  bool quiet{false};
};

/**
 * `srsplan bench clearance SCENARIO`: every solver's path for the scenario's task, checked in N random
 * scenes around the task (bench/clearance_benchmark.h: the run's own steps on the validated spec, the
 * file's obstacles and scene settings, self-collision included, kept in every scene; the same scenes for
 * every solver; `q0: auto` searches again in each), and for each solver the share of scenes its path
 * crosses without collision (points and the motion between them),
 * its mean minimum clearance and mean minimum elbow clearance. Prints a table; `--json FILE` writes
 * `{scenario, scenes, seed, solvers: [{name, collision_free_share, mean_min_clearance_m,
 * mean_min_elbow_clearance_m}]}`. Returns the exit code.
 */
int RunBenchClearance(const BenchClearanceArgs& args);

}  // namespace srsplan::app
