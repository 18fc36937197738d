#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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

/** A run of a scenario file for a library caller (the Python module's srsplan.run): what `srsplan run`
 *  does, without the printing. */
struct RunRequest {
  std::string scenario;
  /** Results folder, written as `srsplan run --out` writes it (staged, renamed into place); empty = no
   *  files, the figures only. */
  std::string out;
  /** Replace an existing `out` (only once the run succeeded). */
  bool force{false};
  /** Solver labels to run; empty = every solver of the file. */
  std::vector<std::string> solvers;
  /** FIELD=VALUE overrides (`--set`). */
  std::vector<std::string> set;
  bool simulate{false};
  /** Progress on standard error. */
  bool progress{false};
};

/** What RunScenarioFile produced. */
struct RunOutput {
  /** The metrics.json object of the run (of a sweep file: its sweep.json object, each run's solvers in it). */
  nlohmann::json results;
  /** The results folder written; empty without `out`. */
  std::string folder;
  /** Plots or a report that could not be made (the run itself succeeded). */
  std::vector<std::string> warnings;
};

/** Loads, validates and runs the scenario as `srsplan run` does, with the same errors (ScenarioError
 *  naming the file and field, ModelError, std::runtime_error for the results folder); nothing is left
 *  behind on an error. */
RunOutput RunScenarioFile(const RunRequest& request);

}  // namespace srsplan::app
