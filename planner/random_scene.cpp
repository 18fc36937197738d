#include "planner/random_scene.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ik/kinematics.h"
#include "scene/primitive_distance.h"

namespace srsplan::planner {
namespace {

double Uniform(std::mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

// The obstacle's distance to the capsule [a, b] of `radius` (a vertical cylinder is taken as the capsule
// around its axis, which contains it: the test is conservative).
double DistanceToCapsule(const Obstacle& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  if (o.shape == ObstacleShape::kBox) return CapsuleBoxDistance(a, b, radius, o.X_BO, 0.5 * o.size_m).distance_m;
  const Eigen::Vector3d c0 = o.X_BO * Eigen::Vector3d(0, 0, -0.5 * o.length_m);
  const Eigen::Vector3d c1 = o.X_BO * Eigen::Vector3d(0, 0, 0.5 * o.length_m);
  return CapsuleCapsuleDistance(a, b, radius, c0, c1, o.radius_m).distance_m;
}

}  // namespace

std::vector<Obstacle> DrawRandomObstacles(const RobotModel& model, const RobotGeometry& geometry,
                                          const CartesianPath& path, const Eigen::VectorXd& q_start, int count,
                                          std::mt19937_64& rng, const RandomSceneOptions& options) {
  // The region around the task.
  std::vector<Eigen::Isometry3d> frames;
  JointFrames(model, q_start, &frames);
  Eigen::AlignedBox3d region;
  for (const auto& X : frames) region.extend(X.translation());
  for (const auto& X : path.X_BT) region.extend(X.translation());
  region.min().array() -= options.region_margin_m;
  region.max().array() += options.region_margin_m;
  region.min().z() = std::max(region.min().z(), options.z_min_m);

  // A world holding nothing: each draw is checked against the start configuration in a world of its own.
  CollisionWorldOptions world_options;
  world_options.self_collision.enabled = false;
  std::vector<Obstacle> out;
  for (int k = 0; k < count; ++k) {
    for (int draw = 0; draw < options.max_draws; ++draw) {
      Obstacle o;
      o.name = "random_" + std::to_string(k);
      const Eigen::Vector3d centre(Uniform(rng, region.min().x(), region.max().x()),
                                   Uniform(rng, region.min().y(), region.max().y()),
                                   Uniform(rng, region.min().z(), region.max().z()));
      const bool box = std::uniform_int_distribution<int>(0, 1)(rng) == 0;
      o.X_BO = Eigen::Translation3d(centre) * Eigen::AngleAxisd(Uniform(rng, -M_PI, M_PI), Eigen::Vector3d::UnitZ());
      if (box) {
        o.shape = ObstacleShape::kBox;
        for (int i = 0; i < 3; ++i) o.size_m[i] = Uniform(rng, options.box_edge_min_m, options.box_edge_max_m);
      } else {
        o.shape = ObstacleShape::kCylinder;
        o.radius_m = Uniform(rng, options.cylinder_radius_min_m, options.cylinder_radius_max_m);
        o.length_m = Uniform(rng, options.cylinder_length_min_m, options.cylinder_length_max_m);
      }
      bool clear = true;
      for (std::size_t i = 0; clear && i < path.X_BT.size(); ++i) {
        const Eigen::Vector3d a = path.X_BT[i].translation();
        const Eigen::Vector3d b = path.X_BT[std::min(i + 1, path.X_BT.size() - 1)].translation();
        clear = DistanceToCapsule(o, a, b, options.keep_out_m) > 0.0;
      }
      if (!clear) continue;
      const CollisionWorld world(model, geometry, {o}, world_options);
      auto ws = world.MakeWorkspace();
      ClearanceResult c;
      world.Evaluate(q_start, *ws, &c);
      if (!(c.min_clearance_m > options.keep_out_m)) continue;
      out.push_back(o);
      break;
    }
  }
  return out;
}

}  // namespace srsplan::planner
