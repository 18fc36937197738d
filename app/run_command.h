#pragma once

#include <string>
#include <vector>

namespace srsplan::app {

/** Arguments of `srsplan run`. */
struct RunArgs {
  std::string scenario;
  /** Results folder; empty = results/<scenario name> in the current folder. */
  std::string out;
  /** Comma-separated solver labels; empty = every solver of the file. */
  std::string solvers;
  /** FIELD=VALUE overrides of the scenario (see scenario_loader.h). */
  std::vector<std::string> set;
  /** The command line, for the results marker (results_marker.h). */
  std::string command_line;
  bool force{false};
  bool quiet{false};
  /** Play every solver's trajectory in the physics world (as `simulate: {enabled: true}`). */
  bool simulate{false};
};

/**
 * `srsplan run`: loads the scenario, solves its path with every chosen solver, writes the results
 * folder (trajectory_<label>.csv, drift.csv, metrics.json, plots, report.html) atomically and prints the summary
 * table. Throws ScenarioError / std::runtime_error on bad input; nothing is left behind then.
 * Returns the exit code.
 */
int RunScenario(const RunArgs& args);

}  // namespace srsplan::app
