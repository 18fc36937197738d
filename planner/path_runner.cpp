#include "planner/path_runner.h"

#include "planner/cancel.h"

namespace srsplan::planner {

PathSolution SolvePath(const IkSolver& solver, const CartesianPath& path,
                       const Eigen::Ref<const Eigen::VectorXd>& theta_init, const PathRunOptions& options) {
  const RobotModel& model = solver.model();
  PathSolution solution;
  solution.solver = solver.name();
  solution.points.reserve(path.X_BT.size());
  auto workspace = solver.MakeWorkspace();
  IkResult result;
  Eigen::VectorXd seed = theta_init;
  const int total = path.size();
  for (int i = 0; i < total; ++i) {
    if (CancelRequested(options.cancel)) break;
    const Eigen::Isometry3d& X_BT = path.X_BT[static_cast<std::size_t>(i)];
    solver.Solve(X_BT, seed, options.ik, *workspace, &result);
    PathPointResult point = result;
    if (point.q.size() != model.num_joints() || !point.q.allFinite()) {
      // A solver must return a full, finite joint vector; record the seed rather than garbage.
      point.q = seed;
      if (point.status == IkStatus::kSolved) {
        point.status = IkStatus::kInvalidInput;
        point.reason = "the solver returned no full, finite joint vector";
      }
    }
    FillPoseError(model, X_BT, &point);
    if (point.status == IkStatus::kSolved) seed = point.q;
    solution.points.push_back(std::move(point));
    if (options.progress) options.progress(i + 1, total);
  }
  return solution;
}

}  // namespace srsplan::planner
