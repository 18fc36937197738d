#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/scenario/robot_args.h"
#include "planner/scenario/scenario_error.h"
#include "ik/robot_model.h"
#include "planner/constrained/plan_task.h"
#include "planner/run_pipeline.h"

namespace srsplan::scenario {

/**
 * @file
 * Scenario files of `srsplan run`. One declarative field table (scenario_loader.cpp) is the source of
 * every key: the allow-list of each map (unknown keys are errors), how each value is read and checked
 * (the wrong type or a value out of range is an error naming the file and the field), its default (read
 * off the options struct it fills) and the reference tables of the README ("Scenario file reference" is
 * ScenarioReferenceMarkdown(), and a test keeps the two equal). Angles in rad, lengths in m, as the key
 * names say.
 *
 * The loader only parses: it loads the robot (a file boundary) and fills a plain planner::RunSpec; the
 * path, its reach and everything computed from it belong to planner::RunPipeline.
 */

/** One validated run: what `srsplan run` hands to the pipeline, and how to name and write it. */
struct Scenario {
  /** The scenario file, as given or resolved against the sweep file. */
  std::string file;
  std::string name;
  std::string description;
  /** Sub-folder of the results in a sweep ("" for a single run). */
  std::string run_name;
  RobotArgs robot;
  /** The file of `scene_file`, resolved; empty when the scene (if any) is written in the scenario. */
  std::string scene_file;
  /** The loaded robot; its address is stable (spec.model points at it). */
  std::unique_ptr<const RobotModel> model;
  /** The run: a path task with its solvers, or (`task: {kind: plan}`) a planning query in spec.plan;
   *  validated (planner::Validate). */
  planner::RunSpec spec;
  bool plots{true};
};

/** What a scenario file asks for: one run, or a sweep of several. */
struct ScenarioPlan {
  std::string file;
  std::string name;
  bool sweep{false};
  std::vector<Scenario> runs;
};

/** Command-line choices that change what a file says. */
struct LoadOptions {
  /** `FIELD=VALUE` overrides (VALUE in YAML), applied to each run's document before it is read. */
  std::vector<std::string> set;
  /** Solver labels to run, in this order; empty = all of the file's. A name the file does not list
   *  but the registry knows runs with its default options. */
  std::vector<std::string> solvers;
  /** Play every solver's trajectory in the physics world (`--simulate`), whatever `simulate.enabled` says. */
  bool simulate{false};
  /** How the robot is loaded; empty = LoadRobot(args, RobotArgsContext::kScenarioFile). A caller loading
   *  many files with one robot (the scenario fuzz target) hands in a cache. Throws ModelError. */
  std::function<RobotModel(const RobotArgs&)> load_robot;
};

/** Loads, validates and resolves `path` (robot loaded, joints mapped). Throws ScenarioError. */
ScenarioPlan LoadScenarioPlan(const std::string& path, const LoadOptions& options = {});

/** A solver entry and its tolerances, read from options given outside a file. */
struct SolverOptions {
  planner::SolverRunSpec entry;
  IkOptions ik;
};

/**
 * One solver entry given outside a scenario file (the Python module's make_solver keywords), read by the
 * same field table as an entry of a file's `solvers:` map: `options_yaml` is the entry's map in YAML (or
 * JSON) text, `name` the registered solver, `tolerances_yaml` a map read as a file's `tolerances:`
 * section (its position_m also the SRS IK's default epsilon_tol_m, as in a file), `srs_tolerance_m`
 * stands for robot.srs_tolerance_mm. Errors are the file's, with `source` for the file and the option
 * for the field (`make_solver('srs'): eps1: expected a positive number, got -1`); `solver` (the name is
 * given apart) and `q0: auto` (it needs a scene) are refused. Throws ScenarioError.
 */
SolverOptions ParseSolverOptions(const RobotModel& model, double srs_tolerance_m, const std::string& name,
                                 const std::string& options_yaml, const std::string& tolerances_yaml,
                                 const std::string& source);

/** The reference of every scenario field, as the README's "Scenario file reference" shows it (Markdown
 *  tables generated from the field table). */
std::string ScenarioReferenceMarkdown();

}  // namespace srsplan::scenario
