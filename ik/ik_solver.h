#pragma once

#include <memory>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "ik/robot_model.h"

namespace srsplan {

/** Outcome of one IK solve. */
enum class IkStatus {
  kSolved,            ///< The solver's own criterion is met; q is inside the joint limits.
  kOutOfReach,        ///< The target is geometrically out of the arm's reach (detected before iterating).
  kNoConvergence,     ///< The iteration cap was reached without meeting the tolerance.
  kNoCandidateInLimits,  ///< Candidates were found but none lies inside the joint limits.
  kTimeout,           ///< The time budget ran out before a solution was found.
  kInvalidInput,      ///< NaN/inf in the target or the initial joints, or wrong joint count.
};

/** Lower-case name of a status ("solved", "out_of_reach", ...), stable for files and scripts. */
const char* to_string(IkStatus status);

/** Options shared by every solver. Solver-specific options are given when the solver is made. */
struct IkOptions {
  /** Position tolerance (m) and rotation tolerance (rad) the solver aims for. */
  double position_tolerance_m{1e-6};
  double rotation_tolerance_rad{1e-6};
  /** Iteration cap; unset = the solver's own default. */
  std::optional<int> max_iterations;
  /** Time budget in s; unset = the solver's own default (solvers without one ignore it). */
  std::optional<double> timeout_s;
};

/** Result of one solve. Errors are those of the paper's Eq. (40) at the returned q. */
struct IkResult {
  IkStatus status{IkStatus::kNoConvergence};
  /** Joint angles in the URDF convention (rad); the best iterate when not solved. */
  Eigen::VectorXd q;
  double position_error_m{0.0};
  double rotation_error_rad{0.0};
  int iterations{0};
  double solve_time_s{0.0};
  /** One-line reason for a status other than kSolved (static storage, never freed). */
  const char* reason{""};

  bool solved() const { return status == IkStatus::kSolved; }
};

/** Per-thread scratch space of a solver; made by IkSolver::MakeWorkspace. */
class IkWorkspace {
 public:
  virtual ~IkWorkspace() = default;
};

/**
 * The interface every IK solver implements. A solver is immutable after construction and may be shared
 * by several threads, each with its own workspace.
 */
class IkSolver {
 public:
  virtual ~IkSolver() = default;

  /** Short name used on the command line and in results ("kdl", "srs", "tracik"). */
  virtual std::string name() const = 0;
  virtual const RobotModel& model() const = 0;
  virtual std::unique_ptr<IkWorkspace> MakeWorkspace() const = 0;

  /** Solves for the tip pose X_BT (base frame) from initial joints theta_init (URDF convention).
   *  `result->q` is resized once and reused across calls. */
  virtual void Solve(const Eigen::Isometry3d& X_BT, const Eigen::Ref<const Eigen::VectorXd>& theta_init,
                     const IkOptions& options, IkWorkspace& workspace, IkResult* result) const = 0;

  /** Convenience form that makes a workspace per call (allocates). */
  IkResult Solve(const Eigen::Isometry3d& X_BT, const Eigen::Ref<const Eigen::VectorXd>& theta_init,
                 const IkOptions& options = {}) const;
};

/** True when the pose has no NaN or inf and its rotation is orthonormal to 1e-6. */
bool IsValidPose(const Eigen::Isometry3d& X);

/** Checks the inputs shared by all solvers (the initial joints, the target pose, and that both
 *  tolerances are positive: a NaN or negative one would make any answer, or none, "solved"); on failure
 *  fills result (kInvalidInput) and returns false. */
bool ValidateIkInput(const RobotModel& model, const Eigen::Isometry3d& X_BT,
                     const Eigen::Ref<const Eigen::VectorXd>& theta_init, const IkOptions& options, IkResult* result);

/** Fills position/rotation error of result->q against X_BT by the model's FK (Eq. 40). */
void FillPoseError(const RobotModel& model, const Eigen::Isometry3d& X_BT, IkResult* result);

}  // namespace srsplan
