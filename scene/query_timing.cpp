// Timing of the clearance queries (FCL stays in this file and the world's).
#include "scene/query_timing.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <random>

#include <fcl/fcl.h>

#include "scene/fcl_narrowphase_internal.h"

#include "ik/kinematics.h"
#include "ik/statistics.h"
#include "scene/collision_world.h"
#include "scene/primitive_distance.h"

namespace srsplan {
namespace {

using Clock = std::chrono::steady_clock;

QueryTiming Time(const std::string& name, int n, const std::function<void(int)>& f) {
  for (int i = 0; i < std::min(n, 200); ++i) f(i);  // warm-up
  std::vector<double> t(static_cast<std::size_t>(n));
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const auto a = Clock::now();
    f(i);
    t[static_cast<std::size_t>(i)] = std::chrono::duration<double, std::micro>(Clock::now() - a).count();
    sum += t[static_cast<std::size_t>(i)];
  }
  std::sort(t.begin(), t.end());
  QueryTiming q;
  q.name = name;
  q.median_us = Percentile(t, 0.5);
  q.p99_us = Percentile(t, 0.99);
  q.mean_us = n > 0 ? sum / n : 0.0;
  return q;
}


using internal::ToFcl;

}  // namespace

QueryTimings TimeQueries(const RobotModel& model, const RobotGeometry& geometry, const std::vector<Obstacle>& obstacles,
                         const std::vector<Eigen::VectorXd>& configurations, int max_mesh_configurations) {
  QueryTimings out;
  const int n = static_cast<int>(configurations.size());
  std::vector<Eigen::Isometry3d> frames;
  out.rows.push_back(Time("floor: FK of every joint frame", n, [&](int i) {
    JointFrames(model, configurations[static_cast<std::size_t>(i)], &frames);
  }));

  // One capsule-box pair: the first box (or a 0.2 m cube at the origin) against a capsule of the
  // elbow's size in seeded random poses around it.
  Obstacle box;
  box.shape = ObstacleShape::kBox;
  box.size_m = Eigen::Vector3d::Constant(0.2);
  for (const Obstacle& o : obstacles) {
    if (o.shape == ObstacleShape::kBox) {
      box = o;
      break;
    }
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < std::max(n, 1); ++i) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = box.X_BO.translation() + 0.8 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    X.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    poses.push_back(X);
  }
  {
    const fcl::Capsuled capsule(0.065, 0.17);
    const fcl::Boxd fcl_box(box.size_m);
    const fcl::Transform3d X_box = ToFcl(box.X_BO);
    const fcl::DistanceRequestd request(true, true);
    out.rows.push_back(Time("floor: one FCL capsule-box distance (signed, libccd)", n, [&](int i) {
      fcl::DistanceResultd result;
      fcl::distance(&capsule, ToFcl(poses[static_cast<std::size_t>(i)]), &fcl_box, X_box, request, result);
    }));
    const Eigen::Vector3d half = 0.5 * box.size_m;
    out.rows.push_back(Time("       one closed-form capsule-box distance (ours)", n, [&](int i) {
      const Eigen::Isometry3d& X = poses[static_cast<std::size_t>(i)];
      volatile double d =
          CapsuleBoxDistance(X * Eigen::Vector3d(0, 0, -0.085), X * Eigen::Vector3d(0, 0, 0.085), 0.065, box.X_BO, half)
              .distance_m;
      (void)d;
    }));
  }

  struct Model {
    const char* name;
    CollisionModel model;
    int count;
  };
  const Model models[] = {{"capsules (broadphase + closed forms)", CollisionModel::kCapsules, n},
                          {"convex hulls", CollisionModel::kConvex, n},
                          {"meshes", CollisionModel::kMesh, std::min(n, max_mesh_configurations)}};
  for (const Model& m : models) {
    CollisionWorldOptions options;
    options.model = m.model;
    options.self_collision.enabled = false;
    const CollisionWorld world(model, geometry, obstacles, options);
    auto ws = world.MakeWorkspace();
    ClearanceResult r;
    int collisions = 0;
    QueryTiming t = Time(m.name, m.count, [&](int i) {
      world.Evaluate(configurations[static_cast<std::size_t>(i)], *ws, &r);
      collisions += r.collision ? 1 : 0;
    });
    t.collision_share = m.count > 0 ? static_cast<double>(collisions) / (m.count + std::min(m.count, 200)) : 0.0;
    out.rows.push_back(t);
  }
  return out;
}

}  // namespace srsplan
