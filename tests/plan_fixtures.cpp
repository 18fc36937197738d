#include "tests/plan_fixtures.h"

#include <stdexcept>

#include "planner/constrained/srs_projection.h"

namespace srsplan::testing {

PlanCase WallCase(const RobotModel& model, bool with_wall) {
  PlanCase c;
  c.name = with_wall ? "wall_pointing_down" : "free_pointing_down";
  c.constraint.axis_B = Eigen::Vector3d(0, 0, -1);
  c.constraint.tolerance = 1e-6;
  if (with_wall) {
    Obstacle wall;
    wall.name = "wall";
    wall.shape = ObstacleShape::kBox;
    wall.X_BO.translation() = Eigen::Vector3d(0.60, 0.0, 0.30);
    wall.size_m = Eigen::Vector3d(0.40, 0.04, 0.60);
    c.obstacles.push_back(wall);
  }
  const planner::ToolConstraintFunction f(model, c.constraint);
  const planner::SrsProjection srs(model, f);
  auto ws = srs.MakeWorkspace();
  Eigen::Matrix3d R_down;  // tool z along -z of the base, x along +x
  R_down << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  auto solve = [&](double y) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = R_down;
    X.translation() = Eigen::Vector3d(0.55, y, 0.30);
    Eigen::VectorXd theta_init = Eigen::VectorXd::Zero(model.num_joints());
    theta_init << 0, 0.6, 0, -1.4, 0, 1.1, 0;
    Eigen::VectorXd q(model.num_joints());
    if (!srs.SolveToolPose(X, 0.0, theta_init, q, ws)) {
      throw std::runtime_error("WallCase: the SRS IK cannot reach the tool pose at y = " + std::to_string(y));
    }
    return q;
  };
  c.start = solve(-0.45);
  c.goal = solve(0.45);
  return c;
}

}  // namespace srsplan::testing
