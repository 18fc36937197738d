// Unit tests of scene/motion_check and scene/trajectory_clearance: a swing of the horizontal iiwa arm
// through a pillar that neither end point touches; first contact against a hand-computed angle.
#include "scene/motion_check.h"

#include <cmath>

#include <gtest/gtest.h>

#include "scene/trajectory_clearance.h"
#include "tests/test_support.h"

namespace srsplan {
namespace {

using srsplan::testing::Iiwa;

// Joint 2 at +90 deg lays the straight arm along +x of the turning joint 1 at height 0.36 m. A thin
// pillar (0.04 x 0.04 x 0.6 m) stands at x = 0.7 on the x axis.
Eigen::VectorXd Swing(double q1) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[0] = q1;
  q[1] = M_PI / 2;
  return q;
}

Obstacle Pillar() {
  Obstacle o;
  o.name = "pillar";
  o.shape = ObstacleShape::kBox;
  o.size_m = Eigen::Vector3d(0.04, 0.04, 0.6);
  o.X_BO.translation() = Eigen::Vector3d(0.7, 0.0, 0.36);
  return o;
}

class MotionCheck : public ::testing::Test {
 protected:
  MotionCheck() : geometry_(RobotGeometry::FromModel(Iiwa())), world_(Iiwa(), geometry_, {Pillar()}, Options()) {}
  static CollisionWorldOptions Options() {
    CollisionWorldOptions o;
    o.self_collision.samples = 500;
    return o;
  }
  RobotGeometry geometry_;
  CollisionWorld world_;
  std::unique_ptr<CollisionWorld::Workspace> ws_{world_.MakeWorkspace()};
};

// By hand: at azimuth phi the arm's axis passes the pillar's centre at 0.7 sin(phi) sideways; the
// links there (4 and 5, capsule radii 0.0655 and 0.0603 m) touch the pillar's 0.02 m half width when
// 0.7 sin(phi) is about 0.02 + r, i.e. phi between 0.114 and 0.126 rad (the pillar's corner and its
// depth along x move it by a few mrad).
TEST_F(MotionCheck, ACollisionBetweenTwoCollisionFreeEndPointsIsCaught) {
  const Eigen::VectorXd a = Swing(-0.5), b = Swing(0.5);
  ClearanceResult end;
  world_.Evaluate(a, *ws_, &end);
  EXPECT_FALSE(end.collision);
  world_.Evaluate(b, *ws_, &end);
  EXPECT_FALSE(end.collision) << "both end points are free: checking them alone misses the pillar";
  for (MotionCheckMode mode : {MotionCheckMode::kResolution, MotionCheckMode::kConservative}) {
    SCOPED_TRACE(static_cast<int>(mode));
    MotionCheckOptions options;
    options.mode = mode;
    MotionCheckResult r;
    CheckMotion(world_, a, b, options, *ws_, &r);
    ASSERT_EQ(r.status, MotionStatus::kCollision);
    EXPECT_EQ(to_string(r.status), "collision");
    EXPECT_EQ(world_.obstacles()[static_cast<std::size_t>(r.at.closest_obstacle)].name, "pillar");
    const std::string link = geometry_.link(r.at.closest_link).name;
    EXPECT_TRUE(link == "iiwa_link_4" || link == "iiwa_link_5") << link;
    // First contact on the way from -0.5: within one 0.01 rad step after the hand-computed angle.
    EXPECT_GT(r.q[0], -0.126 - 1e-9);
    EXPECT_LT(r.q[0], -0.114 + 0.01);
    EXPECT_NEAR(r.q[0], -0.5 + r.s, 1e-12);
  }
}

TEST_F(MotionCheck, ConservativeAdvancementCatchesWhatACoarseResolutionSkips) {
  // From -0.75 to 0.45 at 0.3 rad steps the samples are -0.45, -0.15, 0.15, 0.45: all outside the
  // contact band |q1| < 0.126, so the coarse resolution skips the pillar.
  MotionCheckOptions coarse;
  coarse.max_step_rad = 0.3;
  MotionCheckResult r;
  CheckMotion(world_, Swing(-0.75), Swing(0.45), coarse, *ws_, &r);
  EXPECT_EQ(r.status, MotionStatus::kFree) << "the coarse resolution skips the pillar";
  EXPECT_EQ(r.checks, 4);
  // Conservative advancement: its steps follow the clearance.
  MotionCheckOptions certified;
  certified.mode = MotionCheckMode::kConservative;
  CheckMotion(world_, Swing(-0.75), Swing(0.45), certified, *ws_, &r);
  EXPECT_EQ(r.status, MotionStatus::kCollision);
  EXPECT_GT(r.q[0], -0.126 - 1e-9);
  EXPECT_LT(r.q[0], 0.126);
  // And far from the pillar it needs far fewer checks than the 0.01 rad resolution.
  MotionCheckOptions fine;
  MotionCheckResult rf, rc;
  CheckMotion(world_, Swing(-2.0), Swing(-1.0), fine, *ws_, &rf);
  fine.mode = MotionCheckMode::kConservative;
  CheckMotion(world_, Swing(-2.0), Swing(-1.0), fine, *ws_, &rc);
  EXPECT_EQ(rf.status, MotionStatus::kFree);
  EXPECT_EQ(rc.status, MotionStatus::kFree);
  EXPECT_EQ(rf.checks, 100);
  EXPECT_LT(rc.checks, 50);
}

// scene.margin_m along a motion. A one-joint probe turns a 0.2 m cube centred 0.5 m out on x about z;
// a ball of radius 0.05 sits at (0.8, 0, 0). By hand: the cube's section at the ball's height reaches
// sqrt(0.6^2 + 0.1^2) from the axis with its corners, so over a swing from -0.6 to 0.6 rad the closest
// approach is 0.8 - sqrt(0.37) - 0.05, when a corner points at the ball (q = -atan(1/6) first). With a
// margin 1 mm above it the motion collides near that angle, 1 mm below it is free, in both modes.
TEST(MotionCheckMargin, AMarginJustAboveTheClosestApproachCollidesAndJustBelowIsFree) {
  const RobotModel probe = RobotModel::FromUrdfString(R"(<robot name="probe">
  <link name="base"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <link name="arm"><collision><origin xyz="0.5 0 0"/><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
</robot>)", "probe.urdf", "/tmp");
  const RobotGeometry geometry = RobotGeometry::FromModel(probe);
  Obstacle ball;
  ball.name = "ball";
  ball.shape = ObstacleShape::kSphere;
  ball.radius_m = 0.05;
  ball.X_BO.translation() = Eigen::Vector3d(0.8, 0.0, 0.0);
  const double closest = 0.8 - std::sqrt(0.37) - 0.05;
  const double corner_q = -std::atan(1.0 / 6.0);
  const Eigen::VectorXd a = Eigen::VectorXd::Constant(1, -0.6), b = Eigen::VectorXd::Constant(1, 0.6);
  for (const double delta : {-1e-3, 1e-3}) {
    CollisionWorldOptions options;
    options.model = CollisionModel::kConvex;
    options.clearance_margin_m = closest + delta;
    const CollisionWorld world(probe, geometry, {ball}, options);
    auto ws = world.MakeWorkspace();
    ClearanceResult end;
    world.Evaluate(a, *ws, &end);
    ASSERT_FALSE(end.collision) << "the swing starts clear of the margin";
    for (MotionCheckMode mode : {MotionCheckMode::kResolution, MotionCheckMode::kConservative}) {
      SCOPED_TRACE(std::string(mode == MotionCheckMode::kResolution ? "resolution" : "conservative") +
                   (delta > 0 ? ", margin 1 mm above" : ", margin 1 mm below"));
      MotionCheckOptions motion;
      motion.mode = mode;
      MotionCheckResult r;
      CheckMotion(world, a, b, motion, *ws, &r);
      if (delta < 0) {
        EXPECT_EQ(r.status, MotionStatus::kFree);
        if (mode == MotionCheckMode::kResolution) {
          // Checked every 0.01 rad: the gap grows by at most 1.3 (0.005)^2 m off the corner's angle.
          EXPECT_NEAR(r.min_clearance_m, closest, 5e-5);
        }
        EXPECT_GE(r.min_clearance_m, closest - 1e-9);
        continue;
      }
      ASSERT_EQ(r.status, MotionStatus::kCollision);
      // Within the margin only around the corner's angle (the gap there grows by 1.27 dq^2: 1 mm at
      // 0.028 rad), and the first check inside it is at most one 0.01 rad step late.
      EXPECT_GT(r.q[0], corner_q - 0.029);
      EXPECT_LT(r.q[0], corner_q + 0.01);
      EXPECT_LE(r.at.min_clearance_m, closest + delta);
      EXPECT_GE(r.at.min_clearance_m, closest - 1e-9);
      EXPECT_FALSE(r.at.obstacle_collision && r.at.penetration_depth_m > 0.0) << "inside the margin, not touching";
    }
  }
}

TEST_F(MotionCheck, BadInputIsReported) {
  MotionCheckResult r;
  CheckMotion(world_, Eigen::VectorXd::Zero(6), Swing(0.5), {}, *ws_, &r);
  EXPECT_EQ(r.status, MotionStatus::kInvalidInput);
  MotionCheckOptions zero;
  zero.max_step_rad = 0.0;
  CheckMotion(world_, Swing(-0.5), Swing(0.5), zero, *ws_, &r);
  EXPECT_EQ(r.status, MotionStatus::kInvalidInput);
}

TEST_F(MotionCheck, TrajectoryFiguresCountPointsAndMotionsAndNameTheFirstCollision) {
  std::vector<Eigen::VectorXd> path;
  for (double q1 : {-0.5, -0.25, 0.0, 0.25, 0.5}) path.push_back(Swing(q1));
  const TrajectoryClearance t = CheckTrajectory(world_, path, {}, *ws_);
  ASSERT_EQ(t.status, TrajectoryStatus::kOk);
  ASSERT_EQ(t.points.size(), 5u);
  // Point 2 (azimuth 0) collides; the motions 1 -> 2 (contact at about -0.12 rad) and 2 -> 3 (starting
  // in contact) too: points 2 and 3.
  EXPECT_FALSE(t.points[1].collision);
  EXPECT_TRUE(t.points[2].collision);
  EXPECT_FALSE(t.points[3].collision);
  EXPECT_TRUE(t.points[2].motion_collision);
  EXPECT_TRUE(t.points[3].motion_collision);
  EXPECT_FALSE(t.points[1].motion_collision);
  EXPECT_EQ(t.collision_points, 2);
  ASSERT_TRUE(t.first_collision.has_value());
  EXPECT_EQ(t.first_collision->point, 2);
  EXPECT_TRUE(t.first_collision->between);
  EXPECT_GT(t.first_collision->s, 0.5);  // from -0.25 to 0: contact at about -0.12
  EXPECT_LT(t.first_collision->s, 0.6);
  EXPECT_EQ(t.first_collision->obstacle, "pillar");
  EXPECT_FALSE(t.first_collision->self);
  EXPECT_EQ(t.min_clearance_point, 2);
  EXPECT_DOUBLE_EQ(t.min_clearance_m, t.points[2].min_clearance_m);
  EXPECT_LT(t.min_clearance_m, 0.0);
  for (const PointClearance& p : t.points) {
    ASSERT_EQ(p.link_distance_m.size(), 8u);
    EXPECT_DOUBLE_EQ(p.elbow_clearance_m, std::min(p.link_distance_m[3], p.link_distance_m[4]));
    EXPECT_DOUBLE_EQ(p.min_clearance_m, *std::min_element(p.link_distance_m.begin(), p.link_distance_m.end()));
  }
  // The mesh is inside the capsules: at the closest point it penetrates less deeply.
  ASSERT_FALSE(std::isnan(t.mesh_min_clearance_m));
  EXPECT_GE(t.mesh_min_clearance_m, t.min_clearance_m - 1e-9);
  EXPECT_GT(t.motion_checks, 0);

  TrajectoryCheckOptions points_only;
  points_only.check_motion = false;
  const TrajectoryClearance p = CheckTrajectory(world_, path, points_only, *ws_);
  EXPECT_EQ(p.collision_points, 1);
  ASSERT_TRUE(p.first_collision.has_value());
  EXPECT_EQ(p.first_collision->point, 2);
  EXPECT_FALSE(p.first_collision->between);
  EXPECT_EQ(p.motion_checks, 0);
}

TEST_F(MotionCheck, ATrajectoryWithABadPointStopsThere) {
  std::vector<Eigen::VectorXd> path{Swing(-0.5), Eigen::VectorXd::Zero(3)};
  const TrajectoryClearance t = CheckTrajectory(world_, path, {}, *ws_);
  EXPECT_EQ(t.status, TrajectoryStatus::kInvalidInput);
  EXPECT_EQ(t.points.size(), 1u);
  const TrajectoryClearance empty = CheckTrajectory(world_, {}, {}, *ws_);
  EXPECT_EQ(empty.min_clearance_point, -1);
  EXPECT_FALSE(empty.first_collision.has_value());
}

}  // namespace
}  // namespace srsplan
