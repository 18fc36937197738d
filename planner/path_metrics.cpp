#include "planner/path_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ik/kinematics.h"
#include "ik/statistics.h"

namespace srsplan::planner {

namespace {

constexpr int kElbowFrame = 3;  // joint 4's frame

}  // namespace

Eigen::Vector3d ElbowPoint(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
  thread_local std::vector<Eigen::Isometry3d> frames;
  JointFrames(model, q, &frames);
  return frames[kElbowFrame].translation();
}

PathMetrics ComputePathMetrics(const RobotModel& model, const CartesianPath& path, const PathSolution& solution,
                               const IkOptions& tolerances) {
  if (solution.points.size() != path.X_BT.size()) {
    throw std::invalid_argument("ComputePathMetrics: " + std::to_string(solution.points.size()) + " results for " +
                                std::to_string(path.X_BT.size()) + " path points");
  }
  if (model.num_joints() <= kElbowFrame) throw std::invalid_argument("ComputePathMetrics: the arm has no joint 4");
  PathMetrics m;
  const auto& pts = solution.points;
  if (pts.empty()) return m;

  if (path.closed) {
    // A failed point repeats the last solved joints, which would read as no drift: a cycle whose start
    // (or the path's first point) failed has no drift figure (NaN here, null in metrics.json).
    auto solved = [&](int i) {
      const PathPointResult& p = pts[static_cast<std::size_t>(i)];
      return p.status == IkStatus::kSolved && model.WithinLimits(p.q, 1e-9);
    };
    const Eigen::VectorXd& q0 = pts.front().q;
    for (int k = 1; k <= path.cycles; ++k) {
      const int i = path.CycleStart(k);
      m.drift_per_cycle_rad.push_back(solved(0) && solved(i) ? (pts[static_cast<std::size_t>(i)].q - q0).norm()
                                                             : std::numeric_limits<double>::quiet_NaN());
    }
    if (solved(0) && solved(path.CycleStart(path.cycles))) {
      m.final_drift_rad = m.drift_per_cycle_rad.back();
      m.joint_drift_rad = (pts[static_cast<std::size_t>(path.CycleStart(path.cycles))].q - q0).cwiseAbs();
    }
  }

  std::vector<double> times_us;
  times_us.reserve(pts.size());
  double sum_us = 0.0, sum_w = 0.0;
  Jacobian J;
  const Eigen::Vector3d elbow0 = ElbowPoint(model, pts.front().q);
  Eigen::Vector3d previous = elbow0;
  for (const PathPointResult& p : pts) {
    times_us.push_back(p.solve_time_s * 1e6);
    sum_us += times_us.back();
    m.max_position_error_m = std::max(m.max_position_error_m, p.position_error_m);
    m.max_rotation_error_rad = std::max(m.max_rotation_error_rad, p.rotation_error_rad);
    const bool inside = model.WithinLimits(p.q, 1e-9);
    if (p.status != IkStatus::kSolved || !inside) ++m.failures;
    if (!inside || !(p.position_error_m <= tolerances.position_tolerance_m) ||
        !(p.rotation_error_rad <= tolerances.rotation_tolerance_rad)) {
      ++m.strict_failures;
    }
    const Eigen::Vector3d elbow = ElbowPoint(model, p.q);
    m.elbow_m.push_back(elbow);
    m.elbow_max_displacement_mm = std::max(m.elbow_max_displacement_mm, 1e3 * (elbow - elbow0).norm());
    m.elbow_path_length_mm += 1e3 * (elbow - previous).norm();
    previous = elbow;
    GeometricJacobian(model, p.q, &J);
    m.manipulability.push_back(Manipulability(J));
    sum_w += m.manipulability.back();
  }
  const double n = static_cast<double>(pts.size());
  m.w_avg = sum_w / n;
  std::sort(times_us.begin(), times_us.end());
  m.solve_time = {sum_us / n, Percentile(times_us, 0.5), Percentile(times_us, 0.99)};
  return m;
}

}  // namespace srsplan::planner
