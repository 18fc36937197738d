#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ik/ik_solver.h"
#include "ik/robot_model.h"
#include "ik/solver_registry.h"
#include "planner/cartesian_task.h"
#include "planner/path_metrics.h"
#include "planner/path_runner.h"
#include "planner/q0_search.h"
#include "planner/simulation_spec.h"
#include "scene/collision_world.h"
#include "scene/obstacle.h"
#include "scene/robot_geometry.h"
#include "scene/trajectory_clearance.h"

namespace srsplan::planner {

/**
 * @file
 * One way through a run: a plain RunSpec (what a scenario file asks for, already parsed and validated
 * field by field by the app) goes through a fixed list of steps (the path, then each solver's answers and
 * their figures; clearance, planning and simulation steps slot in as further RunSteps) and comes out as
 * RunResults, which the app writes. No step reads or writes files.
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

/** One solver's outcome: its label, the registered name of the solver that ran, its answers, their
 *  figures. */
struct SolverOutcome {
  std::string label;
  std::string solver_name;
  PathSolution solution;
  PathMetrics metrics;
  /** With a scene: the clearance along the path (every point, the motion between points). */
  std::optional<TrajectoryClearance> clearance;
  /** With a scene: the move from the start configuration (initial_joints) to the first path point, checked
   *  like the motion between points (a q0 far from the start can swing the arm before the path begins). */
  std::optional<MotionCheckResult> start_motion;
  /** With `q0: auto`: what the search chose. */
  std::optional<Q0SearchResult> q0_search;
  /** The physics check of the solution (the simulate step, issue 11); unset when not simulated. */
  std::optional<ScrewSimulationResult> simulation;
};

/** What a run produced. */
struct RunResults {
  CartesianPath path;
  /** The solvers as run: the spec's, with `q0: auto` resolved into a q0, and what each search found. */
  std::vector<SolverRunSpec> solvers_run;
  std::vector<std::optional<Q0SearchResult>> q0_searches;
  std::vector<SolverOutcome> solvers;
  /** With a scene: the robot's collision geometry and the world of obstacles. */
  std::unique_ptr<const RobotGeometry> geometry;
  std::unique_ptr<const CollisionWorld> world;
};

/** Progress of long steps: (step, solver label, points done, points in all); may be empty. */
using RunProgress = std::function<void(const std::string& step, const std::string& label, int done, int total)>;

/** One step of the pipeline. Steps run in order; each reads the spec and what earlier steps produced. */
class RunStep {
 public:
  virtual ~RunStep() = default;
  virtual const char* name() const = 0;
  /** Throws RunSpecError for input only this step can reject. */
  virtual void Run(const RunSpec& spec, RunResults* results, const RunProgress& progress) const = 0;
};

/** The path from the task (generated, and checked for reach when the arm is SRS). */
std::unique_ptr<RunStep> MakePathStep();
/** The scene (when there is one): the robot's collision geometry and the world, and the start
 *  configuration checked (in collision: a RunSpecError naming the link and the obstacle). */
std::unique_ptr<RunStep> MakeSceneStep();
/** `q0: auto` resolved for every SRS solver that asks for it (needs the scene). */
std::unique_ptr<RunStep> MakeQ0SearchStep();
/** Every solver along the path, with its figures (planner::SolvePath, ComputePathMetrics). */
std::unique_ptr<RunStep> MakeSolveStep();
/** Every solver's path checked against the scene (CheckTrajectory). */
std::unique_ptr<RunStep> MakeClearanceStep();

/** The steps of a repetitive-task run, in order. */
std::vector<std::unique_ptr<RunStep>> DefaultRunSteps();

/** Runs `steps` on `spec`. Throws RunSpecError (input), std::invalid_argument (solver options). */
RunResults RunPipeline(const RunSpec& spec, const std::vector<std::unique_ptr<RunStep>>& steps,
                       const RunProgress& progress = {});

}  // namespace srsplan::planner
