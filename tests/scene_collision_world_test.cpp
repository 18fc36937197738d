// Unit tests of scene/collision_world: distances and witness points of the three link models against
// hand computations (box, sphere and plane obstacles), penetration depths, the broadphase minimum
// against brute force, collisions of a hand-built iiwa configuration, self-collision pairs, errors.
#include "scene/collision_world.h"

#include <cmath>
#include <random>
#include <string>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ik/kinematics.h"
#include "scene/primitive_distance.h"
#include "tests/clearance_oracle.h"
#include "tests/test_support.h"

namespace srsplan {
namespace {

using ::testing::HasSubstr;
using srsplan::testing::Iiwa;
using srsplan::testing::RandomJoints;
using srsplan::testing::Reproducer;

constexpr CollisionModel kModels[] = {CollisionModel::kCapsules, CollisionModel::kConvex, CollisionModel::kMesh};

// A one-joint probe: joint 1 turns about z at the base origin and carries `geometry_xml` at `origin`.
RobotModel Probe(const std::string& geometry_xml, const std::string& origin = "0.5 0 0") {
  const std::string xml = R"(<robot name="probe">
  <link name="base"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <link name="arm"><collision><origin xyz=")" + origin + R"("/><geometry>)" + geometry_xml +
                          R"(</geometry></collision></link>
</robot>)";
  return RobotModel::FromUrdfString(xml, "probe.urdf", "/tmp");
}

Obstacle WorldBox(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& p,
             const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Obstacle o;
  o.name = name;
  o.shape = ObstacleShape::kBox;
  o.size_m = size;
  o.X_BO.translation() = p;
  o.X_BO.linear() = R;
  return o;
}

Obstacle Sphere(const std::string& name, double r, const Eigen::Vector3d& p) {
  Obstacle o;
  o.name = name;
  o.shape = ObstacleShape::kSphere;
  o.radius_m = r;
  o.X_BO.translation() = p;
  return o;
}

Obstacle Plane(const std::string& name, const Eigen::Isometry3d& X) {
  Obstacle o;
  o.name = name;
  o.shape = ObstacleShape::kPlane;
  o.X_BO = X;
  return o;
}

CollisionWorldOptions WorldOptions(CollisionModel model) {
  CollisionWorldOptions o;
  o.model = model;
  o.self_collision.samples = 200;
  return o;
}

ClearanceResult Query(const CollisionWorld& world, const Eigen::VectorXd& q, CollisionModel model) {
  auto ws = world.MakeWorkspace();
  ClearanceResult r;
  world.Evaluate(q, model, *ws, &r);
  EXPECT_EQ(r.status, ClearanceStatus::kOk);
  return r;
}

double WorldBoxSd(const Obstacle& box, const Eigen::Vector3d& p) {
  return PointBoxSignedDistance(box.X_BO.inverse() * p, 0.5 * box.size_m);
}

