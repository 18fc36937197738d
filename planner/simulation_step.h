#pragma once

#include <memory>
#include <string>
#include <vector>

#include "planner/run_step.h"
#include "planner/simulation_spec.h"

namespace srsplan::planner {

/** The simulation input of one solver's solution of a screw run (obstacles: the spec's scene), as the
 *  simulation step (run_steps.h) builds it. Precondition: a screw task (Validate refuses simulate for any
 *  other; std::invalid_argument otherwise). */
ScrewSimulationInput MakeScrewSimulationInput(const RunSpec& spec, const SimulationSpec& sim,
                                                       const physics::PartModel& gripper,
                                                       const physics::PartModel& bolt,
                                                       const RobotGeometry& geometry, const PathSolution& solution);

}  // namespace srsplan::planner
