#pragma once

#include <string>
#include <vector>

#include "planner/scenario/scenario_loader.h"

namespace srsplan::scenario {

/** Every file and folder a loaded scenario reads: the scenario file, the robot's URDF, its mesh files
 *  and package folders, the scene file, the obstacles' mesh files and the physics world's URDFs. A
 *  results folder that is or holds one of them is never replaced (StagedDirectory). */
std::vector<std::string> RunInputs(const Scenario& s);

/** The same for every run of a plan, with the plan's own file (a sweep's). */
std::vector<std::string> RunInputs(const ScenarioPlan& plan);

}  // namespace srsplan::scenario
