#include "ik/kinematics.h"

#include <cmath>

namespace srsplan {

namespace {
inline Eigen::Isometry3d JointMotion(const Joint& j, double q) {
  Eigen::Isometry3d X = j.X_PJ;
  X.linear() = j.X_PJ.linear() * Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
  return X;
}
}  // namespace

Eigen::Isometry3d ForwardKinematics(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < model.num_joints(); ++i) X = X * JointMotion(model.joint(i), q[i]);
  return X * model.X_NT();
}

void JointFrames(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                 std::vector<Eigen::Isometry3d>* X_BJ) {
  const int n = model.num_joints();
  X_BJ->resize(static_cast<std::size_t>(n + 1));
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < n; ++i) {
    X = X * JointMotion(model.joint(i), q[i]);
    (*X_BJ)[static_cast<std::size_t>(i)] = X;
  }
  (*X_BJ)[static_cast<std::size_t>(n)] = X * model.X_NT();
}

void GeometricJacobian(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q, Jacobian* J) {
  const int n = model.num_joints();
  if (J->cols() != n) J->resize(6, n);
  // Two passes, no scratch storage: first the tip, then each joint's axis and origin.
  const Eigen::Vector3d p_BT = ForwardKinematics(model, q).translation();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < n; ++i) {
    const Joint& j = model.joint(i);
    X = X * JointMotion(j, q[i]);
    const Eigen::Vector3d z = X.linear() * j.axis;
    J->col(i).head<3>() = z.cross(p_BT - X.translation());
    J->col(i).tail<3>() = z;
  }
}

double Manipulability(const Jacobian& J) {
  const Eigen::Matrix<double, 6, 6> JJt = J * J.transpose();
  const double det = JJt.determinant();
  return det > 0.0 ? std::sqrt(det) : 0.0;
}

double Manipulability(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
  Jacobian J(6, model.num_joints());
  GeometricJacobian(model, q, &J);
  return Manipulability(J);
}

PoseError ComputePoseError(const Eigen::Isometry3d& X_actual, const Eigen::Isometry3d& X_desired) {
  PoseError e;
  e.position_m = (X_actual.translation() - X_desired.translation()).norm();
  const Eigen::Matrix3d R = X_actual.linear().transpose() * X_desired.linear();
  const Eigen::Vector3d axis_sin(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  e.rotation_rad = std::atan2(0.5 * axis_sin.norm(), 0.5 * (R.trace() - 1.0));
  return e;
}

Eigen::Matrix3d RotationBetween(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d a = from.normalized(), b = to.normalized();
  const Eigen::Vector3d c = a.cross(b);
  const double s = c.norm();
  const Eigen::Vector3d axis = s > 1e-12 ? Eigen::Vector3d(c / s) : a.unitOrthogonal();
  return Eigen::AngleAxisd(std::atan2(s, a.dot(b)), axis).toRotationMatrix();
}

}  // namespace srsplan