// The probe's box link: 0.2 m cube centred at (0.5, 0, 0) at q = 0; its tessellation is exact, so the
// convex and mesh models are the box itself.
TEST(CollisionWorld, BoxLinkToBoxObstacleFaceAndEdgeByHand) {
  const RobotModel probe = Probe(R"(<box size="0.2 0.2 0.2"/>)");
  const RobotGeometry geometry = RobotGeometry::FromModel(probe);
  const Obstacle link_box = WorldBox("link", {0.2, 0.2, 0.2}, {0.5, 0, 0});
  // Face to face: obstacle 0.2 x 0.4 x 0.6 centred at x = 1.0: gap 1.0 - 0.1 - 0.6 = 0.3.
  // Edge to face: a cube turned 45 deg about z with its vertical edge towards the link:
  // gap 1.2 - 0.1 sqrt(2) - 0.6.
  const Obstacle face = WorldBox("face", {0.2, 0.4, 0.6}, {1.0, 0.0, 0.0});
  const Obstacle edge = WorldBox("edge", {0.2, 0.2, 0.2}, {1.2, 0.0, 0.05},
                            Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  struct Case {
    Obstacle obstacle;
    double expected;
  };
  for (const Case& c : {Case{face, 0.3}, Case{edge, 0.6 - 0.1 * std::sqrt(2.0)}}) {
    for (CollisionModel model : {CollisionModel::kConvex, CollisionModel::kMesh}) {
      SCOPED_TRACE(c.obstacle.name + " " + to_string(model));
      const CollisionWorld world(probe, geometry, {c.obstacle}, WorldOptions(model));
      const ClearanceResult r = Query(world, Eigen::VectorXd::Zero(1), model);
      ASSERT_EQ(r.links.size(), 1u);
      EXPECT_NEAR(r.min_clearance_m, c.expected, 1e-9);
      EXPECT_NEAR(r.links[0].distance_m, c.expected, 1e-9);
      EXPECT_EQ(r.closest_obstacle, 0);
      EXPECT_NEAR(WorldBoxSd(link_box, r.links[0].p_link_B), 0.0, 1e-9);
      EXPECT_NEAR(WorldBoxSd(c.obstacle, r.links[0].p_obstacle_B), 0.0, 1e-9);
      EXPECT_NEAR((r.links[0].p_link_B - r.links[0].p_obstacle_B).norm(), c.expected, 1e-9);
      EXPECT_FALSE(r.collision);
    }
  }
}

TEST(CollisionWorld, SphereObstacleToBoxLinkCornerByHand) {
  const RobotModel probe = Probe(R"(<box size="0.2 0.2 0.2"/>)");
  const RobotGeometry geometry = RobotGeometry::FromModel(probe);
  const Obstacle link_box = WorldBox("link", {0.2, 0.2, 0.2}, {0.5, 0, 0});
  // Nearest box point is the corner (0.6, 0.1, 0.1): distance |(0.2, 0.2, 0.15)| - 0.05.
  const Eigen::Vector3d c(0.8, 0.3, 0.25);
  const double expected = std::sqrt(0.04 + 0.04 + 0.0225) - 0.05;
  for (CollisionModel model : {CollisionModel::kConvex, CollisionModel::kMesh}) {
    SCOPED_TRACE(to_string(model));
    const CollisionWorld world(probe, geometry, {Sphere("ball", 0.05, c)}, WorldOptions(model));
    const ClearanceResult r = Query(world, Eigen::VectorXd::Zero(1), model);
    EXPECT_NEAR(r.links[0].distance_m, expected, 1e-9);
    EXPECT_NEAR((r.links[0].p_link_B - Eigen::Vector3d(0.6, 0.1, 0.1)).norm(), 0.0, 1e-9);
    EXPECT_NEAR((r.links[0].p_obstacle_B - c).norm(), 0.05, 1e-9);
  }
}

TEST(CollisionWorld, CapsuleLinkToPlaneByHandAndTheTurnOfTheJoint) {
  // A cylinder link of radius 0.05 and length 0.4 along x (rpy about y), at (0.5, 0, 0.3).
  const RobotModel probe = Probe(R"(<cylinder radius="0.05" length="0.4"/>)", "0.5 0 0.3\" rpy=\"0 1.5707963267948966 0");
  const RobotGeometry geometry = RobotGeometry::FromModel(probe);
  const Capsule& cap = geometry.link(0).capsule;
  // Plane through (0, 0, 0.1) tilted by 0.2 rad about the base's y axis.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, 0, 0.1);
  X.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d n = X.linear().col(2);
  const CollisionWorld world(probe, geometry, {Plane("table", X)}, WorldOptions(CollisionModel::kCapsules));
  for (double q1 : {0.0, 0.7, -2.0}) {
    SCOPED_TRACE(q1);
    const Eigen::Matrix3d Rz = Eigen::AngleAxisd(q1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const double h = std::min(n.dot(Rz * cap.a_m - X.translation()), n.dot(Rz * cap.b_m - X.translation()));
    const ClearanceResult r = Query(world, Eigen::VectorXd::Constant(1, q1), CollisionModel::kCapsules);
    EXPECT_NEAR(r.links[0].distance_m, h - cap.radius_m, 1e-12);
    EXPECT_NEAR(n.dot(r.links[0].p_obstacle_B - X.translation()), 0.0, 1e-12);
    EXPECT_NEAR(srsplan::testing::PointSegmentDistance(r.links[0].p_link_B, Rz * cap.a_m, Rz * cap.b_m), cap.radius_m, 1e-12);
  }
}

TEST(CollisionWorld, PenetrationDepthsByHandInEveryModel) {
  const RobotModel probe = Probe(R"(<box size="0.2 0.2 0.2"/>)");
  const RobotGeometry geometry = RobotGeometry::FromModel(probe);
  const Obstacle link_box = WorldBox("link", {0.2, 0.2, 0.2}, {0.5, 0, 0});
  // Obstacle cube overlapping the link's +x face by 0.03 (offset in y and z so the overlap is a face).
  const Obstacle sunk = WorldBox("sunk", {0.2, 0.2, 0.2}, {0.67, 0.02, -0.01});
  for (CollisionModel model : {CollisionModel::kConvex, CollisionModel::kMesh}) {
    SCOPED_TRACE(to_string(model));
    const CollisionWorld world(probe, geometry, {sunk}, WorldOptions(model));
    const ClearanceResult r = Query(world, Eigen::VectorXd::Zero(1), model);
    EXPECT_NEAR(r.links[0].distance_m, -0.03, 1e-6);
    EXPECT_TRUE(r.obstacle_collision);
    EXPECT_TRUE(r.collision);
    EXPECT_NEAR(r.penetration_depth_m, 0.03, 1e-6);
    // The separating translation of the link is -0.03 along x.
    EXPECT_NEAR((r.links[0].p_obstacle_B - r.links[0].p_link_B - Eigen::Vector3d(-0.03, 0, 0)).norm(), 0.0, 1e-6);
    EXPECT_NEAR(WorldBoxSd(sunk, r.links[0].p_obstacle_B), 0.0, 1e-6);
  }
  // A sphere whose centre is 0.02 beyond the link's +x face with radius 0.05: depth 0.03.
  const Obstacle ball = Sphere("ball", 0.05, {0.62, 0.0, 0.03});
  for (CollisionModel model : {CollisionModel::kConvex, CollisionModel::kMesh}) {
    SCOPED_TRACE("ball " + to_string(model));
    const CollisionWorld world(probe, geometry, {ball}, WorldOptions(model));
    const ClearanceResult r = Query(world, Eigen::VectorXd::Zero(1), model);
    EXPECT_NEAR(r.links[0].distance_m, -0.03, 1e-6);
    EXPECT_NEAR(WorldBoxSd(link_box, r.links[0].p_link_B), 0.0, 1e-6);
  }
}

// scene.margin_m: a link within the margin of an obstacle is in collision. The distances are the hand
// computations above (the box link 0.3 from the face box; for the capsule model the link's capsule,
// posed at q = 0 in the base frame, to a sphere by the point-segment closed form); margins 1e-6 above
// and below each. The distance itself does not depend on the margin.
TEST(CollisionWorld, TheMarginMakesACollisionJustAboveTheHandDistanceAndNotJustBelow) {
  const RobotModel probe = Probe(R"(<box size="0.2 0.2 0.2"/>)");
  const RobotGeometry geometry = RobotGeometry::FromModel(probe);
  const Obstacle face = WorldBox("face", {0.2, 0.4, 0.6}, {1.0, 0.0, 0.0});
  const Obstacle ball = Sphere("ball", 0.05, {0.5, 0.0, 0.45});
  const Capsule& cap = geometry.link(0).capsule;
  const double ball_gap = srsplan::testing::PointSegmentDistance(ball.X_BO.translation(), cap.a_m, cap.b_m) -
                          cap.radius_m - ball.radius_m;
  ASSERT_GT(ball_gap, 0.01) << "the ball should be clear of the link's capsule";
  struct Case {
    CollisionModel model;
    Obstacle obstacle;
    double distance;
  };
  for (const Case& c : {Case{CollisionModel::kConvex, face, 0.3}, Case{CollisionModel::kMesh, face, 0.3},
                        Case{CollisionModel::kCapsules, ball, ball_gap}}) {
    for (const double delta : {-1e-6, 1e-6}) {
      SCOPED_TRACE(to_string(c.model) + " margin = distance " + (delta > 0 ? "+" : "-") + " 1e-6");
      CollisionWorldOptions options = WorldOptions(c.model);
      options.clearance_margin_m = c.distance + delta;
      const CollisionWorld world(probe, geometry, {c.obstacle}, options);
      const ClearanceResult r = Query(world, Eigen::VectorXd::Zero(1), c.model);
      EXPECT_NEAR(r.min_clearance_m, c.distance, 1e-9);
      EXPECT_EQ(r.obstacle_collision, delta > 0);
      EXPECT_EQ(r.collision, delta > 0);
      EXPECT_EQ(r.penetration_depth_m, 0.0) << "inside the margin is not a penetration";
    }
  }
}

// Three bodies: a 0.2 m cube on the base, a small cube far above on body 1 (turned by joint 1 about z)
// and a 0.2 m cube at (0.5, 0, 0) of body 2 (joint 2 turns it about the same axis by at most 1e-9 rad).
// Base and body 2 are not neighbours: a self pair; at the same height, their gap is horizontal. By hand, at q1 the outer cube is aligned with the direction u = (cos q1,
// sin q1), its near face at 0.4 along u, and the base cube reaches 0.1 (|cos q1| + |sin q1|) along u
// with its nearest corner, which lies within the face: gap(q1) = 0.4 - 0.1 (|cos q1| + |sin q1|),
// from 0.3 (q1 = 0) down to 0.4 - 0.1 sqrt(2) (q1 = pi/4).
RobotModel SelfProbe() {
  const std::string xml = R"(<robot name="self_probe">
  <link name="base"><collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="mid"/><origin xyz="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <link name="mid"><collision><origin xyz="0 0 0.6"/><geometry><box size="0.02 0.02 0.02"/></geometry></collision></link>
  <joint name="j2" type="revolute"><parent link="mid"/><child link="outer"/><origin xyz="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="0" upper="1e-9" effort="1" velocity="1"/></joint>
  <link name="outer"><collision><origin xyz="0.5 0 0"/><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
</robot>)";
  return RobotModel::FromUrdfString(xml, "self_probe.urdf", "/tmp");
}

double SelfProbeGap(double q1) { return 0.4 - 0.1 * (std::abs(std::cos(q1)) + std::abs(std::sin(q1))); }

TEST(CollisionWorld, SelfDistanceByHandAndTheMarginDecidesTheSelfCollision) {
  const RobotModel probe = SelfProbe();
  const RobotGeometry geometry = RobotGeometry::FromModel(probe);
  ASSERT_EQ(geometry.num_links(), 3);
  for (CollisionModel model : {CollisionModel::kConvex, CollisionModel::kMesh}) {
    // pi/4 and pi/2 exactly: the outer cube's faces parallel to the line between the nearest corners, where
    // libccd's GJK stopped on a degenerate simplex 18.7 mm and 60 mm too far with both points on the surfaces.
    for (const double q1 : {0.0, 0.3, 0.78, M_PI / 4, M_PI / 2, -3 * M_PI / 4, -2.0}) {
      CollisionWorldOptions options = WorldOptions(model);
      options.self_collision.samples = 0;  // every pair but neighbours checked
      const CollisionWorld plain(probe, geometry, {}, options);
      const Eigen::Vector2d q(q1, 0.0);
      const ClearanceResult r = Query(plain, q, model);
      SCOPED_TRACE(to_string(model) + " q1 = " + std::to_string(q1));
      ASSERT_TRUE(r.self_checked);
      EXPECT_EQ(r.self.link_a, 0);
      EXPECT_EQ(r.self.link_b, 2);
      EXPECT_NEAR(r.self.distance_m, SelfProbeGap(q1), 1e-9);
      EXPECT_FALSE(r.self_collision);
      for (const double delta : {-1e-6, 1e-6}) {
        options.clearance_margin_m = SelfProbeGap(q1) + delta;
        const CollisionWorld world(probe, geometry, {}, options);
        const ClearanceResult m = Query(world, q, model);
        EXPECT_NEAR(m.self.distance_m, SelfProbeGap(q1), 1e-9);
        EXPECT_EQ(m.self_collision, delta > 0) << "margin " << options.clearance_margin_m;
        EXPECT_EQ(m.collision, delta > 0) << "margin " << options.clearance_margin_m;
      }
    }
  }
}

// The sampling that decides which self pairs to check counts a sample as a collision within the margin:
// below the smallest gap no sample collides, above the largest every one does, in between the share of
// samples is the share of joint 1's range [-3, 3] where the hand gap is within the margin (a grid of
// 600,000 angles here; 1,000 samples: the binomial deviation is 0.016, 5 of them allowed).
TEST(CollisionWorld, SelfPairSamplingCountsTheMarginByHand) {
  const RobotModel probe = SelfProbe();
  const RobotGeometry geometry = RobotGeometry::FromModel(probe);
  const int samples = 1000;
  struct Case {
    double margin;
    PairCheck expected;
  };
  for (const Case& c : {Case{0.25, PairCheck::kNeverColliding}, Case{0.28, PairCheck::kChecked},
                        Case{0.31, PairCheck::kAlwaysColliding}}) {
    SCOPED_TRACE("margin " + std::to_string(c.margin));
    CollisionWorldOptions options = WorldOptions(CollisionModel::kConvex);
    options.self_collision.samples = samples;
    options.clearance_margin_m = c.margin;
    const CollisionWorld world(probe, geometry, {}, options);
    EXPECT_EQ(world.self_collision().at(0, 2), c.expected) << to_string(world.self_collision().at(0, 2));
    int within = 0;
    const int grid = 600000;
    for (int k = 0; k < grid; ++k) within += SelfProbeGap(-3.0 + 6.0 * (k + 0.5) / grid) <= c.margin ? 1 : 0;
    const double share = static_cast<double>(within) / grid;
    EXPECT_NEAR(static_cast<double>(world.self_collision().collisions(0, 2)) / samples, share,
                5 * std::sqrt(std::max(share * (1 - share), 1e-12) / samples) + 1e-12);
  }
}

// Random obstacles (boxes, spheres, capsules, cylinders, a plane) around the iiwa; several penetrate.
std::vector<Obstacle> RandomScene(std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Obstacle> scene;
  for (int i = 0; i < count; ++i) {
    Obstacle o;
    o.name = "o" + std::to_string(i);
    const double radius = 0.15 + 0.4 * std::abs(u(rng)), angle = M_PI * u(rng);
    o.X_BO.translation() = Eigen::Vector3d(radius * std::cos(angle), radius * std::sin(angle), 0.6 + 0.5 * u(rng));
    o.X_BO.linear() = Eigen::AngleAxisd(M_PI * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    switch (i % 4) {
      case 0: o.shape = ObstacleShape::kBox; o.size_m = Eigen::Vector3d(0.1 + 0.1 * std::abs(u(rng)), 0.1 + 0.1 * std::abs(u(rng)), 0.2); break;
      case 1: o.shape = ObstacleShape::kSphere; o.radius_m = 0.05 + 0.05 * std::abs(u(rng)); break;
      case 2: o.shape = ObstacleShape::kCapsule; o.radius_m = 0.04; o.length_m = 0.3; break;
      default: o.shape = ObstacleShape::kCylinder; o.radius_m = 0.05; o.length_m = 0.3; break;
    }
    scene.push_back(o);
  }
  Eigen::Isometry3d table = Eigen::Isometry3d::Identity();
  table.translation().z() = -0.05;
  scene.push_back(Plane("table", table));
  return scene;
}

TEST(CollisionWorld, BroadphasePerLinkMinimumEqualsBruteForceOverEveryObstacle) {
  const std::uint64_t seed = 23;
  std::mt19937_64 rng(seed);
  const RobotGeometry geometry = RobotGeometry::FromModel(Iiwa());
  const std::vector<Obstacle> scene = RandomScene(rng, 9);
  for (CollisionModel model : kModels) {
    CollisionWorldOptions options = WorldOptions(model);
    options.self_collision.enabled = false;
    const CollisionWorld world(Iiwa(), geometry, scene, options);
    // Brute force: one world per obstacle (no tree pruning), the minimum taken here.
    std::vector<std::unique_ptr<CollisionWorld>> singles;
    for (const Obstacle& o : scene) singles.push_back(std::make_unique<CollisionWorld>(Iiwa(), geometry, std::vector<Obstacle>{o}, options));
    auto ws = world.MakeWorkspace();
    std::vector<std::unique_ptr<CollisionWorld::Workspace>> single_ws;
    for (const auto& single : singles) single_ws.push_back(single->MakeWorkspace());
    const int samples = model == CollisionModel::kMesh ? 20 : 60;
    int penetrating = 0;
    for (int s = 0; s < samples; ++s) {
      const Eigen::VectorXd q = RandomJoints(Iiwa(), rng);
      SCOPED_TRACE(Reproducer(to_string(model), seed, s, q));
      ClearanceResult all;
      world.Evaluate(q, *ws, &all);
      std::vector<double> best(static_cast<std::size_t>(geometry.num_links()), std::numeric_limits<double>::infinity());
      for (std::size_t i = 0; i < singles.size(); ++i) {
        ClearanceResult one;
        singles[i]->Evaluate(q, *single_ws[i], &one);
        for (std::size_t k = 0; k < best.size(); ++k) best[k] = std::min(best[k], one.links[k].distance_m);
      }
      for (std::size_t k = 0; k < best.size(); ++k) {
        EXPECT_NEAR(all.links[k].distance_m, best[k], 1e-9) << "link " << k;
        if (best[k] < 0) ++penetrating;
      }
    }
    EXPECT_GT(penetrating, 0) << to_string(model) << ": the scene should make some links penetrate";
  }
}

// iiwa at q = 0 (straight up): link 4 spans z = 0.78 - 0.065 .. 0.9645 around the axis with radius
// 0.065; a 0.1 m cube centred at z = 0.88, 0.113 m off the axis, overlaps link 4's shell by 2 mm and
// no other link.
TEST(CollisionWorld, AHandBuiltConfigurationTouchingAnObstacleIsACollisionOfTheRightLink) {
  const RobotGeometry geometry = RobotGeometry::FromModel(Iiwa());
  const Obstacle block = WorldBox("block", {0.1, 0.1, 0.1}, {0.113, 0.0, 0.88});
  for (CollisionModel model : kModels) {
    SCOPED_TRACE(to_string(model));
    const CollisionWorld world(Iiwa(), geometry, {block}, WorldOptions(model));
    const ClearanceResult r = Query(world, Eigen::VectorXd::Zero(7), model);
    EXPECT_TRUE(r.collision);
    EXPECT_TRUE(r.obstacle_collision);
    EXPECT_EQ(geometry.link(r.closest_link).name, "iiwa_link_4");
    EXPECT_EQ(r.closest_obstacle, 0);
    EXPECT_EQ(geometry.link(r.elbow_link).name, "iiwa_link_4");
    EXPECT_DOUBLE_EQ(r.elbow_clearance_m, r.min_clearance_m);
    // Shell radius 0.065 (mesh, hull) or the capsule's: depth = radius - (0.113 - 0.05).
    const double radius = model == CollisionModel::kCapsules ? geometry.link(4).capsule.radius_m : 0.065;
    EXPECT_NEAR(r.penetration_depth_m, radius - 0.063, model == CollisionModel::kCapsules ? 1e-12 : 2e-4);
    for (int k : {3, 5}) EXPECT_GT(r.links[static_cast<std::size_t>(k)].distance_m, 0.0) << geometry.link(k).name;
    const ClearanceResult turned = Query(world, (Eigen::VectorXd(7) << 0, 0.5, 0, 0, 0, 0, 0).finished(), model);
    EXPECT_FALSE(turned.obstacle_collision) << "bending joint 2 swings link 4 away from the block";
  }
}

TEST(CollisionWorld, SelfCollisionSkipsAdjacentLinksAndChecksAPairThatCanCollide) {
  const RobotGeometry geometry = RobotGeometry::FromModel(Iiwa());
  CollisionWorldOptions options = WorldOptions(CollisionModel::kCapsules);
  options.self_collision.samples = 2000;
  const CollisionWorld world(Iiwa(), geometry, {}, options);
  const SelfCollisionMatrix& m = world.self_collision();
  for (int i = 0; i + 1 < geometry.num_links(); ++i) EXPECT_EQ(m.at(i, i + 1), PairCheck::kAdjacent) << i;
  // Links 0 and 6 (base and wrist) meet when the arm folds down onto its base: a real, checked pair.
  EXPECT_EQ(m.at(0, 6), PairCheck::kChecked);
  EXPECT_GT(m.collisions(0, 6), 0);
  EXPECT_LT(m.collisions(0, 6), 2000);
  // Links 1 and 3 are both on the shoulder-elbow segment, never near each other.
  EXPECT_EQ(m.at(1, 3), PairCheck::kNeverColliding);
  // The folded configuration: joint 2 at +120 deg tips the upper arm 30 deg below the horizontal, joint 4
  // at -120 deg folds the forearm back under it, which brings the wrist down to the base.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q << 0, 2.0943, 0, -2.0943, 0, 2.0943, 0;
  ClearanceResult r = Query(world, q, CollisionModel::kCapsules);
  ASSERT_TRUE(r.self_checked);
  // The check by the test's own geometry: the fitted capsules posed by JointFrames, the segment-segment
  // distance of every checked pair (tests/clearance_oracle.h), minimum; the witness points lie on the
  // two capsules' surfaces at that distance.
  const double folded = srsplan::testing::CapsuleSelfDistance(Iiwa(), geometry, m, q);
  EXPECT_LT(folded, 0.0) << "the folded arm's wrist should reach into its base";
  EXPECT_NEAR(r.self.distance_m, folded, 1e-9);
  EXPECT_TRUE(r.self_collision);
  EXPECT_TRUE(world.self_collision().IsChecked(r.self.link_a, r.self.link_b));
  EXPECT_FALSE(r.obstacle_collision);
  // And over random configurations (clear of themselves: the sampled pairs rarely meet).
  const std::uint64_t seed = 43;
  std::mt19937_64 rng(seed);
  for (int s = 0; s < 40; ++s) {
    const Eigen::VectorXd qs = RandomJoints(Iiwa(), rng);
    SCOPED_TRACE(Reproducer("self", seed, s, qs));
    const ClearanceResult rs = Query(world, qs, CollisionModel::kCapsules);
    const double expected = srsplan::testing::CapsuleSelfDistance(Iiwa(), geometry, m, qs);
    EXPECT_NEAR(rs.self.distance_m, expected, 1e-9);
    EXPECT_EQ(rs.self_collision, expected <= 0.0);
    if (expected > 0.0) {
      EXPECT_NEAR((rs.self.p_a_B - rs.self.p_b_B).norm(), expected, 1e-9);
    }
  }
}

TEST(CollisionWorld, SelfCollisionPairsCanBeSkippedOrForcedByName) {
  const RobotGeometry geometry = RobotGeometry::FromModel(Iiwa());
  CollisionWorldOptions options = WorldOptions(CollisionModel::kCapsules);
  options.self_collision.skip = {{"iiwa_link_0", "iiwa_link_6"}};
  options.self_collision.check = {{"iiwa_link_2", "iiwa_link_3"}};
  const CollisionWorld world(Iiwa(), geometry, {}, options);
  EXPECT_EQ(world.self_collision().at(0, 6), PairCheck::kSkippedByUser);
  EXPECT_EQ(world.self_collision().at(2, 3), PairCheck::kCheckedByUser);
  // Forcing an adjacent pair whose capsules overlap at the joint makes every configuration collide.
  const ClearanceResult r = Query(world, Eigen::VectorXd::Zero(7), CollisionModel::kCapsules);
  EXPECT_TRUE(r.self_collision);
  EXPECT_EQ(r.self.link_a, 2);
  EXPECT_EQ(r.self.link_b, 3);
  options.self_collision.check = {{"iiwa_link_2", "no_such_link"}};
  try {
    CollisionWorld bad(Iiwa(), geometry, {}, options);
    FAIL() << "expected an error";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr("self_collision.check: unknown link 'no_such_link' (links: iiwa_link_0, "));
  }
}

TEST(CollisionWorld, IgnoredPairsAreNotCheckedAndUnknownNamesAreErrors) {
  const RobotGeometry geometry = RobotGeometry::FromModel(Iiwa());
  Eigen::Isometry3d table = Eigen::Isometry3d::Identity();
  table.translation().z() = 0.02;  // through the base
  CollisionWorldOptions options = WorldOptions(CollisionModel::kCapsules);
  options.self_collision.enabled = false;
  const CollisionWorld touching(Iiwa(), geometry, {Plane("table", table)}, options);
  EXPECT_TRUE(Query(touching, Eigen::VectorXd::Zero(7), CollisionModel::kCapsules).collision);
  options.ignored_pairs = {{"iiwa_link_0", "table"}};
  const CollisionWorld world(Iiwa(), geometry, {Plane("table", table)}, options);
  const ClearanceResult r = Query(world, Eigen::VectorXd::Zero(7), CollisionModel::kCapsules);
  EXPECT_FALSE(r.collision);
  EXPECT_TRUE(std::isinf(r.links[0].distance_m));
  EXPECT_EQ(r.links[0].obstacle, -1);
  EXPECT_EQ(geometry.link(r.closest_link).name, "iiwa_link_1");
  options.ignored_pairs = {{"iiwa_link_0", "chair"}};
  try {
    CollisionWorld bad(Iiwa(), geometry, {Plane("table", table)}, options);
    FAIL() << "expected an error";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()), "ignored pair: unknown obstacle 'chair' (obstacles: table)");
  }
}

