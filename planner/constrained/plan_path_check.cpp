#include "planner/constrained/plan_path_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace srsplan::planner {
namespace {

std::string Fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

PlanPathCheck CheckPlanPath(const ToolConstraintFunction& f, const CollisionWorld* world,
                            const std::vector<Eigen::VectorXd>& path, const PlanPathCheckOptions& options) {
  PlanPathCheck out;
  out.min_clearance_m = std::numeric_limits<double>::infinity();
  auto fail = [&](const std::string& why) {
    if (out.valid) out.failure = why;
    out.valid = false;
  };
  if (path.size() < 2) {
    fail("the path has " + std::to_string(path.size()) + " state(s), expected at least 2");
    return out;
  }
  const RobotModel& model = f.model();
  std::unique_ptr<CollisionWorld::Workspace> ws = world ? world->MakeWorkspace() : nullptr;
  ClearanceResult clearance;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Eigen::VectorXd& q = path[i];
    const std::string at = "state " + std::to_string(i);
    if (q.size() != model.num_joints() || !q.allFinite()) {
      fail(at + ": not a finite configuration of " + std::to_string(model.num_joints()) + " joints");
      continue;
    }
    if (!model.WithinLimits(q)) fail(at + ": outside the joint limits");
    const double v = f.Violation(q);
    out.max_violation = std::max(out.max_violation, v);
    if (!(v <= options.tolerance)) fail(at + ": |F| = " + Fmt(v) + " > tolerance " + Fmt(options.tolerance));
    if (world) {
      world->Evaluate(q, *ws, &clearance);
      if (clearance.status == ClearanceStatus::kOk) out.min_clearance_m = std::min(out.min_clearance_m, clearance.min_clearance_m);
      if (clearance.status != ClearanceStatus::kOk || clearance.collision) {
        fail(at + ": in collision");
      } else if (options.clearance_margin_m > 0.0 && !(clearance.min_clearance_m > options.clearance_margin_m)) {
        fail(at + ": inside the clearance margin (" + Fmt(clearance.min_clearance_m) + " m)");
      }
    }
    if (i == 0) continue;
    const Eigen::VectorXd& p = path[i - 1];
    if (p.size() != q.size() || !p.allFinite()) continue;
    const Eigen::VectorXd dq = q - p;
    const double step = dq.cwiseAbs().maxCoeff();
    out.max_joint_step_rad = std::max(out.max_joint_step_rad, step);
    const std::string seg = "segment " + std::to_string(i - 1) + "-" + std::to_string(i);
    if (!(step <= options.motion_step_rad * (1.0 + 1e-9))) {
      fail(seg + ": joint step " + Fmt(step) + " rad > motion step " + Fmt(options.motion_step_rad) + " rad");
    }
    out.max_segment_violation = std::max(out.max_segment_violation, f.Violation(p + 0.5 * dq));
  }
  return out;
}

}  // namespace srsplan::planner
