#include "planner/reach_check.h"

#include <algorithm>
#include <cmath>

namespace srsplan::planner {

std::optional<ReachViolation> FindPointOutOfReach(const RobotModel& model, const SrsStructure& srs,
                                                  const CartesianPath& path) {
  const WristRange range = ReachableWristRange(srs, model);
  const double max_m = range.max_m, min_m = range.min_m;
  const Eigen::Vector3d p_shoulder = srs.X_BC * Eigen::Vector3d(0, 0, srs.l1);
  const Eigen::Isometry3d X_T7 = srs.X_7T.inverse();
  constexpr double kSlack_m = 1e-9;
  for (int i = 0; i < path.size(); ++i) {
    const Eigen::Isometry3d X_B7 = path.X_BT[static_cast<std::size_t>(i)] * X_T7;
    const Eigen::Vector3d p_wrist = X_B7.translation() - srs.l4 * X_B7.linear().col(2);
    const double d = (p_wrist - p_shoulder).norm();
    if (d > max_m + kSlack_m || d < min_m - kSlack_m) return ReachViolation{i, d, min_m, max_m};
  }
  return std::nullopt;
}

}  // namespace srsplan::planner
