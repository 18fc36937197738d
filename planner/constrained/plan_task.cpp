#include "planner/constrained/plan_task.h"

#include "planner/constrained/srs_projection.h"

namespace srsplan::planner {

std::optional<std::string> ResolvePlanGoal(const RobotModel& model, PlanTaskSpec* task) {
  if (!task->goal_pose) return std::nullopt;
  const ToolConstraintFunction f(model, task->request.constraint);
  const SrsProjection srs(model, f);
  auto ws = srs.MakeWorkspace();
  const double swivel = task->goal_pose->swivel_rad.value_or(srs.solver().SwivelAngle(task->request.start));
  Eigen::VectorXd q(model.num_joints());
  if (!srs.SolveToolPose(task->goal_pose->X_BE, swivel, task->request.start, q, ws)) {
    return "the SRS IK finds no answer inside the joint limits at swivel " + std::to_string(swivel) +
           " rad (out of reach or outside the limits)";
  }
  task->request.goal = q;
  return std::nullopt;
}

}  // namespace srsplan::planner
