#include "app/run_results.h"

#include <algorithm>
#include <cstdio>

namespace srsplan::app {

namespace {

void Append(std::string* out, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, ",%.17g", v);
  *out += buf;
}

}  // namespace

std::string TrajectoryCsv(const RobotModel& model, const planner::CartesianPath& path, const SolverOutcome& outcome) {
  const int n = model.num_joints();
  std::string out = "index,cycle,x_m,y_m,z_m,qw,qx,qy,qz";
  for (int j = 1; j <= n; ++j) out += ",q" + std::to_string(j);
  out += ",position_error_m,rotation_error_rad,solve_time_us,iterations,status,elbow_x_m,elbow_y_m,elbow_z_m,"
         "elbow_displacement_mm,manipulability\n";
  const auto& points = outcome.solution.points;
  const auto& m = outcome.metrics;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    const Eigen::Isometry3d& X = path.X_BT[i];
    const Eigen::Quaterniond quat(X.linear());
    out += std::to_string(i) + "," + std::to_string(static_cast<int>(i) / std::max(1, path.points_per_cycle));
    for (int k = 0; k < 3; ++k) Append(&out, X.translation()[k]);
    Append(&out, quat.w());
    Append(&out, quat.x());
    Append(&out, quat.y());
    Append(&out, quat.z());
    for (int j = 0; j < n; ++j) Append(&out, p.q[j]);
    Append(&out, p.position_error_m);
    Append(&out, p.rotation_error_rad);
    Append(&out, p.solve_time_s * 1e6);
    out += "," + std::to_string(p.iterations) + "," + to_string(p.status);
    for (int k = 0; k < 3; ++k) Append(&out, m.elbow_m[i][k]);
    Append(&out, 1e3 * (m.elbow_m[i] - m.elbow_m.front()).norm());
    Append(&out, m.manipulability[i]);
    out += "\n";
  }
  return out;
}

std::string DriftCsv(const std::vector<SolverOutcome>& outcomes) {
  std::string out = "cycle";
  for (const auto& o : outcomes) out += "," + o.label;
  out += "\n";
  const std::size_t cycles = outcomes.empty() ? 0 : outcomes.front().metrics.drift_per_cycle_rad.size();
  for (std::size_t k = 0; k < cycles; ++k) {
    out += std::to_string(k + 1);
    for (const auto& o : outcomes) Append(&out, o.metrics.drift_per_cycle_rad[k]);
    out += "\n";
  }
  return out;
}

nlohmann::json SolverMetricsJson(const planner::PathMetrics& m) {
  nlohmann::json j;
  j["drift_per_cycle_rad"] = m.drift_per_cycle_rad;
  j["final_drift_rad"] = m.final_drift_rad ? nlohmann::json(*m.final_drift_rad) : nlohmann::json(nullptr);
  if (m.joint_drift_rad) {
    j["joint_drift_rad"] = std::vector<double>(m.joint_drift_rad->data(), m.joint_drift_rad->data() + m.joint_drift_rad->size());
  } else {
    j["joint_drift_rad"] = nullptr;
  }
  j["solve_us"] = {{"mean", m.solve_time.mean_us}, {"median", m.solve_time.median_us}, {"p99", m.solve_time.p99_us}};
  j["max_position_error_m"] = m.max_position_error_m;
  j["max_rotation_error_rad"] = m.max_rotation_error_rad;
  j["failures"] = m.failures;
  j["strict_failures"] = m.strict_failures;
  j["elbow_max_displacement_mm"] = m.elbow_max_displacement_mm;
  j["elbow_path_length_mm"] = m.elbow_path_length_mm;
  j["w_avg"] = m.w_avg;
  return j;
}

}  // namespace srsplan::app
