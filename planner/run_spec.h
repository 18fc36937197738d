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
#include "planner/constrained/plan_task.h"
#include "planner/heap_optional.h"
#include "planner/q0_search.h"
#include "scene/collision_world.h"
#include "scene/obstacle.h"
#include "scene/trajectory_clearance.h"

namespace srsplan::planner {

/**
 * @file
 * What a run asks for, as plain values: the input of planner::RunPipeline (run_pipeline.h). A scenario
 * file becomes one through planner/scenario (which checks every field); a library user may fill one
 * directly. Validate() makes the checks that concern the run as a whole (which task allows which steps,
 * the work it asks for), for both.
 */

struct SimulationSpec;  // planner/simulation_spec.h: the physics world's settings (its header is not included here)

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

/** The kinds of run; the pipeline picks its steps by kind (StepsFor). */
enum class RunKind {
  kPath,  ///< a repetitive Cartesian path solved point by point by every solver (RunSpec::task)
  kPlan,  ///< a constrained planning query planned once per projection (RunSpec::plan)
};
/** "path", "plan". */
const char* to_string(RunKind kind);

/** Everything a run needs, as plain values. The model must outlive the run. */
struct RunSpec {
  /** Names the run in progress reports. */
  std::string name;
  const RobotModel* model{nullptr};
  /** Kind path: the solvers that trace the path (each names its results). Unused by a plan. */
  std::vector<SolverRunSpec> solvers;
  /** Kind path: the repetitive task. */
  CartesianTask task;
  /** Kind plan: the query (its request's start is initial_joints; the obstacles are the scene's), planned
   *  once per projection. Set = the run is a plan. */
  std::optional<PlanTaskSpec> plan;
  /** Θ_init in the URDF convention; the path starts at FK(Θ_init). */
  Eigen::VectorXd initial_joints;
  /** Tolerances of every solve and of the strict check. */
  IkOptions ik;
  /** SRS structure tolerance (m) for the reach check (SrsSolverOptions::structure_tolerance_m). */
  double srs_tolerance_m{1e-4};
  /** Obstacles: when set, the start is checked, `q0: auto` resolved and every path's clearance measured. */
  std::optional<SceneSpec> scene;
  /** When set, every solver's trajectory is played in the physics world (screw tasks only). */
  HeapOptional<SimulationSpec> simulate;

  RunKind kind() const { return plan ? RunKind::kPlan : RunKind::kPath; }
};

/** The task's name as results give it: the path kind ("circle", "screw", ...) or "plan". */
std::string TaskName(const RunSpec& spec);

/** The most path points a run may ask for (a bound on its work and memory). */
inline constexpr long long kMaxPathPoints = 10'000'000;

/** A check of Validate that failed: the field to blame (as a scenario file names it) and why. */
struct SpecProblem {
  std::string field;
  std::string message;
  /** Set when the robot model is why (not an SRS arm): lets a loader add its own advice. */
  std::optional<ModelErrorKind> model_error;
};

/**
 * The checks that concern the run as a whole, for every way a RunSpec is made: a model and start joints
 * of its size; a path task asks for at most kMaxPathPoints points, has solvers, and its SRS solvers need
 * an SRS arm and `q0: auto` a scene; a plan needs an SRS arm (its projection and sampler are the SRS IK)
 * and at least one projection; the physics check plays screw tasks only (never a plan); every obstacle
 * lies within the physical ranges (value_range.h). Returns the first problem, or nullopt. RunPipeline
 * calls it first.
 */
std::optional<SpecProblem> Validate(const RunSpec& spec);

}  // namespace srsplan::planner
