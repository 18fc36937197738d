#pragma once

#include <functional>
#include <optional>
#include <memory>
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
#include "scene/physics/screw_simulation.h"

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
};

/** One solver's outcome: its label, the registered name of the solver that ran, its answers, their
 *  figures. */
struct SolverOutcome {
  std::string label;
  std::string solver_name;
  PathSolution solution;
  PathMetrics metrics;
  /** The physics check of the solution (the simulate step, issue 11); unset when not simulated. */
  std::optional<physics::ScrewSimulationResult> simulation;
};

/** What a run produced. */
struct RunResults {
  CartesianPath path;
  std::vector<SolverOutcome> solvers;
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
/** Every solver along the path, with its figures (planner::SolvePath, ComputePathMetrics). */
std::unique_ptr<RunStep> MakeSolveStep();

/** The steps of a repetitive-task run, in order. */
std::vector<std::unique_ptr<RunStep>> DefaultRunSteps();

/** Runs `steps` on `spec`. Throws RunSpecError (input), std::invalid_argument (solver options). */
RunResults RunPipeline(const RunSpec& spec, const std::vector<std::unique_ptr<RunStep>>& steps,
                       const RunProgress& progress = {});

}  // namespace srsplan::planner
