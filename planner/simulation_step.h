#pragma once

#include <memory>
#include <string>
#include <vector>

#include "planner/run_pipeline.h"
#include "planner/simulation_spec.h"

namespace srsplan::planner {

/** The simulation input of one solver's solution of a screw run (obstacles: the spec's scene). Throws RunSpecError("simulate...")
 *  when the task is not a screw task; the parts' URDFs must load (ModelError names the file). */
ScrewSimulationInput MakeScrewSimulationInput(const RunSpec& spec, const SimulationSpec& sim,
                                                       const physics::PartModel& gripper,
                                                       const physics::PartModel& bolt,
                                                       const RobotGeometry& geometry, const PathSolution& solution);

/** A RunStep that, when the spec asks for it (RunSpec::simulate), simulates every solver's solution
 *  (SolverOutcome::simulation); the obstacles are the scene's. */
std::unique_ptr<RunStep> MakeSimulationStep();

}  // namespace srsplan::planner
