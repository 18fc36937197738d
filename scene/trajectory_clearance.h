#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scene/collision_world.h"
#include "scene/motion_check.h"

namespace srsplan {

/** Options of CheckTrajectory. */
struct TrajectoryCheckOptions {
  /** Check the motion between consecutive points (MotionCheckOptions::include_end is ignored: the
   *  points themselves are always checked). */
  bool check_motion{true};
  MotionCheckOptions motion;
  /** Evaluate the mesh model at the point of minimum clearance (mesh_min_clearance_m). */
  bool mesh_at_closest{true};
};

/** One path point's figures (the row of clearance_<label>.csv). */
struct PointClearance {
  double min_clearance_m{std::numeric_limits<double>::infinity()};
  double elbow_clearance_m{std::numeric_limits<double>::infinity()};
  /** Index into RobotGeometry::links() / CollisionWorld::obstacles(), -1 without obstacles. */
  int closest_link{-1};
  int closest_obstacle{-1};
  /** The point itself collides (an obstacle or a self pair). */
  bool collision{false};
  bool self_collision{false};
  /** The motion from the previous point collides somewhere between the two. */
  bool motion_collision{false};
  /** Signed distance of every link to its nearest obstacle, in RobotGeometry::links() order. */
  std::vector<double> link_distance_m;
};

/** The first collision along a path. */
struct CollisionEvent {
  /** Index of the path point; for a collision between points, the point the motion leads to. */
  int point{-1};
  /** True when found between point - 1 and point by the motion check, at s in (0, 1). */
  bool between{false};
  double s{1.0};
  /** The colliding link and what it hits: an obstacle's name, or for a self collision the other
   *  link's name (self = true). */
  std::string link;
  std::string obstacle;
  bool self{false};
};

enum class TrajectoryStatus {
  kOk,
  kInvalidInput,  ///< a point with the wrong joint count or a non-finite joint (at `points.size()`)
};

/** Per trajectory: the figures of results_formats.md. */
struct TrajectoryClearance {
  TrajectoryStatus status{TrajectoryStatus::kOk};
  std::vector<PointClearance> points;
  /** Minimum over the path points, and the point where it occurs (-1 for an empty path). */
  double min_clearance_m{std::numeric_limits<double>::infinity()};
  int min_clearance_point{-1};
  double min_elbow_clearance_m{std::numeric_limits<double>::infinity()};
  /** Points that collide themselves or are reached by a colliding motion. */
  int collision_points{0};
  std::optional<CollisionEvent> first_collision;
  /** The mesh model's minimum clearance at min_clearance_point (NaN when not evaluated), with its
   *  link and obstacle. */
  double mesh_min_clearance_m{std::numeric_limits<double>::quiet_NaN()};
  int mesh_closest_link{-1};
  int mesh_closest_obstacle{-1};
  /** Minimum obstacle clearance over the configurations the motion check evaluated between points. */
  double min_clearance_between_m{std::numeric_limits<double>::infinity()};
  /** Configurations evaluated between points. */
  int motion_checks{0};
};

/** Checks every point of `path` (URDF joints, rad) in `world` with its model, and the motion between
 *  consecutive points. */
TrajectoryClearance CheckTrajectory(const CollisionWorld& world, const std::vector<Eigen::VectorXd>& path,
                                    const TrajectoryCheckOptions& options, CollisionWorld::Workspace& workspace);

}  // namespace srsplan
