#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ik/ik_solver.h"
#include "ik/robot_model.h"
#include "ik/solver_registry.h"
#include "planner/cartesian_task.h"
#include "planner/q0_search.h"
#include "planner/simulation_spec.h"
#include "scene/collision_world.h"
#include "scene/obstacle.h"
#include "scene/trajectory_clearance.h"

namespace srsplan::planner {

/**
 * @file
 * What a run asks for, as plain values: the input of planner::RunPipeline (run_pipeline.h). A scenario
 * file becomes one through planner/scenario; a library user may fill one directly.
 */

/** A run's input that fails a check only the whole run can make (a path point out of reach, ...):
 *  names the scenario field to blame. The app prefixes the file. */
class RunSpecError : public std::invalid_argument {
 public:
  RunSpecError(std::string field, const std::string& what) : std::invalid_argument(what), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/** One solver of a run: the label that names its results and how to make it. */
struct SolverRunSpec {
  std::string label;
  SolverConfig config;
  /** SRS only (`q0: auto`): choose q0 for the largest minimum clearance of the path (SearchQ0ForClearance). */
  bool q0_auto{false};
};

/** The obstacles of a run and how the robot is checked against them. */
struct SceneSpec {
  std::vector<Obstacle> obstacles;
  CollisionWorldOptions world;
  TrajectoryCheckOptions check;
  Q0SearchOptions q0_search;
};

/** Everything a run needs, as plain values. The model must outlive the run. */
struct RunSpec {
  /** Names the run in progress reports. */
  std::string name;
  const RobotModel* model{nullptr};
  std::vector<SolverRunSpec> solvers;
  CartesianTask task;
  /** Θ_init in the URDF convention; the path starts at FK(Θ_init). */
  Eigen::VectorXd initial_joints;
  /** Tolerances of every solve and of the strict check. */
  IkOptions ik;
  /** SRS structure tolerance (m) for the reach check (SrsSolverOptions::structure_tolerance_m). */
  double srs_tolerance_m{1e-4};
  /** Obstacles: when set, the start is checked, `q0: auto` resolved and every path's clearance measured. */
  std::optional<SceneSpec> scene;
  /** When set, every solver's trajectory is played in the physics world (screw tasks, issue 11). */
  std::optional<SimulationSpec> simulate;
};

}  // namespace srsplan::planner
