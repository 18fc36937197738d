#pragma once

#include <memory>
#include <random>

#include <Eigen/Geometry>

#include "ik/srs_solver.h"
#include "planner/constrained/tool_constraint.h"

namespace srsplan::planner {

/** Options of the SRS projection and sampler. */
struct SrsProjectionOptions {
  /** Position tolerance handed to the SRS IK (m); the IK runs h to its exact fixed point. */
  double ik_tolerance_m{1e-9};
  /** Iteration cap of the SRS IK's h per call: from the swivel start h begins at its limit point when no
   *  joint limit acts, so a few iterations suffice; a bend creeping onto its limit would otherwise run to
   *  the solver's default cap of millions. */
  int ik_max_iterations{200};
  /** A projection whose answer moves any joint by more than this (rad, infinity norm) from its input
   *  counts as a jump (another branch or elbow) and fails instead. Two lambda * delta steps of OMPL's
   *  defaults (2 * 2 * 0.05). */
  double max_joint_step_rad{0.2};
  /** Poses the sampler draws before it gives up on one sample (unreachable poses and joint limits). */
  int max_sample_attempts{200};
};

enum class ProjectionStatus {
  kProjected,    ///< the output satisfies the constraint (F = 0 up to the IK's tolerance), inside limits
  kIkFailed,     ///< the SRS IK found no answer inside the joint limits (or the pose is out of reach)
  kJumped,       ///< the answer lies more than max_joint_step_rad from the input
  kInvalidInput, ///< wrong size or a non-finite joint
};
const char* to_string(ProjectionStatus status);

/** Where SrsProjection::SampleOnBranch draws: one branch, swivels uniform in centre +- half_width (rad),
 *  theta_init for the roll joints' 2 pi shifts. */
struct SrsSampleBias {
  SrsBranch branch;
  double swivel_centre_rad{0.0};
  double swivel_half_width_rad{M_PI};
  Eigen::VectorXd theta_init;
};

/**
 * The SRS IK as projection and sampling operator of a tool constraint (7-joint SRS arms).
 *
 * Project(x): the tool pose FK(x) is moved to the nearest pose satisfying the constraint
 * (ToolConstraintFunction::NearestSatisfyingPose), then the SRS IK solves for it starting from x's own
 * elbow swivel (SrsSolver::InitialStateFromSwivel with SwivelAngle(x)) and with theta_init = x, so g picks
 * the candidate on x's branch (paper Eq. 41). Sample: a pose from ToolConstraintFunction::SamplePose, a
 * uniform swivel and a uniform theta_init inside the limits (a random branch), solved the same way;
 * SampleOnBranch: the same pose on one branch at a swivel from an interval (the planner's sampler).
 * Immutable; allocation-free per call given a workspace.
 */
class SrsProjection {
 public:
  struct Workspace {
    std::unique_ptr<IkWorkspace> ik;
    IkResult result;
    Eigen::VectorXd theta_init;
  };

  /** Throws ModelError when the model is not an SRS arm. Both references must outlive this object. */
  SrsProjection(const RobotModel& model, const ToolConstraintFunction& constraint,
                const SrsProjectionOptions& options = {});

  Workspace MakeWorkspace() const;

  /** Projects x onto the constraint in place; on failure x is left unchanged. */
  ProjectionStatus Project(Eigen::Ref<Eigen::VectorXd> x, Workspace& workspace) const;

  /** Draws a configuration on the constraint inside the limits into q; false after
   *  max_sample_attempts unreachable draws (q unchanged). `attempts` (optional) counts the draws. */
  bool Sample(const ToolRegion& region, std::mt19937_64& rng, Eigen::Ref<Eigen::VectorXd> q, Workspace& workspace,
              int* attempts = nullptr) const;

  /** Like Sample, on bias.branch with the swivel drawn from the bias's interval, each pose solved by
   *  SrsSolver::SolveOnBranch (one bounded IK step). */
  bool SampleOnBranch(const ToolRegion& region, const SrsSampleBias& bias, std::mt19937_64& rng,
                      Eigen::Ref<Eigen::VectorXd> q, Workspace& workspace, int* attempts = nullptr) const;

  /** Solves the tool pose X_BE with the elbow at swivel_rad and theta_init for the branch; true when
   *  solved inside the limits. */
  bool SolveToolPose(const Eigen::Isometry3d& X_BE, double swivel_rad, const Eigen::Ref<const Eigen::VectorXd>& theta_init,
                     Eigen::Ref<Eigen::VectorXd> q, Workspace& workspace) const;

  const SrsSolver& solver() const { return solver_; }
  const ToolConstraintFunction& constraint() const { return constraint_; }
  const SrsProjectionOptions& options() const { return options_; }
  /** Default sampling region: a cube around the shoulder whose half edge is the arm's reach
   *  l2 + l3 + l4 plus the tool offset. */
  ToolRegion DefaultRegion() const;

 private:
  const RobotModel& model_;
  const ToolConstraintFunction& constraint_;
  SrsProjectionOptions options_;
  SrsSolver solver_;
  IkOptions ik_options_;
  Eigen::Isometry3d X_ET_;
};

}  // namespace srsplan::planner
