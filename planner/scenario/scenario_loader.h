#pragma once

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
};

/** Loads, validates and resolves `path` (robot loaded, joints mapped). Throws ScenarioError. */
ScenarioPlan LoadScenarioPlan(const std::string& path, const LoadOptions& options = {});

/** The reference of every scenario field, as the README's "Scenario file reference" shows it (Markdown
 *  tables generated from the field table). */
std::string ScenarioReferenceMarkdown();

}  // namespace srsplan::scenario
