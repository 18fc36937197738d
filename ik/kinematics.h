#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "ik/robot_model.h"

namespace srsplan {

/** 6 x n geometric Jacobian in the base frame; rows 0-2 linear velocity of the tip origin (m/s per
 *  rad/s), rows 3-5 angular velocity. */
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/** Pose of the tip link in the base frame, X_BT(q). Allocation-free. Precondition: q.size() == n. */
Eigen::Isometry3d ForwardKinematics(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q);

/** Pose of every joint frame (the body each joint moves, rotated by q_i) in the base frame, followed by
 *  the tip: X_BJ->size() becomes n + 1. Allocates only when X_BJ is too small. */
void JointFrames(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                 std::vector<Eigen::Isometry3d>* X_BJ);

/** Geometric Jacobian of the tip origin at q, in the base frame. Resizes J only when needed. */
void GeometricJacobian(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q, Jacobian* J);

/** Manipulability w = sqrt(det(J J^T)) (paper Eq. 4); 0 at a singularity. */
double Manipulability(const Jacobian& J);

/** Manipulability at q (paper Eq. 4). */
double Manipulability(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q);

/** Pose errors of Eq. (40): position error ||p - p_des|| in m and rotation error, the angle of
 *  R^T R_des in rad (computed with atan2, which is exact near zero where acos is not). */
struct PoseError {
  double position_m{0.0};
  double rotation_rad{0.0};
};
PoseError ComputePoseError(const Eigen::Isometry3d& X_actual, const Eigen::Isometry3d& X_desired);

/** The smallest rotation taking the direction of `from` onto that of `to` (both nonzero): about
 *  from x to by their angle (atan2, exact near 0 and pi); a half turn about a normal of `from` when they
 *  are opposite. Eigen's Quaternion::FromTwoVectors gives the same rotation up to rounding (for exactly
 *  opposite directions it picks another normal), but instantiates an SVD: about 20 s of compile time
 *  per translation unit under the sanitizers. */
Eigen::Matrix3d RotationBetween(const Eigen::Vector3d& from, const Eigen::Vector3d& to);

}  // namespace srsplan
