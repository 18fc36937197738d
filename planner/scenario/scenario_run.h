#pragma once

#include <filesystem>
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "planner/run_pipeline.h"
#include "planner/scenario/scenario_loader.h"

namespace srsplan::scenario {

/** Runs `s` through the pipeline (planner::RunPipeline with the steps of its kind); an input only the run
 *  can reject (a path point out of reach, a start in collision, a goal pose without an answer) becomes a
 *  ScenarioError naming the file and the field. `progress` may be empty. */
planner::RunResults Execute(const Scenario& s, const planner::RunProgress& progress = {});

/** A run of a scenario file (`srsplan run`, the Python module's srsplan.run). */
struct RunRequest {
  std::string scenario;
  /** Results folder, staged and renamed into place once every file is written; empty = no files, the
   *  figures only. */
  std::string out;
  /** Replace an existing `out` (only once the run succeeded, and only a srsplan results folder that holds
   *  none of the run's inputs: StagedDirectory); without it an existing folder is refused before any work. */
  bool force{false};
  /** How the caller spells `force`, for the message that refuses an existing folder. */
  std::string force_option{"--force"};
  /** Solver labels to run; empty = every solver of the file. */
  std::vector<std::string> solvers;
  /** FIELD=VALUE overrides (scenario_loader.h). */
  std::vector<std::string> set;
  /** Play every solver's trajectory in the physics world (as `simulate: {enabled: true}`). */
  bool simulate{false};
  /** Progress lines on standard error. */
  bool progress{false};
  /** The command line that made the run, recorded in the results folder's marker (results_marker.h). */
  std::string command_line;
  /** Cancellation (planner/cancel.h): handed to every run's spec; once set, the run stops at its next
   *  safe point, nothing of it is committed and `stop_if_cancelled` is called. Null = never. */
  const std::atomic<bool>* cancel{nullptr};
  /** Called at the safe points between a run's steps (after each run, before the commit); the program
   *  throws its own "interrupted" exception there when a signal came. May be empty. */
  std::function<void()> stop_if_cancelled;
  /** Wraps the commit of the results folder (the program holds signals during its renames); empty = the
   *  commit is called as it is. */
  std::function<void(const std::function<void()>& commit)> around_commit;
  /** Called on each run's folder once its files and plots are written, before the folder is committed
   *  (the program adds report.html there); an exception it throws becomes a warning, not a failure. */
  std::function<void(const std::filesystem::path& dir, const planner::RunResults& results)> finish_folder;
};

/** What a run produced. */
struct RunOutput {
  ScenarioPlan plan;
  /** One per plan.runs, in order. */
  std::vector<planner::RunResults> results;
  /** metrics.json's object (of a sweep file: sweep.json's), whether or not files were written. */
  nlohmann::json json;
  /** The results folder written; empty without `out`. */
  std::string folder;
  /** Plots (or what finish_folder adds) that could not be made; the run itself succeeded. */
  std::vector<std::string> warnings;
};

/** The loader's options of a request. */
LoadOptions ToLoadOptions(const RunRequest& request);

/** Runs a loaded plan (`request.scenario` unused) and writes its results folder when `request.out` is
 *  set (the shared writer, docs/results-schema.md). Throws ScenarioError / ModelError for bad input,
 *  std::runtime_error for a folder that exists (without force) or cannot be written; nothing is left
 *  behind then. */
RunOutput RunPlan(ScenarioPlan plan, const RunRequest& request);

/** Loads `request.scenario` (LoadScenarioPlan) and runs it (RunPlan). */
RunOutput RunScenarioFile(const RunRequest& request);

}  // namespace srsplan::scenario
