#include "ik/ik_solver.h"

#include <cmath>

#include "ik/kinematics.h"

namespace srsplan {

const char* to_string(IkStatus status) {
  switch (status) {
    case IkStatus::kSolved: return "solved";
    case IkStatus::kOutOfReach: return "out_of_reach";
    case IkStatus::kNoConvergence: return "no_convergence";
    case IkStatus::kNoCandidateInLimits: return "no_candidate_in_limits";
    case IkStatus::kTimeout: return "timeout";
    case IkStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

IkResult IkSolver::Solve(const Eigen::Isometry3d& X_BT, const Eigen::Ref<const Eigen::VectorXd>& theta_init,
                         const IkOptions& options) const {
  auto workspace = MakeWorkspace();
  IkResult result;
  Solve(X_BT, theta_init, options, *workspace, &result);
  return result;
}

bool IsValidPose(const Eigen::Isometry3d& X) {
  if (!X.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = X.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 && R.determinant() > 0;
}

bool ValidateIkInput(const RobotModel& model, const Eigen::Isometry3d& X_BT,
                     const Eigen::Ref<const Eigen::VectorXd>& theta_init, const IkOptions& options, IkResult* result) {
  const char* reason = nullptr;
  if (theta_init.size() != model.num_joints()) {
    reason = "initial joint vector has the wrong number of joints";
  } else if (!theta_init.allFinite()) {
    reason = "initial joint vector contains NaN or inf";
  } else if (!IsValidPose(X_BT)) {
    reason = "target pose contains NaN/inf or its rotation is not orthonormal";
  } else if (!(options.position_tolerance_m > 0.0) || !(options.rotation_tolerance_rad > 0.0)) {
    reason = "IkOptions tolerances must be positive";
  }
  if (!reason) return true;
  result->status = IkStatus::kInvalidInput;
  result->reason = reason;
  result->q.setZero(model.num_joints());
  result->position_error_m = std::numeric_limits<double>::infinity();
  result->rotation_error_rad = std::numeric_limits<double>::infinity();
  result->iterations = 0;
  return false;
}

void FillPoseError(const RobotModel& model, const Eigen::Isometry3d& X_BT, IkResult* result) {
  const PoseError e = ComputePoseError(ForwardKinematics(model, result->q), X_BT);
  result->position_error_m = e.position_m;
  result->rotation_error_rad = e.rotation_rad;
}

}  // namespace srsplan
