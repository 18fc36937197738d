#include "planner/scenario/srs_report.h"

#include <vector>

#include <Eigen/Geometry>

namespace srsplan::scenario {

namespace {

std::vector<double> ToVector(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

SrsReport CheckSrs(const RobotModel& model, double tolerance_mm, RobotArgsContext context) {
  SrsReport r;
  r.tolerance_mm = tolerance_mm;
  try {
    r.srs = ExtractSrsStructure(model, 1e-3 * tolerance_mm);
    r.measured = r.srs;
  } catch (const ModelError& e) {
    r.error = e.what() + RobotAdvice(e.kind(), context);
    try {
      r.measured = ExtractSrsStructure(model, 0.05);
    } catch (const ModelError&) {
    }
  }
  return r;
}

nlohmann::json SrsReportJson(const SrsReport& r) {
  nlohmann::json s;
  s["is_srs"] = r.srs.has_value();
  s["tolerance_mm"] = r.tolerance_mm;
  s["error"] = r.srs ? nlohmann::json(nullptr) : nlohmann::json(r.error);
  if (const auto& m = r.measured) {
    s["lengths_m"] = {m->l1, m->l2, m->l3, m->l4};
    s["sign"] = std::vector<double>(m->sign.begin(), m->sign.end());
    s["offsets_mm"] = {{"shoulder", 1e3 * m->shoulder_offset_m},
                       {"elbow", 1e3 * m->elbow_offset_m},
                       {"wrist", 1e3 * m->wrist_offset_m},
                       {"straight", 1e3 * m->straight_offset_m},
                       {"max", 1e3 * m->max_offset_m}};
    const Eigen::Quaterniond q(m->X_BC.linear());
    s["paper_frame"] = {{"position_m", ToVector(m->X_BC.translation())},
                        {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
  }
  return s;
}

}  // namespace srsplan::scenario
