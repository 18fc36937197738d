#pragma once

#include <functional>
#include <atomic>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/clearance_benchmark.h"
#include "planner/scenario/scenario_loader.h"

namespace srsplan::bench {

/**
 * @file
 * The clearance benchmark of a scenario file (`srsplan bench clearance`) and its split by scene: a run of
 * scenes first_scene.. of the seed's sequence is a part, and parts that cover scenes 0..N-1 merge into
 * the object a serial run of N scenes gives (the figures summed in scene order, so to the bit).
 */

struct ClearanceExperimentRequest {
  std::string scenario;
  /** FIELD=VALUE overrides and solver labels, as `srsplan run` takes them. */
  std::vector<std::string> set;
  std::vector<std::string> solvers;
  ClearanceBenchmarkOptions options;
  /** Cancellation (planner/cancel.h): once set, the scenes stop and `result.cancelled` is set. */
  const std::atomic<bool>* cancel{nullptr};
};

struct ClearanceExperiment {
  scenario::ScenarioPlan plan;
  ClearanceBenchmarkResult result;
  /** The --json object (without query speed): scenario, file, scenes, first_scene, obstacles_per_scene,
   *  seed, machine, short_placements, solvers (name, collision_free_share, mean_min_clearance_m,
   *  mean_min_elbow_clearance_m) and per_scene (per solver: collision_free, min_clearance_m,
   *  min_elbow_clearance_m; null for an infinite clearance). */
  nlohmann::json json;
};

/** Loads the scenario and runs the benchmark; `progress(scene, scenes)` may be empty. Throws
 *  scenario::ScenarioError naming the file and field, std::invalid_argument naming the option
 *  (--random-obstacles, --obstacles-per-scene, --first-scene) or a sweep file. */
ClearanceExperiment RunClearanceExperiment(const ClearanceExperimentRequest& request,
                                           const std::function<void(int, int)>& progress = {});

/** Parts of one experiment (the same scenario, seed, obstacles per scene and solvers) covering scenes 0 ..
 *  N-1 without gap or overlap, in any order, as the object of a serial run of N scenes. Throws
 *  std::invalid_argument saying which part does not fit. */
nlohmann::json MergeClearanceParts(const std::vector<nlohmann::json>& parts);

/** The table `srsplan bench clearance` prints for a part's or a merged object. */
std::string ClearanceTable(const nlohmann::json& result);

}  // namespace srsplan::bench
