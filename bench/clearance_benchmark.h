#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "planner/cartesian_task.h"
#include "planner/run_spec.h"
#include "planner/value_range.h"
#include "scene/robot_geometry.h"

namespace srsplan::bench {

/**
 * @file
 * The clearance benchmark: a path run's validated spec (planner::RunSpec of kind path, from a scenario
 * file) run through the run's own steps in N random scenes around its task. Every scene keeps the
 * spec's obstacles and its scene settings (margin, self-collision, motion step) and adds random obstacles
 * placed clear of the task; the solvers with a fixed q0 trace the path once (it does not depend on the
 * scene), `q0: auto` searches again in each scene, and every path is checked by the clearance step.
 */

/** Random scenes (--random-obstacles) and random obstacles per scene (--obstacles-per-scene). */
inline constexpr planner::ValueRange kRandomScenesRange{1.0, 100000.0, false, true, ""};
inline constexpr planner::ValueRange kObstaclesPerSceneRange{1.0, 100.0, false, true, ""};

/** Where a part of the experiment starts in the seed's scene sequence (--first-scene). */
inline constexpr planner::ValueRange kFirstSceneRange{0.0, 100000.0, false, true, ""};

struct ClearanceBenchmarkOptions {
  int scenes{100};
  int obstacles_per_scene{1};
  std::uint64_t seed{1};
  /** Scenes first_scene .. first_scene + scenes - 1 of the seed's sequence are measured (the ones before
   *  are drawn and skipped, so scene k is the same whichever part measures it). */
  int first_scene{0};
};

/** One solver's figures over the scenes. */
struct ClearanceTally {
  std::string label;
  /** Scenes its path crosses without collision: every point solved, no point or motion between points in
   *  collision (obstacles and, when the scene checks it, the robot itself), the move from the start free. */
  int free{0};
  /** Sums over the scenes of its minimum clearance and minimum elbow clearance (m). */
  double sum_min_clearance_m{0.0};
  double sum_min_elbow_clearance_m{0.0};
  /** The same per scene, in scene order (what parts of an experiment are merged from). */
  std::vector<bool> free_per_scene;
  std::vector<double> min_clearance_m, min_elbow_clearance_m;
};

struct ClearanceBenchmarkResult {
  std::vector<ClearanceTally> solvers;
  int scenes{0};
  /** Random obstacles that found no place clear of the task (RandomSceneOptions::max_draws). */
  int short_placements{0};
  /** What the query timing reuses: the task's path, the robot's collision geometry and the joints of every
   *  fixed-q0 solver's path. */
  planner::CartesianPath path;
  std::unique_ptr<const RobotGeometry> geometry;
  std::vector<Eigen::VectorXd> configurations;
  /** The spec's cancel flag (planner/cancel.h) stopped the run: the figures are partial and must not be
   *  reported. */
  bool cancelled{false};
};

/** Runs the benchmark; `progress(scene, scenes)` may be empty. Throws planner::RunSpecError naming the
 *  field (the caller prefixes the file), std::invalid_argument for a spec that is not a path run. */
ClearanceBenchmarkResult RunClearanceBenchmark(const planner::RunSpec& spec, const ClearanceBenchmarkOptions& options,
                                               const std::function<void(int, int)>& progress = {});

}  // namespace srsplan::bench
