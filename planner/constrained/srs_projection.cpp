#include "planner/constrained/srs_projection.h"

#include <cmath>

namespace srsplan::planner {
namespace {

SrsSolverOptions ProjectionSolverOptions() {
  SrsSolverOptions o;
  o.exact_fixed_point = true;        // no eps_tol-sized residue in F
  o.closed_form_degenerate = true;   // the coupled-sum problems in closed form: no NLopt, no allocation
  return o;                          // no fallback q0: SolveFrom uses the caller's state alone
}

}  // namespace

const char* to_string(ProjectionStatus status) {
  switch (status) {
    case ProjectionStatus::kProjected: return "projected";
    case ProjectionStatus::kIkFailed: return "ik_failed";
    case ProjectionStatus::kJumped: return "jumped";
    case ProjectionStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

SrsProjection::SrsProjection(const RobotModel& model, const ToolConstraintFunction& constraint,
                             const SrsProjectionOptions& options)
    : model_(model), constraint_(constraint), options_(options), solver_(model, ProjectionSolverOptions()) {
  ik_options_.position_tolerance_m = options_.ik_tolerance_m;
  ik_options_.rotation_tolerance_rad = options_.ik_tolerance_m;
  ik_options_.max_iterations = options_.ik_max_iterations;
  X_ET_ = constraint_.spec().X_TE.inverse();
}

SrsProjection::Workspace SrsProjection::MakeWorkspace() const {
  Workspace ws;
  ws.ik = solver_.MakeWorkspace();
  ws.result.q = Eigen::VectorXd::Zero(model_.num_joints());
  ws.theta_init = Eigen::VectorXd::Zero(model_.num_joints());
  return ws;
}

bool SrsProjection::SolveToolPose(const Eigen::Isometry3d& X_BE, double swivel_rad,
                                  const Eigen::Ref<const Eigen::VectorXd>& theta_init, Eigen::Ref<Eigen::VectorXd> q,
                                  Workspace& workspace) const {
  const Eigen::Isometry3d X_BT = X_BE * X_ET_;
  const SrsInitialState start = solver_.InitialStateFromSwivel(X_BT, swivel_rad);
  solver_.SolveFrom(start, X_BT, theta_init, ik_options_, *workspace.ik, &workspace.result);
  if (!workspace.result.solved() || !model_.WithinLimits(workspace.result.q)) return false;
  q = workspace.result.q;
  return true;
}

ProjectionStatus SrsProjection::Project(Eigen::Ref<Eigen::VectorXd> x, Workspace& workspace) const {
  if (x.size() != model_.num_joints() || !x.allFinite()) return ProjectionStatus::kInvalidInput;
  const Eigen::Isometry3d X_star = constraint_.NearestSatisfyingPose(constraint_.ToolPose(x));
  const Eigen::Isometry3d X_BT = X_star * X_ET_;
  const SrsInitialState start = solver_.InitialStateFromSwivel(X_BT, solver_.SwivelAngle(x));
  solver_.SolveFrom(start, X_BT, x, ik_options_, *workspace.ik, &workspace.result);
  if (!workspace.result.solved() || !model_.WithinLimits(workspace.result.q)) return ProjectionStatus::kIkFailed;
  if ((workspace.result.q - x).cwiseAbs().maxCoeff() > options_.max_joint_step_rad) return ProjectionStatus::kJumped;
  x = workspace.result.q;
  return ProjectionStatus::kProjected;
}

bool SrsProjection::Sample(const ToolRegion& region, std::mt19937_64& rng, Eigen::Ref<Eigen::VectorXd> q,
                           Workspace& workspace, int* attempts) const {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 1; k <= options_.max_sample_attempts; ++k) {
    const Eigen::Isometry3d X_BE = constraint_.SamplePose(region, rng);
    const double swivel = -M_PI + 2.0 * M_PI * unit(rng);
    for (int i = 0; i < model_.num_joints(); ++i) {
      const Joint& j = model_.joint(i);
      const double lo = std::isfinite(j.lower_rad) ? j.lower_rad : -M_PI;
      const double hi = std::isfinite(j.upper_rad) ? j.upper_rad : M_PI;
      workspace.theta_init[i] = lo + (hi - lo) * unit(rng);
    }
    if (SolveToolPose(X_BE, swivel, workspace.theta_init, q, workspace)) {
      if (attempts) *attempts = k;
      return true;
    }
  }
  if (attempts) *attempts = options_.max_sample_attempts;
  return false;
}

bool SrsProjection::SampleOnBranch(const ToolRegion& region, const SrsSampleBias& bias, std::mt19937_64& rng,
                                   Eigen::Ref<Eigen::VectorXd> q, Workspace& workspace, int* attempts) const {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int k = 1; k <= options_.max_sample_attempts; ++k) {
    const Eigen::Isometry3d X_BE = constraint_.SamplePose(region, rng);
    const double swivel = bias.swivel_centre_rad + bias.swivel_half_width_rad * unit(rng);
    solver_.SolveOnBranch(X_BE * X_ET_, swivel, bias.branch, bias.theta_init, ik_options_, *workspace.ik,
                          &workspace.result);
    if (workspace.result.solved() && model_.WithinLimits(workspace.result.q)) {
      q = workspace.result.q;
      if (attempts) *attempts = k;
      return true;
    }
  }
  if (attempts) *attempts = options_.max_sample_attempts;
  return false;
}

ToolRegion SrsProjection::DefaultRegion() const {
  const SrsStructure& s = solver_.structure();
  const Eigen::Vector3d shoulder = s.X_BC * Eigen::Vector3d(0, 0, s.l1);
  const double reach = s.l2 + s.l3 + s.l4 + constraint_.spec().X_TE.translation().norm();
  return {shoulder - Eigen::Vector3d::Constant(reach), shoulder + Eigen::Vector3d::Constant(reach)};
}

}  // namespace srsplan::planner
