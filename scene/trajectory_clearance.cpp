#include "scene/trajectory_clearance.h"

#include <algorithm>

namespace srsplan {
namespace {

// The colliding link and what it hits, from a clearance query that reports a collision.
void Describe(const CollisionWorld& world, const ClearanceResult& r, CollisionEvent* e) {
  const RobotGeometry& g = world.geometry();
  if (r.obstacle_collision) {
    e->self = false;
    e->link = g.link(r.closest_link).name;
    e->obstacle = world.obstacles()[static_cast<std::size_t>(r.closest_obstacle)].name;
  } else {
    e->self = true;
    e->link = g.link(r.self.link_a).name;
    e->obstacle = g.link(r.self.link_b).name;
  }
}

}  // namespace

TrajectoryClearance CheckTrajectory(const CollisionWorld& world, const std::vector<Eigen::VectorXd>& path,
                                    const TrajectoryCheckOptions& options, CollisionWorld::Workspace& workspace) {
  TrajectoryClearance t;
  const int n = world.model().num_joints();
  const int links = world.geometry().num_links();
  t.points.resize(path.size());
  ClearanceResult r;
  MotionCheckResult motion;
  MotionCheckOptions motion_options = options.motion;
  motion_options.include_end = false;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Eigen::VectorXd& q = path[i];
    if (q.size() != n || !q.allFinite()) {
      t.status = TrajectoryStatus::kInvalidInput;
      t.points.resize(i);
      return t;
    }
    PointClearance& p = t.points[i];
    if (options.check_motion && i > 0) {
      CheckMotion(world, path[i - 1], q, motion_options, workspace, &motion);
      t.motion_checks += motion.checks;
      t.min_clearance_between_m = std::min(t.min_clearance_between_m, motion.min_clearance_m);
      if (motion.status == MotionStatus::kCollision) {
        p.motion_collision = true;
        if (!t.first_collision) {
          CollisionEvent e;
          e.point = static_cast<int>(i);
          e.between = true;
          e.s = motion.s;
          Describe(world, motion.at, &e);
          t.first_collision = e;
        }
      }
    }
    world.Evaluate(q, workspace, &r);
    p.min_clearance_m = r.min_clearance_m;
    p.elbow_clearance_m = r.elbow_clearance_m;
    p.closest_link = r.closest_link;
    p.closest_obstacle = r.closest_obstacle;
    p.collision = r.collision;
    p.self_collision = r.self_collision;
    p.link_distance_m.resize(static_cast<std::size_t>(links));
    for (int k = 0; k < links; ++k) p.link_distance_m[static_cast<std::size_t>(k)] = r.links[static_cast<std::size_t>(k)].distance_m;
    if (p.collision && !t.first_collision) {
      CollisionEvent e;
      e.point = static_cast<int>(i);
      Describe(world, r, &e);
      t.first_collision = e;
    }
    if (p.collision || p.motion_collision) ++t.collision_points;
    if (p.min_clearance_m < t.min_clearance_m || t.min_clearance_point < 0) {
      t.min_clearance_m = p.min_clearance_m;
      t.min_clearance_point = static_cast<int>(i);
    }
    t.min_elbow_clearance_m = std::min(t.min_elbow_clearance_m, p.elbow_clearance_m);
  }
  if (options.mesh_at_closest && t.min_clearance_point >= 0) {
    world.Evaluate(path[static_cast<std::size_t>(t.min_clearance_point)], CollisionModel::kMesh, workspace, &r);
    t.mesh_min_clearance_m = r.min_clearance_m;
    t.mesh_closest_link = r.closest_link;
    t.mesh_closest_obstacle = r.closest_obstacle;
  }
  return t;
}

}  // namespace srsplan
