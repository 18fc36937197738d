#include "ik/robot_model.h"

#include <utility>

namespace srsplan {

RobotModel::RobotModel(std::string name, std::string base_link, std::string tip_link,
                       std::vector<Joint> joints, Eigen::Isometry3d X_NT, std::vector<Shape> shapes,
                       std::string urdf_xml, std::string source_name, std::vector<BodyInertia> inertias)
    : name_(std::move(name)),
      base_link_(std::move(base_link)),
      tip_link_(std::move(tip_link)),
      joints_(std::move(joints)),
      X_NT_(X_NT),
      shapes_(std::move(shapes)),
      inertias_(std::move(inertias)),
      urdf_xml_(std::move(urdf_xml)),
      source_name_(std::move(source_name)) {
  const int n = num_joints();
  lower_.resize(n);
  upper_.resize(n);
  for (int i = 0; i < n; ++i) {
    Joint& j = joints_[static_cast<std::size_t>(i)];
    j.axis.normalize();
    lower_[i] = j.lower_rad;
    upper_[i] = j.upper_rad;
  }
}

bool RobotModel::WithinLimits(const Eigen::Ref<const Eigen::VectorXd>& q, double tolerance_rad) const {
  if (q.size() != num_joints()) return false;
  for (int i = 0; i < num_joints(); ++i) {
    if (!(q[i] >= lower_[i] - tolerance_rad && q[i] <= upper_[i] + tolerance_rad)) return false;
  }
  return true;
}

int RobotModel::JointIndex(const std::string& joint_name) const {
  for (int i = 0; i < num_joints(); ++i) {
    if (joints_[static_cast<std::size_t>(i)].name == joint_name) return i;
  }
  return -1;
}

}  // namespace srsplan
