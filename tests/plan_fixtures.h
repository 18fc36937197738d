// Test fixtures of the constrained planner: the wall case. Not part of any library.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ik/robot_model.h"
#include "planner/constrained/constrained_planner.h"
#include "scene/obstacle.h"

namespace srsplan::testing {

/** A constrained planning case: obstacles, the constraint, start and goal. */
struct PlanCase {
  std::string name;
  std::vector<Obstacle> obstacles;
  planner::ToolConstraintSpec constraint;
  Eigen::VectorXd start, goal;
  std::optional<planner::ToolRegion> region;
};

/** The wall case on the iiwa 14 (scenarios/plan_wall.yaml holds the same): the tool held pointing down
 *  (axis constraint, z along -z of the base), a wall 0.6 m high between start (tool at y = -0.45 m) and
 *  goal (y = +0.45 m) in front of the robot, tolerance 1e-6. Start and goal are solved by the SRS IK at
 *  swivel 0. Throws std::runtime_error when they cannot be solved (a changed model). */
PlanCase WallCase(const RobotModel& model, bool with_wall = true);

}  // namespace srsplan::testing
