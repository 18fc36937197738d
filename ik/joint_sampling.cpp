#include "ik/joint_sampling.h"

#include <cmath>

namespace srsplan {

double SampleRangeLow(const Joint& joint, double margin_rad) {
  return std::isfinite(joint.lower_rad) ? joint.lower_rad + margin_rad : -M_PI;
}

double SampleRangeHigh(const Joint& joint, double margin_rad) {
  return std::isfinite(joint.upper_rad) ? joint.upper_rad - margin_rad : M_PI;
}

void SampleJointsUniform(const RobotModel& model, std::mt19937_64& rng, Eigen::VectorXd* q, double margin_rad) {
  q->resize(model.num_joints());
  for (int i = 0; i < model.num_joints(); ++i) {
    const Joint& j = model.joint(i);
    (*q)[i] = std::uniform_real_distribution<double>(SampleRangeLow(j, margin_rad), SampleRangeHigh(j, margin_rad))(rng);
  }
}

Eigen::VectorXd SampleJointsUniform(const RobotModel& model, std::mt19937_64& rng, double margin_rad) {
  Eigen::VectorXd q;
  SampleJointsUniform(model, rng, &q, margin_rad);
  return q;
}

Eigen::VectorXd MidRangeJoints(const RobotModel& model) {
  Eigen::VectorXd q(model.num_joints());
  for (int i = 0; i < model.num_joints(); ++i) q[i] = 0.5 * (SampleRangeLow(model.joint(i)) + SampleRangeHigh(model.joint(i)));
  return q;
}

}  // namespace srsplan
