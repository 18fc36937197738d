#include "scene/motion_check.h"

#include <algorithm>
#include <cmath>

namespace srsplan {
namespace {

// r[j][k]: a bound on the distance of any point of link k from the origin of joint j (0-based joint,
// moving bodies j + 1 ...), independent of the configuration: the chain's joint offsets from joint j
// to the link's body, plus the farthest point of the link's capsule (which contains its mesh).
double ReachBound(const CollisionWorld& world, int joint, int link) {
  const RobotModel& model = world.model();
  const LinkGeometry& g = world.geometry().link(link);
  double r = 0.0;
  for (int m = joint + 1; m < g.body; ++m) r += model.joint(m).X_PJ.translation().norm();
  return r + std::max(g.capsule.a_m.norm(), g.capsule.b_m.norm()) + g.capsule.radius_m;
}

bool Collides(const ClearanceResult& r) { return r.collision; }

}  // namespace

std::string to_string(MotionStatus status) {
  switch (status) {
    case MotionStatus::kFree: return "free";
    case MotionStatus::kCollision: return "collision";
    case MotionStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

void CheckMotion(const CollisionWorld& world, const Eigen::Ref<const Eigen::VectorXd>& q_a,
                 const Eigen::Ref<const Eigen::VectorXd>& q_b, const MotionCheckOptions& options,
                 CollisionWorld::Workspace& workspace, MotionCheckResult* result) {
  const int n = world.model().num_joints();
  result->status = MotionStatus::kFree;
  result->checks = 0;
  result->s = 0.0;
  result->min_clearance_m = std::numeric_limits<double>::infinity();
  if (q_a.size() != n || q_b.size() != n || !q_a.allFinite() || !q_b.allFinite() ||
      !(options.max_step_rad > 0.0) || !(options.tolerance_m > 0.0)) {
    result->status = MotionStatus::kInvalidInput;
    return;
  }
  const CollisionModel model = options.model.value_or(world.options().model);
  const double span = (q_b - q_a).cwiseAbs().maxCoeff();
  const int steps = std::max(1, static_cast<int>(std::ceil(span / options.max_step_rad)));
  const double end = options.include_end ? 1.0 : 1.0 - 0.5 / steps;
  auto check = [&](double s) {
    result->q = q_a + s * (q_b - q_a);
    world.Evaluate(result->q, model, workspace, &result->at);
    ++result->checks;
    result->min_clearance_m = std::min(result->min_clearance_m, result->at.min_clearance_m);
    if (Collides(result->at)) {
      result->status = MotionStatus::kCollision;
      result->s = s;
      return true;
    }
    return false;
  };

  if (options.mode == MotionCheckMode::kResolution) {
    for (int i = 1; i <= steps; ++i) {
      const double s = static_cast<double>(i) / steps;
      if (s > end) break;
      if (check(s)) return;
    }
    return;
  }

  // Conservative advancement. L_k: a bound on how far link k's points move per unit of s.
  const int links = world.geometry().num_links();
  const double margin = world.options().clearance_margin_m;
  const Eigen::VectorXd dq = (q_b - q_a).cwiseAbs();
  double s = 0.0;
  bool first = true;
  while (true) {
    // The start q_a is not a check of this motion, but its clearance sets the first step.
    result->q = q_a + s * (q_b - q_a);
    if (first) {
      world.Evaluate(result->q, model, workspace, &result->at);
      first = false;
    }
    double ds = std::numeric_limits<double>::infinity();
    double fastest = 0.0;
    for (int k = 0; k < links; ++k) {
      double speed = 0.0;
      for (int j = 0; j < world.geometry().link(k).body; ++j) speed += dq[j] * ReachBound(world, j, k);
      fastest = std::max(fastest, speed);
      const double d = result->at.links[static_cast<std::size_t>(k)].distance_m - margin;
      if (speed > 0.0 && std::isfinite(d)) ds = std::min(ds, std::max(0.0, d) / speed);
    }
    // Two links approach each other at most at the sum of their speeds; every checked pair is at
    // least as far apart as the nearest one.
    if (result->at.self_checked && std::isfinite(result->at.self.distance_m) && fastest > 0.0) {
      ds = std::min(ds, std::max(0.0, result->at.self.distance_m - margin) / (2.0 * fastest));
    }
    if (fastest > 0.0) ds = std::max(ds, options.tolerance_m / fastest);
    if (!(fastest > 0.0) || !std::isfinite(ds)) ds = 1.0;  // nothing moves, or nothing to hit
    const double next = std::min(1.0, s + ds);
    if (next >= 1.0 && !options.include_end) return;
    if (check(next)) return;
    if (next >= 1.0) return;
    if (result->checks >= options.max_checks) {
      result->status = MotionStatus::kCollision;
      result->s = next;
      return;
    }
    s = next;
  }
}

}  // namespace srsplan
