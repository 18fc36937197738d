// An independent clearance oracle for the tests: distances from points and segments to the obstacle
// primitives and between segments, by closed forms and a ternary search written here (no code of
// scene/ is called), and the clearance of a robot's link capsules posed by ik's JointFrames (itself
// checked against the DH model in kinematics_test). Not part of any library.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ik/robot_model.h"
#include "scene/collision_world.h"
#include "scene/obstacle.h"
#include "scene/robot_geometry.h"

namespace srsplan::testing {

/** Distance from p to the segment [a, b] (closed form). */
double PointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/** Distance between the segments [a0, a1] and [b0, b1]: the minimum over the first segment's parameter
 *  of PointSegmentDistance, a convex function of it, found by a ternary search to about 1e-12 m. */
double SegmentSegmentDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& b0,
                              const Eigen::Vector3d& b1);

/** Distance from p (base frame) to the solid obstacle, 0 inside: boxes, spheres, cylinders, capsules and
 *  planes (the half-space below the obstacle frame's x-y plane) by closed forms. A mesh obstacle fails
 *  the calling test (the oracle has no closed form for it) and gives NaN. */
double PointObstacleDistance(const Obstacle& obstacle, const Eigen::Vector3d& p_B);

/** Minimum over the segment [a, b] of PointObstacleDistance: the distance to a convex set is convex
 *  along the segment, so a ternary search finds it (to about 1e-12 m). 0 when the segment enters. */
double SegmentObstacleDistance(const Obstacle& obstacle, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/** The nearest link-obstacle pair of a configuration by the oracle. */
struct OracleClearance {
  /** Segment distance minus the capsule's radius (m): exact when positive; <= 0 only says that the
   *  capsule touches or enters the obstacle (not how deep). +inf without a pair to check. */
  double min_clearance_m;
  std::string link;
  std::string obstacle;
};

/** Every link's capsule (RobotGeometry's fit, in its body frame) posed at q by JointFrames, against every
 *  obstacle but the ignored pairs, by SegmentObstacleDistance. */
OracleClearance CapsuleClearance(const RobotModel& model, const RobotGeometry& geometry,
                                 const std::vector<Obstacle>& obstacles, const std::vector<LinkObstaclePair>& ignored,
                                 const Eigen::VectorXd& q);

/** The checked self pairs of `matrix` at q: the smallest capsule-capsule distance (segment distance
 *  minus both radii), by SegmentSegmentDistance; +inf without a checked pair. */
double CapsuleSelfDistance(const RobotModel& model, const RobotGeometry& geometry, const SelfCollisionMatrix& matrix,
                           const Eigen::VectorXd& q);

/** The oracle along a joint path (URDF joints, rad). */
struct PathClearance {
  /** CapsuleClearance's minimum and where it is ("state 12", "motion 11 -> 12 at 3/7"), link, obstacle. */
  double min_clearance_m;
  std::string where;
  std::string link;
  std::string obstacle;
  /** CapsuleSelfDistance's minimum (+inf without a self matrix) and where it is. */
  double min_self_distance_m;
  std::string self_where;
  /** Configurations checked. */
  int configurations;
};

/** Every state of `path` and, between neighbours, the straight joint motion at steps of at most
 *  max_step_rad on every joint, by CapsuleClearance and (when `self` is given) CapsuleSelfDistance. */
PathClearance CapsuleClearanceAlongPath(const RobotModel& model, const RobotGeometry& geometry,
                                        const std::vector<Obstacle>& obstacles,
                                        const std::vector<LinkObstaclePair>& ignored, const SelfCollisionMatrix* self,
                                        const std::vector<Eigen::VectorXd>& path, double max_step_rad);

}  // namespace srsplan::testing
