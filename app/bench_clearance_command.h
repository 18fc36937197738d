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
  /** The first scene of the seed's sequence this run measures (scenes first_scene .. first_scene + scenes
   *  - 1): a part of a larger experiment (bench/clearance_experiment.h). */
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
 * scenes around the task (bench/clearance_benchmark.h: the run's own steps on the validated spec, the
 * file's obstacles and scene settings, self-collision included, kept in every scene; the same scenes for
 * every solver; `q0: auto` searches again in each), and for each solver the share of scenes its path
 * crosses without collision (points and the motion between them),
 * its mean minimum clearance and mean minimum elbow clearance. Prints a table; `--json FILE` writes
 * bench::ClearanceExperiment's object (with `query_speed`); `--merge PART.json ...` prints and writes the
 * object of parts merged (bench::MergeClearanceParts) instead of running. Returns the exit code.
 */
int RunBenchClearance(const BenchClearanceArgs& args);

}  // namespace srsplan::app