TEST(CollisionWorld, BadObstaclesAndBadJointsAreReported) {
  const RobotGeometry geometry = RobotGeometry::FromModel(Iiwa());
  try {
    CollisionWorld bad(Iiwa(), geometry, {WorldBox("crate", {0.1, -0.2, 0.1}, {1, 0, 0})});
    FAIL() << "expected an error";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()), "obstacle 'crate' (0): size_m: expected three positive numbers, got [0.1, -0.2, 0.1]");
  }
  try {
    CollisionWorld bad(Iiwa(), geometry, {Sphere("ball", 0.1, {1, 0, 0}), Sphere("ball", 0.2, {0, 1, 0})});
    FAIL() << "expected an error";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()), "obstacle 'ball': the name is used twice");
  }
  CollisionWorldOptions options;
  options.self_collision.samples = 10;
  const CollisionWorld world(Iiwa(), geometry, {Sphere("ball", 0.1, {1, 0, 0})}, options);
  auto ws = world.MakeWorkspace();
  ClearanceResult r;
  world.Evaluate(Eigen::VectorXd::Zero(6), *ws, &r);
  EXPECT_EQ(r.status, ClearanceStatus::kInvalidInput);
  EXPECT_EQ(to_string(r.status), "invalid_input");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[2] = std::nan("");
  world.Evaluate(q, *ws, &r);
  EXPECT_EQ(r.status, ClearanceStatus::kInvalidInput);
  EXPECT_EQ(ParseCollisionModel("capsules"), CollisionModel::kCapsules);
  EXPECT_EQ(ParseCollisionModel("mesh"), CollisionModel::kMesh);
  EXPECT_FALSE(ParseCollisionModel("spheres").has_value());
}

