#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "planner/constrained/constrained_planner.h"

namespace srsplan::planner {

/** A goal given as a tool pose: solved by the SRS IK at `swivel_rad` (unset = the start's swivel) with
 *  the start as theta_init (so on the start's branch). */
struct PlanGoalPose {
  Eigen::Isometry3d X_BE{Eigen::Isometry3d::Identity()};
  std::optional<double> swivel_rad;
};

/** A scenario's `kind: plan` task: one request, planned once per projection. */
struct PlanTaskSpec {
  /** request.start is the scenario's initial joints; request.goal the goal joints (or the solved pose). */
  PlanRequest request;
  std::optional<PlanGoalPose> goal_pose;
  std::vector<Projection> projections{Projection::kSrs, Projection::kNewton};
};

/** Fills task->request.goal from task->goal_pose (when given). Returns nullopt, or a message saying
 *  why the pose has no answer ("out of reach or outside the joint limits at swivel ... rad"). */
std::optional<std::string> ResolvePlanGoal(const RobotModel& model, PlanTaskSpec* task);

}  // namespace srsplan::planner
