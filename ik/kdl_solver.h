#pragma once

#include <memory>

#include "ik/ik_solver.h"

namespace srsplan {

/** Options of the KDL baseline. */
struct KdlSolverOptions {
  /** Newton iterations per solve (KDL's maxiter; IkOptions::max_iterations overrides it): the bound on
   *  the work of one solve, one start from theta_init and no restarts, each iteration one FK, one
   *  Jacobian and one pseudo-inverse of the chain. */
  int max_iterations{100};
  /** KDL's eps on each twist component; unset = min(position, rotation tolerance) of IkOptions. */
  std::optional<double> eps;
};

/**
 * The KDL baseline: orocos-kdl's joint-limited Newton-Raphson solver (ChainIkSolverPos_NR_JL with
 * ChainIkSolverVel_pinv) on a chain built by kdl_parser from the model's URDF, seeded with theta_init.
 * Its own success criterion: every component of the twist between the reached and the desired frame
 * below eps, inside the joint limits (a seed outside them that already meets eps is kNoCandidateInLimits). `iterations` counts KDL's FK evaluations, one per Newton step. The model must outlive the
 * solver.
 */
class KdlSolver final : public IkSolver {
 public:
  explicit KdlSolver(const RobotModel& model, KdlSolverOptions options = {});
  ~KdlSolver() override;

  /** The registered name (ik/solver_registry.h): "kdl". */
  std::string name() const override;
  const RobotModel& model() const override { return model_; }
  std::unique_ptr<IkWorkspace> MakeWorkspace() const override;
  using IkSolver::Solve;
  void Solve(const Eigen::Isometry3d& X_BT, const Eigen::Ref<const Eigen::VectorXd>& theta_init,
             const IkOptions& options, IkWorkspace& workspace, IkResult* result) const override;

 private:
  struct Chain;
  const RobotModel& model_;
  KdlSolverOptions options_;
  std::unique_ptr<const Chain> chain_;
};

}  // namespace srsplan
