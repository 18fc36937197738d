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
  bool force{false};
  bool quiet{false};
  /** Play every solver's trajectory in the physics world (as `simulate: {enabled: true}`). */
  bool simulate{false};
};

/** Exit code of a run that finished and wrote its results but whose task was not done: every projection
 *  of a plan failed to find a path. */
constexpr int kExitNotSolved = 4;

/**
 * `srsplan run`: loads the scenario (any kind: a path solved by every chosen solver, a plan planned once
 * per projection, a sweep), refuses an existing results folder without --force before any work, runs the
 * pipeline, writes the results folder (the shared writer: trajectory_<label>.csv, clearance_<label>.csv,
 * metrics.json, plots, report.html, ...) atomically and prints the summary tables. Throws ScenarioError /
 * std::runtime_error on bad input; nothing is left behind then. Returns the exit code: 0, or
 * kExitNotSolved.
 */
int RunScenario(const RunArgs& args);

}  // namespace srsplan::app
