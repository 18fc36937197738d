// The test oracle of clearance_oracle.h: closed forms and a ternary search, written for the tests.
#include "tests/clearance_oracle.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "ik/kinematics.h"

namespace srsplan::testing {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Minimum of a convex function on [0, 1]: each step keeps the two thirds holding a minimiser, so 80
// steps leave an interval of (2/3)^80 = 8e-15.
template <typename F>
double ConvexMinimum(const F& f) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 80; ++i) {
    const double m1 = lo + (hi - lo) / 3.0, m2 = hi - (hi - lo) / 3.0;
    if (f(m1) < f(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return std::min({f(0.0), f(1.0), f(0.5 * (lo + hi))});
}

Eigen::Isometry3d BodyPose(const std::vector<Eigen::Isometry3d>& X_BJ, int body) {
  return body == 0 ? Eigen::Isometry3d::Identity() : X_BJ[static_cast<std::size_t>(body - 1)];
}

}  // namespace

double PointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double SegmentSegmentDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& b0,
                              const Eigen::Vector3d& b1) {
  return ConvexMinimum([&](double t) { return PointSegmentDistance(a0 + t * (a1 - a0), b0, b1); });
}

double PointObstacleDistance(const Obstacle& o, const Eigen::Vector3d& p_B) {
  const Eigen::Vector3d p = o.X_BO.inverse() * p_B;
  switch (o.shape) {
    case ObstacleShape::kBox:
      return (p.cwiseAbs() - 0.5 * o.size_m).cwiseMax(0.0).norm();
    case ObstacleShape::kSphere:
      return std::max(0.0, p.norm() - o.radius_m);
    case ObstacleShape::kCylinder: {
      const double radial = std::max(0.0, p.head<2>().norm() - o.radius_m);
      const double axial = std::max(0.0, std::abs(p.z()) - 0.5 * o.length_m);
      return std::hypot(radial, axial);
    }
    case ObstacleShape::kCapsule: {
      const Eigen::Vector3d half(0.0, 0.0, 0.5 * o.length_m);
      return std::max(0.0, PointSegmentDistance(p, -half, half) - o.radius_m);
    }
    case ObstacleShape::kPlane:
      return std::max(0.0, p.z());
    case ObstacleShape::kMesh:
      break;
  }
  ADD_FAILURE() << "clearance oracle: obstacle '" << o.name << "' is a mesh, which the oracle cannot check";
  return std::numeric_limits<double>::quiet_NaN();
}

double SegmentObstacleDistance(const Obstacle& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return ConvexMinimum([&](double t) { return PointObstacleDistance(o, a + t * (b - a)); });
}

OracleClearance CapsuleClearance(const RobotModel& model, const RobotGeometry& geometry,
                                 const std::vector<Obstacle>& obstacles, const std::vector<LinkObstaclePair>& ignored,
                                 const Eigen::VectorXd& q) {
  std::vector<Eigen::Isometry3d> X_BJ;
  JointFrames(model, q, &X_BJ);
  OracleClearance best{kInf, "", ""};
  for (const LinkGeometry& link : geometry.links()) {
    const Eigen::Isometry3d X = BodyPose(X_BJ, link.body);
    const Eigen::Vector3d a = X * link.capsule.a_m, b = X * link.capsule.b_m;
    for (const Obstacle& o : obstacles) {
      const bool skip = std::any_of(ignored.begin(), ignored.end(), [&](const LinkObstaclePair& p) {
        return p.link == link.name && p.obstacle == o.name;
      });
      if (skip) continue;
      const double d = SegmentObstacleDistance(o, a, b) - link.capsule.radius_m;
      if (d < best.min_clearance_m) best = {d, link.name, o.name};
    }
  }
  return best;
}

double CapsuleSelfDistance(const RobotModel& model, const RobotGeometry& geometry, const SelfCollisionMatrix& matrix,
                           const Eigen::VectorXd& q) {
  std::vector<Eigen::Isometry3d> X_BJ;
  JointFrames(model, q, &X_BJ);
  double best = kInf;
  for (int i = 0; i < geometry.num_links(); ++i) {
    for (int j = i + 1; j < geometry.num_links(); ++j) {
      if (!matrix.IsChecked(i, j)) continue;
      const LinkGeometry &a = geometry.link(i), &b = geometry.link(j);
      const Eigen::Isometry3d Xa = BodyPose(X_BJ, a.body), Xb = BodyPose(X_BJ, b.body);
      const double d = SegmentSegmentDistance(Xa * a.capsule.a_m, Xa * a.capsule.b_m, Xb * b.capsule.a_m,
                                              Xb * b.capsule.b_m) -
                       a.capsule.radius_m - b.capsule.radius_m;
      best = std::min(best, d);
    }
  }
  return best;
}

PathClearance CapsuleClearanceAlongPath(const RobotModel& model, const RobotGeometry& geometry,
                                        const std::vector<Obstacle>& obstacles,
                                        const std::vector<LinkObstaclePair>& ignored, const SelfCollisionMatrix* self,
                                        const std::vector<Eigen::VectorXd>& path, double max_step_rad) {
  PathClearance out{kInf, "", "", "", kInf, "", 0};
  auto check = [&](const Eigen::VectorXd& q, const std::string& where) {
    ++out.configurations;
    const OracleClearance c = CapsuleClearance(model, geometry, obstacles, ignored, q);
    if (c.min_clearance_m < out.min_clearance_m) {
      out.min_clearance_m = c.min_clearance_m;
      out.where = where;
      out.link = c.link;
      out.obstacle = c.obstacle;
    }
    if (self) {
      const double d = CapsuleSelfDistance(model, geometry, *self, q);
      if (d < out.min_self_distance_m) {
        out.min_self_distance_m = d;
        out.self_where = where;
      }
    }
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i > 0) {
      const Eigen::VectorXd dq = path[i] - path[i - 1];
      const int steps = static_cast<int>(std::ceil(dq.cwiseAbs().maxCoeff() / max_step_rad));
      for (int k = 1; k < steps; ++k) {
        check(path[i - 1] + dq * (static_cast<double>(k) / steps), "motion " + std::to_string(i - 1) + " -> " +
                                                                       std::to_string(i) + " at " + std::to_string(k) +
                                                                       "/" + std::to_string(steps));
      }
    }
    check(path[i], "state " + std::to_string(i));
  }
  return out;
}

}  // namespace srsplan::testing