TEST(CollisionWorld, RepeatedQueriesGiveTheSameBitsAndModelsAreOrderedByContainment) {
  const std::uint64_t seed = 31;
  std::mt19937_64 rng(seed);
  const RobotGeometry geometry = RobotGeometry::FromModel(Iiwa());
  const std::vector<Obstacle> scene = RandomScene(rng, 6);
  CollisionWorldOptions options = WorldOptions(CollisionModel::kCapsules);
  options.self_collision.enabled = false;
  const CollisionWorld world(Iiwa(), geometry, scene, options);
  auto ws1 = world.MakeWorkspace();
  auto ws2 = world.MakeWorkspace();
  for (int s = 0; s < 10; ++s) {
    const Eigen::VectorXd q = RandomJoints(Iiwa(), rng);
    SCOPED_TRACE(Reproducer("containment", seed, s, q));
    ClearanceResult a, b, convex, mesh;
    world.Evaluate(q, *ws1, &a);
    world.Evaluate(q, *ws2, &b);
    world.Evaluate(q, CollisionModel::kConvex, *ws1, &convex);
    world.Evaluate(q, CollisionModel::kMesh, *ws2, &mesh);
    for (int k = 0; k < geometry.num_links(); ++k) {
      const auto kk = static_cast<std::size_t>(k);
      EXPECT_EQ(a.links[kk].distance_m, b.links[kk].distance_m);
      EXPECT_EQ(a.links[kk].p_link_B, b.links[kk].p_link_B);
      // capsule contains hull contains mesh: distances grow (penetrations shrink) in that order.
      EXPECT_LE(a.links[kk].distance_m, convex.links[kk].distance_m + 1e-6) << k;
      EXPECT_LE(convex.links[kk].distance_m, mesh.links[kk].distance_m + 1e-6) << k;
    }
  }
}

TEST(CollisionWorld, OneWorldServesTwoThreadsWithTheirOwnWorkspaces) {
  const std::uint64_t seed = 37;
  std::mt19937_64 rng(seed);
  const RobotGeometry geometry = RobotGeometry::FromModel(Iiwa());
  const std::vector<Obstacle> scene = RandomScene(rng, 5);
  CollisionWorldOptions options = WorldOptions(CollisionModel::kConvex);
  const CollisionWorld world(Iiwa(), geometry, scene, options);
  std::vector<Eigen::VectorXd> qs;
  for (int s = 0; s < 40; ++s) qs.push_back(RandomJoints(Iiwa(), rng));
  auto run = [&](std::vector<double>* out) {
    auto ws = world.MakeWorkspace();
    ClearanceResult r;
    for (const Eigen::VectorXd& q : qs) {
      world.Evaluate(q, *ws, &r);
      out->push_back(r.min_clearance_m);
      out->push_back(r.self.distance_m);
    }
  };
  std::vector<double> alone, first, second;
  run(&alone);
  std::thread a(run, &first), b(run, &second);
  a.join();
  b.join();
  EXPECT_EQ(first, alone);
  EXPECT_EQ(second, alone);
}


}  // namespace
}  // namespace srsplan
